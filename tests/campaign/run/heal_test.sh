#!/bin/bash
# Damaged job files heal, to the same numbers as an uninterrupted run:
#  1. a checkpoint (.jobstate) with a flipped byte, or cut short, is set aside and its job runs
#     from its start;
#  2. a finished job's .result that later jobs start from, damaged, is set aside and that job
#     runs again before them.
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

# interrupt STORE UNTIL: runs the campaign until UNTIL (a shell test) holds, then SIGUSR1.
interrupt() {
  "$jamcampaign" "$campaign" --store "$1" --checkpoint-seconds 0.05 > "$1.log" 2>&1 &
  local run=$!
  for wait in $(seq 1 400); do
    eval "$2" && break
    sleep 0.02
  done
  kill -USR1 "$run"
  wait "$run"; local status=$?
  [ "$status" -eq 3 ] || fail "$1: SIGUSR1 gave status $status, not 3 (the run ended first?): $(tail -3 "$1.log")"
}

for damage in flip cut; do
  interrupt "$damage.h5" "compgen -G '$damage.h5.jobs/*.jobstate' > /dev/null"
  checkpoint=$(ls "$damage.h5.jobs/"*.jobstate | head -1)
  [ -f "$checkpoint" ] || fail "no checkpoint to damage"
  if [ "$damage" = flip ]; then flip_byte "$checkpoint"; else truncate -s 100 "$checkpoint"; fi
  "$jamcampaign" "$campaign" --store "$damage.h5" > "$damage-again.log" 2>&1 || fail "$damage: the rerun failed: $(tail -3 "$damage-again.log")"
  grep -q "restarts from its start" "$damage-again.log" || fail "$damage: no word of the damaged checkpoint: $(head -5 "$damage-again.log")"
  "$digest" "$damage.h5" | diff reference.digest - || fail "$damage: the healed store differs"
  echo "ok: a checkpoint damaged ($damage) is set aside and its job restarted, same numbers"
done

# The dense specimen the shear job starts from finished, the shear not yet (it is handed out
# next, being the longest ready job): damage the results.
source=$("$jamcampaign" "$campaign" --dry-run | grep -o "from job [0-9]*" | head -1 | awk '{print $3}')
[ -n "$source" ] || fail "no job starts from another in the dry-run's listing"
interrupt result.h5 "grep -q '^\[done\] job $source ' result.h5.log"
grep -q "^\[done\] job 4 " result.h5.log && fail "the shear job finished before the interruption"
for result in result.h5.jobs/*.result; do
  flip_byte "$result"
done
"$jamcampaign" "$campaign" --store result.h5 > result-again.log 2>&1 || fail "result: the rerun failed: $(tail -3 result-again.log)"
grep -q "runs again for the jobs that start from it" result-again.log || fail "no word of the damaged result: $(head -5 result-again.log)"
"$digest" result.h5 | diff reference.digest - || fail "a rerun after a damaged result differs"
echo "ok: a damaged result is set aside and its job runs again before the jobs that start from it"
