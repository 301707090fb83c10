#include "run/progress.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace jam::campaign {
namespace {

TEST(Progress, TheSnapshotReadsBackAsWritten) {
  Progress p;
  p.campaign = "laptop";
  p.hash = "0123456789abcdef";
  p.host = "node7";
  p.pid = 4242;
  p.workers = 2;
  p.running = false;
  p.started = 1.8e9;
  p.updated = 1.8e9 + 60.0;
  p.status_seconds = 5.0;
  p.jobs = 10;
  p.done = 4;
  p.running_jobs = 2;
  p.failed = 1;
  p.remaining = 3;
  p.running_list = {{7, "job 7 (dense 1)", 0, 1.8e9 + 30.0}, {8, "job 8 (dense 2)", 1, 1.8e9}};
  p.failures = {"job 3 (compression 3): blow-up"};
  p.particle_steps_this_run = 1e9;
  p.worker_seconds_this_run = 80.0;
  p.particle_steps_per_second = 1.25e7;
  p.throughput_measured = true;
  p.remaining_particle_steps = 5e8;
  p.seconds_left = 20.0;
  const Progress q = progress_from_json(nlohmann::json::parse(progress_json(p).dump()));
  EXPECT_EQ(progress_json(q), progress_json(p));
  ASSERT_EQ(q.running_list.size(), 2u);
  EXPECT_EQ(q.running_list[1].rank, 1);
  EXPECT_EQ(q.failures, p.failures);
}

TEST(Progress, ASnapshotWithoutItsCountsIsRefused) {
  nlohmann::json j = progress_json(Progress{});
  j.erase("done");
  EXPECT_THROW(progress_from_json(j), nlohmann::json::exception);
}

// The time left counts down while jobs run, not only when one ends: 100 s of jobs not done (two
// running, estimated 40 s and 10 s), 25 s after the first and 15 s after the second was handed
// out, leave 100 − 25 − 10 = 65 worker-seconds; two workers share them, but job 0 alone has 15 s.
TEST(Progress, TheTimeLeftCountsDownWhileJobsRun) {
  const std::vector<double> job_seconds = {40.0, 10.0, 50.0};
  const double now = 1.8e9;
  const std::vector<RunningJob> running = {{0, "job 0", 0, now - 25.0},
                                           {1, "job 1", 1, now - 15.0}};
  EXPECT_DOUBLE_EQ(seconds_left(100.0, job_seconds, running, now, 1), 65.0);
  EXPECT_DOUBLE_EQ(seconds_left(100.0, job_seconds, running, now, 2), 32.5);
  EXPECT_DOUBLE_EQ(seconds_left(100.0, job_seconds, {}, now, 2), 50.0);
  // A clock that went back counts nothing run; the estimate never goes below zero.
  EXPECT_DOUBLE_EQ(seconds_left(100.0, job_seconds, {{2, "job 2", 0, now + 5.0}}, now, 1), 100.0);
  EXPECT_DOUBLE_EQ(seconds_left(5.0, job_seconds, running, now, 1), 15.0);  // job 0's 15 s
  // The last job does not end sooner for the idle workers: 50 s left, not 25.
  EXPECT_DOUBLE_EQ(seconds_left(50.0, job_seconds, {{2, "job 2", 0, now}}, now, 2), 50.0);
  EXPECT_THROW(seconds_left(50.0, job_seconds, {{3, "job 3", 0, now}}, now, 2), std::out_of_range);
}

TEST(Progress, LocalTimeIsADateAndATime) {
  const std::string t = local_time(unix_seconds());
  ASSERT_EQ(t.size(), 19u);
  EXPECT_EQ(t[4], '-');
  EXPECT_EQ(t[10], ' ');
  EXPECT_EQ(t[13], ':');
}

}  // namespace
}  // namespace jam::campaign
