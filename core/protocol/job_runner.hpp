#pragma once
/// @file
/// Runs one job's stages on a Simulation, records rows, and can stop after any step and resume.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "io/state.hpp"
#include "protocol/job.hpp"
#include "system/simulation.hpp"

namespace jam::core {

/// Where a job is inside its current stage; with the simulation state and the result so far it
/// is everything a resumed job needs to continue bit for bit.
struct StageProgress {
  std::int64_t stage = 0;  ///< index of the current stage
  std::int64_t steps_in_stage = 0;
  bool started = false;                ///< the stage's opening observation is done
  std::int64_t phase = 0;              ///< isotropic: 0 loading, 1 relaxing after
  double pressure_side = 0.0;          ///< isotropic: sign of p' − target at the stage start
  bool capped = true;                  ///< relax: displacement cap in force
  double fire_mixing = 0.1;            ///< relax, FIRE: α
  std::int64_t fire_uphill_free = 0;   ///< relax, FIRE: steps since the power was last ≤ 0
  double restore_overlap_limit = 0.0;  ///< relax: health limit to restore at the end
  Eigen::Vector3d start_strain = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_row_strain = Eigen::Vector3d::Zero();
  double last_row_time = 0.0;
  std::vector<double> sample_strain, sample_pressure, sample_deviatoric;  ///< shear window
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
  bool advance(std::int64_t& budget);  // true when the current stage ended
  bool run_insert(const InsertStage& stage);
  bool run_relax(const RelaxStage& stage, std::int64_t& budget, const char* name);
  bool run_isotropic(const IsotropicStage& stage, std::int64_t& budget);
  bool run_shear(const ShearStage& stage, std::int64_t& budget);
  Observation open_stage(std::int64_t& budget);
  std::optional<Observation> advance_to_check(std::int64_t interval, std::int64_t& budget,
                                              const std::function<void()>& after_each_step = {});
  void fire_step();
  void record(const Observation& o, bool force);
  void end_stage(const char* name, const std::string& outcome);
  Simulation& specimen();

  Job job_;
  std::optional<Simulation> simulation_;
  StageProgress progress_;
  JobResult result_;
};

}  // namespace jam::core
