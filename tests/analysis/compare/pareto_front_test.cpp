// The Pareto front of hand-made (cost, |error|) points.

#include "compare/pareto_front.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace jam::analysis {
namespace {

TEST(ParetoFront, KeepsThePointsNoOtherBeatsInCostAndError) {
  const std::vector<CostAndError> points = {
      {10.0, 0.0},    // 0 the reference: error 0
      {2.0, 0.05},    // 1 cheapest
      {4.0, 0.01},    // 2 dearer, more accurate
      {5.0, 0.02},    // 3 beaten by 2 (cheaper and more accurate)
      {20.0, 0.005},  // 4 dearer than the reference: beaten by it
      {1.0, NAN},     // 5 no error known: on no front
      {3.0, 0.05},    // 6 beaten by 1 (cheaper, same error)
      {2.0, 0.05},    // 7 equal to 1: both on the front
  };
  const std::vector<bool> expected = {true, true, true, false, false, false, false, true};
  EXPECT_EQ(pareto_front(points), expected);
}

TEST(ParetoFront, UnknownPointsBeatNoOne) {
  // A point of unknown cost cannot push the others off the front.
  const std::vector<bool> front = pareto_front({{NAN, 0.0}, {3.0, 0.1}, {1.0, 0.2}});
  EXPECT_EQ(front, (std::vector<bool>{false, true, true}));
}

TEST(ParetoFront, ReferenceIsBeatenOnlyByAZeroErrorThatCostsLess) {
  EXPECT_EQ(pareto_front({{10.0, 0.0}, {5.0, 0.0}}), (std::vector<bool>{false, true}));
  EXPECT_EQ(pareto_front({{10.0, 0.0}, {5.0, 1e-9}}), (std::vector<bool>{true, true}));
  EXPECT_TRUE(pareto_front({}).empty());
}

}  // namespace
}  // namespace jam::analysis
