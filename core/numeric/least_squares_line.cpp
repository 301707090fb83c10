#include "numeric/least_squares_line.hpp"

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

}  // namespace jam::core
