#pragma once
/// @file
/// Runs a campaign over the ranks of an MPI communicator: every rank runs jobs, and rank 0's
/// main thread is also the master (it owns the store, hands out ready jobs and records
/// results) while a second thread of rank 0 runs its jobs. Resumes whatever an earlier run of
/// the same campaign left.

#include <mpi.h>

#include <string>

#include "plan/campaign_plan.hpp"

namespace jam::campaign {

/// Options of a run.
struct RunOptions {
  std::string store_path;
  double checkpoint_seconds = 600.0;  ///< wall time between a running job's checkpoints [s]
  double status_seconds = 60.0;       ///< wall time between the master's status lines [s]
};

/// Exit statuses of jamcampaign.
enum ExitStatus : int {
  complete = 0,
  complete_with_failures = 1,
  bad_input = 2,
  interrupted = 3,
  error = 4,  ///< the store could not be written, or another error outside any job
};

/// Runs the campaign on every rank of comm (collective; MPI initialised with at least
/// MPI_THREAD_FUNNELED, MPI called from the main thread only). Returns the exit status on
/// every rank.
int run_campaign(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm);

}  // namespace jam::campaign
