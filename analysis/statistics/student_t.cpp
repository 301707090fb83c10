#include "statistics/student_t.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace jam::analysis {

namespace {

// The continued fraction of I_x(a, b), converging fast for x < (a + 1)/(a + b + 2).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double tiny = 1e-300;
  constexpr double accuracy = 1e-15;
  double c = 1.0;
  double d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::abs(d) < tiny ? tiny : d);
  double fraction = d;
  for (int m = 1; m <= 500; ++m) {
    const double two_m = 2.0 * m;
    // Even step d_{2m}, then odd step d_{2m+1}.
    for (const double term : {m * (b - m) * x / ((a + two_m - 1.0) * (a + two_m)),
                              -(a + m) * (a + b + m) * x / ((a + two_m) * (a + two_m + 1.0))}) {
      d = 1.0 + term * d;
      d = 1.0 / (std::abs(d) < tiny ? tiny : d);
      c = 1.0 + term / c;
      c = std::abs(c) < tiny ? tiny : c;
      fraction *= d * c;
      if (term < 0.0 && std::abs(d * c - 1.0) < accuracy) {
        return fraction;
      }
    }
  }
  return fraction;
}

}  // namespace

double regularized_incomplete_beta(double a, double b, double x) {
  if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0 && x <= 1.0)) {
    throw std::invalid_argument("regularized_incomplete_beta: needs a > 0, b > 0, x in [0, 1]");
  }
  if (x == 0.0 || x == 1.0) {
    return x;
  }
  const double log_front =
      std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x);
  const double front = std::exp(log_front);
  if (x < (a + 1.0) / (a + b + 2.0)) {
    return front * beta_continued_fraction(a, b, x) / a;
  }
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

double two_sided_p_value(double t, double degrees_of_freedom) {
  if (!std::isfinite(t) || !std::isfinite(degrees_of_freedom) || !(degrees_of_freedom > 0.0)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double nu = degrees_of_freedom;
  return regularized_incomplete_beta(0.5 * nu, 0.5, nu / (nu + t * t));
}

}  // namespace jam::analysis
