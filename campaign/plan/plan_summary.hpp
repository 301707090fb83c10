#pragma once
/// @file
/// The dry-run's plan of a campaign: what it will cost (particle-steps, core-hours by set),
/// what decides its wall time (jobs ready at the start, the longest job, the critical path, a
/// list-scheduling simulation on P ranks), the store's expected size and an sbatch line.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "plan/campaign_plan.hpp"
#include "plan/cost_estimate.hpp"
#include "run/schedule_forecast.hpp"

namespace jam::campaign {

/// What the plan is made for.
struct PlanRequest {
  int ranks = 1;              ///< ranks of the run (every rank runs jobs)
  int cores = 0;              ///< at most this many cores for the sbatch line; 0: as many as help
  std::string store_path;     ///< for the sbatch line
  std::string campaign_path;  ///< for the sbatch line
};

/// The plan's numbers.
struct PlanEstimate {
  PlanRequest request;
  CostModel model;
  std::vector<double> job_steps;    ///< expected steps of each job
  std::vector<double> job_seconds;  ///< [s] of one core
  double particle_steps = 0.0;
  double core_seconds = 0.0;
  PlanShape shape;
  ScheduleForecast on_ranks;               ///< on request.ranks
  std::size_t useful_ranks = 1;            ///< the fewest ranks that finish as soon as any more
  std::vector<ScheduleForecast> by_ranks;  ///< 1, 2, 4, … ranks up to useful_ranks
  double store_bytes = 0.0;                ///< expected size of the finished store [bytes]
  int sbatch_ranks = 1;
  double sbatch_seconds = 0.0;  ///< the time limit it asks for [s]
  int sbatch_links = 1;         ///< allocations of the resubmitting chain
  std::string sbatch;           ///< the suggested command line
};

/// Estimates the plan with a cost model (the default: calibrated_cost_model()).
PlanEstimate estimate_plan(const CampaignPlan& plan, const CostModel& model,
                           const PlanRequest& request);

/// [s] of one core for each job of the plan under the model (what estimate_plan schedules).
std::vector<double> estimated_job_seconds(const CampaignPlan& plan, const CostModel& model);

/// Totals by set and for the campaign, then the plan (ready jobs, longest job, critical path,
/// wall time by ranks, store size, sbatch line). With list_jobs, one line per job (index, set,
/// hash, N, steps, parameters) first.
void print_plan_summary(std::ostream& out, const CampaignPlan& plan, const PlanEstimate& estimate,
                        bool list_jobs);

/// The same as one JSON object: campaign, hash, jobs, particle_steps, core_hours,
/// particle_steps_per_second (the campaign's mean: particle_steps / core-seconds),
/// critical_path_hours, longest_job_hours, jobs_ready_at_start, store_bytes, wall_hours on the
/// planned ranks and by ranks, sbatch, the cost model, and per set its jobs, largest N,
/// particle-steps and core-hours.
nlohmann::json plan_summary_json(const CampaignPlan& plan, const PlanEstimate& estimate);

}  // namespace jam::campaign
