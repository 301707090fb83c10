#include "protocol/job_runner.hpp"

#include <stdexcept>
#include <utility>
#include <variant>

#include "protocol/instant_controllers.hpp"

namespace jam::core {

namespace {

// A callable of several lambdas, for std::visit.
template <class... Lambdas>
struct Overloaded : Lambdas... {
  using Lambdas::operator()...;
};

}  // namespace

JobRunner::JobRunner(Job job, std::optional<State> start) : job_(std::move(job)) {
  job_.material.validate("job.material");
  if (start) {
    simulation_.emplace(*start);
  }
  for (std::size_t k = 0; k < job_.stages.size(); ++k) {
    const bool inserts = std::holds_alternative<InsertStage>(job_.stages[k]);
    if (inserts && (k > 0 || start)) {
      throw std::invalid_argument("job.stages[" + std::to_string(k) +
                                  "]: insert must be the first stage of a job without a "
                                  "starting specimen");
    }
    if (k == 0 && !inserts && !start) {
      throw std::invalid_argument(
          "job.stages[0]: a job without a starting specimen must begin "
          "with insert");
    }
  }
}

JobRunner::JobRunner(Job job, const JobState& state)
    : job_(std::move(job)), progress_(state.progress), result_(state.result) {
  if (state.simulation) {
    simulation_.emplace(*state.simulation);
  }
}

JobState JobRunner::save() const {
  JobState s;
  if (simulation_) {
    s.simulation = simulation_->save();
  }
  s.progress = progress_;
  s.result = result_;
  return s;
}

bool JobRunner::run(std::int64_t step_budget) {
  while (!result_.finished) {
    if (static_cast<std::size_t>(progress_.stage) >= job_.stages.size()) {
      result_.finished = true;
      break;
    }
    const std::optional<StageOutcome> ended = advance_stage(step_budget);
    if (ended) {
      end_stage(*ended);
    }
    if (!ended && step_budget <= 0) {
      break;
    }
  }
  return result_.finished;
}

void JobRunner::run_to_end() {
  while (!run(std::int64_t{1} << 40)) {
  }
}

std::optional<StageOutcome> JobRunner::advance_stage(std::int64_t& budget) {
  StageContext context(job_, simulation_, progress_, result_);
  const auto overloads = Overloaded{
      [&](const InsertStage& s) { return advance(s, context); },
      [&](const SetFrictionStage& s) { return advance(s, context); },
      [&](const SaveStage& s) { return advance(s, context); },
      [&](const RelaxStage& s) {
        return advance(s, StageKind::relax, progress_.relax, context, budget);
      },
      [&](const IsotropicStage& s) {
        return advance(s, progress_.isotropic, progress_.relax, context, budget);
      },
      [&](const ShearStage& s) { return advance(s, progress_.shear, context, budget); },
  };
  return std::visit(overloads, job_.stages[static_cast<std::size_t>(progress_.stage)]);
}

void JobRunner::end_stage(const StageOutcome& outcome) {
  result_.outcomes.push_back(outcome);
  const std::int64_t next = progress_.stage + 1;
  progress_ = StageProgress{};
  progress_.stage = next;
  if (!result_.rows.empty()) {
    progress_.last_row_strain = result_.rows.back().strain;
    progress_.last_row_time = result_.rows.back().time;
  }
}

}  // namespace jam::core
