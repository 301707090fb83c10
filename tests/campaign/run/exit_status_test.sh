#!/bin/bash
# Exit statuses are the same under mpirun as with one rank:
#  1. a usage error is status 2 in every binary (not CLI11's 105-114), printed once;
#  2. SIGINT, SIGTERM and SIGHUP end a run with status 3 (every running job checkpointed) with
#     one rank, and through jamcampaign-mpirun with two; the same command completes it;
#  3. a store of another campaign is refused with status 2, a message, no MPI_Abort banner and
#     nothing written beside it;
#  4. a run that cannot start (MPI's session folder, TMPDIR, not a writable folder) ends with
#     status 4 and says why, for --status and --dry-run too: not MPI's 1, "complete with failed
#     jobs", which the sbatch script would take for the end of the campaign.
# Usage: exit_status_test.sh BIN_FOLDER CAMPAIGN.json
source "$(dirname "$(realpath "$0")")/scratch_run.sh"
expect() {  # expect STATUS COMMAND...: runs it (60 s at most) into out.log
  local want=$1 status
  shift
  timeout 60 "$@" > out.log 2>&1; status=$?
  [ "$status" -eq "$want" ] || fail "$* gave status $status, not $want: $(tail -3 out.log)"
}

for binary in jamcampaign jamjob jamanalyze jambench; do
  expect 2 "$bin/$binary" --no-such-option
  grep -q "Run with --help" out.log || fail "$binary: no usage message"
  expect 0 "$bin/$binary" --help
done
expect 2 "$bin/jamcampaign"                               # no campaign file
expect 2 "$bin/jamcampaign" "$campaign" --status x.h5     # two requests
expect 2 "$bin/jamcampaign" "$campaign" --cores 4         # a planning option without --dry-run
expect 2 "$bin/jamcampaign" "$campaign" --checkpoint-seconds x
expect 2 "$bin/jamjob"                                    # no job file
expect 2 "$bin/jambench" --steps 10                       # no packing
expect 2 "$bin/jamcampaign-mpirun"
expect 2 mpirun -n 2 "$bin/jamcampaign" --no-such-option
[ "$(grep -c "no-such-option" out.log)" -eq 1 ] || fail "2 ranks printed the usage error more than once"
[ -e "$(basename "$campaign" .json).h5" ] && fail "a usage error wrote a store"
echo "ok: usage errors end with status 2 in every binary, printed once under mpirun"

# interrupt SIGNAL NAME COMMAND...: starts the run, signals it while a job is under way (a process
# of the run stopped inside it by the freeze hook, then continued), expects 3.
interrupt() {
  local signal=$1 name=$2 status
  shift 2
  # Job control on: a background job of a script would otherwise ignore SIGINT from its start
  # (and a shell script, the wrapper, could not trap it), unlike a command run from a terminal.
  set -m
  freeze_after 200 "$name.frozen" "$@" "$campaign" --store "$name.h5" > "$name.log" 2>&1
  set +m
  wait_for_freeze "$name.frozen" || fail "SIG$signal to $*: the run ended before a job was under way"
  kill "-$signal" "$leader"
  continue_run
  wait "$leader"; status=$?
  [ "$status" -eq 3 ] || fail "SIG$signal to $* gave status $status, not 3: $(tail -5 "$name.log")"
  grep -q "\[interrupted\]" "$name.log" || fail "SIG$signal to $*: no job checkpointed"
  "$bin/jamcampaign" "$campaign" --store "$name.h5" > "$name-resumed.log" 2>&1 ||
    fail "resume after SIG$signal: $(tail -5 "$name-resumed.log")"
  grep -q "(resumed)" "$name-resumed.log" || fail "after SIG$signal no job resumed from its checkpoint"
}
interrupt INT one-rank-int "$bin/jamcampaign"
interrupt TERM one-rank-term "$bin/jamcampaign"
interrupt INT two-ranks-int "$bin/jamcampaign-mpirun" 2
interrupt TERM two-ranks-term "$bin/jamcampaign-mpirun" 2
# Under nohup (SIGHUP ignored from the start, as this test then is) a run rightly ignores SIGHUP.
if (( 0x$(awk '/^SigIgn/ { print $2 }' /proc/$$/status) & 1 )); then
  echo "ok: SIGINT and SIGTERM end with status 3 on one rank and through jamcampaign-mpirun on two (SIGHUP is ignored here: not tried)"
else
  interrupt HUP one-rank-hup "$bin/jamcampaign"
  interrupt HUP two-ranks-hup "$bin/jamcampaign-mpirun" 2  # the launcher must not die and leave mpirun
  echo "ok: SIGINT, SIGTERM and SIGHUP end with status 3 on one rank and through jamcampaign-mpirun on two"
fi

sed 's/"seed": 7/"seed": 8/' "$campaign" > other.json
cp one-rank-int.h5 other.h5
expect 2 mpirun -n 2 "$bin/jamcampaign" other.json --store other.h5
grep -q "holds campaign" out.log || fail "no message naming the other campaign: $(cat out.log)"
grep -qi "MPI_ABORT" out.log && fail "a refusal printed MPI_Abort's banner: $(cat out.log)"
cmp -s one-rank-int.h5 other.h5 || fail "the refused store was modified"
for beside in other.h5.lock other.h5.jobs other.h5.writing; do
  [ -e "$beside" ] && fail "a refusal left $beside"
done
echo "ok: another campaign's store refused with status 2, no MPI_Abort, nothing beside it"

for tmpdir in /etc/hostname /nonexistent; do
  TMPDIR=$tmpdir expect 4 "$bin/jamcampaign" --version
  TMPDIR=$tmpdir expect 4 "$bin/jamcampaign" --status nowhere.h5
  TMPDIR=$tmpdir expect 4 "$bin/jamcampaign" "$campaign" --dry-run
  TMPDIR=$tmpdir expect 4 "$bin/jamcampaign" "$campaign" --store t.h5
  grep -q "cannot start: TMPDIR=$tmpdir is not a folder" out.log || fail "TMPDIR=$tmpdir: $(cat out.log)"
done
[ -e t.h5 ] && fail "a run that could not start wrote a store"
echo "ok: a run that cannot start (TMPDIR not a folder) ends with status 4 and says why"
