#!/bin/bash
# --store pointed at anything that is not a store of this campaign is refused with status 2 and
# left exactly as it was, with nothing written beside it: a text file, the campaign file itself,
# a folder, a device, a FIFO (which must not hang), a plain HDF5 file; with 1 rank and 2.
# Usage: refusal_test.sh JAMCAMPAIGN CAMPAIGN.json
set -u
jamcampaign=$(realpath "$1") campaign=$(realpath "$2")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
cp "$campaign" tiny.json
echo "my notes" > notes.txt
mkdir folder && echo "kept" > folder/inside.txt
mkfifo fifo
printf '\x89HDF\r\n\x1a\n%s' "not really hdf5" > fake.h5

# refuse RANKS PATH: status 2, a message saying it is left as it is, nothing beside it.
refuse() {
  local ranks=$1 path=$2 before="" status
  [ -f "$path" ] && before=$(sha256sum < "$path")
  if [ "$ranks" -eq 1 ]; then
    timeout 60 "$jamcampaign" tiny.json --store "$path" > refuse.log 2>&1; status=$?
  else
    timeout 60 mpirun -n "$ranks" --oversubscribe "$jamcampaign" tiny.json --store "$path" \
      > refuse.log 2>&1; status=$?
  fi
  [ "$status" -eq 2 ] || fail "--store $path ($ranks ranks) gave status $status, not 2: $(tail -3 refuse.log)"
  grep -q "left as it is" refuse.log || fail "--store $path: no refusal message: $(tail -3 refuse.log)"
  [ -e "$path" ] || fail "--store $path was removed"
  if [ -f "$path" ]; then
    [ "$(sha256sum < "$path")" = "$before" ] || fail "--store $path was modified"
  fi
  for beside in "$path.lock" "$path.jobs" "$path.writing" "$path.creating"; do
    [ -e "$beside" ] && fail "a refusal of $path wrote $beside"
  done
  compgen -G "$path.damaged-*" > /dev/null && fail "$path was set aside"
  return 0
}

for ranks in 1 2; do
  refuse "$ranks" notes.txt
  refuse "$ranks" tiny.json
  refuse "$ranks" folder
  refuse "$ranks" fifo
  refuse "$ranks" fake.h5
done
refuse 1 /dev/null
[ -p fifo ] || fail "the FIFO is gone"
[ "$(cat folder/inside.txt)" = "kept" ] || fail "the folder's contents changed"
[ "$(ls folder)" = "inside.txt" ] || fail "something was written into the folder"
echo "ok: a text file, the campaign file, a folder, a FIFO, /dev/null and a fake HDF5 file refused, untouched"
