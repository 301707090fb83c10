// The loosest jammed line averaged from hand-made branches.

#include "critical/loosest_jammed_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/straight_branch.hpp"

namespace jam::analysis {
namespace {

using test::straight_branch;

TEST(LoosestJammedLine, TheMeanOfStraightBranchesAndItsStandardError) {
  const LoosestJammedLine line(
      {straight_branch(0.570, 1.0, 0.05), straight_branch(0.574, 1.0, 0.04),
       straight_branch(0.578, 1.0, 0.06)},
      1e-5);
  EXPECT_EQ(line.tests(), 3u);
  EXPECT_DOUBLE_EQ(line.measured_from(), 0.001);  // the first sample at or above 1e-5
  EXPECT_NEAR(line.measured_to(), 0.04, 1e-12);   // the shortest branch
  const auto point = line.at(0.0205);
  ASSERT_TRUE(point);
  EXPECT_NEAR(point->solid_fraction, 0.574 + 0.0205, 1e-12);
  // sd of {0.570, 0.574, 0.578} is 0.004; over √3.
  EXPECT_NEAR(point->standard_error, 0.004 / std::sqrt(3.0), 1e-12);
}

TEST(LoosestJammedLine, NeverExtrapolates) {
  const LoosestJammedLine line(
      {straight_branch(0.570, 1.0, 0.05), straight_branch(0.574, 1.0, 0.02)}, 1e-5);
  EXPECT_FALSE(line.at(0.0201));
  EXPECT_FALSE(line.at(0.0005));
  EXPECT_TRUE(line.at(0.02));
}

TEST(LoosestJammedLine, ABranchIsReadAsItsRunningMaximumInPressure) {
  // A dip in p' (a rearrangement) is dropped, not read as a second φ at the same p'.
  CompressionBranch b{{0.57, 0.58, 0.59, 0.60}, {0.001, 0.003, 0.002, 0.005}};
  const LoosestJammedLine line({b}, 1e-5);
  EXPECT_NEAR(line.at(0.004)->solid_fraction, 0.58 + 0.5 * (0.60 - 0.58), 1e-12);
  EXPECT_TRUE(std::isnan(line.at(0.004)->standard_error));  // one test: no spread
}

TEST(LoosestJammedLine, RefusesWhatCannotBeALine) {
  EXPECT_THROW(LoosestJammedLine({}, 1e-5), std::invalid_argument);
  EXPECT_THROW(LoosestJammedLine({CompressionBranch{{0.5, 0.6}, {0.1}}}, 1e-5),
               std::invalid_argument);
  EXPECT_THROW(LoosestJammedLine({CompressionBranch{{0.5, 0.6}, {0.0, 1e-6}}}, 1e-5),
               std::invalid_argument);
  EXPECT_THROW(LoosestJammedLine({CompressionBranch{{0.5, NAN}, {0.1, 0.2}}}, 1e-5),
               std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
