#include "protocol/steadiness.hpp"

#include "numeric/least_squares_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace jam::core {

WindowStatistics window_statistics(std::span<const double> strain, std::span<const double> x) {
  WindowStatistics s;
  s.mean = 0.0;
  for (const double v : x) {
    s.mean += v / static_cast<double>(x.size());
  }
  const StraightLine line = least_squares_line(strain, x);
  double squares = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double off_line = x[k] - (line.slope * strain[k] + line.intercept);
    squares += off_line * off_line;
  }
  const double scale = std::abs(s.mean);
  s.relative_trend = std::abs(line.slope) * (strain.back() - strain.front()) / scale;
  s.relative_scatter = std::sqrt(squares / static_cast<double>(x.size())) / scale;
  return s;
}

bool constant_over_window(const WindowStatistics& s, double tolerance) {
  return s.relative_trend <= tolerance && s.relative_scatter <= tolerance;
}

Steadiness steadiness(std::span<const double> strain, std::span<const double> pressure,
                      std::span<const double> deviatoric, double tolerance,
                      double liquefied_pressure) {
  if (pressure.empty() || pressure.size() != deviatoric.size() ||
      pressure.size() != strain.size()) {
    return Steadiness::drifting;
  }
  if (*std::max_element(pressure.begin(), pressure.end()) < liquefied_pressure) {
    return Steadiness::liquefied;
  }
  if (constant_over_window(window_statistics(strain, pressure), tolerance) &&
      constant_over_window(window_statistics(strain, deviatoric), tolerance)) {
    return Steadiness::stationary;
  }
  return Steadiness::drifting;
}

}  // namespace jam::core
