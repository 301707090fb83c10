#!/usr/bin/env bash
# Usage: bench/studies/varying-friction.sh OUT_DIR [MU0S] [PHI0L] [N] [SEED]
# The varying-friction method (paper §4): insert N grains (default 2000) at phi_0l (default 0.63),
# relax at mu_0 for each MU0 (default "0.01 0.1 0.25 0.5 1 10"), switch to mu = 0.5 and relax
# again; prints p' and Z after each relaxation. The paper: p' = 0 below a critical mu_0, rising
# with mu_0, a peak at mu_0 = 0.5 and the same level above. Two jobs at a time.
set -euo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:?output folder}
mu0s=${2:-0.01 0.1 0.25 0.5 1 10}
phi0=${3:-0.63}
n=${4:-2000}
seed=${5:-1}
mkdir -p "$out"
side=$(python3 -c "import math; print(repr(($n*math.pi*1.7e-4**3/6/$phi0)**(1/3)))")
: > "$out/jobs.txt"
for mu0 in $mu0s; do
  name="phi${phi0}-mu${mu0}-seed${seed}"
  cat > "$out/$name.json" <<JSON
{
  "recording": {"strain_interval": 0, "time_interval": 1e-3},
  "stages": [
    {"insert": {"solid_fraction": $phi0, "side": $side, "seed": $seed}},
    {"relax": {"friction": $mu0, "max_steps": 2000000}},
    {"set_friction": {"friction": 0.5}},
    {"relax": {"friction": 0.5, "max_steps": 2000000}}
  ]
}
JSON
  echo "$name" >> "$out/jobs.txt"
done
source "$top/bench/studies/run_jobs.sh"
run_jobs "$top" "$out" "$top/bench/studies/varying-friction-summary.py"
