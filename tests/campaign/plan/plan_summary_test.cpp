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
  // Every particle-step at one of the model's two throughputs: the mean lies between them.
  const CostModel model = calibrated_cost_model();
  const double mean = by_hand / (summary["core_hours"].get<double>() * 3600.0);
  EXPECT_DOUBLE_EQ(summary["particle_steps_per_second"].get<double>(), mean);
  EXPECT_GE(mean, model.particle_steps_per_second * (1.0 - 1e-12));
  EXPECT_LE(mean, model.gas_particle_steps_per_second * (1.0 + 1e-12));
  double sets = 0.0;
  std::size_t jobs = 0;
  for (const auto& set : summary["sets"]) {
    sets += set["core_hours"].get<double>();
    jobs += set["jobs"].get<std::size_t>();
  }
  EXPECT_NEAR(sets, summary["core_hours"].get<double>(), 1e-12 * sets);
  EXPECT_EQ(jobs, plan.jobs.size());
}

TEST(PlanSummary, TheJsonPlanSaysWhatDecidesTheWallTime) {
  const CampaignPlan plan = read_campaign_file(std::string(JAM_SHIPPED_CAMPAIGNS) + "/quick.json");
  const PlanEstimate e =
      estimate_plan(plan, calibrated_cost_model(), {2, 8, "out/quick.h5", "campaigns/quick.json"});
  const nlohmann::json j = plan_summary_json(plan, e);
  for (const char* key : {"core_hours", "critical_path_hours", "longest_job_hours",
                          "jobs_ready_at_start", "store_bytes", "particle_steps", "sets",
                          "particle_steps_per_second", "wall_hours", "sbatch"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  // Jobs that start from no other job: the sets without "from".
  std::size_t ready = 0;
  for (const auto& job : plan.jobs) {
    ready += job.source ? 0 : 1;
  }
  EXPECT_EQ(j["jobs_ready_at_start"], ready);
  const double core = j["core_hours"], critical = j["critical_path_hours"];
  const double longest = j["longest_job_hours"], wall = j["wall_hours"];
  EXPECT_LE(longest, critical);
  EXPECT_LE(critical, wall);
  // Two ranks take at least half the work and at most all of it.
  EXPECT_GE(wall, core / 2.0 * (1.0 - 1e-12));
  EXPECT_LE(wall, core);
  EXPECT_GT(j["store_bytes"].get<double>(), 1e6);
  EXPECT_NE(j["sbatch"].get<std::string>().find("--ntasks=8 "), std::string::npos);
  EXPECT_NE(j["sbatch"].get<std::string>().find("slurm/jamcampaign.sbatch campaigns/quick.json "
                                                "out/quick.h5"),
            std::string::npos);
}

TEST(PlanSummary, TheSbatchLineAsksForNoMoreRanksThanCanWork) {
  const CampaignPlan plan = read_campaign_file(std::string(JAM_SHIPPED_CAMPAIGNS) + "/quick.json");
  const PlanEstimate e = estimate_plan(plan, calibrated_cost_model(), {1, 1000, "q.h5", "q.json"});
  EXPECT_EQ(e.sbatch_ranks, static_cast<int>(e.useful_ranks));
  EXPECT_LE(e.useful_ranks, plan.jobs.size());
  // As many ranks as help finish with the critical path; a time limit covers it with margin.
  EXPECT_DOUBLE_EQ(e.by_ranks.back().wall_seconds, e.shape.critical_path_seconds);
  EXPECT_GT(e.sbatch_seconds, e.shape.critical_path_seconds);
}

}  // namespace
}  // namespace jam::campaign
