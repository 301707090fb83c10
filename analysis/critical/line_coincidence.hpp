#pragma once
/// @file
/// Whether critical states lie on the loosest jammed line (the paper's title claim; SPEC §4.7 and
/// §6 `csl_vs_loosest_jammed`): each state's signed distance in φ at its own p', and a t test of
/// the states' mean distance against zero.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "critical/loosest_jammed_line.hpp"

namespace jam::analysis {

/// One critical state: φ, p' = p/E, and the uncertainty of its p' over its steady window.
struct StatePoint {
  double solid_fraction = 0.0;
  double pressure = 0.0;
  double pressure_error = 0.0;  ///< ≥ 0, p/E
};

/// One state against the line.
struct StateDistance {
  bool compared = false;  ///< false: its p' lies beyond the measured line
  double line_solid_fraction = std::numeric_limits<double>::quiet_NaN();  ///< φ_LJ(p'_state)
  double line_error = std::numeric_limits<double>::quiet_NaN();  ///< the line's standard error
  /// Δφ = φ_state − φ_LJ(p'_state): negative, the state is looser than the line.
  double dphi = std::numeric_limits<double>::quiet_NaN();
  /// √(line_error² + (dφ_LJ/dp'·δp')²): the line's error and the state's p' uncertainty carried
  /// through the line's slope (φ is constant in an isochoric shear).
  double dphi_error = std::numeric_limits<double>::quiet_NaN();
};

/// The states against the line, together.
struct LineCoincidence {
  std::vector<StateDistance> states;  ///< in the order given
  std::size_t compared = 0;           ///< states within the measured line
  std::size_t outside_line = 0;       ///< states beyond it: counted, never compared
  double signed_mean_dphi = std::numeric_limits<double>::quiet_NaN();  ///< mean Δφ, compared
  /// √(s²/n + ē²): s the standard deviation of Δφ over the n compared states (their scatter,
  /// seed and window together), ē the mean line error at their p' (common to every state: the
  /// same tests make the whole line, so it does not average out). One state: its dphi_error.
  double signed_mean_dphi_error = std::numeric_limits<double>::quiet_NaN();
  /// Welch–Satterthwaite's ν of that error (n − 1 for the states, tests − 1 for the line).
  double degrees_of_freedom = std::numeric_limits<double>::quiet_NaN();
  /// Two-sided p-value of t = signed_mean_dphi / signed_mean_dphi_error with ν (Student).
  double p_value = std::numeric_limits<double>::quiet_NaN();
  double mean_abs_dphi = std::numeric_limits<double>::quiet_NaN();
  double max_abs_dphi = std::numeric_limits<double>::quiet_NaN();
  double confidence = 0.95;
  bool coincidence_rejected = false;  ///< p_value < 1 − confidence
  std::string verdict;                ///< one sentence with the numbers
};

/// Compares critical states with the loosest jammed line at `confidence` (e.g. 0.95). A state's
/// line slope is the line's difference over p' ± δp' (one-sided at the line's ends, 0 when
/// δp' = 0). Throws std::invalid_argument when a state's value is not finite, its pressure_error
/// is negative, or confidence is not in (0, 1).
LineCoincidence coincidence_with_line(const LoosestJammedLine& line,
                                      const std::vector<StatePoint>& states,
                                      double confidence = 0.95);

}  // namespace jam::analysis
