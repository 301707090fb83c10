#include "run/schedule_forecast.hpp"

#include <algorithm>
#include <functional>
#include <optional>
#include <queue>

#include "run/scheduler.hpp"

namespace jam::campaign {

ScheduleForecast forecast_schedule(const CampaignPlan& plan,
                                   const std::vector<double>& job_seconds, int workers) {
  ScheduleForecast forecast;
  forecast.workers = std::max(workers, 1);
  Scheduler schedule(plan, std::vector<JobStatus>(plan.jobs.size(), JobStatus::pending));
  // (end time, job) of the running jobs, the earliest end on top; ties end in job order.
  using Running = std::pair<double, std::size_t>;
  std::priority_queue<Running, std::vector<Running>, std::greater<>> running;
  double now = 0.0, busy = 0.0;
  for (;;) {
    while (running.size() < static_cast<std::size_t>(forecast.workers)) {
      const auto k = schedule.next();
      if (!k) {
        break;
      }
      running.emplace(now + job_seconds.at(*k), *k);
      busy += job_seconds[*k];
    }
    forecast.most_running = std::max(forecast.most_running, running.size());
    if (running.empty()) {
      break;
    }
    const auto [end, k] = running.top();
    running.pop();
    now = end;
    schedule.finish(k, JobStatus::done);
  }
  forecast.wall_seconds = now;
  forecast.busy_fraction = now > 0.0 ? busy / (now * forecast.workers) : 1.0;
  return forecast;
}

PlanShape plan_shape(const CampaignPlan& plan, const std::vector<double>& job_seconds) {
  PlanShape shape;
  const std::size_t n = plan.jobs.size();
  // chain[k]: the longest chain ending at job k; its predecessor is k's source.
  std::vector<double> chain(n, -1.0);
  const std::function<double(std::size_t)> chain_to = [&](std::size_t k) {
    if (chain[k] < 0.0) {
      const auto& source = plan.jobs[k].source;
      chain[k] = job_seconds.at(k) + (source ? chain_to(source->job) : 0.0);
    }
    return chain[k];
  };
  std::size_t last = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!plan.jobs[k].source) {
      ++shape.ready_at_start;
    }
    if (job_seconds[k] > job_seconds[shape.longest_job]) {
      shape.longest_job = k;
    }
    const double chain_to_k = chain_to(k);
    if (chain_to_k > chain[last]) {
      last = k;
    }
  }
  if (n == 0) {
    return shape;
  }
  shape.longest_job_seconds = job_seconds[shape.longest_job];
  shape.critical_path_seconds = chain[last];
  for (std::optional<std::size_t> k = last; k; ) {
    shape.critical_path.insert(shape.critical_path.begin(), *k);
    const auto& source = plan.jobs[*k].source;
    k = source ? std::optional<std::size_t>(source->job) : std::nullopt;
  }
  return shape;
}

}  // namespace jam::campaign
