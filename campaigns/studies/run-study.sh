#!/usr/bin/env bash
# Runs study campaigns one after the other and analyses each store.
#   campaigns/studies/run-study.sh OUTDIR CAMPAIGN.json [CAMPAIGN.json ...]
# Each campaign NAME gets OUTDIR/NAME.h5 and OUTDIR/NAME-analysis/; a store that exists is resumed
# (or found complete). Ranks: JAM_RANKS (default 2: one master, one worker, leaving a core free);
# binaries: JAM_BIN (default build/bin).
set -uo pipefail
top=$(cd "$(dirname "$0")/../.." && pwd)
out=$1; shift
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for campaign in "$@"; do
  name=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["name"])' "$campaign")
  echo "== $name ($(date -u +%FT%TZ))"
  mpirun -n "${JAM_RANKS:-2}" --oversubscribe "${JAM_BIN:-$top/build/bin}/jamcampaign" "$campaign" \
    --store "$out/$name.h5" > "$out/$name.log" 2>&1
  echo "   jamcampaign exit $? ($(date -u +%FT%TZ))"
  "${JAM_BIN:-$top/build/bin}/jamanalyze" "$out/$name.h5" --out "$out/$name-analysis" > "$out/$name-analysis.log" 2>&1
  echo "   jamanalyze exit $?"
done
