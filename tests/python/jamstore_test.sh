#!/bin/bash
# jamstore (python/) on the tiny campaign: the store made and analysed here, then read by
# tests/python/test_jamstore.py with the system Python (numpy, h5py, pandas from Debian).
# Usage: jamstore_test.sh JAMCAMPAIGN JAMANALYZE TINY_CAMPAIGN PYTHON_DIR
set -u
jamcampaign=$(realpath "$1") jamanalyze=$(realpath "$2") campaign=$(realpath "$3") python=$(realpath "$4")
here=$(dirname "$(realpath "$0")")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
"$jamcampaign" "$campaign" --store tiny.h5 > campaign.log 2>&1 || { echo "FAIL: the tiny campaign: $(tail -3 campaign.log)"; exit 1; }
"$jamanalyze" tiny.h5 --out tiny-analysis --export dense/0/dense > analysis.log 2>&1 || { echo "FAIL: jamanalyze: $(tail -3 analysis.log)"; exit 1; }
PYTHONPATH="$python" /usr/bin/python3 "$here/test_jamstore.py" tiny.h5 tiny-analysis
