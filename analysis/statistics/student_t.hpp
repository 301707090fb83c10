#pragma once
/// @file
/// Student's t distribution: the two-sided p-value of a t statistic, for the tests of coincidence
/// (a mean difference against its standard error with few samples).

namespace jam::analysis {

/// The regularized incomplete beta function I_x(a, b) for a, b > 0 and x in [0, 1], by its
/// continued fraction (modified Lentz; Press et al., Numerical Recipes, 3rd ed., §6.4), to a
/// relative accuracy of about 1e-14. Throws std::invalid_argument outside that domain.
double regularized_incomplete_beta(double a, double b, double x);

/// Two-sided p-value of a t statistic with `degrees_of_freedom` (> 0, not necessarily an
/// integer, e.g. Welch–Satterthwaite's): P(|T| ≥ |t|) = I_{ν/(ν+t²)}(ν/2, 1/2). 1 at t = 0; NaN
/// when t or ν is not finite or ν ≤ 0.
double two_sided_p_value(double t, double degrees_of_freedom);

}  // namespace jam::analysis
