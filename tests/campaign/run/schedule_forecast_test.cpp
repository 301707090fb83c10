#include "run/schedule_forecast.hpp"

#include <gtest/gtest.h>

#include <optional>

namespace jam::campaign {
namespace {

// Jobs 0..2 stand alone; 3 and 4 start from job 1's specimen, 5 from job 3's. The estimate
// orders them longest first: particle-steps = steps × 100 grains.
CampaignPlan plan_of_six() {
  const std::vector<std::pair<double, std::optional<std::size_t>>> jobs = {
      {10, {}}, {30, {}}, {20, {}}, {50, 1}, {40, 1}, {5, 3}};
  CampaignPlan plan;
  for (const auto& [steps, source] : jobs) {
    PlannedJob& job = plan.jobs.emplace_back();
    job.index = plan.jobs.size() - 1;
    job.grains = 100;
    job.estimated_steps = steps;
    if (source) {
      job.source = SpecimenSource{*source, "specimen"};
    }
  }
  return plan;
}

const std::vector<double> seconds = {10, 30, 20, 50, 40, 5};

TEST(ScheduleForecast, TheCriticalPathIsTheLongestChainOfSources) {
  const PlanShape shape = plan_shape(plan_of_six(), seconds);
  EXPECT_EQ(shape.ready_at_start, 3u);
  EXPECT_EQ(shape.longest_job, 3u);
  EXPECT_DOUBLE_EQ(shape.longest_job_seconds, 50.0);
  EXPECT_EQ(shape.critical_path, (std::vector<std::size_t>{1, 3, 5}));
  EXPECT_DOUBLE_EQ(shape.critical_path_seconds, 30.0 + 50.0 + 5.0);
}

TEST(ScheduleForecast, OneWorkerRunsEverythingInTurn) {
  const ScheduleForecast f = forecast_schedule(plan_of_six(), seconds, 1);
  EXPECT_DOUBLE_EQ(f.wall_seconds, 155.0);
  EXPECT_EQ(f.most_running, 1u);
  EXPECT_DOUBLE_EQ(f.busy_fraction, 1.0);
}

TEST(ScheduleForecast, TwoWorkersFollowTheSchedulersOrderByHand) {
  // t = 0: job 1 (30 s) and job 2 (20 s); t = 20: job 0 (10 s); t = 30: jobs 0 and 1 end,
  // jobs 3 (50 s) and 4 (40 s) start; t = 70: job 4 ends; t = 80: job 3 ends, job 5 (5 s)
  // runs to t = 85.
  const ScheduleForecast f = forecast_schedule(plan_of_six(), seconds, 2);
  EXPECT_DOUBLE_EQ(f.wall_seconds, 85.0);
  EXPECT_EQ(f.most_running, 2u);
  EXPECT_NEAR(f.busy_fraction, 155.0 / (2 * 85.0), 1e-12);
}

TEST(ScheduleForecast, NoNumberOfWorkersBeatsTheCriticalPath) {
  const CampaignPlan plan = plan_of_six();
  const ScheduleForecast f = forecast_schedule(plan, seconds, 100);
  EXPECT_DOUBLE_EQ(f.wall_seconds, plan_shape(plan, seconds).critical_path_seconds);
  EXPECT_EQ(f.most_running, 3u);
}

}  // namespace
}  // namespace jam::campaign
