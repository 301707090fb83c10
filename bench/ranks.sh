#!/usr/bin/env bash
# Wall time of whole campaigns on 1 and 2 ranks (every rank runs jobs; rank 0 also the master),
# and the dry-run's estimates beside what the stores measured. Run it on an otherwise idle
# machine (wall times of a loaded one mean nothing); about 45 minutes for both campaigns.
# Usage: bench/ranks.sh [CAMPAIGN.json ...]   (default: campaigns/quick.json campaigns/laptop.json)
# JAM_BIN=DIR takes the binaries from DIR (default build/bin; a copy lets you rebuild meanwhile);
# JAM_KEEP=DIR keeps the stores and their logs in DIR, which must not exist yet.
# One JSON line per run: campaign, ranks, wall_seconds, rank0_cpu_seconds, particle_steps, and
# the dry-run's core_hours and wall_hours for that many ranks; then the ratio of 1 to 2 ranks.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bin=${JAM_BIN:-$top/build/bin}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ -n "${JAM_KEEP:-}" ]; then
  [ ! -e "$JAM_KEEP" ] || { echo "ranks.sh: JAM_KEEP=$JAM_KEEP exists; name a new folder" >&2; exit 2; }
  mkdir -p "$JAM_KEEP"
  work=$(cd "$JAM_KEEP" && pwd)
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
campaigns=("$@")
[ ${#campaigns[@]} -gt 0 ] || campaigns=("$top/campaigns/quick.json" "$top/campaigns/laptop.json")
for campaign in "${campaigns[@]}"; do
  name=$(basename "$campaign" .json)
  declare -A wall=()
  for ranks in 1 2; do
    store=$work/$name-$ranks.h5
    plan=$("$bin/jamcampaign" "$campaign" --dry-run --format json --ranks "$ranks")
    start=$(date +%s.%N)
    if [ "$ranks" -eq 1 ]; then
      "$bin/jamcampaign" "$campaign" --store "$store" > "$store.log"
    else
      mpirun -n "$ranks" "$bin/jamcampaign" "$campaign" --store "$store" > "$store.log"
    fi
    end=$(date +%s.%N)
    wall[$ranks]=$(echo "$end - $start" | bc)
    cpu=$(grep -o "rank 0's CPU [0-9.]*" "$store.log" | awk '{print $4}')
    measured=$("$bin/jamcampaign" --status "$store" | grep -o "particle-steps/s per worker over .*" || true)
    printf '{"campaign": "%s", "ranks": %d, "wall_seconds": %.1f, "rank0_cpu_seconds": %s, "estimated_core_hours": %s, "estimated_wall_hours": %s, "measured": "%s"}\n' \
      "$name" "$ranks" "${wall[$ranks]}" "$cpu" \
      "$(python3 -c 'import json,sys; print(json.load(sys.stdin)["core_hours"])' <<< "$plan")" \
      "$(python3 -c 'import json,sys; print(json.load(sys.stdin)["wall_hours"])' <<< "$plan")" \
      "$measured"
  done
  printf '{"campaign": "%s", "wall_1_rank_over_2_ranks": %.3f}\n' "$name" \
    "$(echo "${wall[1]} / ${wall[2]}" | bc -l)"
  "$bin/jamcampaign" "$campaign" --dry-run --calibrate "$work/$name-1.h5" | sed -n '/cost model refitted/,/particle-steps$/p'
done
