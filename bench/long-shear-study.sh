#!/usr/bin/env bash
# Usage: bench/long-shear-study.sh [STEPS] [REPEATS]
# A run where grains rearrange and neighbour rebuilds count: the shared N = 2000 packing sheared
# isochorically at 100/s (x extends, z shortens) for STEPS steps (default 150000: 30 % strain), in
# jambench and in LAMMPS (the shared throughput input with the rate raised to 100/s; `remap x`,
# so a throughput reference only). Prints the medians of REPEATS runs (default 3) and the ratio.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
shared="$top/../shared/bench"
steps=${1:-150000}
repeats=${2:-3}
[ -d "$shared" ] || { echo "long-shear-study: $shared not found (benchmarks need ../shared)" >&2; exit 2; }
command -v lmp >/dev/null || { echo "long-shear-study: lmp not found: apt-get install -y lammps" >&2; exit 2; }
t=$(mktemp -d); trap 'rm -rf "$t"' EXIT
awk 'NR==2{n=$1;L=$2; printf "LAMMPS data\n\n%d atoms\n1 atom types\n\n0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\nAtoms # sphere\n\n",n,L,L,L}
     NR>2{printf "%d 1 1.7e-4 2650 %s %s %s\n",NR-2,$1,$2,$3}' "$shared/packing-N2000.txt" > "$t/packing.data"
sed -e 's/x trate 1.0 z trate -1.0/x trate 100.0 z trate -100.0/' "$shared/lammps/in.throughput.lmp" > "$t/in.lmp"
grep -q "trate 100.0" "$t/in.lmp" || { echo "long-shear-study: could not raise the LAMMPS rate" >&2; exit 2; }
ours=(); theirs=()
for _ in $(seq "$repeats"); do
  ours+=("$("$top/build/bin/jambench" --packing "$shared/packing-N2000.txt" --steps "$steps" --rate -100 0 100 |
           python3 -c "import json,sys; print(json.loads(sys.stdin.read())['particle_steps_per_second'])")")
  OMP_NUM_THREADS=1 lmp -in "$t/in.lmp" -var data "$t/packing.data" -var steps "$steps" -log "$t/log" -screen none
  theirs+=("$(awk -v n=2000 -v s="$steps" '/^Loop time/{print n*s/$4}' "$t/log")")
done
python3 - "$steps" "${ours[*]}" "${theirs[*]}" <<'PY'
import json, statistics, sys
steps, ours, theirs = int(sys.argv[1]), [float(x) for x in sys.argv[2].split()], [float(x) for x in sys.argv[3].split()]
m, l = statistics.median(ours), statistics.median(theirs)
print(json.dumps({"N": 2000, "steps": steps, "rate": 100, "jambench": float('%.4g' % m),
                  "lammps": float('%.4g' % l), "ratio": round(m / l, 2), "jambench_runs": ours,
                  "lammps_runs": theirs}))
PY
