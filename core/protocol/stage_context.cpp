#include "protocol/stage_context.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace jam::core {

namespace {

// Steps to the next multiple of interval within the stage, at most budget.
std::int64_t steps_to_check(std::int64_t steps_in_stage, std::int64_t interval,
                            std::int64_t budget) {
  const std::int64_t next = (steps_in_stage / interval + 1) * interval;
  return std::min(budget, next - steps_in_stage);
}

}  // namespace

Simulation& StageContext::specimen() {
  if (!simulation_) {
    throw std::logic_error("job stage needs a specimen but none exists");
  }
  return *simulation_;
}

Observation StageContext::open_stage(std::int64_t& budget) {
  const Observation o = specimen().step_observed();
  ++clock_.steps_in_stage;
  --budget;
  ++result_.steps;
  clock_.started = true;
  clock_.start_strain = o.strain;
  return o;
}

std::optional<Observation> StageContext::advance_to_check(
    std::int64_t interval, std::int64_t& budget, const std::function<void()>& after_each_step) {
  Simulation& sim = specimen();
  const std::int64_t chunk = steps_to_check(clock_.steps_in_stage, interval, budget);
  const bool reaches_check = (clock_.steps_in_stage + chunk) % interval == 0;
  std::optional<Observation> checked;
  if (after_each_step) {  // step by step
    for (std::int64_t s = 0; s < chunk; ++s) {
      if (reaches_check && s == chunk - 1) {
        checked = sim.step_observed();
      } else {
        sim.run(1);
      }
      after_each_step();
    }
  } else {
    sim.run(reaches_check ? chunk - 1 : chunk);
    if (reaches_check) {
      checked = sim.step_observed();
    }
  }
  clock_.steps_in_stage += chunk;
  budget -= chunk;
  result_.steps += chunk;
  return checked;
}

std::optional<Observation> StageContext::next_check(std::int64_t interval, std::int64_t& budget) {
  while (budget > 0) {
    if (std::optional<Observation> checked = advance_to_check(interval, budget)) {
      record(*checked, false);
      return checked;
    }
  }
  return std::nullopt;
}

void StageContext::record(const Observation& o, bool force) {
  const double moved = (o.strain - clock_.last_row_strain).cwiseAbs().maxCoeff();
  const Recording& rec = job_.recording;
  const bool due = force || (rec.strain_interval > 0.0 && moved >= rec.strain_interval) ||
                   (rec.time_interval > 0.0 && o.time - clock_.last_row_time >= rec.time_interval);
  if (!due || (!result_.rows.empty() && result_.rows.back().step == o.step)) {
    return;
  }
  const Row row = Row::of(o, job_.material.young_modulus, static_cast<std::int32_t>(clock_.stage));
  if (const char* column = first_non_finite(row)) {
    // A number that is not finite is never recorded: the job fails with its reason.
    throw NumericalBlowUp("non-finite recorded value " + std::string(column) + " in stage " +
                              std::to_string(clock_.stage),
                          o.step);
  }
  if (static_cast<std::int64_t>(result_.rows.size()) >= rec.max_rows) {
    throw std::runtime_error("more than recording.max_rows = " + std::to_string(rec.max_rows) +
                             " rows at step " + std::to_string(o.step) + " (stage " +
                             std::to_string(clock_.stage) +
                             "): record less often (a larger recording.strain_interval or "
                             "time_interval)");
  }
  result_.rows.push_back(row);
  clock_.last_row_strain = o.strain;
  clock_.last_row_time = o.time;
}

void StageContext::end_phase(StageKind stage, Outcome outcome) {
  result_.outcomes.push_back({stage, outcome, clock_.steps_in_stage});
  clock_.started = false;
  clock_.steps_in_stage = 0;
}

}  // namespace jam::core
