#pragma once
/// @file
/// Detection of a numerical blow-up: the run stops with a reason instead of producing numbers.

#include <cstdint>
#include <stdexcept>
#include <string>

namespace jam::core {

/// Raised when a run has become numerically meaningless.
class NumericalBlowUp : public std::runtime_error {
 public:
  NumericalBlowUp(const std::string& reason, std::int64_t step)
      : std::runtime_error("numerical blow-up at step " + std::to_string(step) + ": " + reason),
        step_(step) {}
  /// Step at which it was detected.
  std::int64_t step() const { return step_; }

 private:
  std::int64_t step_;
};

/// Limits checked every health_interval steps (and on every observed step).
struct HealthLimits {
  std::int64_t interval = 1000;  ///< steps between checks
  /// Max allowed δ/(R_g+R_b). The paper's densest states (p/E = 0.02) have mean overlaps near
  /// 0.02 and the largest several times that; beyond 0.3 the linear law means nothing.
  double largest_overlap = 0.3;
  /// Allowed relative growth of kinetic + elastic energy between checks while the cell is not
  /// deformed and the contact law is unchanged (no work is done on the grains then).
  double energy_growth = 0.1;
  /// Consecutive checks that must each exceed energy_growth. More than one: the incremental
  /// tangential spring with the slider's reset is not conservative, and a hot, dense frictional
  /// gas was seen to gain 13 % between two checks once (φ = 0.63, just after μ 0.01 → 0.5); an
  /// unstable integration grows at every check.
  std::int64_t energy_growth_checks = 3;
  /// Energy multiplied by more than this between two checks without load stops the run at once.
  double energy_jump = 10.0;
};

}  // namespace jam::core
