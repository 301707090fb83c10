#include "envelope/stress_ratio.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace jam::analysis {

double lode_angle_of_intermediate_ratio(double b) {
  if (!(b >= 0.0 && b <= 1.0)) {
    throw std::invalid_argument("lode_angle_of_intermediate_ratio: b = " + std::to_string(b) +
                                " is outside [0, 1]");
  }
  return std::atan2(std::sqrt(3.0) * b, 2.0 - b);
}

double critical_stress_ratio(FailureCriterion criterion, double constant, double b) {
  const double radius = envelope_radius(criterion, constant, lode_angle_of_intermediate_ratio(b));
  return std::sqrt(1.5) * radius;
}

}  // namespace jam::analysis
