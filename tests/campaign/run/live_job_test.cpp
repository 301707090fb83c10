// A running job's live state from hand-made rows: its stage as the file names it, ε₁ since the
// stage began, the last row's p', q and Z, the time left; and its file's round trip.

#include "run/live_job.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace jam::campaign {
namespace {

PlannedJob planned() {
  PlannedJob job;
  job.index = 7;
  job.set = "shear_dense";
  job.set_index = 2;
  job.estimated_steps = 1000.0;
  job.description = {{"stages", {{{"relax", {{"friction", 0.5}}}}, {{"shear", {{"b", 0.5}}}}}}};
  return job;
}

core::Row row(std::int32_t stage, double strain_1, double p) {
  core::Row r;
  r.stage = stage;
  r.strain[0] = strain_1;
  r.pressure = p;
  r.deviatoric = 0.5 * p;
  r.coordination = 4.5;
  return r;
}

TEST(LiveJob, TheLastRowInItsStage) {
  core::JobResult result;
  result.rows = {row(0, 0.0, 1e-3), row(1, 0.02, 2e-3), row(1, 0.05, 3e-3), row(1, 0.12, 4e-3)};
  result.steps = 400;
  const LiveJob live = live_job(planned(), 1, result, 100.0);
  EXPECT_EQ(live.job, 7u);
  EXPECT_EQ(live.set, "shear_dense");
  EXPECT_EQ(live.index, 2u);
  EXPECT_EQ(live.rank, 1);
  EXPECT_EQ(live.stage, "shear");
  EXPECT_EQ(live.stage_index, 1u);
  EXPECT_NEAR(live.strain_1, 0.10, 1e-15);  // since the shear's first row
  EXPECT_EQ(live.p, 4e-3);
  EXPECT_EQ(live.q, 2e-3);
  EXPECT_EQ(live.z, 4.5);
  EXPECT_NEAR(live.eta_seconds, (1000.0 - 400.0) / 100.0, 1e-12);
  // Past its estimate, no time left is claimed.
  result.steps = 2000;
  EXPECT_TRUE(std::isnan(live_job(planned(), 1, result, 100.0).eta_seconds));
}

TEST(LiveJob, ItsFileReadsBackAndAPartialOneIsIgnored) {
  const auto folder = std::filesystem::temp_directory_path() / "live_job_test";
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  core::JobResult result;
  result.rows = {row(0, 0.0, 1e-3)};
  result.steps = 10;
  const LiveJob live = live_job(planned(), 0, result, 0.0);
  std::ofstream(folder / "abc.live.json") << live_job_json(live).dump();
  std::ofstream(folder / "cut.live.json") << live_job_json(live).dump().substr(0, 20);
  std::ofstream(folder / "abc.result") << "not a live file";
  const std::vector<LiveJob> read = read_live_jobs(folder);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].stage, "relax");
  EXPECT_EQ(read[0].p, 1e-3);
  EXPECT_TRUE(std::isnan(read[0].eta_seconds));  // no rate yet: written as null
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace jam::campaign
