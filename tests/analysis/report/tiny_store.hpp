#pragma once
// The tiny campaign (tests/campaign/campaigns/tiny.json), run job by job without MPI into a
// store: the store that the report and the comparison tests analyse.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "plan/campaign_plan.hpp"
#include "protocol/job_state_file.hpp"
#include "run/job_execution.hpp"
#include "store/store.hpp"

namespace jam::analysis {

// Writes folder/<campaign name>.h5 (folder emptied first) and returns its path; vary changes the
// campaign file before it is planned (a variant of one knob); jobs listed in skip stay pending;
// results_version is the engine's whose jobs to run (an older one: a store made before).
inline std::string make_tiny_store(const std::filesystem::path& folder,
                                   const std::set<std::size_t>& skip = {},
                                   const std::function<void(nlohmann::json&)>& vary = {},
                                   int results_version = core::results_version) {
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  nlohmann::json campaign = nlohmann::json::parse(std::ifstream(JAM_TINY_CAMPAIGN));
  if (vary) {
    vary(campaign);
  }
  const campaign::CampaignPlan plan =
      campaign::plan_campaign(campaign, JAM_TINY_CAMPAIGN, true, results_version);
  const std::string path = (folder / (plan.name + ".h5")).string();
  campaign::Store store(path, plan);
  const campaign::JobFiles files(path);
  for (const auto& job : plan.jobs) {  // the tiny campaign lists sources before dependants
    if (skip.contains(job.index)) {
      continue;
    }
    const auto e = campaign::execute_job(plan, job.index, files, {600.0, {}});
    EXPECT_EQ(e.end, campaign::ExecutionEnd::done) << e.failure;
    store.write_done(job, core::read_job_state_file(files.result(job.hash).string()).result,
                     {campaign::JobStatus::done, 0, e.wall_seconds, e.steps, ""});
  }
  return path;
}

}  // namespace jam::analysis
