#pragma once
/// @file
/// The least-squares straight line through samples (the shear stage's steadiness test and the
/// analysis's extrapolations use it).

#include <span>

namespace jam::core {

/// y = slope·x + intercept.
struct StraightLine {
  double slope = 0.0;
  double intercept = 0.0;
};

/// The least-squares line of y against x (equal lengths, at least one sample); slope 0 when x
/// does not vary.
StraightLine least_squares_line(std::span<const double> x, std::span<const double> y);

}  // namespace jam::core
