#include "protocol/shear_controller.hpp"

#include "protocol/steadiness.hpp"

namespace jam::core {

namespace {

// Adds a check's sample and keeps the samples of the last window only.
void keep_window(ShearProgress& progress, double axial, double pressure, double deviatoric,
                 double window) {
  progress.sample_strain.push_back(axial);
  progress.sample_pressure.push_back(pressure);
  progress.sample_deviatoric.push_back(deviatoric);
  std::size_t first = 0;
  while (first < progress.sample_strain.size() && progress.sample_strain[first] < axial - window) {
    ++first;
  }
  for (auto* v :
       {&progress.sample_strain, &progress.sample_pressure, &progress.sample_deviatoric}) {
    v->erase(v->begin(), v->begin() + static_cast<std::ptrdiff_t>(first));
  }
}

// The end reached at axial strain `axial`, if any.
std::optional<Outcome> end_reached(const ShearStage& stage, const ShearProgress& progress,
                                   double axial) {
  const bool window_full = !progress.sample_strain.empty() &&
                           axial - progress.sample_strain.front() >= 0.9 * stage.window;
  const Steadiness state =
      window_full
          ? steadiness(progress.sample_strain, progress.sample_pressure, progress.sample_deviatoric,
                       stage.tolerance, stage.liquefied_pressure)
          : Steadiness::drifting;
  if (axial >= stage.minimum_axial_strain && state == Steadiness::stationary) {
    return Outcome::stationary;
  }
  if (axial >= stage.minimum_axial_strain && state == Steadiness::liquefied) {
    return Outcome::liquefied;
  }
  if (axial >= stage.maximum_axial_strain) {
    return Outcome::maximum_strain;
  }
  return std::nullopt;
}

}  // namespace

std::optional<StageOutcome> advance(const ShearStage& stage, ShearProgress& progress,
                                    StageContext& context, std::int64_t& budget) {
  Simulation& sim = context.specimen();
  if (!context.clock().started) {
    const ShearRates rates = shear_rates(stage.b, stage.axial_rate);
    sim.set_strain_rate(Eigen::Vector3d(rates.axial, rates.intermediate, rates.lateral));
    const Observation o = context.open_stage(budget);
    context.record(o, true);
  }
  const double young_modulus = context.job().material.young_modulus;
  while (const std::optional<Observation> checked =
             context.next_check(stage.check_interval, budget)) {
    const Observation& o = *checked;
    const double axial = o.strain[0] - context.clock().start_strain[0];
    keep_window(progress, axial, o.invariants.mean / young_modulus,
                o.invariants.deviatoric / young_modulus, stage.window);
    if (const std::optional<Outcome> outcome = end_reached(stage, progress, axial)) {
      context.record(o, true);
      sim.set_strain_rate(Eigen::Vector3d::Zero());
      return StageOutcome{StageKind::shear, *outcome, context.clock().steps_in_stage};
    }
  }
  return std::nullopt;
}

}  // namespace jam::core
