#pragma once
/// @file
/// What every stage controller shares: the job, its simulation, the clock of the current stage
/// and the rows recorded so far, with the three services stages are built from (open a stage,
/// advance to the next check, record a row).

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>

#include "protocol/job.hpp"
#include "system/simulation.hpp"

namespace jam::core {

/// Where a job is inside its current stage, whatever the stage.
struct StageClock {
  std::int64_t stage = 0;  ///< index of the current stage
  std::int64_t steps_in_stage = 0;
  bool started = false;  ///< the stage's (or phase's) opening observation is done
  Eigen::Vector3d start_strain = Eigen::Vector3d::Zero();  ///< at the opening observation
  Eigen::Vector3d last_row_strain = Eigen::Vector3d::Zero();
  double last_row_time = 0.0;  ///< [s]

  /// Calls v(name, field) for every field (job-state files).
  template <class Visitor>
  void visit(Visitor& v) {
    v("progress/stage", stage);
    v("progress/steps_in_stage", steps_in_stage);
    v("progress/started", started);
    v("progress/start_strain", start_strain);
    v("progress/last_row_strain", last_row_strain);
    v("progress/last_row_time", last_row_time);
  }
};

/// The job's simulation, clock and result as one stage sees them.
class StageContext {
 public:
  StageContext(const Job& job, std::optional<Simulation>& simulation, StageClock& clock,
               JobResult& result)
      : job_(job), simulation_(simulation), clock_(clock), result_(result) {}

  const Job& job() const { return job_; }
  /// The simulation; throws std::logic_error before a stage has created one.
  Simulation& specimen();
  /// Creates the simulation from Simulation's constructor arguments (the insert stage).
  template <class... Arguments>
  void emplace_specimen(Arguments&&... arguments) {
    simulation_.emplace(std::forward<Arguments>(arguments)...);
  }
  StageClock& clock() { return clock_; }
  JobResult& result() { return result_; }

  /// One observed step that opens the stage (or phase): counted, and its strain kept as the
  /// stage's start.
  Observation open_stage(std::int64_t& budget);
  /// Steps to the next multiple of interval within the stage, at most budget, and the
  /// observation there when it is reached; after_each_step (when given) runs after every step.
  std::optional<Observation> advance_to_check(std::int64_t interval, std::int64_t& budget,
                                              const std::function<void()>& after_each_step = {});
  /// Advances check by check until one is reached (recorded when due) or budget is spent;
  /// the observation of the check reached, or none.
  std::optional<Observation> next_check(std::int64_t interval, std::int64_t& budget);
  /// Records a row when due (by the recording intervals) or forced. Throws NumericalBlowUp for
  /// a non-finite value and std::runtime_error beyond recording.max_rows.
  void record(const Observation& o, bool force);
  /// Ends one phase of a stage that goes on (isotropic loading before its relaxation): its
  /// outcome is kept and the next phase starts at step 0.
  void end_phase(StageKind stage, Outcome outcome);

 private:
  const Job& job_;
  std::optional<Simulation>& simulation_;
  StageClock& clock_;
  JobResult& result_;
};

}  // namespace jam::core
