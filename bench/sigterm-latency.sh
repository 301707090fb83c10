#!/usr/bin/env bash
# Usage: bench/sigterm-latency.sh GRAINS...
# How long a running job takes to honour SIGTERM, whatever its size: for each GRAINS (about that
# many grains in one specimen), runs a one-job campaign on one rank until its job is relaxing,
# sends SIGTERM and prints the seconds until jamcampaign exited (status 3 expected) and the
# checkpoint's size. Needs a build (scripts/test).
set -uo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
jamcampaign=$top/build/bin/jamcampaign
[ -x "$jamcampaign" ] || { echo "sigterm-latency: build first (scripts/test)" >&2; exit 2; }
[ $# -ge 1 ] || { sed -n '2p' "$0" | sed 's/^# //' >&2; exit 2; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2
for grains in "$@"; do
  # A cube holding GRAINS spheres of the default diameter (1.7e-4 m) at solid fraction 0.55.
  side=$(/usr/bin/python3 -c "import math; print('%.6g' % ((${grains} * math.pi / 6 * 1.7e-4**3 / 0.55) ** (1 / 3)))")
  cat > "latency-$grains.json" <<JSON
{"name": "latency-$grains", "description": "one relaxing specimen of about $grains grains, for bench/sigterm-latency.sh",
 "seed": 1, "sets": [{"name": "relax", "description": "insert and relax", "count": 1,
 "stages": [{"insert": {"solid_fraction": 0.55, "side": $side, "seed": "\$seed"}},
            {"relax": {"friction": 0.0, "max_steps": 100000000}}]}]}
JSON
  "$jamcampaign" "latency-$grains.json" --store "l$grains.h5" --status-seconds 2 > "l$grains.log" 2>&1 &
  run=$!
  until compgen -G "l$grains.h5.jobs/*.live.json" > /dev/null || ! kill -0 "$run" 2>/dev/null; do sleep 0.2; done
  kill -0 "$run" 2>/dev/null || { echo "$grains grains: the run ended before its job: $(tail -3 "l$grains.log")"; continue; }
  begin=$(date +%s.%N)
  kill -TERM "$run"
  wait "$run"; status=$?
  end=$(date +%s.%N)
  checkpoint=$(stat -c %s "l$grains.h5.jobs/"*.jobstate 2>/dev/null | head -1)
  echo "$grains grains: SIGTERM honoured in $(/usr/bin/python3 -c "print('%.2f' % ($end - $begin))") s, status $status, checkpoint ${checkpoint:-none} bytes"
  rm -rf "l$grains.h5" "l$grains.h5".*
done
