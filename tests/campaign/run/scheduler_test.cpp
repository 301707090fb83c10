#include "run/scheduler.hpp"

#include <gtest/gtest.h>

namespace jam::campaign {
namespace {

// Jobs 0..2 stand alone (0 the shortest); 3 and 4 start from job 1's specimen.
CampaignPlan plan_of_five() {
  CampaignPlan plan;
  plan.jobs.resize(5);
  const double steps[] = {10, 30, 20, 50, 40};
  for (std::size_t k = 0; k < 5; ++k) {
    plan.jobs[k].index = k;
    plan.jobs[k].grains = 100;
    plan.jobs[k].estimated_steps = steps[k];
  }
  plan.jobs[3].source = SpecimenSource{1, "dense"};
  plan.jobs[4].source = SpecimenSource{1, "dense"};
  return plan;
}

TEST(Scheduler, LongestReadyFirstAndDependenciesWait) {
  const CampaignPlan plan = plan_of_five();
  Scheduler s(plan, std::vector<JobStatus>(5, JobStatus::pending));
  EXPECT_EQ(s.next(), 1u);
  EXPECT_EQ(s.next(), 2u);
  EXPECT_EQ(s.next(), 0u);
  EXPECT_EQ(s.next(), std::nullopt);  // 3 and 4 wait for job 1
  s.finish(1, JobStatus::done);
  EXPECT_EQ(s.next(), 3u);
  EXPECT_EQ(s.next(), 4u);
  EXPECT_EQ(s.running(), 4u);
  EXPECT_EQ(s.done(), 1u);
}

TEST(Scheduler, WhatRemainsCountsThePendingAndRunningJobs) {
  const CampaignPlan plan = plan_of_five();
  Scheduler s(plan, std::vector<JobStatus>(5, JobStatus::pending));
  const std::vector<double> cost = {1, 2, 4, 8, 16};
  EXPECT_EQ(s.remaining(cost), 31.0);
  EXPECT_EQ(s.next(), 1u);  // running: still to finish
  EXPECT_EQ(s.remaining(cost), 31.0);
  s.finish(1, JobStatus::done);
  EXPECT_EQ(s.remaining(cost), 29.0);
  EXPECT_EQ(s.remaining_particle_steps(), 100.0 * (10 + 20 + 50 + 40));
}

TEST(Scheduler, FailureBlocksDependants) {
  const CampaignPlan plan = plan_of_five();
  Scheduler s(plan, std::vector<JobStatus>(5, JobStatus::pending));
  EXPECT_EQ(s.next(), 1u);
  s.finish(1, JobStatus::failed);
  const auto blocked = s.take_blocked();
  ASSERT_EQ(blocked.size(), 2u);
  EXPECT_EQ(blocked[0].job, 3u);
  EXPECT_NE(blocked[0].reason.find("job 1 failed"), std::string::npos);
  EXPECT_EQ(s.failed(), 3u);
  EXPECT_TRUE(s.take_blocked().empty());
}

TEST(Scheduler, ResumedStoreSkipsFinishedAndRequeueReturnsAJob) {
  const CampaignPlan plan = plan_of_five();
  Scheduler s(plan, {JobStatus::done, JobStatus::done, JobStatus::pending, JobStatus::pending,
                     JobStatus::failed});
  EXPECT_EQ(s.done(), 2u);
  EXPECT_EQ(s.failed(), 1u);
  EXPECT_EQ(s.next(), 3u);
  s.requeue(3);
  EXPECT_EQ(s.pending(), 2u);
  EXPECT_EQ(s.next(), 3u);
  EXPECT_EQ(s.next(), 2u);
  EXPECT_EQ(s.next(), std::nullopt);
  EXPECT_DOUBLE_EQ(s.remaining_particle_steps(), 100.0 * (50 + 20));
}

}  // namespace
}  // namespace jam::campaign
