#!/usr/bin/env bash
# Stress tests of numerical stability (issue 10, docs/studies/stability.md). Every case must end with
# right numbers or a detected, named failure.
#   bench/stability-study.sh OUTDIR [part ...]     parts: timestep energy protocols scaling (default all)
# Uses build/bin (JAM_BIN overrides) and bench/packings/packing-N2000.txt. One core at a time.
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${JAM_BIN:-$top/build/bin}
out=$1; shift
parts=${*:-timestep energy protocols scaling}
mkdir -p "$out"
packing=$top/bench/packings/packing-N2000.txt

json() { python3 -c "import json,sys; d=json.loads(sys.stdin.readline()); print($1)"; }

# The packing's stable limit (the bound of core/integrate/packing_time_step.hpp) at rest.
limit=$("$bin/jambench" --packing "$packing" --steps 1 --dt 1e-9 | json 'd["packing_time_step"]')
echo "packing limit: $limit s" | tee "$out/limit.txt"

timestep_part() {
  # Dense packing under isochoric shear at 10/s for a strain of 2e-3: stress against the
  # smallest step, and what the run says, for Δt from 0.1 to 1.5 of the packing's limit.
  echo "fraction,dt,exit,p_pa,q_pa,contacts_per_particle,message" > "$out/timestep.csv"
  for f in 0.1 0.25 0.5 0.75 1.0 1.25 1.5 2.0 3.0; do
    dt=$(python3 -c "print($f*$limit)")
    steps=$(python3 -c "print(int(round(2e-4/$dt)))")
    line=$("$bin/jambench" --packing "$packing" --steps "$steps" --dt "$dt" --rate 10 0 -10 --force \
      --observe-every 1000 2>"$out/timestep-$f.err")
    code=$?
    if [ $code -eq 0 ]; then
      echo "$line" | json "','.join(map(str,[$f,$dt,0,sum(d['stress_pa'][i] for i in (0,4,8))/3,
        ((d['stress_pa'][0]-d['stress_pa'][4])**2+(d['stress_pa'][4]-d['stress_pa'][8])**2+(d['stress_pa'][8]-d['stress_pa'][0])**2)**0.5/2**0.5,
        d['contacts_per_particle'],'']))" >> "$out/timestep.csv"
    else
      echo "$f,$dt,$code,,,,\"$(tr -d '\n"' < "$out/timestep-$f.err")\"" >> "$out/timestep.csv"
    fi
  done
}

energy_part() {
  # Undamped, frictionless, unloaded: kinetic + elastic energy should stay constant.
  echo "fraction,dt,steps,energy_start_j,energy_end_j,relative_drift" > "$out/energy.csv"
  for f in 0.1 0.25 0.5 0.75 0.9; do
    dt=$(python3 -c "print($f*$limit)")
    steps=$(python3 -c "print(int(round(2e-3/$dt)))")   # 2 ms of simulated time
    "$bin/jambench" --packing "$packing" --steps "$steps" --dt "$dt" --rate 0 0 0 --mu 0 --damping 0 \
      --energy --force | json "','.join(map(str,[$f,$dt,d['steps'],d['energy_j'][0],d['energy_j'][1],
        (d['energy_j'][1]-d['energy_j'][0])/d['energy_j'][0]]))" >> "$out/energy.csv"
  done
}

protocols_part() {
  echo "case,exit,status,outcomes,failure,final_phi,final_p,final_q,wall_seconds,steps" > "$out/protocols.csv"
  for job in high-rate-1e3 high-rate-1e4 insert-0.70 friction-1000 b1-to-0.6 liquefying-shear; do
    rm -rf "$out/$job"
    "$bin/jamjob" "$top/bench/stability/$job.json" --out "$out/$job" > "$out/$job.log" 2>&1
    code=$?
    python3 - "$out/$job/summary.json" "$job" "$code" >> "$out/protocols.csv" <<'PY'
import json, sys
path, job, code = sys.argv[1:]
try:
    s = json.load(open(path))
except OSError:
    print(f"{job},{code},,,no summary,,,,,"); sys.exit()
outcomes = " ".join(f"{o.get('stage')}:{o.get('outcome')}" for o in s.get("stages", []))
final = s.get("final", {})
fields = [job, code, s.get("status"), outcomes, s.get("reason", ""), final.get("solid_fraction", ""),
          final.get("p", ""), final.get("q", ""), s.get("wall_seconds", ""), s.get("steps", "")]
print(",".join('"%s"' % str(f).replace('"', "'") for f in fields))
PY
  done
}

scaling_part() {
  # Cost per particle-step and memory per grain against N (insertion at phi = 0.6 and a relaxation
  # of 3000 steps; N is the requested count, the insertion rounds it).
  echo "grains,side_m,steps,wall_seconds,max_rss_kb,rss_per_grain_bytes,particle_steps_per_second" > "$out/scaling.csv"
  for n in 500 2000 8000 32000 100000; do
    side=$(python3 -c "import math; print((($n*math.pi*1.7e-4**3/6)/0.6)**(1/3))")
    sed "s/\"SIDE\"/$side/" "$top/bench/stability/scaling-relax.json" > "$out/scaling-$n.json"
    rm -rf "$out/scaling-$n"
    /usr/bin/time -f "%M" -o "$out/scaling-$n.rss" "$bin/jamjob" "$out/scaling-$n.json" \
      --out "$out/scaling-$n" > "$out/scaling-$n.log" 2>&1
    python3 - "$out/scaling-$n/summary.json" "$(tail -1 "$out/scaling-$n.rss")" "$side" "$n" >> "$out/scaling.csv" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); rss = int(sys.argv[2]); side = sys.argv[3]; n = int(sys.argv[4])
steps = s["steps"]; wall = s["wall_seconds"]
print(f"{n},{side},{steps},{wall},{rss},{rss*1024/n:.0f},{n*steps/wall:.4g}")
PY
  done
}

for part in $parts; do
  case $part in
    timestep | energy | protocols | scaling) "${part}_part" && cat "$out/$part.csv" ;;
    *) echo "stability-study.sh: no part named $part (timestep energy protocols scaling)" >&2; exit 2 ;;
  esac
done
