#pragma once
/// @file
/// The end state of one isochoric shear test (paper §5): the critical state, where p' and q stay
/// constant under continued shear, or liquefaction, where p' falls to ≈ 0.

#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "protocol/steadiness.hpp"

namespace jam::analysis {

/// What the end of a shear test shows.
enum class SteadyStateStatus {
  steady,     ///< p' and q constant over the window: the critical state
  liquefied,  ///< p' below the liquefaction threshold throughout the window
  drifting,   ///< neither: p' or q still changes
  too_short,  ///< the series covers less than one window, or the window holds too few samples
};

/// The window and tolerances of steady_state.
struct SteadyStateOptions {
  double window = 0.05;              ///< span of axial strain ε_1 at the end of the series
  double tolerance = 0.05;           ///< relative, for the trend and the scatter of p' and q'
  double liquefied_pressure = 1e-6;  ///< p' = p/E below which a sample counts as liquefied
  std::size_t minimum_samples = 5;   ///< fewer samples in the window: too_short
};

/// Mean, trend and scatter of p' or q' over the window: the shear stage's own definition.
using jam::core::WindowStatistics;

/// The end state of one shear test.
struct SteadyState {
  SteadyStateStatus status = SteadyStateStatus::too_short;
  std::size_t first_sample = 0;  ///< index of the window's first sample
  std::size_t samples = 0;       ///< samples in the window
  double strain_begin = std::numeric_limits<double>::quiet_NaN();  ///< ε_1 of the first sample
  double strain_end = std::numeric_limits<double>::quiet_NaN();    ///< ε_1 of the last sample
  WindowStatistics pressure;                                       ///< of p' = p/E
  WindowStatistics deviatoric;                                     ///< of q' = q/E
  std::map<std::string, double> means;  ///< window mean of every extra column, by its name
};

/// Classifies the end of one shear test from its samples in the order recorded: axial strain ε_1
/// (true strain, compression positive, non-decreasing), p' = p/E, q' = q/E, and any further named
/// columns of the same length (e.g. "phi", "sigma_1", "sigma_2", "sigma_3") whose window means
/// are wanted. The window is the samples with ε_1 ≥ ε_1,last − window.
/// too_short: ε_1,last − ε_1,first < window, or fewer than minimum_samples in the window (nothing
/// else is filled in then). liquefied: every p' in the window below liquefied_pressure.
/// steady: p' and q' each constant over the window (jam::core::constant_over_window: trend and
/// scatter about it each at most tolerance), the test the shear stage stops on. drifting
/// otherwise.
/// Throws std::invalid_argument when a column's length differs from the strain's (naming the
/// column), a value is not finite, or the strain decreases.
SteadyState steady_state(const std::vector<double>& axial_strain,
                         const std::vector<double>& pressure, const std::vector<double>& deviatoric,
                         const std::map<std::string, std::vector<double>>& columns = {},
                         const SteadyStateOptions& options = {});

}  // namespace jam::analysis
