# Sourced by the shell tests that take BIN_FOLDER CAMPAIGN.json: $bin and $campaign as absolute
# paths, mpirun allowed as root and on more ranks than cores, a scratch folder (the current one,
# removed at exit), and fail MESSAGE.
set -u
bin=$(realpath "$1") campaign=$(realpath "$2")
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail() { echo "FAIL: $*"; exit 1; }
