#!/bin/bash
# Damaged job files heal, to the same numbers as an uninterrupted run:
#  1. a checkpoint (.jobstate) with a flipped byte, or cut short, is set aside and its job runs
#     from its start;
#  2. a finished job's .result that later jobs start from, damaged, is set aside and that job
#     runs again before them;
#  3. a complete store with 20 kB zeroed is not reported complete, and is set aside and rebuilt.
# Usage: heal_test.sh BIN_FOLDER CAMPAIGN.json
source "$(dirname "$(realpath "$0")")/scratch_run.sh"
flip_byte() {  # flip one bit of the byte in the middle of a file
  local size offset byte
  size=$(stat -c %s "$1"); offset=$((size / 2))
  byte=$(od -An -tu1 -j "$offset" -N1 "$1" | tr -d ' ')
  printf "$(printf '\\%03o' $((byte ^ 4)))" | dd of="$1" bs=1 seek="$offset" conv=notrunc status=none
}

"$jamcampaign" "$campaign" --store reference.h5 > reference.log 2>&1 || fail "reference run: $(tail -3 reference.log)"
"$digest" reference.h5 > reference.digest || fail "digest of the reference"

# interrupt STORE STEPS: runs the campaign on one rank until it has run STEPS steps and stopped
# inside a job (the freeze hook), then SIGUSR1; the run checkpoints that job and ends with 3.
interrupt() {
  freeze_after "$2" "$1.frozen" "$jamcampaign" "$campaign" --store "$1" > "$1.log" 2>&1
  wait_for_freeze "$1.frozen" || fail "$1: the run ended before $2 steps: $(tail -3 "$1.log")"
  kill -USR1 "$leader"
  continue_run
  wait "$leader"; local status=$?
  [ "$status" -eq 3 ] || fail "$1: SIGUSR1 gave status $status, not 3: $(tail -3 "$1.log")"
}

for damage in flip cut; do
  interrupt "$damage.h5" 200
  checkpoint=$(ls "$damage.h5.jobs/"*.jobstate | head -1)
  [ -f "$checkpoint" ] || fail "no checkpoint to damage"
  if [ "$damage" = flip ]; then flip_byte "$checkpoint"; else truncate -s 100 "$checkpoint"; fi
  "$jamcampaign" "$campaign" --store "$damage.h5" > "$damage-again.log" 2>&1 || fail "$damage: the rerun failed: $(tail -3 "$damage-again.log")"
  grep -q "restarts from its start" "$damage-again.log" || fail "$damage: no word of the damaged checkpoint: $(head -5 "$damage-again.log")"
  "$digest" "$damage.h5" | diff reference.digest - || fail "$damage: the healed store differs"
  echo "ok: a checkpoint damaged ($damage) is set aside and its job restarted, same numbers"
done

# The dense specimen the shear job starts from finished, the shear not yet (it is handed out
# next, being the longest ready job): damage the results. One rank runs the jobs one after the
# other in the reference's order, so the run stops 100 steps past the source's last step.
source=$("$jamcampaign" "$campaign" --dry-run | grep -o "from job [0-9]*" | head -1 | awk '{print $3}')
[ -n "$source" ] || fail "no job starts from another in the dry-run's listing"
through_source=$(sed -n 's/^\[done\] job \([0-9]*\) .*: [0-9.]* s, \([0-9]*\) steps.*/\1 \2/p' reference.log |
  awk -v s="$source" '{ n += $2 } $1 == s { print n; exit }')
[ -n "$through_source" ] || fail "job $source not in the reference's log"
interrupt result.h5 $((through_source + 100))
grep -q "^\[done\] job 4 " result.h5.log && fail "the shear job finished before the interruption"
for result in result.h5.jobs/*.result; do
  flip_byte "$result"
done
"$jamcampaign" "$campaign" --store result.h5 > result-again.log 2>&1 || fail "result: the rerun failed: $(tail -3 result-again.log)"
grep -q "runs again for the jobs that start from it" result-again.log || fail "no word of the damaged result: $(head -5 result-again.log)"
"$digest" result.h5 | diff reference.digest - || fail "a rerun after a damaged result differs"
echo "ok: a damaged result is set aside and its job runs again before the jobs that start from it"

# A complete store with 20 kB in its middle zeroed: its data no longer read back, so --status does
# not call it complete, and the same command sets it aside and builds it again.
cp reference.h5 zeroed.h5
size=$(stat -c %s zeroed.h5)
dd if=/dev/zero of=zeroed.h5 bs=1 seek=$((size / 2)) count=20000 conv=notrunc status=none
"$jamcampaign" --status zeroed.h5 > zeroed-status.log 2>&1; status=$?
[ "$status" -ne 0 ] || fail "--status of a zeroed store gave status 0: $(cat zeroed-status.log)"
grep -q "complete" zeroed-status.log && fail "a zeroed store reported complete: $(cat zeroed-status.log)"
"$jamcampaign" "$campaign" --store zeroed.h5 > zeroed.log 2>&1 || fail "rerun of a zeroed store: $(tail -3 zeroed.log)"
grep -q "does not read back\|damaged" zeroed.log || fail "no word of the zeroed store: $(head -5 zeroed.log)"
compgen -G "zeroed.h5.damaged-*" > /dev/null || fail "the zeroed store was not set aside"
"$digest" zeroed.h5 | diff reference.digest - || fail "the store rebuilt after zeroing differs"
echo "ok: a zeroed complete store is not reported complete, and is set aside and built again"
