#include "protocol/steadiness.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace jam::core {

StraightLine least_squares_line(std::span<const double> x, std::span<const double> y) {
  const auto n = static_cast<double>(x.size());
  double mean_x = 0.0, mean_y = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    mean_x += x[k] / n;
    mean_y += y[k] / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (x[k] - mean_x) * (x[k] - mean_x);
    sxy += (x[k] - mean_x) * (y[k] - mean_y);
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  return {slope, mean_y - slope * mean_x};
}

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
