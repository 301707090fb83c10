#include "plan/plan_summary.hpp"

#include <cstdio>

#include "plan/cost_estimate.hpp"

namespace jam::campaign {

namespace {

std::string format(const char* pattern, auto... values) {
  char line[512];
  std::snprintf(line, sizeof line, pattern, values...);
  return line;
}

std::string duration(double seconds) {
  if (seconds < 120.0) {
    return format("%.0f s", seconds);
  }
  if (seconds < 7200.0) {
    return format("%.1f min", seconds / 60.0);
  }
  return format("%.1f h", seconds / 3600.0);
}

/// A set's estimated particle-steps and its largest specimen.
struct SetCost {
  double particle_steps = 0.0;
  std::int64_t grains = 0;
};

SetCost set_cost(const CampaignPlan& plan, const JobSet& set) {
  SetCost cost;
  for (const std::size_t k : set.jobs) {
    cost.particle_steps += plan.jobs[k].estimated_steps * static_cast<double>(plan.jobs[k].grains);
    cost.grains = std::max(cost.grains, plan.jobs[k].grains);
  }
  return cost;
}

}  // namespace

void print_plan_summary(std::ostream& out, const CampaignPlan& plan, int ranks, bool list_jobs) {
  if (list_jobs) {
    out << format("%6s  %-20s %5s  %-16s %7s %12s  %s\n", "job", "set", "#", "hash", "N",
                  "est. steps", "parameters");
    for (const auto& job : plan.jobs) {
      std::string parameters = job.parameters.dump();
      if (job.source) {
        parameters += " from job " + std::to_string(job.source->job) + ":" + job.source->specimen;
      }
      out << format("%6zu  %-20s %5zu  %-16s %7lld %12.3g  %s\n", job.index, job.set.c_str(),
                    job.set_index, job.hash.c_str(), static_cast<long long>(job.grains),
                    job.estimated_steps, parameters.c_str());
    }
  }
  double total = 0.0;
  out << "campaign " << plan.name << " (" << plan.source_file << ", hash " << plan.hash
      << "): " << plan.jobs.size() << " jobs in " << plan.sets.size() << " sets\n";
  for (const auto& set : plan.sets) {
    const SetCost cost = set_cost(plan, set);
    total += cost.particle_steps;
    out << format("  %-20s %5zu jobs, N up to %7lld, %10.3g particle-steps, %s of one core\n",
                  set.name.c_str(), set.jobs.size(), static_cast<long long>(cost.grains),
                  cost.particle_steps,
                  duration(cost.particle_steps / measured_particle_steps_per_second).c_str());
  }
  const double core_seconds = total / measured_particle_steps_per_second;
  out << format("  estimate: %.3g particle-steps = %.3g core-hours at %.2g particle-steps/s", total,
                core_seconds / 3600.0, measured_particle_steps_per_second);
  if (ranks > 1) {
    out << format("; about %s on %d worker%s", duration(core_seconds / (ranks - 1)).c_str(),
                  ranks - 1, ranks > 2 ? "s" : "");
  }
  out << "\n  (relaxations counted at 2e5 steps, compressions to a target p' as ending at "
         "phi = 0.64, shear to its minimum strain: a rough guide)\n";
}

nlohmann::json plan_summary_json(const CampaignPlan& plan) {
  nlohmann::json sets = nlohmann::json::array();
  double total = 0.0;
  for (const auto& set : plan.sets) {
    const SetCost cost = set_cost(plan, set);
    total += cost.particle_steps;
    sets.push_back(
        {{"name", set.name},
         {"jobs", set.jobs.size()},
         {"largest_grains", cost.grains},
         {"particle_steps", cost.particle_steps},
         {"core_hours", cost.particle_steps / measured_particle_steps_per_second / 3600.0}});
  }
  return {{"campaign", plan.name},
          {"hash", plan.hash},
          {"file", plan.source_file},
          {"jobs", plan.jobs.size()},
          {"particle_steps", total},
          {"core_hours", total / measured_particle_steps_per_second / 3600.0},
          {"particle_steps_per_second", measured_particle_steps_per_second},
          {"basis",
           "relaxations counted at 2e5 steps, compressions to a target p' as ending at phi = "
           "0.64, shear to its minimum strain: a rough guide"},
          {"sets", sets}};
}

}  // namespace jam::campaign
