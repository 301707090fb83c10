// The slices a job steps in between looks at the clock: halved while one takes longer than
// 0.2 s, down to one step, doubled while one takes less than 0.05 s, up to a million steps.

#include "run/step_slice.hpp"

#include <gtest/gtest.h>

namespace jam::campaign {
namespace {

TEST(StepSlice, AJobStartsWithOneStep) {
  EXPECT_EQ(kFirstSlice, 1);
}

TEST(StepSlice, ASlowSliceIsHalvedDownToOneStep) {
  EXPECT_EQ(next_slice(1000, 0.5), 500);
  EXPECT_EQ(next_slice(1, 30.0), 1);  // one step of a huge specimen: the bound is that step
}

TEST(StepSlice, AFastSliceIsDoubledUpToAMillionSteps) {
  EXPECT_EQ(next_slice(1000, 0.01), 2000);
  EXPECT_EQ(next_slice(800'000, 0.01), 1'000'000);
}

TEST(StepSlice, ASliceOfAboutATenthOfASecondStays) {
  EXPECT_EQ(next_slice(1000, 0.1), 1000);
  EXPECT_EQ(next_slice(1000, 0.2), 1000);
  EXPECT_EQ(next_slice(1000, 0.05), 1000);
}

TEST(StepSlice, FromOneStepASliceReachesATenthOfASecondInAFewLooks) {
  // A specimen stepping at 1e-5 s per step: 0.05 s is 5000 steps, reached in 13 doublings.
  std::int64_t slice = kFirstSlice;
  int looks = 0;
  while (1e-5 * static_cast<double>(slice) < 0.05) {
    slice = next_slice(slice, 1e-5 * static_cast<double>(slice));
    ++looks;
  }
  EXPECT_LE(looks, 13);
  EXPECT_EQ(next_slice(slice, 1e-5 * static_cast<double>(slice)), slice);
}

}  // namespace
}  // namespace jam::campaign
