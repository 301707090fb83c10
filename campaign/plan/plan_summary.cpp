#include "plan/plan_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "plan/readable.hpp"

namespace jam::campaign {

namespace {

// The store's size, from the quick campaign's store (25 jobs, 2546 rows, 5148 saved grains:
// 3.38 MB; docs/performance.md): a saved grain is 224 bytes of complete state and its H5MD
// copy; a row 20 quantities in chunked, checksummed datasets; a job its group, its datasets'
// headers and chunk indices, its description and outcomes.
constexpr double store_bytes_per_job = 5.5e4;
constexpr double store_bytes_per_row = 165.0;
constexpr double store_bytes_per_saved_grain = 300.0;
constexpr double store_bytes_fixed = 5.0e4;

// The sbatch line's time limit: the simulated wall time with this margin, plus the lead of the
// time-limit warning and a start-up; and the longest allocation it asks for.
constexpr double time_limit_margin = 1.25;
constexpr double time_limit_extra_seconds = 600.0;
constexpr double longest_allocation_seconds = 24.0 * 3600.0;
constexpr int default_resubmissions = 20;  // slurm/jamcampaign.sbatch's JAMCAMPAIGN_MAX_RESUBMITS

std::string describe(const PlannedJob& job) {
  return "job " + std::to_string(job.index) + " (" + job.set + " " + std::to_string(job.set_index) +
         ")";
}

// "[D-]HH:MM:00", Slurm's --time.
std::string slurm_time(double seconds) {
  const auto minutes = static_cast<long long>(std::ceil(seconds / 60.0));
  const long long days = minutes / 1440, hours = minutes % 1440 / 60, rest = minutes % 60;
  return days > 0 ? formatted("%lld-%02lld:%02lld:00", days, hours, rest)
                  : formatted("%02lld:%02lld:00", hours, rest);
}

/// A set's estimated particle-steps, core-seconds and its largest specimen.
struct SetCost {
  double particle_steps = 0.0, core_seconds = 0.0;
  std::int64_t grains = 0;
};

SetCost set_cost(const CampaignPlan& plan, const PlanEstimate& estimate, const JobSet& set) {
  SetCost cost;
  for (const std::size_t k : set.jobs) {
    cost.particle_steps += estimate.job_steps[k] * static_cast<double>(plan.jobs[k].grains);
    cost.core_seconds += estimate.job_seconds[k];
    cost.grains = std::max(cost.grains, plan.jobs[k].grains);
  }
  return cost;
}

// Expected steps and rows of every job under the model; a job that starts from another's
// specimen starts at that job's expected final solid fraction.
void estimate_jobs(const CampaignPlan& plan, PlanEstimate& e) {
  const std::size_t n = plan.jobs.size();
  std::vector<double> final_phi(n, -1.0);
  const std::function<double(std::size_t)> start_phi = [&](std::size_t k) {
    const auto& source = plan.jobs[k].source;
    if (!source) {
      return 0.0;
    }
    if (final_phi[source->job] < 0.0) {
      final_phi[source->job] = estimated_final_solid_fraction(plan.jobs[source->job].job,
                                                              start_phi(source->job), e.model);
    }
    return final_phi[source->job];
  };
  e.job_steps.resize(n);
  e.job_seconds.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PlannedJob& job = plan.jobs[k];
    const double phi = start_phi(k);
    const JobSteps steps = estimated_job_steps(job.job, phi, e.model);
    e.job_steps[k] = steps.all;
    e.job_seconds[k] = core_seconds(steps, job.grains, e.model);
    e.particle_steps += steps.all * static_cast<double>(job.grains);
    e.core_seconds += e.job_seconds[k];
    const auto saves = std::count_if(job.job.stages.begin(), job.job.stages.end(), [](auto& s) {
      return std::holds_alternative<core::SaveStage>(s);
    });
    e.store_bytes += store_bytes_per_job +
                     store_bytes_per_row * estimated_rows(job.job, phi, e.model) +
                     store_bytes_per_saved_grain * static_cast<double>(saves * job.grains);
  }
}

}  // namespace

std::vector<double> estimated_job_seconds(const CampaignPlan& plan, const CostModel& model) {
  PlanEstimate e;
  e.model = model;
  estimate_jobs(plan, e);
  return e.job_seconds;
}

PlanEstimate estimate_plan(const CampaignPlan& plan, const CostModel& model,
                           const PlanRequest& request) {
  PlanEstimate e;
  e.request = request;
  e.model = model;
  estimate_jobs(plan, e);
  e.store_bytes += store_bytes_fixed;
  e.shape = plan_shape(plan, e.job_seconds);
  e.on_ranks = forecast_schedule(plan, e.job_seconds, std::max(request.ranks, 1));
  // The fewest ranks that finish as soon as unlimited ones (those run at most most_running
  // jobs at once).
  const int all = static_cast<int>(std::max<std::size_t>(plan.jobs.size(), 1));
  const ScheduleForecast unlimited = forecast_schedule(plan, e.job_seconds, all);
  int low = 1, high = static_cast<int>(std::max<std::size_t>(unlimited.most_running, 1));
  while (low < high) {
    const int middle = (low + high) / 2;
    if (forecast_schedule(plan, e.job_seconds, middle).wall_seconds <=
        unlimited.wall_seconds * (1.0 + 1e-9)) {
      high = middle;
    } else {
      low = middle + 1;
    }
  }
  e.useful_ranks = static_cast<std::size_t>(low);
  for (int ranks = 1;; ranks *= 2) {
    const int r = std::min(ranks, static_cast<int>(e.useful_ranks));
    e.by_ranks.push_back(forecast_schedule(plan, e.job_seconds, r));
    if (r == static_cast<int>(e.useful_ranks)) {
      break;
    }
  }
  const int cores = request.cores > 0 ? request.cores : static_cast<int>(e.useful_ranks);
  e.sbatch_ranks = std::clamp(cores, 1, static_cast<int>(e.useful_ranks));
  const double wall = forecast_schedule(plan, e.job_seconds, e.sbatch_ranks).wall_seconds;
  const double needed = wall * time_limit_margin + time_limit_extra_seconds;
  e.sbatch_links = static_cast<int>(std::ceil(needed / longest_allocation_seconds));
  e.sbatch_seconds = std::min(needed, longest_allocation_seconds);
  e.sbatch = formatted("sbatch --ntasks=%d --time=%s slurm/jamcampaign.sbatch %s %s",
                       e.sbatch_ranks, slurm_time(e.sbatch_seconds).c_str(),
                       request.campaign_path.c_str(), request.store_path.c_str());
  if (e.sbatch_links > default_resubmissions) {
    e.sbatch = formatted("JAMCAMPAIGN_MAX_RESUBMITS=%d ", e.sbatch_links) + e.sbatch;
  }
  return e;
}

void print_plan_summary(std::ostream& out, const CampaignPlan& plan, const PlanEstimate& e,
                        bool list_jobs) {
  if (list_jobs) {
    out << formatted("%6s  %-20s %5s  %-16s %7s %12s  %s\n", "job", "set", "#", "hash", "N",
                     "est. steps", "parameters");
    for (const auto& job : plan.jobs) {
      std::string parameters = job.parameters.dump();
      if (job.source) {
        parameters += " from job " + std::to_string(job.source->job) + ":" + job.source->specimen;
      }
      out << formatted("%6zu  %-20s %5zu  %-16s %7lld %12.3g  %s\n", job.index, job.set.c_str(),
                       job.set_index, job.hash.c_str(), static_cast<long long>(job.grains),
                       e.job_steps[job.index], parameters.c_str());
    }
  }
  out << "campaign " << plan.name << " (" << plan.source_file << ", hash " << plan.hash
      << "): " << plan.jobs.size() << " jobs in " << plan.sets.size() << " sets\n";
  for (const auto& set : plan.sets) {
    const SetCost cost = set_cost(plan, e, set);
    out << formatted("  %-20s %5zu jobs, N up to %7lld, %10.3g particle-steps, %s of one core\n",
                     set.name.c_str(), set.jobs.size(), static_cast<long long>(cost.grains),
                     cost.particle_steps, readable_duration(cost.core_seconds).c_str());
  }
  out << formatted(
      "  estimate: %.3g particle-steps = %.3g core-hours at %.2g particle-steps/s "
      "on a packing, %.2g relaxing a gas\n",
      e.particle_steps, e.core_seconds / 3600.0, e.model.particle_steps_per_second,
      e.model.gas_particle_steps_per_second);
  if (plan.jobs.empty()) {
    return;
  }
  std::string path;
  for (const std::size_t k : e.shape.critical_path) {
    path += (path.empty() ? "" : " -> ") + std::to_string(k);
  }
  out << "  plan: " << e.shape.ready_at_start << " jobs ready at the start; longest "
      << describe(plan.jobs[e.shape.longest_job]) << ", "
      << readable_duration(e.shape.longest_job_seconds) << "; critical path (jobs " << path << ") "
      << readable_duration(e.shape.critical_path_seconds)
      << ": no number of ranks finishes sooner\n";
  out << "  wall time (list scheduling, longest ready job first):";
  for (const ScheduleForecast& f : e.by_ranks) {
    out << " " << f.workers << (f.workers > 1 ? " ranks " : " rank ")
        << readable_duration(f.wall_seconds) << (&f == &e.by_ranks.back() ? "" : ",");
  }
  out << "; more than " << e.useful_ranks << " ranks would wait idle\n";
  out << formatted("  on %d rank%s: about %s, its workers %.0f %% busy\n", e.on_ranks.workers,
                   e.on_ranks.workers > 1 ? "s" : "",
                   readable_duration(e.on_ranks.wall_seconds).c_str(),
                   100.0 * e.on_ranks.busy_fraction);
  out << formatted("  store: about %.3g MB\n", e.store_bytes / 1e6);
  out << "  sbatch ("
      << (e.request.cores > 0 ? "at most " + std::to_string(e.request.cores) + " cores"
                              : std::string("as many cores as help"))
      << (e.sbatch_links > 1 ? ", a chain of " + std::to_string(e.sbatch_links) + " allocations"
                             : std::string())
      << "): " << e.sbatch << "\n";
}

nlohmann::json plan_summary_json(const CampaignPlan& plan, const PlanEstimate& e) {
  nlohmann::json sets = nlohmann::json::array();
  for (const auto& set : plan.sets) {
    const SetCost cost = set_cost(plan, e, set);
    sets.push_back({{"name", set.name},
                    {"jobs", set.jobs.size()},
                    {"largest_grains", cost.grains},
                    {"particle_steps", cost.particle_steps},
                    {"core_hours", cost.core_seconds / 3600.0}});
  }
  nlohmann::json by_ranks = nlohmann::json::object();
  for (const ScheduleForecast& f : e.by_ranks) {
    by_ranks[std::to_string(f.workers)] = f.wall_seconds / 3600.0;
  }
  const CostModel& m = e.model;
  return {{"campaign", plan.name},
          {"hash", plan.hash},
          {"file", plan.source_file},
          {"jobs", plan.jobs.size()},
          {"particle_steps", e.particle_steps},
          {"core_hours", e.core_seconds / 3600.0},
          {"particle_steps_per_second", e.core_seconds > 0.0 ? e.particle_steps / e.core_seconds
                                                             : e.model.particle_steps_per_second},
          {"jobs_ready_at_start", e.shape.ready_at_start},
          {"longest_job", e.shape.longest_job},
          {"longest_job_hours", e.shape.longest_job_seconds / 3600.0},
          {"critical_path", e.shape.critical_path},
          {"critical_path_hours", e.shape.critical_path_seconds / 3600.0},
          {"ranks", e.on_ranks.workers},
          {"wall_hours", e.on_ranks.wall_seconds / 3600.0},
          {"wall_hours_by_ranks", by_ranks},
          {"useful_ranks", e.useful_ranks},
          {"store", e.request.store_path},
          {"store_bytes", e.store_bytes},
          {"sbatch", e.sbatch},
          {"cost_model",
           {{"relax_balance_steps", m.relax_balance_steps},
            {"relax_gas_fraction", m.relax_gas_fraction},
            {"compression_factor", m.compression_factor},
            {"expansion_factor", m.expansion_factor},
            {"shear_factor", m.shear_factor},
            {"packing_particle_steps_per_second", m.particle_steps_per_second},
            {"gas_particle_steps_per_second", m.gas_particle_steps_per_second}}},
          {"basis",
           "job lengths: relaxations by what ends them, loading along its strain path, fitted "
           "to measured campaigns; wall times: the scheduler simulated on the ranks"},
          {"sets", sets}};
}

}  // namespace jam::campaign
