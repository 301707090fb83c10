#!/bin/bash
# cmake --install into a temporary prefix gives the binaries, the campaigns and a CMake package
# from which a tiny consumer builds and runs against jam::core.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -u
build=$(realpath "$1") source=$(realpath "$2")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log" 2>&1 || fail "cmake --install: $(tail -5 "$work/install.log")"
for binary in jamcampaign jamanalyze jambench jamjob jamcampaign-mpirun; do
  [ -x "$work/prefix/bin/$binary" ] || fail "no bin/$binary"
done
"$work/prefix/bin/jamjob" --version | grep -q "^jamjob " || fail "the installed jamjob does not run"
[ -f "$work/prefix/share/jamcampaign/campaigns/quick.json" ] || fail "no campaigns"
[ -f "$work/prefix/share/jamcampaign/campaigns/campaign.schema.json" ] || fail "no campaign schema"
[ -f "$work/prefix/include/jamcampaign/system/simulation.hpp" ] || fail "no headers"
[ -x "$work/prefix/share/jamcampaign/slurm/jamcampaign.sbatch" ] || fail "no executable slurm/jamcampaign.sbatch"
[ -f "$work/prefix/share/jamcampaign/python/jamstore/__init__.py" ] || fail "no python/jamstore"
cmake -S "$source/tests/cmake/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1 || fail "the consumer does not configure: $(tail -5 "$work/configure.log")"
cmake --build "$work/consumer" -j1 > "$work/build.log" 2>&1 || fail "the consumer does not build: $(tail -20 "$work/build.log")"
out=$("$work/consumer/two_grains") || fail "the consumer does not run"
echo "$out" | head -1 | grep -q "^two_grains [0-9]" || fail "no version from the library: $out"
speed=$(echo "$out" | tail -1)
awk -v s="$speed" 'BEGIN { exit !(s > 0) }' || fail "the grains do not part: $speed"
echo "ok: installed to a prefix; a consumer built with find_package(jamcampaign) and jam::core ran"
