#!/usr/bin/env bash
# Runs a jamcampaign campaign in one Slurm allocation and resubmits itself until the campaign is done.
#
#   sbatch [OPTIONS] slurm/jamcampaign.sbatch CAMPAIGN.json [STORE.h5]
#
# Options on the sbatch command line override the defaults below. See slurm/README.md for sizing.
#SBATCH --job-name=jamcampaign
#SBATCH --ntasks=16
#SBATCH --time=24:00:00
#SBATCH --output=%x-%j.out
# The batch shell (B:) gets USR1 five minutes before the time limit; it passes the signal on to the
# ranks, which checkpoint their running jobs and exit with status 3.
#SBATCH --signal=B:USR1@300

set -euo pipefail

log() { printf '%s jamcampaign.sbatch[%s]: %s\n' "$(date '+%F %T')" "$SLURM_JOB_ID" "$*"; }

if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: sbatch [OPTIONS] $0 CAMPAIGN.json [STORE.h5]" >&2
  exit 2
fi
campaign=$1
store=${2:-}

if [[ -z ${SLURM_JOB_ID:-} ]]; then
  echo "$0 is a batch script: submit it with sbatch (or run jamcampaign under mpirun directly)" >&2
  exit 2
fi

# JAMCAMPAIGN_ENV names a file of shell lines to set the environment up first (module load ...,
# a virtual environment): sourced here, so that the binary, mpirun or srun find their libraries.
if [[ -n ${JAMCAMPAIGN_ENV:-} ]]; then
  if [[ ! -r $JAMCAMPAIGN_ENV ]]; then
    log "JAMCAMPAIGN_ENV=$JAMCAMPAIGN_ENV: no such readable file"
    exit 2
  fi
  set +u  # module scripts read unset variables
  # shellcheck source=/dev/null
  source "$JAMCAMPAIGN_ENV"
  set -u
  log "sourced JAMCAMPAIGN_ENV=$JAMCAMPAIGN_ENV"
fi

# This file runs as a copy in slurmd's spool folder. The path that was submitted is the job's
# Command (the script followed by its arguments; a relative path is from the submit folder): it
# locates the repository's binary and is what gets resubmitted.
command_line=$(scontrol show job "$SLURM_JOB_ID" | sed -n 's/^ *Command=//p')
script=${command_line% "$*"}
[[ $script == /* ]] || script=$SLURM_SUBMIT_DIR/$script
# The binary: JAMCAMPAIGN, else the build of the repository this script is in, else an installed
# copy's (this script in PREFIX/share/jamcampaign/slurm, the binary in PREFIX/bin), else PATH's.
binary=${JAMCAMPAIGN:-}
if [[ -z $binary ]]; then
  here=$(cd "$(dirname "$script")" && pwd)
  for candidate in "$here/../build/bin/jamcampaign" "$here/../../../bin/jamcampaign" \
                   "$(command -v jamcampaign || true)"; do
    if [[ -n $candidate && -x $candidate ]]; then binary=$candidate; break; fi
  done
fi
if [[ ! -x $binary ]]; then
  log "no jamcampaign binary (looked at JAMCAMPAIGN, build/bin of this repository, PREFIX/bin and PATH): build the repository or set JAMCAMPAIGN"
  exit 2
fi

# Debian's Open MPI is built against PMIx, not Slurm's PMI-2: srun can start its ranks only through
# Slurm's pmix plugin. Without it, mpirun starts them inside the allocation. JAMCAMPAIGN_SRUN_MPI
# names another plugin for an MPI that needs one, or 'none' to use mpirun.
srun_mpi=${JAMCAMPAIGN_SRUN_MPI:-}
if [[ -z $srun_mpi ]]; then
  # Captured first: grep -q quitting early would fail the pipe under pipefail.
  plugins=$(srun --mpi=list 2>&1 || true)
  if grep -qw pmix <<<"$plugins"; then srun_mpi=pmix; else srun_mpi=none; fi
fi
args=("$campaign")
[[ -z $store ]] || args+=(--store "$store")
if [[ $srun_mpi != none ]]; then
  launch=(srun --mpi="$srun_mpi" "$binary" "${args[@]}")
else
  # mpirun refuses root unless told; root is what containers and test clusters run as.
  if [[ $EUID -eq 0 ]]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  fi
  launch=(mpirun -n "$SLURM_NTASKS" "$binary" "${args[@]}")
fi

resubmits=${JAMCAMPAIGN_RESUBMIT:-0}
max_resubmits=${JAMCAMPAIGN_MAX_RESUBMITS:-20}
log "campaign $campaign, store ${store:-(default)}, resubmission $resubmits of at most $max_resubmits"
if [[ ${SLURM_RESTART_COUNT:-0} -gt 0 ]]; then
  log "restart ${SLURM_RESTART_COUNT} of this job (requeued by Slurm): the campaign resumes"
fi
log "ranks: $SLURM_NTASKS on $SLURM_JOB_NODELIST; launching ${launch[*]}"

# A trap runs only between commands, so the step runs in the background and the shell waits on it.
# USR1 (the time-limit warning) and TERM (scancel, node shutdown) both make the ranks checkpoint;
# only the first is a reason to carry on in a new job.
step=
cancelled=false
interrupt() {
  log "got SIG$1: asking the ranks to checkpoint"
  if [[ $1 == TERM ]]; then cancelled=true; fi
  [[ -z $step ]] || kill -USR1 "$step" 2>/dev/null || true
}
trap 'interrupt USR1' USR1
trap 'interrupt TERM' TERM

"${launch[@]}" &
step=$!
# wait returns early whenever a trap runs; bash keeps the step's status for the last wait.
while kill -0 "$step" 2>/dev/null; do
  wait "$step" || true
done
status=0
wait "$step" || status=$?

# Status 1 means complete with failed jobs; an MPI that could not start exits 1 too. Believe it
# only when the store says it is complete.
if [[ $status -eq 1 ]]; then
  store_path=$store
  if [[ -z $store_path ]]; then
    plan=$("$binary" "$campaign" --dry-run --format json 2>/dev/null) || plan=""
    store_path=$(sed -n 's/^ *"store": "\(.*\)",$/\1/p' <<<"$plan")
  fi
  state=$("$binary" --status "$store_path" --format json 2>/dev/null) || state=""
  if ! grep -q '"state": "complete"' <<<"$state"; then
    log "status 1, but the store ${store_path:-(unknown)} is not complete: the run did not start or stopped early"
    status=4
  fi
fi
case $status in
  0) log "campaign complete" ;;
  1) log "campaign complete, but some jobs failed (see the store)" ;;
  2) log "bad input: nothing was run" ;;
  3) log "interrupted: every running job is checkpointed" ;;
  *) log "jamcampaign ended with status $status (not started, or stopped by an error or a signal)" ;;
esac
# Only a finished campaign (0, 1) or bad input (2) ends the chain: anything else (3 interrupted,
# 4 a run that could not start or go on, a rank killed) resumes in a new job, up to
# max_resubmits times.
if [[ $status -le 2 ]]; then
  exit "$status"
fi
# A TERM is a scancel or a preemption. Neither resubmits: a cancel ends the chain, and a job that
# Slurm requeues (a preemption of a requeueable job: --requeue, or Slurm's default JobRequeue=1)
# comes back under the same id by itself, so a resubmission would start a second chain.
if $cancelled; then
  log "SIGTERM, so not resubmitting: a scancel ends the chain here (resume by submitting the" \
      "same command again); a preempted job that Slurm requeues comes back and resumes by itself"
  exit 3
fi
if [[ $resubmits -ge $max_resubmits ]]; then
  log "$max_resubmits resubmissions reached (JAMCAMPAIGN_MAX_RESUBMITS); resume by submitting again"
  exit "$status"
fi

# The new job inherits this environment (sbatch's default --export=ALL) and gets this allocation's
# shape; other options given to the first sbatch are not known here (see README).
carry=(--nodes="$SLURM_JOB_NUM_NODES" --ntasks="$SLURM_NTASKS" --job-name="$SLURM_JOB_NAME")
limit=$(squeue -h -j "$SLURM_JOB_ID" -o %l 2>/dev/null || true)
[[ -z $limit ]] || carry+=(--time="$limit")
for option in partition:SLURM_JOB_PARTITION account:SLURM_JOB_ACCOUNT qos:SLURM_JOB_QOS \
              ntasks-per-node:SLURM_NTASKS_PER_NODE cpus-per-task:SLURM_CPUS_PER_TASK \
              mem:SLURM_MEM_PER_NODE mem-per-cpu:SLURM_MEM_PER_CPU; do
  variable=${option#*:}
  [[ -z ${!variable:-} ]] || carry+=("--${option%%:*}=${!variable}")
done
[[ -z ${SLURM_OVERCOMMIT:-} ]] || carry+=(--overcommit)
# An exclusive job is one that shares its nodes with no one (OverSubscribe NO).
[[ $(squeue -h -j "$SLURM_JOB_ID" -o %h) != NO ]] || carry+=(--exclusive)
export JAMCAMPAIGN=$binary JAMCAMPAIGN_RESUBMIT=$((resubmits + 1))
if ! next=$(sbatch --parsable --dependency=afterany:"$SLURM_JOB_ID" "${carry[@]}" "$script" "$@"); then
  log "resubmission failed (${carry[*]}); resume by submitting again"
  exit 3
fi
log "resubmitted as job $next (${carry[*]}), to start when this one ends"
exit "$status"
