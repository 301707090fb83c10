#include "run/scheduler.hpp"

#include <algorithm>
#include <numeric>

namespace jam::campaign {

namespace {
double particle_steps(const PlannedJob& job) {
  return job.estimated_steps * static_cast<double>(job.grains);
}
}  // namespace

Scheduler::Scheduler(const CampaignPlan& plan, const std::vector<JobStatus>& status)
    : plan_(plan), state_(plan.jobs.size(), State::pending), dependants_(plan.jobs.size()) {
  order_.resize(plan.jobs.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return particle_steps(plan.jobs[a]) > particle_steps(plan.jobs[b]);
  });
  for (const auto& job : plan.jobs) {
    if (job.source) {
      dependants_[job.source->job].push_back(job.index);
    }
  }
  pending_ = plan.jobs.size();
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    if (status.at(k) == JobStatus::done) {
      state_[k] = State::done;
      --pending_;
      ++done_;
    } else if (status[k] == JobStatus::failed) {
      state_[k] = State::failed;
      --pending_;
      ++failed_;
    }
  }
  for (std::size_t k = 0; k < plan.jobs.size(); ++k) {
    if (state_[k] == State::failed) {
      block_dependants(k);
    }
  }
}

void Scheduler::block_dependants(std::size_t failed) {
  for (const std::size_t d : dependants_[failed]) {
    if (state_[d] != State::pending) {
      continue;
    }
    state_[d] = State::failed;
    --pending_;
    ++failed_;
    blocked_.push_back({d, "its starting specimen's job " + std::to_string(failed) + " failed"});
    block_dependants(d);
  }
}

std::optional<std::size_t> Scheduler::next() {
  for (const std::size_t k : order_) {
    if (state_[k] != State::pending) {
      continue;
    }
    const auto& source = plan_.jobs[k].source;
    if (source && state_[source->job] != State::done) {
      continue;
    }
    state_[k] = State::running;
    --pending_;
    ++running_;
    return k;
  }
  return std::nullopt;
}

void Scheduler::finish(std::size_t job, JobStatus status) {
  if (state_.at(job) != State::running) {
    return;
  }
  --running_;
  if (status == JobStatus::done) {
    state_[job] = State::done;
    ++done_;
    return;
  }
  state_[job] = State::failed;
  ++failed_;
  block_dependants(job);
}

void Scheduler::requeue(std::size_t job) {
  if (state_.at(job) == State::running) {
    state_[job] = State::pending;
    --running_;
    ++pending_;
  }
}

std::vector<BlockedJob> Scheduler::take_blocked() {
  return std::exchange(blocked_, {});
}

double Scheduler::remaining_particle_steps() const {
  std::vector<double> cost(plan_.jobs.size());
  for (std::size_t k = 0; k < cost.size(); ++k) {
    cost[k] = particle_steps(plan_.jobs[k]);
  }
  return remaining(cost);
}

double Scheduler::remaining(const std::vector<double>& cost) const {
  double total = 0.0;
  for (std::size_t k = 0; k < state_.size(); ++k) {
    if (state_[k] == State::pending || state_[k] == State::running) {
      total += cost.at(k);
    }
  }
  return total;
}

}  // namespace jam::campaign
