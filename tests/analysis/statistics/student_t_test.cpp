// Student's t p-values against the printed tables and closed forms.

#include "statistics/student_t.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace jam::analysis {
namespace {

TEST(StudentT, TwoSidedCriticalValuesOfTheTablesGiveFivePercent) {
  // t_{0.975, ν} from the standard tables (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2).
  EXPECT_NEAR(two_sided_p_value(12.706, 1), 0.05, 1e-5);
  EXPECT_NEAR(two_sided_p_value(4.303, 2), 0.05, 1e-5);
  EXPECT_NEAR(two_sided_p_value(2.776, 4), 0.05, 1e-4);
  EXPECT_NEAR(two_sided_p_value(2.228, 10), 0.05, 1e-4);
  EXPECT_NEAR(two_sided_p_value(1.984, 100), 0.05, 1e-4);
  // t_{0.995, 6} = 3.707: p = 0.01.
  EXPECT_NEAR(two_sided_p_value(3.707, 6), 0.01, 1e-5);
}

TEST(StudentT, OneDegreeOfFreedomIsTheCauchyDistribution) {
  // P(|T| ≥ t) = 1 − (2/π)·atan t for ν = 1.
  for (const double t : {0.1, 0.5, 1.0, 3.0, 30.0}) {
    EXPECT_NEAR(two_sided_p_value(t, 1.0), 1.0 - 2.0 / M_PI * std::atan(t), 1e-13) << t;
  }
}

TEST(StudentT, TwoDegreesOfFreedomHaveTheirClosedForm) {
  // P(|T| ≥ t) = 1 − t/√(t² + 2) for ν = 2.
  for (const double t : {0.2, 1.0, 2.5, 10.0}) {
    EXPECT_NEAR(two_sided_p_value(-t, 2.0), 1.0 - t / std::sqrt(t * t + 2.0), 1e-13) << t;
  }
}

TEST(StudentT, ManyDegreesOfFreedomApproachTheNormal) {
  EXPECT_NEAR(two_sided_p_value(1.959964, 1e7), 0.05, 1e-6);
  EXPECT_DOUBLE_EQ(two_sided_p_value(0.0, 5.0), 1.0);
}

TEST(StudentT, BadInputIsNoNumberOrRefused) {
  EXPECT_TRUE(std::isnan(two_sided_p_value(NAN, 3.0)));
  EXPECT_TRUE(std::isnan(two_sided_p_value(1.0, 0.0)));
  EXPECT_TRUE(std::isnan(two_sided_p_value(1.0, INFINITY)));
  EXPECT_THROW(regularized_incomplete_beta(0.0, 1.0, 0.5), std::invalid_argument);
  EXPECT_THROW(regularized_incomplete_beta(1.0, 1.0, 1.5), std::invalid_argument);
}

TEST(StudentT, IncompleteBetaOfOneAndOneIsX) {
  for (const double x : {0.0, 0.25, 0.5, 0.9, 1.0}) {
    EXPECT_NEAR(regularized_incomplete_beta(1.0, 1.0, x), x, 1e-14);
  }
  // I_x(a, 1) = x^a.
  EXPECT_NEAR(regularized_incomplete_beta(3.5, 1.0, 0.7), std::pow(0.7, 3.5), 1e-13);
}

}  // namespace
}  // namespace jam::analysis
