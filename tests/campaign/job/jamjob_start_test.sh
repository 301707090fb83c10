#!/bin/bash
# jamjob --start takes a packing text file (the format of bench/packings/) and a LAMMPS data
# file of the same grains, and both give the same rows; it prints progress lines; SIGTERM
# checkpoints with status 3 and the same command resumes to the rows of an uninterrupted run.
# Usage: jamjob_start_test.sh JAMJOB
set -u
fail() { echo "FAIL: $*"; exit 1; }
jamjob=$(realpath "$1")
work=$(mktemp -d) && cd "$work" || fail "no scratch folder"
trap 'rm -rf "$work"' EXIT

# 40 grains at random in a 0.6 mm cube, as a packing and as a LAMMPS data file.
awk 'BEGIN { srand(7); L = 6e-4; n = 40; print "# N L"; print n, L;
             for (i = 0; i < n; i++) printf "%.17g %.17g %.17g\n", rand() * L, rand() * L, rand() * L }' > packing.txt
awk 'NR == 2 { n = $1; L = $2; print "from awk\n"; print n " atoms\n1 atom types\n";
               print "0 " L " xlo xhi\n0 " L " ylo yhi\n0 " L " zlo zhi\n\nAtoms # sphere\n" }
     NR > 2 { print NR - 2, 1, 1.7e-4, 2650, $1, $2, $3 }' packing.txt > packing.data
printf '{"stages": [{"relax": {"max_steps": 600, "check_interval": 100}}, {"save": {"name": "s"}}]}\n' > relax.json
"$jamjob" relax.json --start packing.txt --out from-packing > packing.log 2>&1 || fail "--start packing.txt: $(tail -3 packing.log)"
"$jamjob" relax.json --start packing.data --out from-data > data.log 2>&1 || fail "--start packing.data: $(tail -3 data.log)"
[ -f from-packing/s.jamstate ] || fail "no saved specimen from the packing"
grep -q '"status": "done"' from-data/summary.json || fail "the data file's job is not done"
cmp -s from-packing/rows.csv from-data/rows.csv || fail "the packing and the data file of the same grains gave different rows"
[ "$(wc -l < from-packing/rows.csv)" -gt 2 ] || fail "too few rows"
"$jamjob" relax.json --start from-packing/s.jamstate --out from-state > state.log 2>&1 || fail "--start s.jamstate: $(tail -3 state.log)"
printf 'not a packing\n' > junk.txt
"$jamjob" relax.json --start junk.txt --out junk > junk.log 2>&1; status=$?
[ "$status" -eq 2 ] || fail "a junk --start gave status $status, not 2"
grep -q "junk.txt" junk.log || fail "the junk file is not named: $(cat junk.log)"
[ ! -e junk ] || fail "a refused --start wrote its --out"

# Progress lines, SIGTERM, resume.
printf '{"stages": [{"insert": {"solid_fraction": 0.5, "side": 6e-4, "seed": 3}}, {"relax": {"max_steps": 2000000, "check_interval": 1000, "force_ratio": 1e-12, "gas_speed_per_diameter": 1e-30}}]}\n' > long.json
"$jamjob" long.json --out whole > whole.log 2>&1 || fail "the uninterrupted job: $(tail -3 whole.log)"
# Stopped inside the relaxation by the test hook (campaign/run/test_freeze.hpp) after 300 000
# of its 2e6 steps, whatever the machine's speed; signalled while stopped, then continued.
rm -f cut.frozen cut.frozen.claim
JAMCAMPAIGN_TEST_FREEZE_AFTER_STEPS=300000 JAMCAMPAIGN_TEST_FREEZE_MARKER=$work/cut.frozen \
  "$jamjob" long.json --out cut --status-seconds 0.01 > cut.log 2>&1 &
pid=$!
while [ ! -s cut.frozen ] && kill -0 "$pid" 2>/dev/null; do sleep 0.02; done
[ -s cut.frozen ] || fail "the job ended before the hook stopped it: $(tail -3 cut.log)"
# Stopped (state T) before it is continued: the marker comes just before the stop.
while [ "$(awk '{ print $3 }' "/proc/$pid/stat" 2>/dev/null)" != T ] && kill -0 "$pid" 2>/dev/null; do sleep 0.01; done
kill -TERM "$pid"
kill -CONT "$pid"
wait "$pid"; status=$?
# 300 000 steps of 40 grains take tens of status periods of 0.01 s on any machine.
grep -q "jamjob: stage 2 of 2 (relax), [0-9]* steps" cut.log || fail "no progress line: $(cat cut.log)"
[ "$status" -eq 3 ] || fail "SIGTERM gave status $status, not 3: $(tail -3 cut.log)"
[ -f cut/checkpoint.jobstate ] || fail "no checkpoint after SIGTERM"
grep -q "run the same command to resume" cut.log || fail "no resume hint: $(tail -3 cut.log)"
"$jamjob" long.json --out cut > resumed.log 2>&1 || fail "the resumed job: $(tail -3 resumed.log)"
grep -q "resumed from" resumed.log || fail "the job did not resume: $(cat resumed.log)"
cmp -s whole/rows.csv cut/rows.csv || fail "interrupted and resumed rows differ from the uninterrupted ones"
[ ! -e cut/checkpoint.jobstate ] || fail "the implicit checkpoint was left behind"
echo "ok: --start packing, LAMMPS data and state; progress lines; SIGTERM status 3 and resume bit for bit"
