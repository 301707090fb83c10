#!/bin/bash
# A job that fails (a numerical blow-up) is recorded as failed with its reason and no numbers,
# the job that starts from it fails too, the good job is done, the summary lists the failures,
# the exit status is 1, and running again changes nothing.
# Usage: failure_test.sh BIN_FOLDER CAMPAIGN.json
source "$(dirname "$(realpath "$0")")/scratch_run.sh"
mpirun -n 2 --oversubscribe "$jamcampaign" "$campaign" --store failing.h5 > run.log 2>&1
status=$?
[ "$status" -eq 1 ] || fail "exit status $status, not 1: $(tail -5 run.log)"
grep -q "failed: job 0 (unstable 0)" run.log || fail "the summary does not list the blow-up"
grep -q "failed: job 1 (after_unstable 0): its starting specimen's job 0 failed" run.log ||
  fail "the dependent job is not listed as failed"
"$digest" failing.h5 > digest.txt || fail "digest"
grep -q "^0 [0-9a-f]* failed .*" digest.txt || fail "job 0 not failed in the store"
grep -qi "blow\|non-finite\|overlap\|energy" <(grep "^0 " digest.txt) || fail "no reason stored: $(cat digest.txt)"
grep -q "^1 [0-9a-f]* failed its starting specimen" digest.txt || fail "job 1 not failed in the store"
grep -q "^2 [0-9a-f]* done rows" digest.txt || fail "the good job is not done"
mpirun -n 2 --oversubscribe "$jamcampaign" "$campaign" --store failing.h5 > again.log 2>&1
[ $? -eq 1 ] || fail "a second run did not report the failures again"
"$digest" failing.h5 | diff digest.txt - || fail "a second run changed the store"
echo "ok: blow-up recorded with its reason, dependant failed, good job done, exit 1"
