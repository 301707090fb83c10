#pragma once
/// @file
/// What the scheduler will do with a campaign before it runs: a list-scheduling simulation of
/// the real Scheduler (ready jobs, longest first) on W workers, and the dependency graph's
/// critical path. Job lengths are estimated wall times; no MPI, nothing runs.

#include <cstddef>
#include <vector>

#include "plan/campaign_plan.hpp"

namespace jam::campaign {

/// The schedule of one simulated run.
struct ScheduleForecast {
  int workers = 1;
  double wall_seconds = 0.0;      ///< from the first job's start to the last one's end [s]
  std::size_t most_running = 0;   ///< the most jobs running at once
  double busy_fraction = 0.0;     ///< worker time spent on jobs / (workers × wall)
};

/// The shape of the dependency graph (a job depends on the job whose specimen it starts from).
struct PlanShape {
  std::size_t ready_at_start = 0;      ///< jobs that start from no other job
  std::size_t longest_job = 0;         ///< index of the job with the longest estimate
  double longest_job_seconds = 0.0;    ///< [s]
  std::vector<std::size_t> critical_path;  ///< the longest chain, first job first
  double critical_path_seconds = 0.0;  ///< its length [s]: no number of workers beats it
};

/// Simulates the campaign on workers workers, job k taking job_seconds[k] [s] (workers ≥ 1).
ScheduleForecast forecast_schedule(const CampaignPlan& plan,
                                   const std::vector<double>& job_seconds, int workers);

/// The plan's ready jobs, longest job and critical path, job k taking job_seconds[k] [s].
PlanShape plan_shape(const CampaignPlan& plan, const std::vector<double>& job_seconds);

}  // namespace jam::campaign
