#pragma once
/// @file
/// The blow-up checks of a simulation: when they are due, and the check itself (non-finite
/// state, an overlap beyond the limit, energy that grows while no work is done).

#include <cstdint>

#include "health/blow_up.hpp"
#include "health/health_limits.hpp"
#include "material/material.hpp"
#include "observe/observation.hpp"
#include "particles/particles.hpp"

namespace jam::core {

/// Checks a simulation's health every limits().interval steps and on every observed step.
class HealthMonitor {
 public:
  /// Throws std::invalid_argument for limits out of range.
  explicit HealthMonitor(const HealthLimits& limits = {}, const HealthHistory& history = {});

  const HealthLimits& limits() const { return limits_; }
  /// Replaces the limits; throws std::invalid_argument for limits out of range.
  void set_limits(const HealthLimits& limits);
  const HealthHistory& history() const { return history_; }

  /// True when the next step must be observed and checked (always before the first check, so
  /// that a blow-up within the first interval is measured against the starting state).
  bool check_due() const {
    return !history_.has_reference_energy || history_.steps_since_check + 1 >= limits_.interval;
  }
  /// Counts a step taken without a check.
  void count_unchecked_step() { ++history_.steps_since_check; }
  /// Work may have been done on the grains (loading, a change of the law or of the grains).
  void mark_loaded() { history_.loaded_since_check = true; }

  /// Checks the observation o of a step of the grains p of material m; deforming: the cell's
  /// strain rate is not zero. Throws NumericalBlowUp with the reason.
  void check(const Observation& o, const Particles& p, const Material& m, bool deforming);
  /// Checks a step forced above the packing's stable bound: torque balance keeps the contact
  /// stress of observation o symmetric, and an unstable tangential–rotational mode shows as its
  /// antisymmetric part ‖σ − σᵀ‖_F/√2 growing beyond kStressAsymmetry of the mean stress
  /// |tr σ|/3 long before any blow-up, while the stresses are already wrong
  /// (docs/studies/stability.md). time_step and packing_limit [s] name the step in the reason.
  /// Throws NumericalBlowUp.
  static void check_forced_step(const Observation& o, double time_step, double packing_limit);

  /// The largest antisymmetric part of the stress, relative to the mean stress, that a forced
  /// step may show [-]: stable steps show 1e-5 in a sheared dense packing, unstable ones 3e-2
  /// and more.
  static constexpr double kStressAsymmetry = 1e-3;

 private:
  HealthLimits limits_;
  HealthHistory history_;
};

}  // namespace jam::core
