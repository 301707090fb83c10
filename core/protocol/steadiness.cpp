#include "protocol/steadiness.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace jam::core {

WindowStatistics window_statistics(std::span<const double> strain, std::span<const double> x) {
  WindowStatistics s;
  s.mean = 0.0;
  const auto n = static_cast<double>(x.size());
  double mean_strain = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    s.mean += x[k] / n;
    mean_strain += strain[k] / n;
  }
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxx += (strain[k] - mean_strain) * (strain[k] - mean_strain);
    sxy += (strain[k] - mean_strain) * (x[k] - s.mean);
  }
  const double slope = sxx > 0.0 ? sxy / sxx : 0.0;
  double squares = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double off_line = x[k] - s.mean - slope * (strain[k] - mean_strain);
    squares += off_line * off_line;
  }
  const double scale = std::abs(s.mean);
  s.relative_trend = std::abs(slope) * (strain.back() - strain.front()) / scale;
  s.relative_scatter = std::sqrt(squares / n) / scale;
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
