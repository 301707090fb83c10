#!/usr/bin/env bash
# Usage: bench/compare-lammps.sh N STEPS [--mu M] [--damping B] [--rate E1 E2 E3] [--dt S]
#                                [--scene both|aligned|plain] [--segment K] [--json]
#
# Physics check against an independent code. Runs the jambench scene (SPEC.md §6) on the shared
# packing ../shared/bench/packing-N<N>.txt for STEPS steps in build/bin/jambench and in LAMMPS
# (pair_style gran/hooke/history, Debian package `lammps`, binary `lmp`, one process), and prints
# the Love stress after the run, p, q and the contacts per particle of each, with the relative
# differences: a table, then one JSON line (--json: the JSON line only).
#
# Options mean what they mean to jambench and are passed to both codes: --mu (LAMMPS xmu),
# --damping (β_n = β_t; LAMMPS γ = 2β·√(k/m*), since its dashpot is m*·γ·v), --rate (true strain
# rates, compression positive; LAMMPS's velocity gradient g = −E), --dt.
#
# LAMMPS scenes (bench/lammps/in.physics.lmp; both are the lab-frame form of SPEC.md §2: velocities
# start on the affine field, `fix deform ... remap v`, and `limit_damping` for the no-tension rule):
#   plain    what a LAMMPS user writes: `fix deform 1 x trate 1 z trate -1 remap v`, v(0) = affine.
#            It differs from jambench by discrete conventions of order Δt at the start: velocity
#            Verlet starts from v(0) where jambench's leapfrog starts from v(−Δt/2) (half a kick);
#            LAMMPS's setup force adds no spring increment where jambench's first force adds one;
#            its box changes after the force (the force of step n sees the box of step n−1); and
#            trate leaves the face velocity at zero for the first two forces of a run.
#   aligned  the same physics with LAMMPS driven through jambench's conventions (details in the
#            input file), so that what remains is the force law: lever arm R (LAMMPS) against
#            R − δ/2 (jambench) in the spin term of v_t and in the torque, the rotated spring not
#            rescaled to its length in LAMMPS, lab-frame against fluctuating velocities (terms of
#            order ε̇·Δt), the box linear in t within a segment of --segment steps (default 1000),
#            and round-off amplified by the dynamics (strongly once contacts slide and rearrange:
#            beyond a strain of ~2e-4 here, or in the collapse of the packing at --mu 0).
#   both     (default) runs both.
#
# Stress conventions. jambench: σ_ab = (1/V)·Σ_c f_a·r_b, f the force on the second grain, r the
# branch from the first to the second, compressive positive, row-major. LAMMPS `compute pressure
# NULL virial`: P_ab = (1/V)·Σ_pairs del_a·f_b with del = x_i − x_j and f the force on i, also
# positive in compression (LAMMPS's per-atom `stress/atom` has the other sign: it sums to −P·V,
# so σ = −Σ stress/atom / V, transposed as below). Since f_on_j ⊗ (x_j − x_i) = f_on_i ⊗ (x_i − x_j),
# σ = Pᵀ: no sign change, a transpose. LAMMPS reports only xy, xz, yz (= our σ_yx, σ_zx, σ_zy); the
# other triangle is rebuilt from the total torque T of all grains: per contact
# del × f = −(r/2R)·(τ_i + τ_j), so σ_xy = σ_yx + c·T_z/V, σ_xz = σ_zx − c·T_y/V,
# σ_yz = σ_zy + c·T_x/V with c = ⟨r⟩/D = 1 − ⟨δ⟩/D (⟨δ⟩ from p; its error is ~1e-4 of the
# antisymmetric part, itself a few 1e-7 of p). p = tr σ/3, q = √(3·J₂) of the symmetric part.
#
# A benchmark: it needs ../shared (not part of a clone) and lmp, and exits 2 when either is missing.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
shared="$top/../shared/bench"
bench=${JAMBENCH:-$top/build/bin/jambench}
template="$top/bench/lammps/in.physics.lmp"
lmp=${LMP:-lmp}  # LMP and JAMBENCH override the binaries

usage() { sed -n '2,3p' "$0" | sed 's/^# //' >&2; exit 2; }
[ $# -ge 2 ] || usage
n=$1; steps=$2; shift 2
mu=0.5; damping=0.2; rate=(-1 0 1); dt=2e-8; scene=both; segment=1000; json_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --mu) mu=$2; shift 2 ;;
    --damping) damping=$2; shift 2 ;;
    --rate) rate=("$2" "$3" "$4"); shift 4 ;;
    --dt) dt=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    --segment) segment=$2; shift 2 ;;
    --json) json_only=1; shift ;;
    *) echo "compare-lammps: unknown option $1" >&2; usage ;;
  esac
done
case "$scene" in both) scenes=(aligned plain) ;; aligned|plain) scenes=("$scene") ;;
  *) echo "compare-lammps: --scene expects both, aligned or plain" >&2; exit 2 ;; esac

[ -d "$shared" ] || { echo "compare-lammps: $shared not found (this benchmark needs ../shared)" >&2; exit 2; }
packing="$shared/packing-N$n.txt"
[ -f "$packing" ] || { echo "compare-lammps: $packing not found" >&2; exit 2; }
command -v "$lmp" >/dev/null || { echo "compare-lammps: $lmp not found: apt-get install -y lammps" >&2; exit 2; }
[ -x "$bench" ] || { echo "compare-lammps: $bench not found: build first (scripts/test)" >&2; exit 2; }
command -v python3 >/dev/null || { echo "compare-lammps: python3 not found" >&2; exit 2; }

work=$(mktemp -d); trap 'rm -rf "$work"' EXIT

# The material of SPEC.md §1 (jam::core::Material defaults) as LAMMPS parameters, the velocity
# gradient and, for the aligned scene, the segments and their erate values.
python3 - "$packing" "$damping" "$steps" "$dt" "$segment" "${rate[@]}" > "$work/vars" <<'EOF'
import math, sys
packing, beta, steps, dt, segment = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), \
    float(sys.argv[4]), int(sys.argv[5])
rate = [float(x) for x in sys.argv[6:9]]
with open(packing) as f:
    f.readline()
    side = float(f.readline().split()[1])
E, D, rho, kappa = 0.5e9, 1.7e-4, 2650.0, 0.5
kn = math.pi / 2 * E * (D / 2)  # (π/2)·E·D*, D* = D/2
kt = kn / kappa
reduced_mass = rho * math.pi * D**3 / 6 / 2
g = [-e for e in rate]
segments = max(1, -(-steps // max(1, segment)))
length = -(-steps // segments)
last = steps - (segments - 1) * length
erate = lambda g_, k: math.expm1(g_ * k * dt) / (k * dt)  # exact box at the segment's end
out = {"kn": kn, "kt": kt, "gamman": 2 * beta * math.sqrt(kn / reduced_mass),
       "gammat": 2 * beta * math.sqrt(kt / reduced_mass), "lx": side, "ly": side, "lz": side,
       "gx": g[0], "gy": g[1], "gz": g[2], "segments": segments, "segment": length, "last": last}
for a, g_ in zip("xyz", g):
    out["r" + a] = erate(g_, length)
    out["q" + a] = erate(g_, last)
for k, v in out.items():
    print(k, v if isinstance(v, int) else "%.17g" % v)
EOF
lammps_vars=()
while read -r key value; do lammps_vars+=(-var "$key" "$value"); done < "$work/vars"

awk 'NR==2{n=$1;L=$2; printf "LAMMPS data (from %s)\n\n%d atoms\n1 atom types\n\n0 %s xlo xhi\n0 %s ylo yhi\n0 %s zlo zhi\n\nAtoms # sphere\n\n",FILENAME,n,L,L,L}
     NR>2{printf "%d 1 1.7e-4 2650 %s %s %s\n",NR-2,$1,$2,$3}' "$packing" > "$work/packing.data"

for s in "${scenes[@]}"; do
  OMP_NUM_THREADS=1 nice -n 10 "$lmp" -in "$template" -log "$work/log.$s" -screen none \
    -var data "$work/packing.data" -var steps "$steps" -var dt "$dt" -var mu "$mu" \
    -var scene "$s" -var iterations 4 "${lammps_vars[@]}" \
    || { echo "compare-lammps: LAMMPS ($s) failed; its log:" >&2; tail -20 "$work/log.$s" >&2; exit 1; }
  { grep '^COMPARE_LAMMPS' "$work/log.$s" | tail -1
    awk '/^Loop time/{t += $4} END{print "seconds", t}' "$work/log.$s"; } > "$work/lammps.$s"
done

nice -n 10 "$bench" --packing "$packing" --steps "$steps" --dt "$dt" --mu "$mu" \
  --damping "$damping" --rate "${rate[@]}" > "$work/jambench.json"

python3 - "$work" "$n" "$steps" "$mu" "$damping" "$dt" "$json_only" "${rate[@]}" "${scenes[@]}" <<'EOF'
import json, math, sys

work, n, steps, mu, damping, dt, json_only = sys.argv[1:8]
rate = [float(x) for x in sys.argv[8:11]]
scenes = sys.argv[11:]
n, steps = int(n), int(steps)
D, E = 1.7e-4, 0.5e9
kn = math.pi / 4 * E * D


def invariants(s):
    sym = [[(s[3 * i + j] + s[3 * j + i]) / 2 for j in range(3)] for i in range(3)]
    p = (sym[0][0] + sym[1][1] + sym[2][2]) / 3
    j2 = 0.5 * sum((sym[i][j] - (p if i == j else 0)) ** 2 for i in range(3) for j in range(3))
    antisymmetric = max(abs(s[3 * i + j] - s[3 * j + i]) / 2 for i in range(3) for j in range(3))
    return p, math.sqrt(3 * j2), antisymmetric


def lammps(scene):
    lines = open("%s/lammps.%s" % (work, scene)).read().split("\n")
    values = [float(x) for x in lines[0].split()[1:]]
    seconds = float(lines[1].split()[1])
    pxx, pyy, pzz, pxy, pxz, pyz, tx, ty, tz, touching, volume, lx, ly, lz, kinetic = values
    contacts = touching / 2
    p = (pxx + pyy + pzz) / 3
    # Σ f_n·r ≈ k_n·D·Σδ = 3pV gives the mean overlap, hence c = ⟨r⟩/D = 1 − ⟨δ⟩/D.
    c = 1 - 3 * p * volume / (kn * D * contacts) / D if contacts > 0 else 1.0
    stress = [pxx, pxy + c * tz / volume, pxz - c * ty / volume,  # σ = Pᵀ, upper triangle
              pxy, pyy, pyz + c * tx / volume,                    # rebuilt from the torque
              pxz, pyz, pzz]
    p, q, antisymmetric = invariants(stress)
    return {"stress_pa": stress, "p_pa": p, "q_pa": q, "antisymmetric_max_pa": antisymmetric,
            "contacts_per_particle": touching / n, "kinetic_energy_j": kinetic,
            "box_m": [lx, ly, lz], "seconds": seconds}


jam = json.load(open(work + "/jambench.json"))
ours = jam["stress_pa"]
p_o, q_o, a_o = invariants(ours)
out = {"N": n, "steps": steps, "dt": float(dt), "mu": float(mu), "damping": float(damping),
       "rate": rate, "strain": [abs(e) * steps * float(dt) for e in rate],
       "jambench": {"stress_pa": ours, "p_pa": p_o, "q_pa": q_o, "antisymmetric_max_pa": a_o,
                    "contacts_per_particle": jam["contacts_per_particle"],
                    "seconds": jam["seconds"]}}
rel = lambda a, b: (a - b) / abs(b) if b != 0 else float("nan")
for scene in scenes:
    theirs = lammps(scene)
    out["lammps_" + scene] = theirs
    out["difference_" + scene] = {
        "stress_relative": [rel(a, b) for a, b in zip(ours, theirs["stress_pa"])],
        "stress_over_p": [(a - b) / theirs["p_pa"] for a, b in zip(ours, theirs["stress_pa"])],
        "p_relative": rel(p_o, theirs["p_pa"]), "q_relative": rel(q_o, theirs["q_pa"]),
        "contacts_per_particle_relative": rel(jam["contacts_per_particle"],
                                              theirs["contacts_per_particle"])}

if json_only != "1":
    print("N = %d, %d steps of %g s, mu = %g, damping = %g, rate %s (strain %.3g)"
          % (n, steps, float(dt), float(mu), float(damping), " ".join("%g" % e for e in rate),
             max(out["strain"])))
    print("%-4s %20s" % ("", "jambench") + "".join(
        " %20s %10s %10s" % ("LAMMPS " + s, "rel.diff", "diff/p") for s in scenes))
    names = ["xx", "xy", "xz", "yx", "yy", "yz", "zx", "zy", "zz"]
    for k, name in enumerate(names):
        print("%-4s %20.13g" % (name, ours[k]) + "".join(
            " %20.13g %10.2e %10.2e" % (out["lammps_" + s]["stress_pa"][k],
                                        out["difference_" + s]["stress_relative"][k],
                                        out["difference_" + s]["stress_over_p"][k])
            for s in scenes))
    for label, key, mine in (("p", "p", p_o), ("q", "q", q_o)):
        print("%-4s %20.13g" % (label, mine) + "".join(
            " %20.13g %10.2e %10s" % (out["lammps_" + s][key + "_pa"],
                                      out["difference_" + s][key + "_relative"], "")
            for s in scenes))
    print("%-4s %20.13g" % ("Z", jam["contacts_per_particle"]) + "".join(
        " %20.13g %10.2e %10s" % (out["lammps_" + s]["contacts_per_particle"],
                                  out["difference_" + s]["contacts_per_particle_relative"], "")
        for s in scenes))
print(json.dumps(out))
EOF
