#pragma once
/// @file
/// Whether a shear test has reached its end state over a window of samples (paper §5).

#include <vector>

namespace jam::core {

/// The end state of a series of (p', q) samples over a strain window.
enum class Steadiness {
  drifting,    ///< neither of the below
  stationary,  ///< p' and q each within ±tolerance·mean over the window: the critical state
  liquefied,   ///< p' below the liquefaction threshold throughout the window (p' ≈ 0)
};

/// Classifies the window. pressure and deviatoric are p/E and q/E samples; tolerance is relative;
/// liquefied_pressure is the p/E below which a sample counts as liquefied. Empty input drifts.
Steadiness steadiness(const std::vector<double>& pressure, const std::vector<double>& deviatoric,
                      double tolerance, double liquefied_pressure);

}  // namespace jam::core
