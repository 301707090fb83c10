#!/bin/bash
# scripts/force-chains on a specimen of the tiny campaign: a PNG of the picture's size is made, a
# missing export is refused with exit 2 and nothing written. Exit 77 (skipped) without pvpython
# or Xvfb.
# Usage: force_chains_test.sh JAMCAMPAIGN JAMANALYZE TINY_CAMPAIGN FORCE_CHAINS
set -u
jamcampaign=$(realpath "$1") jamanalyze=$(realpath "$2") campaign=$(realpath "$3") force_chains=$(realpath "$4")
command -v pvpython > /dev/null || { echo "SKIP: no pvpython (apt-get install python3-paraview)"; exit 77; }
[ -n "${DISPLAY:-}" ] || command -v Xvfb > /dev/null || { echo "SKIP: no display and no Xvfb"; exit 77; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$jamcampaign" "$campaign" --store tiny.h5 > campaign.log 2>&1 || fail "the tiny campaign: $(tail -3 campaign.log)"
"$jamanalyze" tiny.h5 --out out --export dense/0/dense > analysis.log 2>&1 || fail "jamanalyze: $(tail -3 analysis.log)"
"$force_chains" out/specimens/dense.0.dense chains.png > draw.log 2>&1 || fail "force-chains: $(grep -v 0x draw.log | tail -5)"
/usr/bin/python3 - chains.png <<'PYTHON' || fail "chains.png is not a 960x720 PNG"
import struct, sys
with open(sys.argv[1], "rb") as f:
    head = f.read(24)
assert head[:8] == b"\x89PNG\r\n\x1a\n"
assert struct.unpack(">II", head[16:24]) == (960, 720)
PYTHON
"$force_chains" out/specimens/dense.9.dense none.png > missing.log 2>&1
[ $? -eq 2 ] || fail "a missing export did not exit 2: $(cat missing.log)"
grep -q "dense.9.dense.vtu: no such file" missing.log || fail "the missing file is not named: $(cat missing.log)"
[ ! -e none.png ] || fail "a picture was written for a missing export"
echo "ok: the picture drawn, a missing export refused"
