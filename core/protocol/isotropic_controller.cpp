#include "protocol/isotropic_controller.hpp"

#include <cmath>

namespace jam::core {

namespace {

// The target reached at a check, if any. A target pressure on the far side of the loading (a
// compression that starts above it, an expansion that starts below it) is already passed: the
// stage ends at its first check.
std::optional<Outcome> target_reached(const IsotropicStage& stage,
                                      const IsotropicProgress& progress, const Observation& o,
                                      const StageClock& clock, double young_modulus) {
  const double pressure = o.invariants.mean / young_modulus;
  if (stage.target_solid_fraction > 0.0 &&
      (stage.strain_rate > 0.0 ? o.solid_fraction >= stage.target_solid_fraction
                               : o.solid_fraction <= stage.target_solid_fraction)) {
    return Outcome::target_solid_fraction;
  }
  if (stage.target_pressure > 0.0 && progress.pressure_side * stage.strain_rate >= 0.0) {
    return Outcome::target_pressure_passed;
  }
  if (stage.target_pressure > 0.0 &&
      (pressure - stage.target_pressure) * progress.pressure_side <= 0.0) {
    return Outcome::target_pressure;
  }
  if (stage.target_strain > 0.0 &&
      std::abs(o.strain.sum() - clock.start_strain.sum()) >= stage.target_strain) {
    return Outcome::target_strain;
  }
  if (o.solid_fraction <= stage.minimum_solid_fraction ||
      o.solid_fraction >= stage.maximum_solid_fraction) {
    return Outcome::solid_fraction_limit;
  }
  if (clock.steps_in_stage >= stage.max_steps) {
    return Outcome::step_limit;
  }
  return std::nullopt;
}

}  // namespace

std::optional<StageOutcome> advance(const IsotropicStage& stage, IsotropicProgress& progress,
                                    RelaxProgress& relaxation, StageContext& context,
                                    std::int64_t& budget) {
  if (progress.phase == 1) {
    return advance(stage.relax, StageKind::isotropic_relax, relaxation, context, budget);
  }
  Simulation& sim = context.specimen();
  const double young_modulus = context.job().material.young_modulus;
  if (!context.clock().started) {
    sim.set_strain_rate(Eigen::Vector3d::Constant(stage.strain_rate));
    const Observation o = context.open_stage(budget);
    progress.pressure_side = o.invariants.mean / young_modulus - stage.target_pressure;
    context.record(o, true);
  }
  while (const std::optional<Observation> checked =
             context.next_check(stage.check_interval, budget)) {
    const std::optional<Outcome> outcome =
        target_reached(stage, progress, *checked, context.clock(), young_modulus);
    if (!outcome) {
      continue;
    }
    const Observation& o = *checked;
    context.record(o, true);
    sim.set_strain_rate(Eigen::Vector3d::Zero());
    if (!stage.relax_after) {
      return StageOutcome{StageKind::isotropic, *outcome, context.clock().steps_in_stage};
    }
    // Relax at constant volume and the current friction, then end the stage.
    progress.phase = 1;
    context.end_phase(StageKind::isotropic, *outcome);
    return advance(stage.relax, StageKind::isotropic_relax, relaxation, context, budget);
  }
  return std::nullopt;
}

}  // namespace jam::core
