#!/usr/bin/env bash
# Usage: bench/studies/jamming-density.sh OUT_DIR [RATES] [SEEDS] [METHODS] [N]
# Jamming density of the isotropic-compression protocol (paper §3; protocols issue): insert N grains
# (default 2000) at phi_0 = 0.5233 and 0.5762, relax at mu = 0 with each METHOD (default
# "dynamic viscous fire"), switch to mu = 0.5, relax, compress at each RATE (default "10") to
# p' = 0.02. phi_j is the solid fraction of the first recorded row of the compression with
# p' > 1e-5. Runs two jobs at a time; prints one JSON line per job and a summary table.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:?output folder}
rates=${2:-10}
seeds=${3:-1 2 3}
methods=${4:-dynamic viscous fire}
n=${5:-2000}
mkdir -p "$out"
jobs_file="$out/jobs.txt"
: > "$jobs_file"
for phi0 in 0.5233 0.5762; do
  side=$(python3 -c "import math; print(repr(($n*math.pi*1.7e-4**3/6/$phi0)**(1/3)))")
  for method in $methods; do
    for rate in $rates; do
      for seed in $seeds; do
        name="phi${phi0}-${method}-rate${rate}-seed${seed}"
        cat > "$out/$name.json" <<JSON
{
  "recording": {"strain_interval": 2e-4},
  "stages": [
    {"insert": {"solid_fraction": $phi0, "side": $side, "seed": $seed}},
    {"relax": {"friction": 0.0, "method": "$method", "max_steps": 2000000}},
    {"set_friction": {"friction": 0.5}},
    {"relax": {"friction": 0.5, "max_steps": 2000000}},
    {"isotropic": {"strain_rate": $rate, "target_pressure": 0.02}}
  ]
}
JSON
        echo "$name" >> "$jobs_file"
      done
    done
  done
done
source "$top/bench/studies/run_jobs.sh"
run_jobs "$top" "$out" "$top/bench/studies/jamming-density-summary.py"
python3 - "$out/results.jsonl" <<'PY'
import json, sys, statistics, collections
groups = collections.defaultdict(list)
for line in open(sys.argv[1]):
    r = json.loads(line)
    key = r["job"].rsplit("-seed", 1)[0]
    if r["phi_j"] is not None:
        groups[key].append(r)
print("\n%-36s %6s %8s %8s %10s" % ("phi_0 / method / rate", "seeds", "phi_j", "spread", "wall [s]"))
for key in sorted(groups):
    v = [r["phi_j"] for r in groups[key]]
    print("%-36s %6d %8.4f %8.4f %10.0f" % (key, len(v), statistics.mean(v), max(v) - min(v),
                                           statistics.mean(r["wall_seconds"] for r in groups[key])))
PY
