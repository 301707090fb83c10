#pragma once
/// @file
/// The limits of a simulation's blow-up checks and what the checks carry from one to the next:
/// plain records, saved with every state.

#include <cstdint>

namespace jam::core {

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

/// What the checks carry from one to the next.
struct HealthHistory {
  double reference_energy = 0.0;  ///< kinetic + elastic energy at the last check [J]
  bool has_reference_energy = false;
  bool loaded_since_check = false;  ///< work may have been done on the grains since that check
  std::int64_t steps_since_check = 0;
  std::int64_t growing_checks = 0;  ///< consecutive checks at which energy grew without load
};

}  // namespace jam::core
