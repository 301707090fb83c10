#!/usr/bin/env bash
# Runs slurm/jamcampaign.sbatch for real on a private one-node Slurm cluster on localhost:
#
#   slurm_localhost_test.sh JAMCAMPAIGN CAMPAIGN.json
#
# It starts its own munged, slurmctld and slurmd (own key, socket, ports and state folders, so a
# system Slurm is left alone) and runs the campaign four times: straight through with srun, and
# with mpirun; with the time-limit warning sent mid-run, which must checkpoint, resubmit itself and
# complete; cancelled mid-run, which must checkpoint and stop, after which the same sbatch
# completes it; with a stand-in binary whose run exits 1 at once (an MPI that cannot start),
# which must not be taken for a complete campaign; and requeued, which must come back and resume.
# Exit 77 (skipped) when slurm-wlm/munge are missing or the cluster cannot start here.
set -euo pipefail

export PATH=$PATH:/usr/sbin:/sbin
skip() { echo "skipped: $*"; exit 77; }
for tool in slurmctld slurmd munged sbatch; do
  command -v "$tool" >/dev/null || skip "slurm-wlm/munge not installed (apt-get install slurm-wlm munge)"
done
# slurmd starts every job's processes as the submitting user, which only root can do.
[[ $EUID -eq 0 ]] || skip "slurmd needs root"

binary=$(realpath "$1")
campaign=$(realpath "$2")
sbatch_script=$(realpath "$(dirname "$0")/../../slurm/jamcampaign.sbatch")

tmp=$(mktemp -d /tmp/jamslurm.XXXXXX)
chmod 755 "$tmp"  # munged insists that everyone can reach its socket
daemons=()
cleanup() {
  set +e
  if [[ ${#daemons[@]} -eq 3 ]]; then
    scancel --quiet --user=root
    wait_for 20 queue_empty
  fi
  for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do kill "${daemons[i]}" 2>/dev/null; done
  wait
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 1' TERM INT HUP  # so that a killed test still stops its daemons

# wait_for SECONDS COMMAND...: true once COMMAND succeeds, false if it never does in time. It looks
# five times a second: the campaign (tests/campaign/campaigns/tiny-long.json, jobs of about 3 s)
# is over in seconds and is to be caught mid-run.
wait_for() {
  local tries=$(($1 * 5)) i
  shift
  for ((i = 0; i < tries; i++)); do
    "$@" && return 0
    sleep 0.2
  done
  return 1
}
queue_empty() { [[ -z $(squeue --noheader --format=%i 2>/dev/null) ]]; }
node_idle() { [[ $(sinfo --noheader --nodes=localhost --format=%T 2>/dev/null) == idle ]]; }
# job_field JOBID FIELD: one field of scontrol's record of the job (kept for MinJobAge below).
job_field() { scontrol --oneliner show job "$1" | tr ' ' '\n' | sed -n "s/^$2=//p"; }
fail() {
  echo "FAILED: $*"
  tail -n 20 "$tmp"/log/* "$tmp"/work*/*.out 2>/dev/null
  exit 1
}

mkdir -m 700 "$tmp/munge"
mkdir "$tmp/run" "$tmp/log" "$tmp/state" "$tmp/spool" "$tmp/tmpfs"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 400 "$tmp/munge/munge.key"
munged --foreground --key-file="$tmp/munge/munge.key" --socket="$tmp/run/munge.socket" \
  --pid-file="$tmp/run/munged.pid" --seed-file="$tmp/munge/seed" --log-file="$tmp/log/munged.log" 2>/dev/null &
daemons+=($!)

# Ports away from Slurm's 6817/6818; the node is this machine as slurmd -C sees it, so that it
# is not drained for a mismatch. No cgroups, no accounting: plain process tracking is enough.
port=$((20000 + RANDOM % 20000))
export SLURM_CONF=$tmp/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=jamtest
SlurmctldHost=localhost
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$tmp/run/munge.socket
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/run/slurmctld.pid
SlurmdPidFile=$tmp/run/slurmd.pid
TmpFS=$tmp/tmpfs
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
ReturnToService=2
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 $(slurmd -C | sed -n 's/^NodeName=[^ ]* //p')
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
# In the foreground, without a LogFile, the daemons log to their standard error.
slurmctld -D -i 2>"$tmp/log/slurmctld.log" &
daemons+=($!)
slurmd -D -N localhost 2>"$tmp/log/slurmd.log" &
daemons+=($!)
if ! wait_for 30 node_idle; then
  tail -n 20 "$tmp"/log/*
  skip "the private Slurm cluster (munged, slurmctld, slurmd) did not come up within 30 s; logs above"
fi
echo "private Slurm cluster up on port $port"
srun --mpi=list

# submit NAME [VARIABLE=VALUE...]: the campaign with its store in $tmp/NAME, in that environment;
# prints the job id. Every rank runs jobs: two ranks on the node's two cores.
submit() {
  local work=$tmp/$1
  shift
  mkdir -p "$work"
  (cd "$work" && env JAMCAMPAIGN="$binary" "$@" sbatch --parsable --exclusive --ntasks=2 \
    --time=10 "$sbatch_script" "$campaign" "$work/store.h5")
}
# output NAME JOBID: a job's log. started NAME JOBID: jamcampaign's status line is in it, printed
# just before the first specimen job starts.
output() { echo "$tmp/$1/jamcampaign-$2.out"; }
started() { grep -qs ' to run on ' "$(output "$1" "$2")"; }
expect_exit() {
  local code
  code=$(job_field "$1" ExitCode)
  [[ $code == "$2:0" ]] || fail "job $1 ended with exit code $code, not $2"
}
# check_resumed NAME OLD NEW: job OLD checkpointed its running specimen jobs and job NEW resumed them.
check_resumed() {
  grep -q 'checkpointed' "$(output "$1" "$2")" || fail "job $2 checkpointed no running specimen job"
  grep -q '(resumed)' "$(output "$1" "$3")" || fail "job $3 resumed no checkpointed specimen job"
}
# check_complete NAME: the store exists and a rerun of the same command finds nothing left to do.
check_complete() {
  local store=$tmp/$1/store.h5 status=0
  [[ -s $store ]] || fail "$1: no store at $store"
  "$binary" "$campaign" --store "$store" >"$tmp/$1/rerun.txt" 2>&1 || status=$?
  [[ $status -eq 0 ]] || fail "$1: rerun on the finished store exited $status: $(cat "$tmp/$1/rerun.txt")"
  grep -q ', 0 to run' "$tmp/$1/rerun.txt" || fail "$1: the rerun found work left: $(cat "$tmp/$1/rerun.txt")"
}

echo "== straight run, its environment from JAMCAMPAIGN_ENV"
echo 'export JAM_TEST_MARKER=from-the-env-file' > "$tmp/jam.env"
job=$(submit work1 JAMCAMPAIGN_ENV="$tmp/jam.env")
wait_for 120 queue_empty || fail "job $job still queued or running after 120 s"
expect_exit "$job" 0
grep -q "sourced JAMCAMPAIGN_ENV=$tmp/jam.env" "$(output work1 "$job")" || fail "job $job did not source JAMCAMPAIGN_ENV"
check_complete work1
echo "job $job sourced its environment file and completed the campaign"

echo "== straight run with mpirun instead of srun"
job=$(submit work4 JAMCAMPAIGN_SRUN_MPI=none)
wait_for 120 queue_empty || fail "job $job still queued or running after 120 s"
expect_exit "$job" 0
grep -q 'launching mpirun' "$(output work4 "$job")" || fail "job $job did not launch with mpirun"
check_complete work4
echo "job $job completed the campaign under mpirun"

echo "== time-limit warning mid-run: checkpoint and resubmit"
first=$(submit work2)
wait_for 60 started work2 "$first" || fail "job $first did not start the campaign within 60 s"
scancel --signal=USR1 --batch "$first"
wait_for 120 queue_empty || fail "the chain from job $first did not finish within 120 s"
expect_exit "$first" 3
second=$(sed -n 's/.*resubmitted as job \([0-9]*\).*/\1/p' "$(output work2 "$first")")
[[ -n $second ]] || fail "job $first did not resubmit itself"
expect_exit "$second" 0
check_resumed work2 "$first" "$second"
check_complete work2
echo "job $first checkpointed and resubmitted itself as job $second, which resumed and completed the campaign"

echo "== scancel mid-run: no resubmission; the same sbatch again resumes"
job=$(submit work3)
wait_for 60 started work3 "$job" || fail "job $job did not start the campaign within 60 s"
scancel "$job"
wait_for 60 queue_empty || fail "cancelled job $job still in the queue after 60 s"
grep -q 'not resubmitting' "$(output work3 "$job")" || fail "cancelled job $job did not stop the chain"
again=$(submit work3)
wait_for 120 queue_empty || fail "job $again still queued or running after 120 s"
expect_exit "$again" 0
check_resumed work3 "$job" "$again"
check_complete work3
echo "cancelled job $job checkpointed and stopped; job $again resumed and completed the campaign"
echo "== a run that exits 1 at once (an MPI that cannot start): not taken for a complete campaign"
# A stand-in binary: --status and --dry-run go to the real one, a run exits 1 as mpirun does when
# MPI cannot start. The store is not complete, so the script takes the 1 for a failed start (4)
# and would resubmit; JAMCAMPAIGN_MAX_RESUBMITS=0 ends the chain there with status 4.
cat >"$tmp/mpi-cannot-start" <<STANDIN
#!/bin/bash
for argument in "\$@"; do
  case \$argument in --status | --dry-run) exec "$binary" "\$@" ;; esac
done
exit 1
STANDIN
chmod +x "$tmp/mpi-cannot-start"
job=$(submit work6 JAMCAMPAIGN="$tmp/mpi-cannot-start" JAMCAMPAIGN_MAX_RESUBMITS=0)
wait_for 120 queue_empty || fail "job $job still queued or running after 120 s"
expect_exit "$job" 4
grep -q 'status 1, but the store .* is not complete' "$(output work6 "$job")" ||
  fail "job $job took the 1 of a run that did not start for the end of the campaign: $(cat "$(output work6 "$job")")"
echo "job $job: a run that exited 1 without completing the store was not taken for a complete campaign"

echo "== requeued (what a preemption does to a job submitted with --requeue): the same job resumes"
job=$(submit work5 SBATCH_REQUEUE=1)
wait_for 60 started work5 "$job" || fail "job $job did not start the campaign within 60 s"
scontrol requeue "$job" || fail "scontrol requeue $job failed"
# Slurm holds a requeued job back for a while (its BeginTime); a preempted job waits for its
# partition anyway. Let it start at once.
pending() { [[ $(job_field "$1" JobState) == PENDING ]]; }
wait_for 60 pending "$job" || fail "requeued job $job is not pending again: $(job_field "$job" JobState)"
scontrol update JobId="$job" StartTime=now || fail "cannot release requeued job $job"
wait_for 180 queue_empty || fail "requeued job $job did not finish within 180 s"
expect_exit "$job" 0
grep -q 'restart 1 of this job (requeued by Slurm)' "$(output work5 "$job")" || fail "job $job did not come back as a restart: $(cat "$(output work5 "$job")")"
grep -q '(resumed)' "$(output work5 "$job")" || fail "requeued job $job resumed no checkpointed specimen job"
grep -q 'resubmitted as job' "$(output work5 "$job")" && fail "requeued job $job also resubmitted itself"
check_complete work5
echo "job $job was requeued, came back under the same id and completed the campaign"
echo "passed"
