# Sourced by the shell tests that take BIN_FOLDER CAMPAIGN.json: $bin, $jamcampaign, $digest
# (store_digest) and $campaign as absolute paths, mpirun allowed as root and on more ranks than
# cores, a scratch folder (the current one, removed at exit), fail MESSAGE, and
# wait_for_checkpoint STORE (until a job of STORE has written its first checkpoint, at most 30 s).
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
