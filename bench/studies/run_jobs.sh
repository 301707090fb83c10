# Sourced by the study scripts. run_jobs TOP OUT SUMMARY.py runs every job named in OUT/jobs.txt
# (OUT/NAME.json) with TOP/build/bin/jamjob, two at a time, and prints one line per job from
# `python3 SUMMARY.py OUT/NAME NAME`, collected in OUT/results.jsonl.
run_one() {
  local top=$1 out=$2 name=$3 summary=$4
  "$top/build/bin/jamjob" "$out/$name.json" --out "$out/$name" > "$out/$name.log" 2>&1 || true
  python3 "$summary" "$out/$name" "$name"
}
export -f run_one
run_jobs() {
  xargs -P 2 -I{} bash -c 'run_one "$0" "$1" "$2" "$3"' "$1" "$2" {} "$3" < "$2/jobs.txt" |
    tee "$2/results.jsonl"
}
