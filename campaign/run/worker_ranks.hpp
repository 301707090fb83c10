#pragma once
/// @file
/// The messages between the master (rank 0, main thread) and the worker ranks: a job to run,
/// a request to checkpoint and stop, the report of a job's run, and the release at the end.

#include <mpi.h>

#include <chrono>
#include <functional>
#include <string>
#include <optional>
#include <vector>

#include "plan/campaign_plan.hpp"
#include "run/campaign_run.hpp"
#include "run/local_worker.hpp"

namespace jam::campaign {

/// How long a waiting rank sleeps between looks at its messages: it must not burn a core that
/// a worker needs (Open MPI's blocking receive spins).
inline constexpr auto poll_pause = std::chrono::milliseconds(5);

/// Every worker of the campaign seen from rank 0: its own worker thread (as "rank 0") and the
/// ranks 1 … P−1 of comm.
class Workers {
 public:
  Workers(LocalWorker& local, MPI_Comm comm);

  int count() const { return static_cast<int>(busy_.size()); }
  bool idle(int rank) const { return !busy_.at(static_cast<std::size_t>(rank)); }
  bool any_busy() const;
  /// Hands job to an idle worker.
  void start(int rank, std::size_t job);
  /// Asks every busy worker to checkpoint its job and report it interrupted.
  void stop_all();
  /// Lets the worker ranks exit (collective end of the campaign); every worker must be idle.
  void release_all();
  /// The next report and the rank it came from, calling on_idle between looks. A rank whose
  /// launcher died exits here (the job files hold every finished job and checkpoint).
  std::pair<int, JobReport> wait(const std::function<void()>& on_idle);

 private:
  LocalWorker& local_;
  MPI_Comm comm_;
  std::vector<bool> busy_;
};

/// A worker rank's loop (ranks 1 … P−1): runs the jobs rank 0 sends until released.
void serve_jobs(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm);

}  // namespace jam::campaign
