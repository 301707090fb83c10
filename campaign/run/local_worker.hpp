#pragma once
/// @file
/// Rank 0's own worker: a thread that runs the jobs the master hands it, beside the master's
/// loop. It never calls MPI or HDF5 (execute_job does neither), so MPI is used from the main
/// thread only (MPI_THREAD_FUNNELED) and the store has one writer.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "plan/campaign_plan.hpp"
#include "run/job_execution.hpp"

namespace jam::campaign {

/// A finished run of one job, as a worker reports it.
struct JobReport {
  std::size_t job = 0;
  Execution execution;
};

/// One job at a time on a thread of this process.
class LocalWorker {
 public:
  /// Starts the thread; jobs write their files beside store_path, checkpointing every
  /// checkpoint_seconds [s] of wall time.
  LocalWorker(const CampaignPlan& plan, const std::string& store_path, double checkpoint_seconds,
              double live_seconds);
  LocalWorker(const LocalWorker&) = delete;
  LocalWorker& operator=(const LocalWorker&) = delete;
  /// Stops a running job (it checkpoints) and joins the thread.
  ~LocalWorker();

  /// Hands it a job; it must be idle (no job given since the last report was taken).
  void start(std::size_t job);
  /// Asks the running job to checkpoint and stop; it then reports itself interrupted.
  void request_stop();
  /// The report of the job that ended, waiting up to timeout for one; rethrows a JobFileError
  /// the job raised (an error of the run, not of the job).
  std::optional<JobReport> wait_for_report(std::chrono::milliseconds timeout);

 private:
  void serve();

  const CampaignPlan& plan_;
  const std::string store_path_;
  const double checkpoint_seconds_;
  const double live_seconds_;  ///< between a running job's live files [s]
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<std::size_t> job_;  // given, not yet taken by the thread
  std::optional<JobReport> report_;
  std::exception_ptr error_;
  bool quit_ = false;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: starts once everything above is built
};

}  // namespace jam::campaign
