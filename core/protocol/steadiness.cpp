#include "protocol/steadiness.hpp"

#include <algorithm>
#include <cmath>

namespace jam::core {

namespace {
bool within(const std::vector<double>& v, double tolerance) {
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  double mean = 0.0;
  for (double x : v) {
    mean += x / static_cast<double>(v.size());
  }
  return *hi - *lo <= tolerance * std::abs(mean);
}
}  // namespace

Steadiness steadiness(const std::vector<double>& pressure, const std::vector<double>& deviatoric,
                      double tolerance, double liquefied_pressure) {
  if (pressure.empty() || pressure.size() != deviatoric.size()) {
    return Steadiness::drifting;
  }
  if (*std::max_element(pressure.begin(), pressure.end()) < liquefied_pressure) {
    return Steadiness::liquefied;
  }
  if (within(pressure, tolerance) && within(deviatoric, tolerance)) {
    return Steadiness::stationary;
  }
  return Steadiness::drifting;
}

}  // namespace jam::core
