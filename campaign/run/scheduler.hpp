#pragma once
/// @file
/// Which job runs next: pending jobs whose starting specimen is done, the longest first
/// (estimated particle-steps), ties in campaign order. Pure bookkeeping, no MPI.

#include <optional>
#include <string>
#include <vector>

#include "plan/campaign_plan.hpp"
#include "store/store_layout.hpp"

namespace jam::campaign {

/// A job that can never run because the job it starts from failed.
struct BlockedJob {
  std::size_t job = 0;
  std::string reason;
};

/// Tracks the state of every job of a plan.
class Scheduler {
 public:
  /// status[k] is job k's state in the store; failed sources block their dependants at once.
  Scheduler(const CampaignPlan& plan, const std::vector<JobStatus>& status);

  /// A ready job, now counted as running; none when nothing is ready.
  std::optional<std::size_t> next();
  /// Records the end of a running job (done or failed; a failure blocks its dependants).
  void finish(std::size_t job, JobStatus status);
  /// Returns a running job to the pending jobs (it was interrupted).
  void requeue(std::size_t job);
  /// Jobs blocked since the last call, to be recorded as failed.
  std::vector<BlockedJob> take_blocked();

  std::size_t done() const { return done_; }
  std::size_t failed() const { return failed_; }
  std::size_t running() const { return running_; }
  std::size_t pending() const { return pending_; }
  /// Estimated particle-steps of the pending and running jobs.
  double remaining_particle_steps() const;
  /// Σ cost[k] over the jobs pending or running (cost: one number per job of the plan).
  double remaining(const std::vector<double>& cost) const;

 private:
  enum class State { pending, running, done, failed };
  // Fails every pending job that starts, directly or not, from the failed job.
  void block_dependants(std::size_t failed);
  const CampaignPlan& plan_;
  std::vector<State> state_;
  std::vector<std::vector<std::size_t>> dependants_;
  std::vector<std::size_t> order_;  // longest first
  std::vector<BlockedJob> blocked_;
  std::size_t done_ = 0, failed_ = 0, running_ = 0, pending_ = 0;
};

}  // namespace jam::campaign
