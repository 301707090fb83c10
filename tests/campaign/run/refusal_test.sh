#!/bin/bash
# --store pointed at anything that is not a store of this campaign is refused with status 2 and
# left exactly as it was, with nothing written beside it: a text file, the campaign file itself,
# a folder, a device, a FIFO (which must not hang), a plain HDF5 file; with 1 rank and 2.
# Options that are not finite numbers > 0 are refused (status 2); a folder the process may not
# write stops the run (status 4) with the system's reason; 1e999 is named with its place.
# Usage: refusal_test.sh BIN_FOLDER CAMPAIGN.json
source "$(dirname "$(realpath "$0")")/scratch_run.sh"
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
# Numeric options that are not finite numbers > 0 are refused (NaN used to disable checkpoints).
for option in "--checkpoint-seconds nan" "--checkpoint-seconds inf" "--checkpoint-seconds -1" \
              "--status-seconds nan" "--checkpoint-seconds 0"; do
  timeout 60 "$jamcampaign" tiny.json --store options.h5 $option > option.log 2>&1; status=$?
  [ "$status" -eq 2 ] || fail "$option gave status $status, not 2: $(tail -3 option.log)"
  [ -e options.h5 ] && fail "$option wrote a store"
done
# A folder the process may not write: status 4 with the system's reason.
timeout 60 "$jamcampaign" tiny.json --store /sys/store.h5 > unwritable.log 2>&1; status=$?
[ "$status" -eq 4 ] || fail "an unwritable folder gave status $status, not 4: $(tail -3 unwritable.log)"
grep -q "Permission denied\|Read-only file system" unwritable.log || fail "no system reason: $(cat unwritable.log)"
grep -q "run the same command" unwritable.log && fail "an unwritable folder says to run the same command"
# A number no double holds is named with the file and its place.
sed 's/"seed": 7/"seed": 1e999/' tiny.json > overflow.json
timeout 60 "$jamcampaign" overflow.json > overflow.log 2>&1; status=$?
[ "$status" -eq 2 ] || fail "1e999 gave status $status, not 2"
grep -q "overflow.json: line [0-9]*, column [0-9]*: the number 1e999" overflow.log || fail "1e999 without its place: $(cat overflow.log)"
# A FIFO anywhere a file is read is refused at once (status 2), never opened: an open would
# block with no writer, and a signal with it.
jamjob="$(dirname "$jamcampaign")/jamjob"
printf '{"stages": [{"insert": {"solid_fraction": 0.5, "side": 1e-3, "seed": 1}}]}' > job.json
for command in "$jamcampaign --status fifo" "$jamcampaign tiny.json --dry-run --calibrate fifo" \
               "$jamcampaign fifo --dry-run" "$jamjob job.json --start fifo --out out-start" \
               "$jamjob job.json --checkpoint fifo --out out-checkpoint"; do
  timeout -k 5 20 $command > fifo.log 2>&1; status=$?
  [ "$status" -eq 2 ] || fail "'$command' gave status $status, not 2 (124: it hung): $(tail -2 fifo.log)"
  grep -q "FIFO" fifo.log || fail "'$command' does not say it is a FIFO: $(tail -2 fifo.log)"
done
echo "ok: a FIFO given to --status, --calibrate, as the campaign, to jamjob --start and --checkpoint refused at once"
# Store names: an empty one, a folder's (trailing '/'), a literal '~/', and a name too long for
# its companion files are refused (status 2, nothing written); a one-character name runs.
for bad in "" "folder/" "~/tiny.h5" "$(printf 'a%.0s' $(seq 1 240))"; do
  timeout 60 "$jamcampaign" tiny.json --store "$bad" > name.log 2>&1; status=$?
  [ "$status" -eq 2 ] || fail "--store '$bad' gave status $status, not 2: $(tail -2 name.log)"
done
ls a* > /dev/null 2>&1 && fail "a refused long store name left files: $(ls a*)"
timeout 120 "$jamcampaign" tiny.json --store z > z.log 2>&1 || fail "--store z: status $?: $(tail -3 z.log)"
timeout 60 "$jamcampaign" tiny.json --store z > z2.log 2>&1 || fail "--store z again: $(tail -3 z2.log)"
grep -q ", 0 to run" z2.log || fail "--store z: the rerun found work left: $(tail -3 z2.log)"
ls z.damaged-* > /dev/null 2>&1 && fail "--store z set its own new store aside"
echo "ok: empty, folder, '~/' and over-long store names refused; a one-character store runs and resumes"
echo "ok: options that are not finite numbers > 0 refused; an unwritable folder named with its reason; 1e999 placed"
echo "ok: a text file, the campaign file, a folder, a FIFO, /dev/null and a fake HDF5 file refused, untouched"
