#pragma once
/// @file
/// What a running job is doing, as its worker last wrote it (STORE.jobs/HASH.live.json, replaced
/// atomically every few seconds while the job runs, removed when it ends): the stage, the last
/// recorded ε₁, p', q and Z, the steps done and the rate, read by jamcampaign --status.

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "plan/campaign_plan.hpp"
#include "protocol/job.hpp"

namespace jam::campaign {

/// One running job, live.
struct LiveJob {
  std::size_t job = 0;  ///< index in the campaign
  std::string set;
  std::size_t index = 0;  ///< in its set
  int rank = 0;           ///< of the worker running it
  std::string stage;      ///< the current stage's kind, as the campaign file names it
  std::size_t stage_index = 0;
  double strain_1 = std::numeric_limits<double>::quiet_NaN();  ///< ε₁ since the stage began
  double p = std::numeric_limits<double>::quiet_NaN();         ///< p' = p/E, last row
  double q = std::numeric_limits<double>::quiet_NaN();         ///< q/E, last row
  double z = std::numeric_limits<double>::quiet_NaN();         ///< coordination Z, last row
  double solid_fraction = std::numeric_limits<double>::quiet_NaN();
  std::int64_t steps = 0;         ///< of the whole job, earlier runs included
  double steps_per_second = 0.0;  ///< over the last interval
  double estimated_steps = 0.0;   ///< the cost model's, for the whole job
  /// (estimated_steps − steps)/steps_per_second; NaN when the job is past its estimate.
  double eta_seconds = std::numeric_limits<double>::quiet_NaN();
  double updated = 0.0;  ///< when written [s since 1970]
};

/// The live state of job from its rows so far (the last one; ε₁ from the first row of its
/// stage) and the stepping rate [steps/s].
LiveJob live_job(const PlannedJob& job, int rank, const core::JobResult& result,
                 double steps_per_second);

/// As JSON (NaN as null), and back; read_live_job gives none for a file that is missing, cut
/// short or not a live file (a worker replacing it in that moment, or an older jamcampaign's).
nlohmann::json live_job_json(const LiveJob& live);
std::optional<LiveJob> read_live_job(const std::filesystem::path& file);

/// Every live file in a store's job folder.
std::vector<LiveJob> read_live_jobs(const std::filesystem::path& jobs_folder);

}  // namespace jam::campaign
