#!/bin/bash
# jamanalyze end to end on the tiny campaign: the exports of a specimen (.vtu, .box.vtu,
# .contacts.vtu, .h5md, .dump, .contacts.dump, .data; specimens.pvd for several), the figures as
# PNG, PDF and SVG, and a second analysis into the same folder that removes what the first wrote (its manifest) and nothing
# else.
# Usage: jamanalyze_test.sh JAMCAMPAIGN JAMANALYZE TINY_CAMPAIGN
set -u
jamcampaign=$(realpath "$1") jamanalyze=$(realpath "$2") campaign=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$jamcampaign" "$campaign" --store tiny.h5 > campaign.log 2>&1 || fail "the tiny campaign: $(tail -3 campaign.log)"

"$jamanalyze" tiny.h5 --out out --export dense/0/dense --export dense/1/dense > first.log 2>&1 || fail "first analysis: $(tail -3 first.log)"
for ext in vtu box.vtu contacts.vtu h5md dump contacts.dump data; do
  [ -s out/specimens/dense.0.dense.$ext ] || fail "no dense.0.dense.$ext"
done
[ -s out/specimens/specimens.pvd ] || fail "no specimens.pvd for two exports"
grep -c '<DataSet' out/specimens/specimens.pvd | grep -qx 6 || fail "the collection does not list 2 specimens, 2 boxes and 2 contact networks"
if command -v gnuplot > /dev/null; then
  for ext in png pdf svg; do
    ls out/figures/*.$ext > /dev/null 2>&1 || fail "no figure as $ext: $(ls out/figures)"
  done
  head -c 4 out/figures/fig1.pdf | grep -q '%PDF' || fail "fig1.pdf is not a PDF"
  grep -q '<svg' out/figures/fig1.svg || fail "fig1.svg is not an SVG"
fi
[ -f out/jamanalyze-manifest.txt ] || fail "no manifest"
grep -qE '^[0-9]+ [0-9a-f]{16} specimens/dense.1.dense.h5md$' out/jamanalyze-manifest.txt || fail "the manifest misses an export: $(cat out/jamanalyze-manifest.txt)"
grep -qE '^[0-9]+ [0-9a-f]{16} report.json$' out/jamanalyze-manifest.txt || fail "the manifest misses report.json"

# A user's files in the folder, and a stale file of an earlier analysis named in the manifest.
echo mine > out/notes.txt
echo mine > out/specimens/my-specimen.txt
echo 'figures/fig3a.png' >> out/jamanalyze-manifest.txt
echo stale > out/figures/fig3a.png
echo '../outside.txt' >> out/jamanalyze-manifest.txt
echo outside > outside.txt
"$jamanalyze" tiny.h5 --out out --export dense/1/dense > second.log 2>&1 || fail "second analysis: $(tail -3 second.log)"
grep -q "removed [0-9]* files an earlier analysis wrote" second.log || fail "no word of the removal: $(cat second.log)"
[ ! -e out/specimens/dense.0.dense.vtu ] || fail "the first analysis's export is still there"
[ ! -e out/specimens/specimens.pvd ] || fail "the collection of two exports is still there"
[ ! -e out/figures/fig3a.png ] || fail "a figure of the earlier analysis is still there"
[ -s out/specimens/dense.1.dense.h5md ] || fail "the second analysis's export is missing"
[ "$(cat out/notes.txt)" = mine ] || fail "a user's file was removed"
[ "$(cat out/specimens/my-specimen.txt)" = mine ] || fail "a user's file beside the exports was removed"
[ "$(cat outside.txt)" = outside ] || fail "a file outside --out was removed"
grep -q 'notes.txt' out/jamanalyze-manifest.txt && fail "the manifest lists a user's file"

# Every argument is checked before anything is removed: a typo in --export removes nothing.
files_before=$(find out -type f | wc -l)
"$jamanalyze" tiny.h5 --out out --export dense/9/dense > typo.log 2>&1
[ $? -eq 2 ] || fail "a bad --export did not exit 2: $(cat typo.log)"
[ "$(find out -type f | wc -l)" = "$files_before" ] || fail "a bad --export removed or wrote files"
# A folder holding a campaign's store is refused, and the store is left as it is.
sum_before=$(md5sum tiny.h5)
"$jamanalyze" tiny.h5 --out . > here.log 2>&1
[ $? -eq 2 ] || fail "--out at the store's folder did not exit 2: $(cat here.log)"
grep -q "holds a campaign's files" here.log || fail "--out at the store's folder: $(cat here.log)"
[ "$(md5sum tiny.h5)" = "$sum_before" ] || fail "the store changed"
# Inside the store's job folder (there while the campaign runs, removed when it completes).
mkdir tiny.h5.jobs
"$jamanalyze" tiny.h5 --out tiny.h5.jobs/analysis > jobs.log 2>&1
[ $? -eq 2 ] || fail "--out inside tiny.h5.jobs did not exit 2: $(cat jobs.log)"
grep -q "the job folder of the store" jobs.log || fail "--out inside tiny.h5.jobs: $(cat jobs.log)"
[ -z "$(ls -A tiny.h5.jobs)" ] || fail "--out inside tiny.h5.jobs wrote there"
rmdir tiny.h5.jobs
"$jamanalyze" tiny.h5 --out / > root.log 2>&1
[ $? -eq 2 ] || fail "--out / did not exit 2: $(cat root.log)"

# Every binary says its version, git revision and libraries.
for binary in "$jamcampaign" "$jamanalyze" "$(dirname "$jamcampaign")/jamjob" "$(dirname "$jamcampaign")/jambench"; do
  "$binary" --version > version.log 2>&1 || fail "$(basename "$binary") --version: status $?"
  grep -q "^$(basename "$binary") [0-9]*\.[0-9]*\.[0-9]* (git [0-9a-z-]*)" version.log || fail "$(basename "$binary") --version: $(cat version.log)"
  grep -q "HDF5 [0-9]" version.log && grep -q "MPI" version.log || fail "$(basename "$binary") --version names no HDF5 or MPI: $(cat version.log)"
  "$binary" --help > help.log 2>&1 || fail "$(basename "$binary") --help: status $?"
  grep -q "Exit status: 0" help.log || fail "$(basename "$binary") --help shows no exit status"
done
# A packing jambench cannot read is bad input: status 2, as in every binary.
echo "not a packing" > bad-packing.txt
"$(dirname "$jamcampaign")/jambench" --packing bad-packing.txt --steps 10 > jambench.log 2>&1
[ $? -eq 2 ] || fail "jambench on a bad packing did not exit 2: $(cat jambench.log)"
grep -q "bad-packing.txt:1:" jambench.log || fail "jambench does not name the file and line: $(cat jambench.log)"
"$jamcampaign" --help | grep -q "checkpoint-seconds FLOAT:POSITIVE=600" || fail "jamcampaign --help shows no default for --checkpoint-seconds: $("$jamcampaign" --help | grep checkpoint-seconds)"
echo "ok: exports, figures in three formats, earlier output removed and nothing else, bad arguments and a store's folder refused before anything is touched, --version and --help"
