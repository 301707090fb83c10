#include "health/health_monitor.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace jam::core {

HealthMonitor::HealthMonitor(const HealthLimits& limits, const HealthHistory& history)
    : history_(history) {
  set_limits(limits);
}

void HealthMonitor::set_limits(const HealthLimits& limits) {
  if (limits.interval < 1 || !(limits.largest_overlap > 0.0) || !(limits.energy_growth >= 0.0) ||
      limits.energy_growth_checks < 1) {
    throw std::invalid_argument(
        "options.health: expected interval >= 1, largest_overlap > 0, energy_growth >= 0, "
        "energy_growth_checks >= 1");
  }
  limits_ = limits;
}

void HealthMonitor::check(const Observation& o, const Particles& p, const Material& m,
                          bool deforming) {
  history_.steps_since_check = 0;
  const bool finite = p.position.allFinite() && p.velocity.allFinite() && p.spin.allFinite() &&
                      o.stress.allFinite() && std::isfinite(o.kinetic_energy()) &&
                      std::isfinite(o.elastic_energy);
  if (!finite) {
    throw NumericalBlowUp("non-finite positions, velocities, spins, stress or energy", o.step);
  }
  if (o.largest_overlap > limits_.largest_overlap) {
    std::ostringstream msg;
    msg << "an overlap of " << o.largest_overlap << " of the contact distance exceeds the limit "
        << limits_.largest_overlap;
    throw NumericalBlowUp(msg.str(), o.step);
  }
  const double energy = o.kinetic_energy() + o.elastic_energy;
  // Without deformation or a change of the law no work enters, so energy can only decay; the
  // floor is the energy of overlaps of 1e-9 contact distance per grain.
  const double diameter = 2.0 * p.radius.maxCoeff();
  const double floor = 0.5 * m.normal_stiffness(diameter, diameter) * std::pow(1e-9 * diameter, 2) *
                       static_cast<double>(p.size());
  HealthHistory& h = history_;
  const bool unloaded = h.has_reference_energy && !h.loaded_since_check;
  const bool grew = unloaded && energy > (1.0 + limits_.energy_growth) * h.reference_energy + floor;
  h.growing_checks = grew ? h.growing_checks + 1 : 0;
  const bool jumped = unloaded && energy > limits_.energy_jump * h.reference_energy + floor;
  if (jumped || h.growing_checks >= limits_.energy_growth_checks) {
    std::ostringstream msg;
    msg << "kinetic + elastic energy grew from " << h.reference_energy << " J to " << energy
        << " J without any load";
    if (!jumped) {
      msg << ", by more than " << 100.0 * limits_.energy_growth << " % at each of "
          << h.growing_checks << " consecutive checks";
    }
    throw NumericalBlowUp(msg.str(), o.step);
  }
  h.reference_energy = energy;
  h.has_reference_energy = true;
  h.loaded_since_check = deforming;
}

void HealthMonitor::check_forced_step(const Observation& o, double time_step,
                                      double packing_limit) {
  const double mean = std::abs(o.stress.trace()) / 3.0;
  const double asymmetry = (o.stress - o.stress.transpose()).norm() / std::sqrt(2.0);
  if (mean > 0.0 && asymmetry > kStressAsymmetry * mean) {
    std::ostringstream msg;
    msg << "the contact stress is asymmetric (" << asymmetry / mean
        << " of the mean stress): an unstable rotation of the grains, with the step forced to "
        << time_step << " s, above the packing's stable bound " << packing_limit
        << " s; do not force the step";
    throw NumericalBlowUp(msg.str(), o.step);
  }
}

}  // namespace jam::core
