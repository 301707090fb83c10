#include "plan/plan_summary.hpp"

#include <gtest/gtest.h>

#include "plan/cost_estimate.hpp"

namespace jam::campaign {
namespace {

TEST(PlanSummary, TheJsonEstimateAddsUpItsSetsAndConvertsAtItsThroughput) {
  const CampaignPlan plan = read_campaign_file(std::string(JAM_SHIPPED_CAMPAIGNS) + "/quick.json");
  const nlohmann::json summary =
      plan_summary_json(plan, estimate_plan(plan, calibrated_cost_model(), {}));
  EXPECT_EQ(summary["campaign"], "quick");
  EXPECT_EQ(summary["jobs"], plan.jobs.size());
  double by_hand = 0.0;
  for (const auto& job : plan.jobs) {
    by_hand += job.estimated_steps * static_cast<double>(job.grains);
  }
  EXPECT_DOUBLE_EQ(summary["particle_steps"].get<double>(), by_hand);
  EXPECT_DOUBLE_EQ(summary["core_hours"].get<double>(),
                   by_hand / measured_particle_steps_per_second / 3600.0);
  double sets = 0.0;
  std::size_t jobs = 0;
  for (const auto& set : summary["sets"]) {
    sets += set["core_hours"].get<double>();
    jobs += set["jobs"].get<std::size_t>();
  }
  EXPECT_NEAR(sets, summary["core_hours"].get<double>(), 1e-12 * sets);
  EXPECT_EQ(jobs, plan.jobs.size());
}

}  // namespace
}  // namespace jam::campaign
