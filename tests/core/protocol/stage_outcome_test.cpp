#include "protocol/stage_outcome.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace jam::core {
namespace {

TEST(StageOutcome, EveryNameReadsBackAsItsEnumerator) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(Outcome::saved); ++k) {
    const auto outcome = static_cast<Outcome>(k);
    names.insert(outcome_name(outcome));
    EXPECT_EQ(outcome_named(outcome_name(outcome)), outcome) << outcome_name(outcome);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(Outcome::saved) + 1);
  for (int k = 0; k <= static_cast<int>(StageKind::save); ++k) {
    const auto stage = static_cast<StageKind>(k);
    EXPECT_EQ(stage_named(stage_name(stage)), stage) << stage_name(stage);
  }
  EXPECT_STREQ(outcome_name(Outcome::target_pressure_passed), "target_pressure_passed");
  EXPECT_STREQ(stage_name(StageKind::isotropic_relax), "isotropic_relax");
}

TEST(StageOutcome, TheFormerInsertionTextIsInsertedAndOtherTextNothing) {
  EXPECT_EQ(outcome_named("inserted 500 grains"), Outcome::inserted);
  EXPECT_EQ(outcome_named("glassy"), std::nullopt);
  EXPECT_EQ(stage_named("anneal"), std::nullopt);
}

}  // namespace
}  // namespace jam::core
