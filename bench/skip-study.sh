#!/usr/bin/env bash
# Usage: bench/skip-study.sh [PACKING] [STEPS] [REPEATS]
# What each part of the contact law costs: jambench on the same packing with friction and damping
# switched off in turn (each combination compiles its own kernel), and with observation every
# step / every 100 steps. Runs are short (default 300 steps) so that the frictionless runs keep
# the contact network of the frictional ones; it prints medians and the contacts per grain after.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
packing=${1:-$top/../shared/bench/packing-N14000.txt}
steps=${2:-300}
repeats=${3:-5}
[ -f "$packing" ] || { echo "skip-study: $packing not found" >&2; exit 2; }
bench="$top/build/bin/jambench"
for variant in "" "--damping 0" "--mu 0" "--mu 0 --damping 0" "--observe-every 100" "--observe-every 1"; do
  # shellcheck disable=SC2086
  out=$(for _ in $(seq "$repeats"); do "$bench" --packing "$packing" --steps "$steps" $variant; done)
  echo "$out" | python3 -c "
import json, statistics, sys
runs = [json.loads(l) for l in sys.stdin if l.strip()]
print(json.dumps({'variant': '${variant:-full law (mu 0.5, beta 0.2)}',
                  'particle_steps_per_second': float('%.4g' % statistics.median(r['particle_steps_per_second'] for r in runs)),
                  'contacts_per_particle': runs[-1]['contacts_per_particle']}))"
done
