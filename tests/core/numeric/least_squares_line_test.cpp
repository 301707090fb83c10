#include "numeric/least_squares_line.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace jam::core {
namespace {

TEST(LeastSquaresLine, PassesThroughPointsOnALine) {
  const std::vector<double> x = {0.0, 1.0, 2.0, 4.0}, y = {1.0, 3.0, 5.0, 9.0};
  const StraightLine line = least_squares_line(x, y);
  EXPECT_DOUBLE_EQ(line.slope, 2.0);
  EXPECT_DOUBLE_EQ(line.intercept, 1.0);
}

TEST(LeastSquaresLine, OfSymmetricScatterIsItsMidline) {
  // (0, 0), (0, 2), (2, 2), (2, 4): the line through the two pairs' means, slope 1.
  const std::vector<double> x = {0.0, 0.0, 2.0, 2.0}, y = {0.0, 2.0, 2.0, 4.0};
  const StraightLine line = least_squares_line(x, y);
  EXPECT_DOUBLE_EQ(line.slope, 1.0);
  EXPECT_DOUBLE_EQ(line.intercept, 1.0);
}

TEST(LeastSquaresLine, WithoutSpreadInXIsFlatAtTheMean) {
  const std::vector<double> x = {3.0, 3.0, 3.0}, y = {1.0, 2.0, 6.0};
  const StraightLine line = least_squares_line(x, y);
  EXPECT_EQ(line.slope, 0.0);
  EXPECT_DOUBLE_EQ(line.intercept, 3.0);
}

}  // namespace
}  // namespace jam::core
