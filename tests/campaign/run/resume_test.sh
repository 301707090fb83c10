#!/bin/bash
# The campaign engine's promises, on the tiny campaign:
#  1. 1, 2 and 3 ranks write the same numbers, bit for bit (rank 0 runs jobs too);
#  2. SIGKILL of the whole run, at random moments and inside jobs (a rank stopped there by the
#     freeze hook), then the same command, until it completes, gives the same numbers as an
#     uninterrupted run;
#  3. SIGUSR1 makes every rank checkpoint and exit with status 3; the same command finishes it;
#  4. a store of another campaign is refused (status 2), and a damaged store is rebuilt.
# Usage: resume_test.sh BIN_FOLDER CAMPAIGN.json
source "$(dirname "$(realpath "$0")")/scratch_run.sh"
mpi() { mpirun -n "$1" --oversubscribe "${@:2}"; }
# SIGKILL to every process of the run's session: mpirun and its ranks (which Open MPI puts in
# process groups of their own). Ranks that survive their launcher would stop by themselves
# (they watch it), but not at once.
kill_session() {
  pkill -KILL -s "$1" 2>/dev/null
  wait "$1" 2>/dev/null
  while pgrep -s "$1" > /dev/null; do sleep 0.05; done
}

mpi 2 "$jamcampaign" "$campaign" --store reference.h5 > reference.log 2>&1 || fail "reference run: $(tail -5 reference.log)"
"$digest" reference.h5 > reference.digest || fail "digest of the reference"
grep -q " done rows " reference.digest || fail "no finished job in the reference"
[ -e reference.h5.jobs ] && fail "job files left after a complete campaign"

"$jamcampaign" "$campaign" --store one-rank.h5 > one-rank.log 2>&1 || fail "one-rank run"
"$digest" one-rank.h5 | diff reference.digest - || fail "1 rank and 2 ranks differ"
mpi 3 "$jamcampaign" "$campaign" --store three-ranks.h5 > three-ranks.log 2>&1 || fail "three-rank run"
"$digest" three-ranks.h5 | diff reference.digest - || fail "3 ranks and 2 ranks differ"
# Every rank runs jobs, rank 0 (the master) too.
grep -q "on rank 0:" reference.log || fail "rank 0 ran no job on 2 ranks"
echo "ok: 1 rank = 2 ranks = 3 ranks, rank 0 running jobs beside the master"

# SIGKILL at random moments (the run's own session: mpirun and every rank), without a count of
# where they land: some before a job, some in a write of the store or of a checkpoint. A store of
# its own, so that a quick machine finishing it here leaves the kills at an event below theirs.
for attempt in $(seq 1 6); do
  setsid mpirun -n 2 --oversubscribe "$jamcampaign" "$campaign" --store random.h5 \
    --checkpoint-seconds 0.05 >> random.log 2>&1 &
  leader=$!
  sleep "0.$((RANDOM % 9 + 1))"
  kill -0 "$leader" 2>/dev/null || break
  kill_session "$leader"
done
"$jamcampaign" "$campaign" --store random.h5 >> random.log 2>&1 || fail "resume after random kills: $(tail -5 random.log)"
"$digest" random.h5 | diff reference.digest - || fail "killed at random moments and resumed differs from the reference"
# SIGKILL inside a job, at an event: each run goes until one of its ranks, after a random number
# of steps, stops inside a job with its checkpoint written (the freeze hook), then the whole run
# is killed; the same command again, until it completes.
kills=0 mid_job=0
for attempt in $(seq 1 15); do
  freeze_after $((RANDOM % 4000 + 500)) frozen.pid setsid mpirun -n 2 --oversubscribe \
    "$jamcampaign" "$campaign" --store killed.h5 --checkpoint-seconds 1000 >> killed.log 2>&1
  if wait_for_freeze frozen.pid; then
    compgen -G "killed.h5.jobs/*.jobstate" > /dev/null && mid_job=$((mid_job + 1))
    kill_session "$leader"
    kills=$((kills + 1))
  else
    wait "$leader"; status=$?
    [ "$status" -eq 0 ] || fail "a resumed run ended with status $status: $(tail -5 killed.log)"
    break
  fi
done
[ "$kills" -ge 2 ] || fail "only $kills kills landed; the campaign is too short for the test"
[ "$mid_job" -eq "$kills" ] || fail "$((kills - mid_job)) of $kills kills found no checkpoint of the stopped job"
"$jamcampaign" "$campaign" --store killed.h5 > after-kills.log 2>&1 || fail "final resume: $(grep -v "^ " after-kills.log | tail -5)"
grep -q "(resumed)" killed.log after-kills.log || fail "no job resumed from its checkpoint"
"$digest" killed.h5 | diff reference.digest - || fail "killed and resumed differs from the reference"
echo "ok: SIGKILLs at random moments, and $kills inside a job (each resumed from its checkpoint), same numbers"

# SIGUSR1: checkpoint and exit 3, then resume.
# Signalled while a job is under way: a rank stopped inside it (the freeze hook), then continued.
freeze_after 200 frozen.pid setsid mpirun -n 2 --oversubscribe "$jamcampaign" "$campaign" \
  --store signalled.h5 > signalled.log 2>&1
wait_for_freeze frozen.pid || fail "the run ended before a job was under way: $(tail -5 signalled.log)"
kill -USR1 "$leader"
continue_run
wait "$leader"; status=$?
[ "$status" -eq 3 ] || fail "SIGUSR1 gave status $status, not 3: $(tail -5 signalled.log)"
grep -q "\[interrupted\]" signalled.log || fail "no job was interrupted by SIGUSR1"
mpi 2 "$jamcampaign" "$campaign" --store signalled.h5 >> signalled.log 2>&1 || fail "resume after SIGUSR1"
grep -q "(resumed)" signalled.log || fail "the interrupted job did not resume from its checkpoint"
"$digest" signalled.h5 | diff reference.digest - || fail "signalled and resumed differs"
echo "ok: SIGUSR1 checkpoints, exits 3 and resumes to the same numbers"

# Another campaign's store is refused and left alone.
sed 's/"seed": 7/"seed": 8/' "$campaign" > other.json
cp reference.h5 other.h5
mpi 2 "$jamcampaign" other.json --store other.h5 > other.log 2>&1; status=$?
[ "$status" -eq 2 ] || fail "a store of another campaign gave status $status, not 2"
grep -q "holds campaign" other.log || fail "no message naming the other campaign"
cmp -s reference.h5 other.h5 || fail "the refused store was modified"
[ -e other.h5.writing ] && fail "a refusal left a write marker"
mpi 2 "$jamcampaign" other.json --store other.h5 > other.log 2>&1; status=$?
[ "$status" -eq 2 ] || fail "a second refusal gave status $status, not 2"
cmp -s reference.h5 other.h5 || fail "the store was modified on the second refusal"
echo "ok: another campaign's store refused, twice, untouched"

# A second run on a store in use stops (status 4) and leaves the first alone.
# The first run is held inside a job (the freeze hook) while the second tries, then continued.
freeze_after 200 busy.pid "$jamcampaign" "$campaign" --store busy.h5 > busy.log 2>&1
first=$leader
wait_for_freeze busy.pid || fail "the first run ended before a job was under way"
"$jamcampaign" "$campaign" --store busy.h5 > busy-second.log 2>&1; status=$?
continue_run
[ "$status" -eq 4 ] || fail "a second run on a busy store gave status $status, not 4"
grep -q "another jamcampaign is running" busy-second.log || fail "no message about the busy store"
wait "$first" || fail "the first run failed after a second one was refused"
"$digest" busy.h5 | diff reference.digest - || fail "the busy store differs"
echo "ok: a second run on a store in use is refused"

# A damaged store (cut short) is set aside and rebuilt from the job files of an interrupted run.
freeze_after 1500 frozen.pid setsid mpirun -n 2 --oversubscribe "$jamcampaign" "$campaign" \
  --store damaged.h5 > damaged.log 2>&1
wait_for_freeze frozen.pid || fail "the run ended before a job was under way"
kill_session "$leader"
truncate -s 1000 damaged.h5
mpi 2 "$jamcampaign" "$campaign" --store damaged.h5 >> damaged.log 2>&1 || fail "rebuild of a damaged store: $(tail -5 damaged.log)"
"$digest" damaged.h5 | diff reference.digest - || fail "rebuilt store differs"
echo "ok: damaged store rebuilt to the same numbers"
