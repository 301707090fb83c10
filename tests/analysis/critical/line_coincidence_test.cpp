// Critical states against a hand-made loosest jammed line: the signed distances, the t test and
// the verdict.

#include "critical/line_coincidence.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/straight_branch.hpp"

#include "statistics/student_t.hpp"

namespace jam::analysis {
namespace {

using test::straight_branch;

// Three branches 0.570, 0.574, 0.578 + p': the line 0.574 + p' with standard error 0.004/√3.
LoosestJammedLine three_tests() {
  return LoosestJammedLine({straight_branch(0.570, 1.0, 0.05), straight_branch(0.574, 1.0, 0.05),
                            straight_branch(0.578, 1.0, 0.05)},
                           1e-5);
}

TEST(LineCoincidence, SignedDistancesAndTheirErrors) {
  const LoosestJammedLine line = three_tests();
  const double line_error = 0.004 / std::sqrt(3.0);
  // Two states 0.005 and 0.003 looser, one beyond the line; the first with a p' uncertainty.
  const LineCoincidence c = coincidence_with_line(
      line,
      {{0.574 + 0.01 - 0.005, 0.01, 0.002}, {0.574 + 0.03 - 0.003, 0.03, 0.0}, {0.7, 0.09, 0.0}});
  ASSERT_EQ(c.states.size(), 3u);
  EXPECT_EQ(c.compared, 2u);
  EXPECT_EQ(c.outside_line, 1u);
  EXPECT_FALSE(c.states[2].compared);
  EXPECT_TRUE(std::isnan(c.states[2].dphi));
  EXPECT_NEAR(c.states[0].dphi, -0.005, 1e-12);
  EXPECT_NEAR(c.states[0].line_solid_fraction, 0.584, 1e-12);
  // The slope is 1: δp' = 0.002 gives 0.002 in φ, in quadrature with the line's error.
  EXPECT_NEAR(c.states[0].dphi_error, std::hypot(line_error, 0.002), 1e-12);
  EXPECT_NEAR(c.states[1].dphi_error, line_error, 1e-12);
  EXPECT_NEAR(c.signed_mean_dphi, -0.004, 1e-12);
  EXPECT_NEAR(c.mean_abs_dphi, 0.004, 1e-12);
  EXPECT_NEAR(c.max_abs_dphi, 0.005, 1e-12);
  // sd of {−0.005, −0.003} over √2 is 0.001, with the common line error in quadrature.
  const double states_term = 0.001 * 0.001, line_term = line_error * line_error;
  EXPECT_NEAR(c.signed_mean_dphi_error, std::sqrt(states_term + line_term), 1e-12);
  const double nu = std::pow(states_term + line_term, 2) /
                    (states_term * states_term / 1.0 + line_term * line_term / 2.0);
  EXPECT_NEAR(c.degrees_of_freedom, nu, 1e-9);
  EXPECT_NEAR(c.p_value, two_sided_p_value(-0.004 / c.signed_mean_dphi_error, nu), 1e-12);
}

TEST(LineCoincidence, StatesFarLooserThanTheLineRejectCoincidence) {
  const LoosestJammedLine line = three_tests();
  std::vector<StatePoint> states;
  for (int k = 0; k < 8; ++k) {
    const double p = 0.005 + 0.005 * k;
    states.push_back({0.574 + p - 0.012 + 0.0005 * (k % 2), p, 0.0});
  }
  const LineCoincidence c = coincidence_with_line(line, states);
  EXPECT_EQ(c.compared, 8u);
  EXPECT_LT(c.signed_mean_dphi, -0.01);
  EXPECT_LT(c.p_value, 0.05);
  EXPECT_TRUE(c.coincidence_rejected);
  EXPECT_NE(c.verdict.find("looser than the loosest jammed line (8 states"), std::string::npos)
      << c.verdict;
  EXPECT_NE(c.verdict.find("coincidence rejected at 95 %"), std::string::npos) << c.verdict;
}

TEST(LineCoincidence, StatesOnTheLineAreConsistentWithIt) {
  const LoosestJammedLine line = three_tests();
  const LineCoincidence c = coincidence_with_line(
      line, {{0.584 + 0.001, 0.01, 0.0}, {0.594 - 0.0012, 0.02, 0.0}, {0.604 + 0.0003, 0.03, 0.0}});
  EXPECT_GT(c.p_value, 0.05);
  EXPECT_FALSE(c.coincidence_rejected);
  EXPECT_NE(c.verdict.find("consistent with coincidence at 95 %"), std::string::npos) << c.verdict;
}

TEST(LineCoincidence, NoStateWithinTheLineIsUndecidedAndSaysWhy) {
  const LineCoincidence c = coincidence_with_line(three_tests(), {{0.7, 0.2, 0.0}});
  EXPECT_EQ(c.compared, 0u);
  EXPECT_EQ(c.outside_line, 1u);
  EXPECT_TRUE(std::isnan(c.p_value));
  EXPECT_FALSE(c.coincidence_rejected);
  EXPECT_NE(c.verdict.find("undecided"), std::string::npos) << c.verdict;
  EXPECT_NE(c.verdict.find("1 state lies beyond the measured line"), std::string::npos)
      << c.verdict;
}

TEST(LineCoincidence, OneStateTakesItsOwnErrorAndTheLinesDegreesOfFreedom) {
  const LineCoincidence c = coincidence_with_line(three_tests(), {{0.584 - 0.01, 0.01, 0.0}});
  EXPECT_NEAR(c.signed_mean_dphi_error, 0.004 / std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(c.degrees_of_freedom, 2.0);
}

TEST(LineCoincidence, RefusesBadStatesAndConfidence) {
  EXPECT_THROW(coincidence_with_line(three_tests(), {{NAN, 0.01, 0.0}}), std::invalid_argument);
  EXPECT_THROW(coincidence_with_line(three_tests(), {{0.58, 0.01, -1.0}}), std::invalid_argument);
  EXPECT_THROW(coincidence_with_line(three_tests(), {}, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
