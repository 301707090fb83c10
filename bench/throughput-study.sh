#!/usr/bin/env bash
# Usage: bench/throughput-study.sh [REPEATS]
# Runs jambench and the LAMMPS reference (../shared/bench/lammps/run-throughput.sh) in turn on the
# shared N = 2000 and N = 14000 packings, REPEATS times each (default 3), and prints the median
# particle-steps per second of each and their ratio. Needs ../shared/bench and Debian's lammps.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
shared="$top/../shared/bench"
repeats=${1:-3}
[ -d "$shared" ] || { echo "throughput-study: $shared not found (benchmarks need ../shared)" >&2; exit 2; }
command -v lmp >/dev/null || { echo "throughput-study: lmp not found: apt-get install -y lammps" >&2; exit 2; }
bench="$top/build/bin/jambench"
[ -x "$bench" ] || { echo "throughput-study: build first (scripts/test or cmake --build build)" >&2; exit 2; }

median() { python3 -c "import sys,statistics; print('%.4g' % statistics.median(float(x) for x in sys.argv[1:]))" "$@"; }
rate() { python3 -c "import json,sys; print(json.loads(sys.stdin.read())['particle_steps_per_second'])"; }

for n in 2000 14000; do
  steps=$([ "$n" = 2000 ] && echo 20000 || echo 5000)
  ours=(); theirs=()
  for _ in $(seq "$repeats"); do
    ours+=("$("$bench" --packing "$shared/packing-N$n.txt" --steps "$steps" | rate)")
    theirs+=("$(bash "$shared/lammps/run-throughput.sh" "$n" "$steps" | rate)")
  done
  m_ours=$(median "${ours[@]}"); m_theirs=$(median "${theirs[@]}")
  ratio=$(python3 -c "print('%.2f' % ($m_ours / $m_theirs))")
  echo "{\"N\": $n, \"steps\": $steps, \"runs\": $repeats, \"jambench\": $m_ours, \"lammps\": $m_theirs, \"ratio\": $ratio, \"jambench_runs\": [$(IFS=,; echo "${ours[*]}")], \"lammps_runs\": [$(IFS=,; echo "${theirs[*]}")]}"
done
