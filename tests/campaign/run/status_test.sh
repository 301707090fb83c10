#!/bin/bash
# Watching a run: status lines carry a timestamp; jamcampaign --status STORE, read-only, reports a
# running campaign (done, running, failed, remaining, throughput, time left, a job's live state),
# one stopped before its end, one whose master was killed, and a complete one; a resumed job's
# wall time counts its earlier run. The running campaign is one stopped inside a job by the test
# hook, so that nothing depends on how fast the machine is.
# Usage: status_test.sh BIN_FOLDER CAMPAIGN.json
source "$(dirname "$(realpath "$0")")/scratch_run.sh"
status() { "$bin/jamcampaign" --status store.h5 > status.log 2>&1 || fail "--status failed: $(cat status.log)"; }

# A process of the run is stopped inside a job by the test hook (scratch_run.sh's freeze_after):
# the run is under way whatever the machine's speed, with the job's checkpoint and live state.
freeze_after 300 store.frozen "$bin/jamcampaign-mpirun" 2 "$campaign" --store store.h5 \
  --status-seconds 0.2 --checkpoint-seconds 0.1 > run.log 2>&1
wait_for_freeze store.frozen || fail "the run ended before a job was under way: $(tail -3 run.log)"
status
cat status.log
grep -q "running on 2 workers" status.log || fail "a running campaign not reported running"
grep -Eq "[0-9]+ done, [0-9]+ running, 0 failed, [0-9]+ remaining of 5 jobs" status.log ||
  fail "no job counts"
grep -q "running: job [0-9]* (.*) on rank [01] for" status.log || fail "no running job listed"
grep -q "particle-steps/s per worker" status.log || fail "no throughput"
grep -q " left" status.log || fail "no time left"
# The stopped job's live state, from its worker's live file, in the JSON status and the text.
"$bin/jamcampaign" --status store.h5 --format json > status.json 2> status.err ||
  fail "--status --format json: $(cat status.err)"
live=$(/usr/bin/python3 -c '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["state"] == "running", d["state"]
for r in d["running"]:
    if r.get("stage"):
        missing = [k for k in ("job", "set", "index", "stage", "strain_1", "p", "q", "z", "steps",
                               "steps_per_second", "eta_seconds") if k not in r]
        assert not missing, missing
        print(r["stage"], r["steps"])
        break' status.json) || fail "--status --format json: $(cat status.json)"
[ -n "$live" ] || fail "no running job's live state: $(cat status.json)"
"$bin/jamcampaign" --status store.h5 | grep -q "running: .* eps_1 .* p' .* Z .* steps" ||
  fail "the text status shows no live state"
kill -USR1 "$leader"
continue_run
wait "$leader"; code=$?
[ "$code" -eq 3 ] || fail "the stopped run gave status $code, not 3"
grep -Eq "^[0-9]{4}-[0-9]{2}-[0-9]{2} [0-9]{2}:[0-9]{2}:[0-9]{2} status: " run.log ||
  fail "status lines without a timestamp: $(grep status: run.log | head -2)"
after=$(sha256sum < store.h5)
status
grep -q "stopped before its end" status.log || fail "a stopped campaign not reported: $(cat status.log)"
[ "$(sha256sum < store.h5)" = "$after" ] || fail "--status changed the store"
echo "ok: --status on a running and a stopped campaign (live state: $live), status lines time-stamped"

# The job interrupted above reports, resumed, its earlier run's time too.
interrupted=$(grep -o "\[interrupted\] job [0-9]*" run.log | head -1 | awk '{print $3}')
earlier=$(grep "\[interrupted\] job $interrupted " run.log | head -1 | sed 's/.* after \([0-9.]*\) s.*/\1/')
"$bin/jamcampaign" "$campaign" --store store.h5 > resumed.log 2>&1 || fail "resume: $(tail -3 resumed.log)"
total=$(grep "\[done\] job $interrupted .*(resumed)" resumed.log | sed 's/.*: \([0-9.]*\) s, .*/\1/')
[ -n "$total" ] || fail "job $interrupted did not resume: $(cat resumed.log)"
awk -v t="$total" -v e="$earlier" 'BEGIN { exit !(t + 0.05 >= e) }' ||
  fail "job $interrupted: resumed wall time $total s is less than its earlier run's $earlier s"
status
grep -q "complete" status.log || fail "a complete campaign not reported complete: $(cat status.log)"
grep -q "5 done, 0 running, 0 failed, 0 remaining of 5 jobs" status.log || fail "wrong counts: $(cat status.log)"
"$bin/jamcampaign" --status store.h5 --format json | /usr/bin/python3 -c '
import json, sys
d = json.load(sys.stdin)
assert d["state"] == "complete" and d["done"] == 5 and d["running"] == [], d' ||
  fail "--status --format json of a complete store"
# A master killed outright (kill -9) is reported gone at once, not "running" until it is silent.
freeze_after 300 killed.frozen "$bin/jamcampaign-mpirun" 1 "$campaign" --store killed.h5 \
  --status-seconds 0.2 --checkpoint-seconds 0.1 > killed-run.log 2>&1
wait_for_freeze killed.frozen || fail "the run to kill ended first: $(tail -3 killed-run.log)"
master=$(/usr/bin/python3 -c 'import json; print(json.load(open("killed.h5.jobs/status.json"))["pid"])')
kill -9 "$master"
continue_run
wait "$leader" 2>/dev/null
"$bin/jamcampaign" --status killed.h5 > killed.log 2>&1
grep -q "is gone: it was killed" killed.log || fail "a killed master not reported: $(cat killed.log)"
"$bin/jamcampaign" --status nowhere.h5 > missing.log 2>&1; code=$?
[ "$code" -eq 2 ] || fail "--status of no store gave status $code, not 2"
# The plan refitted from the finished store: with --format json stdout is one JSON object.
"$bin/jamcampaign" "$campaign" --dry-run --calibrate store.h5 --format json > plan.json \
  2> calibration.log || fail "--calibrate failed: $(cat calibration.log)"
/usr/bin/python3 -c 'import json, sys; assert json.load(open(sys.argv[1]))["core_hours"] > 0' \
  plan.json || fail "--calibrate --format json is not one JSON object: $(head -3 plan.json)"
grep -q "measured" calibration.log || fail "no calibration table on stderr: $(cat calibration.log)"
echo "ok: a resumed job counts its earlier run ($earlier s, then $total s in all); complete store reported"
