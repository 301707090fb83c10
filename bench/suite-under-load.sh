#!/usr/bin/env bash
# Usage: bench/suite-under-load.sh [RUNS]
# The test suite's robustness on a loaded machine: runs the whole ctest suite of build/ RUNS times
# (default 10), no retries, on every core, while a busy loop holds one core; prints each run's
# passed/total and wall time, the tests that failed, and exits 1 if any run failed.
# LOAD_PID=PID: no busy loop; process PID (a campaign at normal priority, say) is the load, and
# each run's line says how much of a core it held meanwhile.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-10}
[ -d "$top/build" ] || { echo "suite-under-load: build first (scripts/test)" >&2; exit 2; }
cd "$top/build" || exit 2
# CPU seconds of process $1 and its children so far (from /proc), for the load's share.
cpu_seconds() {
  local total=0 pid ticks
  for pid in $1 $(pgrep -P "$1"); do
    ticks=$(awk '{ print $14 + $15 }' "/proc/$pid/stat" 2>/dev/null) || continue
    total=$((total + ticks))
  done
  echo "$total $(getconf CLK_TCK)" | awk '{ printf "%.1f", $1 / $2 }'
}
if [ -n "${LOAD_PID:-}" ]; then
  kill -0 "$LOAD_PID" 2>/dev/null || { echo "suite-under-load: LOAD_PID=$LOAD_PID is not running" >&2; exit 2; }
  load=$LOAD_PID
else
  ( while :; do :; done ) &
  load=$!
  trap 'kill "$load" 2>/dev/null' EXIT
fi
failed_runs=0
for run in $(seq "$runs"); do
  begin=$(date +%s)
  load_before=$(cpu_seconds "$load")
  ctest -j"$(nproc)" > "suite-run-$run.log" 2>&1
  status=$?
  wall=$(( $(date +%s) - begin ))
  held=$(awk -v a="$load_before" -v b="$(cpu_seconds "$load")" -v w="$wall" 'BEGIN { printf "%.2f", (b - a) / (w > 0 ? w : 1) }')
  summary=$(grep -E "tests passed" "suite-run-$run.log" | tail -1)
  echo "run $run of $runs: ${summary:-no summary} ($wall s; the load held $held of a core)"
  if [ "$status" -ne 0 ]; then
    failed_runs=$((failed_runs + 1))
    grep -E "^\s+[0-9]+ - " "suite-run-$run.log"
  fi
done
echo "$((runs - failed_runs)) of $runs runs passed every test"
[ "$failed_runs" -eq 0 ]
