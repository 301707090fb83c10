#pragma once
/// @file
/// The per-job files beside a store, in STORE.jobs/: a running job's checkpoint, a finished
/// job's result, a failed job's reason. Each is written atomically (temporary file, fsync,
/// rename), so a kill at any moment leaves either the old file or the new one.

#include <filesystem>
#include <optional>
#include <string>

#include "protocol/job_runner.hpp"

namespace jam::campaign {

/// Why a job failed, and what it had cost.
struct JobFailure {
  std::string reason;
  double wall_seconds = 0.0;
  std::int64_t steps = 0;
};

/// Paths of one store's job files.
class JobFiles {
 public:
  explicit JobFiles(const std::string& store_path);
  /// The folder, created if missing.
  const std::filesystem::path& folder() const { return folder_; }
  /// A running job's latest checkpoint (a job-state file).
  std::filesystem::path checkpoint(const std::string& hash) const;
  /// A finished job's final job state, kept until the whole campaign is in the store: the
  /// store is rebuilt from these if a kill damaged it, and later jobs start from its specimens.
  std::filesystem::path result(const std::string& hash) const;
  /// A failed job's reason (JSON).
  std::filesystem::path failure(const std::string& hash) const;
  /// The master's progress snapshot (JSON), read by jamcampaign --status.
  std::filesystem::path status() const;
  /// What a running job is doing (JSON, run/live_job.hpp), read by jamcampaign --status.
  std::filesystem::path live(const std::string& hash) const;

  /// Wall time [s] that earlier runs of a checkpointed job spent up to its checkpoint (0 when
  /// it has none).
  double earlier_wall_seconds(const std::string& hash) const;
  /// Records the wall time [s] a job has spent up to the checkpoint just written.
  void write_earlier_wall_seconds(const std::string& hash, double seconds) const;
  /// Drops that record (the job has ended).
  void forget_earlier_runs(const std::string& hash) const;

  /// The job state in file (a checkpoint or a result) when it reads whole and belongs to the job
  /// of this hash. Otherwise (damaged, cut short, another job's) the file is set aside in the
  /// folder under a unique name, stderr says so and what follows (consequence), and nothing is
  /// returned: the job runs again from its start.
  std::optional<core::JobState> read_job_state(const std::filesystem::path& file,
                                               const std::string& hash,
                                               const std::string& consequence) const;

  void write_failure(const std::string& hash, const JobFailure& failure) const;
  /// Throws std::runtime_error naming the file when it cannot be read.
  JobFailure read_failure(const std::string& hash) const;
  /// Removes the folder and everything in it (the campaign is complete and in the store).
  void remove_all() const;

 private:
  std::filesystem::path earlier_runs(const std::string& hash) const;
  std::filesystem::path folder_;
};

}  // namespace jam::campaign
