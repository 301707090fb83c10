#pragma once
/// @file
/// What a campaign will cost, printed before it runs (and, job by job, by --dry-run).

#include <nlohmann/json.hpp>
#include <ostream>

#include "plan/campaign_plan.hpp"

namespace jam::campaign {

/// Totals by set and for the campaign: jobs, grains, estimated steps and particle-steps, and
/// core-hours at measured_particle_steps_per_second; with ranks > 1, the wall time on ranks − 1
/// workers. With list_jobs, one line per job (index, set, hash, N, steps, parameters) first.
void print_plan_summary(std::ostream& out, const CampaignPlan& plan, int ranks, bool list_jobs);

/// The same estimate as one JSON object: campaign, hash, jobs, particle_steps, core_hours,
/// particle_steps_per_second (the throughput it assumes) and per set its jobs, largest N,
/// particle-steps and core-hours.
nlohmann::json plan_summary_json(const CampaignPlan& plan);

}  // namespace jam::campaign
