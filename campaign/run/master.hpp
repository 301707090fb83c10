#pragma once
/// @file
/// The master's side of a campaign (rank 0's main thread): the store, the schedule, the
/// progress lines and the progress snapshot for jamcampaign --status. No MPI.

#include <chrono>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plan/campaign_plan.hpp"
#include "run/campaign_run.hpp"
#include "run/job_files.hpp"
#include "run/local_worker.hpp"
#include "run/progress.hpp"
#include "run/scheduler.hpp"
#include "run/store_lock.hpp"
#include "store/store.hpp"

namespace jam::campaign {

/// Owns the store for the whole run; hands out jobs and records what the workers report.
class Master {
 public:
  /// Takes the store's lock, opens (or rebuilds) the store and imports finished job files.
  /// Throws StoreBusy, StoreMismatch or StoreUnwritable before anything is written beside a
  /// store that is not this campaign's. workers: how many run jobs at once.
  Master(const CampaignPlan& plan, const RunOptions& options, int workers);

  /// Prints what this run has to do and publishes the first snapshot.
  void announce();
  /// A ready job for the worker of rank, now running there; none when nothing is ready.
  std::optional<std::size_t> hand_out(int rank);
  /// Records a worker's report: the store, the schedule, a [done]/[failed]/[interrupted] line.
  void record(int rank, const JobReport& report);
  /// Prints a time-stamped status line every status_seconds, and publishes the snapshot when
  /// anything changed or a status line is due.
  void inform_watchers();
  /// Prints the summary; removes the job files once the campaign is complete. Returns the
  /// exit status (complete, complete with failures, interrupted).
  int finish();

 private:
  std::vector<JobStatus> import_job_files();
  void import_once();
  template <class Write>
  void write_to_store(Write&& write);
  void record_blocked();
  void note_failure(std::size_t job, const std::string& reason);
  Progress progress(bool running) const;
  void publish(bool running);

  const CampaignPlan& plan_;
  const RunOptions& options_;
  StoreLock lock_;
  JobFiles files_;
  Store store_;
  Scheduler schedule_;
  int workers_;
  std::chrono::steady_clock::time_point begin_ = std::chrono::steady_clock::now();
  double started_ = unix_seconds();
  double particle_steps_ = 0.0, busy_seconds_ = 0.0;
  /// The cost model's [s] of each job, and its sum over the jobs done this run (busy_seconds_
  /// measured them): the time left is the model's for the jobs left, scaled by the two's ratio,
  /// less what the running jobs have run (seconds_left).
  std::vector<double> model_seconds_;
  double model_seconds_done_ = 0.0;
  std::chrono::steady_clock::time_point last_status_ = std::chrono::steady_clock::now();
  bool changed_ = true;
  std::vector<RunningJob> running_;
  std::vector<std::pair<std::size_t, std::string>> failures_;
};

}  // namespace jam::campaign
