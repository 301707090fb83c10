#pragma once
/// @file
/// Runs one job's stages on a Simulation, records rows, and can stop after any step and resume.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/state.hpp"
#include "protocol/isotropic_controller.hpp"
#include "protocol/job.hpp"
#include "protocol/shear_controller.hpp"
#include "system/simulation.hpp"

namespace jam::core {

/// Where a job is inside its current stage: the clock every stage has and the progress of
/// each stage type that keeps one; with the simulation state and the result so far it is
/// everything a resumed job needs to continue bit for bit.
struct StageProgress : StageClock {
  RelaxProgress relax;  ///< a relax stage, or an isotropic stage's relaxation
  IsotropicProgress isotropic;
  ShearProgress shear;
};

/// A job stopped between two steps.
struct JobState {
  std::optional<State> simulation;  ///< absent before the insertion
  StageProgress progress;
  JobResult result;
  /// The hash of the job it belongs to, so that it is never taken for another job's (empty:
  /// not given, or a file written before the field existed).
  std::string job_identity;
};

/// Executes a Job. Throws std::invalid_argument for a stage list that cannot run (for example a
/// first stage other than insert without a starting state), NumericalBlowUp and CellTooSmall
/// from the simulation.
class JobRunner {
 public:
  /// A job from its first stage, optionally starting from a saved specimen.
  explicit JobRunner(Job job, std::optional<State> start = std::nullopt);
  /// A job resumed where save() left it.
  JobRunner(Job job, const JobState& state);

  /// Advances by at most step_budget steps (stages without steps cost none). True when the job
  /// has finished.
  bool run(std::int64_t step_budget);
  /// Runs to the end.
  void run_to_end();
  /// The state between two steps, for a checkpoint.
  JobState save() const;

  const JobResult& result() const { return result_; }
  bool finished() const { return result_.finished; }
  /// The simulation, once a stage has created or restored it.
  const Simulation* simulation() const { return simulation_ ? &*simulation_ : nullptr; }

 private:
  std::optional<StageOutcome> advance_stage(std::int64_t& budget);
  void end_stage(const StageOutcome& outcome);

  Job job_;
  std::optional<Simulation> simulation_;
  StageProgress progress_;
  JobResult result_;
};

}  // namespace jam::core
