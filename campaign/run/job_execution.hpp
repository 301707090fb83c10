#pragma once
/// @file
/// Runs one job of a campaign on this process: from its checkpoint if it has one, else from the
/// start (or its source job's specimen), checkpointing at a wall-time interval and when asked to
/// stop. A pure function of the job and the files: no MPI, no store.

#include <functional>
#include <stdexcept>
#include <string>

#include "plan/campaign_plan.hpp"
#include "run/job_files.hpp"

namespace jam::campaign {

/// A job file (checkpoint, result, failure record) that cannot be written or read: an error of
/// the run (full disk, lost file system), not a failure of the job, which keeps its last
/// checkpoint.
class JobFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a run of a job ended.
enum class ExecutionEnd { done, failed, interrupted };

/// What execute_job reports.
struct Execution {
  ExecutionEnd end = ExecutionEnd::done;
  std::string failure;  ///< the reason, when failed
  double wall_seconds =
      0.0;                 ///< [s] of every run of the job (earlier ones up to their checkpoints)
  std::int64_t steps = 0;  ///< of the whole job so far
  std::string outcome;     ///< the last stage's outcome, when done
  bool resumed = false;    ///< started from a checkpoint
};

/// When to checkpoint and stop.
struct ExecutionControl {
  double checkpoint_seconds = 600.0;     ///< wall time between checkpoints [s]
  std::function<bool()> stop_requested;  ///< polled about every 0.1 s of stepping
  int rank = 0;                          ///< of the worker, for the live file
  double live_seconds = 5.0;             ///< wall time between live files (run/live_job.hpp) [s]
};

/// The wall time between a running job's live files for a master that prints its status every
/// status_seconds: half of it, within [1, 5] s, so that --status always finds one fresher than
/// its own interval.
double live_seconds(double status_seconds);

/// Runs plan.jobs[job] to its end or until stop_requested() (then checkpoints). A finished job
/// leaves files.result(hash); a failed one files.failure(hash) and no numbers. While it runs,
/// files.live(hash) says what it is doing, every live_seconds; it is removed when the job ends.
/// Throws JobFileError when a job file cannot be written or read.
Execution execute_job(const CampaignPlan& plan, std::size_t job, const JobFiles& files,
                      const ExecutionControl& control);

}  // namespace jam::campaign
