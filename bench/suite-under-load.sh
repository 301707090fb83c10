#!/usr/bin/env bash
# Usage: bench/suite-under-load.sh [RUNS]
# The test suite's robustness on a loaded machine: runs the whole ctest suite of build/ RUNS times
# (default 10), no retries, on every core, while a busy loop holds one core; prints each run's
# passed/total and wall time, the tests that failed, and exits 1 if any run failed.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-10}
[ -d "$top/build" ] || { echo "suite-under-load: build first (scripts/test)" >&2; exit 2; }
cd "$top/build" || exit 2
( while :; do :; done ) &
busy=$!
trap 'kill "$busy" 2>/dev/null' EXIT
failed_runs=0
for run in $(seq "$runs"); do
  begin=$(date +%s)
  ctest -j"$(nproc)" > "suite-run-$run.log" 2>&1
  status=$?
  summary=$(grep -E "tests passed" "suite-run-$run.log" | tail -1)
  echo "run $run of $runs: ${summary:-no summary} ($(( $(date +%s) - begin )) s)"
  if [ "$status" -ne 0 ]; then
    failed_runs=$((failed_runs + 1))
    grep -E "^\s+[0-9]+ - " "suite-run-$run.log"
  fi
done
echo "$((runs - failed_runs)) of $runs runs passed every test"
[ "$failed_runs" -eq 0 ]
