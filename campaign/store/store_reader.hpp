#pragma once
/// @file
/// Reads a campaign store (serially, without MPI): the campaign, the job table, and each job's
/// rows, stage outcomes and saved specimens. What analysis and tests read the store through.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "io/state.hpp"
#include "plan/job_role.hpp"
#include "protocol/job.hpp"
#include "store/hdf5_handle.hpp"
#include "store/store_layout.hpp"

namespace jam::campaign {

/// One job as the store has it.
struct StoredJob {
  std::size_t index = 0;
  std::string hash;
  std::string set;
  std::size_t set_index = 0;
  /// Its set's role as the store has it; none in a store written before roles were stored
  /// (the plan of the stored campaign derives it then).
  std::optional<JobRole> role;
  std::int64_t grains = 0;
  std::int64_t source_index = -1;
  JobStatus status = JobStatus::pending;
  std::int32_t rank = -1;
  double wall_seconds = 0.0;
  std::int64_t steps = 0;
  double estimated_steps = 0.0;
  std::string failure;
  nlohmann::json parameters;
};

/// A store opened read-only.
class StoreReader {
 public:
  /// Throws StoreError naming the path when it is missing, not HDF5, or not a jamcampaign store
  /// of a format this build reads.
  explicit StoreReader(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& campaign_name() const { return campaign_name_; }
  const std::string& campaign_hash() const { return campaign_hash_; }
  /// The results version of the engine that made the store (1 for a store written before the
  /// attribute): the version to re-plan its campaign at (plan_campaign).
  int results_version() const { return results_version_; }
  /// The campaign file as stored (canonical JSON).
  nlohmann::json campaign() const;
  const std::vector<StoredJob>& jobs() const { return jobs_; }

  /// The rows of a done job.
  std::vector<core::Row> rows(const StoredJob& job) const;
  /// The job's description (the single-job JSON) and its stage outcomes.
  nlohmann::json description(const StoredJob& job) const;
  std::vector<core::StageOutcome> outcomes(const StoredJob& job) const;
  /// Names of the specimens a done job saved.
  std::vector<std::string> specimen_names(const StoredJob& job) const;
  /// A saved specimen, complete (restores bit for bit).
  core::State specimen(const StoredJob& job, const std::string& name) const;
  /// Reads everything every done job wrote (rows, outcomes, description, specimens), so that
  /// HDF5 checks each checksummed dataset; throws StoreError naming the job and what failed.
  void verify() const;

 private:
  std::string group_of(const StoredJob& job) const;
  std::string path_;
  Handle file_;
  std::string campaign_name_, campaign_hash_;
  int results_version_ = 1;
  std::vector<StoredJob> jobs_;
};

}  // namespace jam::campaign
