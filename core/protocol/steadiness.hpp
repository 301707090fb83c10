#pragma once
/// @file
/// Whether a shear test has reached its end state over a window of samples (paper §5). The one
/// definition of the critical state: the shear stage stops on it and the analysis reports it.

#include <limits>
#include <span>

namespace jam::core {

/// One series x(ε_1) over a window, relative to its mean (NaN: not computed).
struct WindowStatistics {
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< of x over the window
  /// |slope|·(ε_last − ε_first)/|mean|, slope that of the least-squares line of x against ε_1:
  /// how much x changed over the window.
  double relative_trend = std::numeric_limits<double>::quiet_NaN();
  /// rms distance of x from that line, /|mean|: how much x fluctuates about its trend.
  double relative_scatter = std::numeric_limits<double>::quiet_NaN();
};

/// Mean, trend and scatter of x against strain (equal lengths, at least one sample; strain
/// non-decreasing). A window of zero strain span has no trend.
WindowStatistics window_statistics(std::span<const double> strain, std::span<const double> x);

/// Constant over the window: trend and scatter each at most tolerance (relative).
bool constant_over_window(const WindowStatistics& s, double tolerance);

/// The end state of a series of (p', q) samples over a strain window.
enum class Steadiness {
  drifting,    ///< neither of the below
  stationary,  ///< p' and q each constant over the window: the critical state
  liquefied,   ///< p' below the liquefaction threshold throughout the window (p' ≈ 0)
};

/// Classifies the window. strain is ε_1 (non-decreasing), pressure and deviatoric are p/E and
/// q/E at those strains; tolerance is relative (constant_over_window); liquefied_pressure is the
/// p/E below which a sample counts as liquefied. Empty or unequal input drifts.
Steadiness steadiness(std::span<const double> strain, std::span<const double> pressure,
                      std::span<const double> deviatoric, double tolerance,
                      double liquefied_pressure);

}  // namespace jam::core
