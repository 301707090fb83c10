#!/usr/bin/env bash
# Usage: bench/compare-lammps.sh N STEPS [--mu M] [--damping B] [--rate E1 E2 E3] [--dt S] [--json]
#
# Physics check against an independent code: runs the jambench scene (SPEC.md §6) on the shared
# packing ../shared/bench/packing-N<N>.txt for STEPS steps in build/bin/jambench and in LAMMPS
# (pair_style gran/hooke/history, Debian package `lammps`, binary `lmp`, one process), and prints
# both Love stresses after the run, p, q, the contacts per particle and their relative differences
# (a table, then one JSON line; --json prints the JSON line only).
#
# The LAMMPS scene (bench/lammps/in.physics.lmp) is the physically equivalent lab-frame form:
# velocities start on the affine field, the box deforms with `fix deform ... remap v`, and
# `limit_damping` gives jambench's no-tension rule. Options are passed to both codes with the same
# meaning (jambench's): --mu (LAMMPS xmu), --damping (β_n = β_t; LAMMPS γ = 2β·√(k/m*)), --rate
# (true strain rates, compression positive; LAMMPS trate = −E), --dt.
#
# Stress conventions. jambench: σ_ab = (1/V)·Σ_c f_a·r_b, f the force on the second grain, r the
# branch first → second, compressive positive, row-major. LAMMPS `compute pressure NULL virial`:
# P_ab = (1/V)·Σ_pairs del_a·f_b with del = x_i − x_j and f the force on i, also positive in
# compression (it is the negative of LAMMPS's per-atom `stress/atom` summed and divided by V).
# Since f_on_j ⊗ (x_j − x_i) = f_on_i ⊗ (x_i − x_j), σ = Pᵀ: no sign change, a transpose.
# LAMMPS reports only xy, xz, yz (= our σ_yx, σ_zx, σ_zy); the other triangle is rebuilt from the
# total torque T of all grains: per contact del × f = −(r/2R)·(τ_i + τ_j), so
# σ_xy = σ_yx + c·T_z/V, σ_xz = σ_zx − c·T_y/V, σ_yz = σ_zy + c·T_x/V with c = 1 − ⟨δ⟩/D
# (⟨δ⟩ estimated from p; its error is ~1e-4 of the antisymmetric part, itself ~1e-5 of p).
#
# Benchmark: needs ../shared (not part of a clone) and lmp; exits 2 when either is missing.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
shared="$top/../shared/bench"
bench="$top/build/bin/jambench"
template="$top/bench/lammps/in.physics.lmp"
lmp=${LMP:-lmp}

usage() { sed -n '2p' "$0" | sed 's/^# //' >&2; exit 2; }
[ $# -ge 2 ] || usage
n=$1; steps=$2; shift 2
mu=0.5; damping=0.2; rate=(-1 0 1); dt=2e-8; json_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --mu) mu=$2; shift 2 ;;
    --damping) damping=$2; shift 2 ;;
    --rate) rate=("$2" "$3" "$4"); shift 4 ;;
    --dt) dt=$2; shift 2 ;;
    --json) json_only=1; shift ;;
    *) echo "compare-lammps: unknown option $1" >&2; usage ;;
  esac
done

[ -d "$shared" ] || { echo "compare-lammps: $shared not found (this benchmark needs ../shared)" >&2; exit 2; }
packing="$shared/packing-N$n.txt"
[ -f "$packing" ] || { echo "compare-lammps: $packing not found" >&2; exit 2; }
command -v "$lmp" >/dev/null || { echo "compare-lammps: $lmp not found: apt-get install -y lammps" >&2; exit 2; }
[ -x "$bench" ] || { echo "compare-lammps: $bench not found: build first (scripts/test)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "compare-lammps: python3 not found" >&2; exit 2; }

work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

# The material of SPEC.md §1 (jam::core::Material defaults) in LAMMPS's parameters.
read -r kn kt gamman gammat lx ly lz < <(python3 - "$packing" "$damping" <<'EOF'
import math, sys
with open(sys.argv[1]) as f:
    f.readline()
    _, side = f.readline().split()
beta = float(sys.argv[2])
E, D, rho, kappa = 0.5e9, 1.7e-4, 2650.0, 0.5
kn = math.pi / 2 * E * (D / 2)          # (π/2)·E·D*, D* = D/2
kt = kn / kappa
reduced_mass = rho * math.pi * D**3 / 6 / 2
# LAMMPS damping force = m*·γ·v; ours 2β·√(m*·k)·v.
gamman = 2 * beta * math.sqrt(kn / reduced_mass)
gammat = 2 * beta * math.sqrt(kt / reduced_mass)
print(" ".join("%.17g" % x for x in (kn, kt, gamman, gammat)), side, side, side)
EOF
)

awk 'NR==2{n=$1;L=$2; printf "LAMMPS data (from %s)\n\n%d atoms\n1 atom types\n\n0 %s xlo xhi\n0 %s ylo yhi\n0 %s zlo zhi\n\nAtoms # sphere\n\n",FILENAME,n,L,L,L}
     NR>2{printf "%d 1 1.7e-4 2650 %s %s %s\n",NR-2,$1,$2,$3}' "$packing" > "$work/packing.data"

gx=$(python3 -c "print('%.17g' % -float('${rate[0]}'))")
gy=$(python3 -c "print('%.17g' % -float('${rate[1]}'))")
gz=$(python3 -c "print('%.17g' % -float('${rate[2]}'))")

OMP_NUM_THREADS=1 nice -n 10 "$lmp" -in "$template" -log "$work/log.lammps" -screen none \
  -var data "$work/packing.data" -var steps "$steps" -var dt "$dt" \
  -var kn "$kn" -var kt "$kt" -var gamman "$gamman" -var gammat "$gammat" -var mu "$mu" \
  -var gx "$gx" -var gy "$gy" -var gz "$gz" -var lx "$lx" -var ly "$ly" -var lz "$lz" \
  || { echo "compare-lammps: LAMMPS failed; its log:" >&2; tail -20 "$work/log.lammps" >&2; exit 1; }
grep '^COMPARE_LAMMPS' "$work/log.lammps" | tail -1 > "$work/lammps.txt"
lammps_loop=$(awk '/^Loop time/{print $4}' "$work/log.lammps")

nice -n 10 "$bench" --packing "$packing" --steps "$steps" --dt "$dt" --mu "$mu" \
  --damping "$damping" --rate "${rate[@]}" > "$work/jambench.json"

python3 - "$work/lammps.txt" "$work/jambench.json" "$n" "$steps" "$mu" "$damping" "$dt" \
  "$lammps_loop" "$json_only" "${rate[@]}" <<'EOF'
import json, math, sys

lammps_file, jam_file, n, steps, mu, damping, dt, lammps_loop, json_only = sys.argv[1:10]
rate = [float(x) for x in sys.argv[10:13]]
n, steps = int(n), int(steps)
values = [float(x) for x in open(lammps_file).read().split()[1:]]
pxx, pyy, pzz, pxy, pxz, pyz, tx, ty, tz, touching, volume, lx, ly, lz, kinetic = values
jam = json.load(open(jam_file))

D, E = 1.7e-4, 0.5e9
kn = math.pi / 4 * E * D
p_guess = (pxx + pyy + pzz) / 3
contacts = touching / 2
# Σ f_n·r ≈ k_n·Σδ·D = 3pV gives the mean overlap, hence c = ⟨r⟩/D = 1 − ⟨δ⟩/D.
c = 1 - (3 * p_guess * volume / (kn * D) / contacts) / D if contacts > 0 else 1.0
# LAMMPS in jambench's convention σ = Pᵀ (row-major); upper triangle from the total torque.
sxy = pxy + c * tz / volume  # Σ del_y·f_x / V
sxz = pxz - c * ty / volume  # Σ del_z·f_x / V
syz = pyz + c * tx / volume  # Σ del_z·f_y / V
lammps = [pxx, sxy, sxz, pxy, pyy, syz, pxz, pyz, pzz]
ours = jam["stress_pa"]

def invariants(s):
    sym = [[(s[3 * i + j] + s[3 * j + i]) / 2 for j in range(3)] for i in range(3)]
    p = (sym[0][0] + sym[1][1] + sym[2][2]) / 3
    dev = [[sym[i][j] - (p if i == j else 0) for j in range(3)] for i in range(3)]
    j2 = 0.5 * sum(dev[i][j] ** 2 for i in range(3) for j in range(3))
    antisym = max(abs(s[3 * i + j] - s[3 * j + i]) / 2 for i in range(3) for j in range(3))
    return p, math.sqrt(3 * j2), antisym

p_l, q_l, a_l = invariants(lammps)
p_o, q_o, a_o = invariants(ours)
z_l = touching / n
z_o = jam["contacts_per_particle"]
rel = lambda a, b: (a - b) / abs(b) if b != 0 else float("nan")
out = {
    "N": n, "steps": steps, "dt": float(dt), "mu": float(mu), "damping": float(damping),
    "rate": rate, "strain": abs(rate[0]) * steps * float(dt),
    "lammps": {"stress_pa": lammps, "p_pa": p_l, "q_pa": q_l, "antisymmetric_max_pa": a_l,
               "contacts_per_particle": z_l, "kinetic_energy_j": kinetic,
               "seconds": float(lammps_loop)},
    "jambench": {"stress_pa": ours, "p_pa": p_o, "q_pa": q_o, "antisymmetric_max_pa": a_o,
                 "contacts_per_particle": z_o, "seconds": jam["seconds"]},
    "relative_difference": {
        "stress_component": [rel(a, b) for a, b in zip(ours, lammps)],
        "stress_component_over_p": [(a - b) / p_l for a, b in zip(ours, lammps)],
        "p": rel(p_o, p_l), "q": rel(q_o, q_l),
        "contacts_per_particle": rel(z_o, z_l)},
}
if json_only != "1":
    names = ["xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"]
    print("N = %d, %d steps of %g s (strain %.3g), mu = %g, damping = %g, rate %s"
          % (n, steps, float(dt), out["strain"], float(mu), float(damping), rate))
    print("%-8s %22s %22s %12s %12s" % ("", "jambench", "LAMMPS", "rel. diff", "diff / p"))
    for k, name in enumerate(names):
        print("%-8s %22.15g %22.15g %12.3e %12.3e" % ("s_" + name, ours[k], lammps[k],
              out["relative_difference"]["stress_component"][k],
              out["relative_difference"]["stress_component_over_p"][k]))
    print("%-8s %22.15g %22.15g %12.3e" % ("p", p_o, p_l, out["relative_difference"]["p"]))
    print("%-8s %22.15g %22.15g %12.3e" % ("q", q_o, q_l, out["relative_difference"]["q"]))
    print("%-8s %22.15g %22.15g %12.3e" % ("Z", z_o, z_l,
          out["relative_difference"]["contacts_per_particle"]))
print(json.dumps(out))
EOF
