#!/bin/bash
# jamjob refuses bad input with status 2 and writes nothing: a save name that leaves --out (../x,
# an absolute path, a NUL byte), two saves with one name, a first stage other than insert without
# --start, two inserts, --out "", another job's checkpoint, a damaged checkpoint (with the hint
# to remove it). A job that records a non-finite
# number (E = 1e300) fails (status 1) with its reason, never done with numbers.
# Usage: jamjob_test.sh JAMJOB
set -u
jamjob=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
# job FILE STAGES [MATERIAL]: a tiny job (about 60 grains, a few hundred steps).
job() {
  printf '{"material": {%s}, "stages": [{"insert": {"solid_fraction": 0.5, "side": 6e-4, "seed": 1}}, {"relax": {"max_steps": 300, "check_interval": 100}}%s]}\n' \
    "${3:-}" "$2" > "$1"
}
# refused WHAT ARGS...: status 2, a message, no output folder, nothing new in the folder.
refused() {
  local what=$1 before after status
  shift
  before=$(ls -A | sort)
  "$jamjob" "$@" > refused.log 2>&1; status=$?
  after=$(ls -A | grep -v '^refused.log$' | sort)
  [ "$status" -eq 2 ] || fail "$what gave status $status, not 2: $(tail -3 refused.log)"
  grep -q "jamjob: " refused.log || fail "$what: no message"
  [ "$after" = "$(echo "$before" | grep -v '^refused.log$')" ] || fail "$what wrote: $(comm -13 <(echo "$before") <(echo "$after"))"
}
mkdir keep
job escape.json ', {"save": {"name": "../x"}}'
refused "a save name ../x" escape.json --out keep/out
job absolute.json ", {\"save\": {\"name\": \"$work/abs\"}}"
refused "an absolute save name" absolute.json --out keep/out
job nul.json ', {"save": {"name": "a\u0000b"}}'
refused "a save name with a NUL byte" nul.json --out keep/out
grep -q "stages\[2\].save.name" refused.log || fail "the NUL byte's message has no JSON path: $(cat refused.log)"
job twice.json ', {"save": {"name": "s"}}, {"save": {"name": "s"}}'
refused "two saves with one name" twice.json --out keep/out
grep -q "stages\[3\].save.name" refused.log || fail "the duplicate's message has no JSON path"
printf '{"stages": [{"relax": {"max_steps": 1000}}]}\n' > no-insert.json
refused "a first stage other than insert" no-insert.json --out keep/out
job two-inserts.json ', {"insert": {"solid_fraction": 0.5, "side": 6e-4}}'
refused "two inserts" two-inserts.json --out keep/out
job good.json ', {"save": {"name": "s"}}'
refused "--out \"\"" good.json --out ""

# Another job's checkpoint is refused and left as it was.
"$jamjob" good.json --out keep/good --checkpoint good.jobstate > good.log 2>&1 || fail "the good job: $(tail -3 good.log)"
[ -f keep/good/s.jamstate ] || fail "the good job saved no specimen"
job other.json ', {"save": {"name": "t"}}' '"friction": 0.3'
sum=$(sha256sum < good.jobstate)
refused "another job's checkpoint" other.json --out keep/other --checkpoint good.jobstate
grep -q "another job" refused.log || fail "no message about another job's checkpoint: $(cat refused.log)"
[ "$(sha256sum < good.jobstate)" = "$sum" ] || fail "the refused checkpoint was modified"
"$jamjob" good.json --out keep/good-again --checkpoint good.jobstate > again.log 2>&1 || fail "its own job refused its checkpoint: $(tail -3 again.log)"
grep -q '"resumed_from"' again.log || fail "the job did not resume from its own checkpoint"

# A damaged checkpoint is refused, left as it was, and the message says how to start afresh.
cp good.jobstate damaged.jobstate
dd if=/dev/zero of=damaged.jobstate bs=1 count=64 seek=200 conv=notrunc 2> /dev/null
sum=$(sha256sum < damaged.jobstate)
refused "a damaged checkpoint" good.json --out keep/damaged --checkpoint damaged.jobstate
grep -q "damaged state file.*remove it to run the job from its beginning (rm 'damaged.jobstate')" refused.log ||
  fail "no hint to remove the damaged checkpoint: $(cat refused.log)"
[ "$(sha256sum < damaged.jobstate)" = "$sum" ] || fail "the damaged checkpoint was modified"
rm damaged.jobstate
"$jamjob" good.json --out keep/damaged --checkpoint damaged.jobstate > afresh.log 2>&1 ||
  fail "the job did not run afresh once its damaged checkpoint was removed: $(tail -3 afresh.log)"

# A non-finite recorded number fails the job with its reason.
job huge.json '' '"young_modulus": 1e300'
"$jamjob" huge.json --out keep/huge > huge.log 2>&1; status=$?
[ "$status" -eq 1 ] || fail "E = 1e300 gave status $status, not 1: $(tail -3 huge.log)"
grep -q '"status": "failed"' keep/huge/summary.json || fail "E = 1e300 is not failed: $(cat keep/huge/summary.json)"
grep -q "non-finite recorded value" keep/huge/summary.json || fail "no reason for E = 1e300"
grep -qi "nan\|inf" keep/huge/rows.csv && fail "non-finite numbers in rows.csv"
echo "ok: bad save names, twin saves, stage orders, --out \"\", another job's and a damaged checkpoint refused; non-finite fails"
