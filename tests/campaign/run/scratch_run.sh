# Sourced by the shell tests that take BIN_FOLDER CAMPAIGN.json: $bin, $jamcampaign, $digest
# (store_digest) and $campaign as absolute paths, mpirun allowed as root and on more ranks than
# cores, a scratch folder (the current one, removed at exit), fail MESSAGE,
# wait_for_checkpoint STORE (until a job of STORE has written its first checkpoint, at most 30 s),
# and the freeze hook (campaign/run/test_freeze.hpp) for interrupting a run at an event, not at a
# moment of the clock:
#   freeze_after STEPS MARKER COMMAND... runs COMMAND in the background ($leader its pid) with the
#     hook set: the first of its processes to have run STEPS steps stops inside a job, its
#     checkpoint written, and writes its pid into MARKER (once per run: MARKER.claim);
#   wait_for_freeze MARKER: until MARKER names a stopped process ($frozen, true) or the run has
#     ended ($frozen empty, false). Polled, with no limit of time: a loaded machine only waits.
#   continue_run: continues every process of the run (Open MPI 4.1's mpirun stops a job's other
#     ranks when one stops, as seen here), so that a signal sent meanwhile is handled.
set -u
bin=$(realpath "$1") campaign=$(realpath "$2")
jamcampaign=$bin/jamcampaign digest=$bin/store_digest
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
wait_for_checkpoint() {
  local wait
  for wait in $(seq 1 600); do
    compgen -G "$1.jobs/*.jobstate" > /dev/null && return 0
    sleep 0.05
  done
}
freeze_after() {
  local steps=$1 marker=$2
  shift 2
  rm -f "$marker" "$marker.claim"
  JAMCAMPAIGN_TEST_FREEZE_AFTER_STEPS=$steps JAMCAMPAIGN_TEST_FREEZE_MARKER=$(realpath -m "$marker") "$@" &
  leader=$!
}
wait_for_freeze() {
  frozen=""
  while [ ! -s "$1" ] && kill -0 "$leader" 2>/dev/null; do sleep 0.02; done
  [ -s "$1" ] && frozen=$(cat "$1")
  [ -n "$frozen" ] || return 1
  # The marker is written just before the process stops itself: a SIGCONT sent in between would
  # be lost and leave it stopped for good, so wait until it is stopped (state T) or gone.
  while [ -e "/proc/$frozen" ] && [ "$(awk '{ print $3 }' "/proc/$frozen/stat" 2>/dev/null)" != T ]; do
    sleep 0.01
  done
  return 0
}
continue_run() {
  local pids=$leader next
  while [ -n "$pids" ]; do
    kill -CONT $pids 2>/dev/null
    next=""
    for pid in $pids; do next="$next $(pgrep -P "$pid" | tr '\n' ' ')"; done
    pids=$(echo $next)
  done
}
