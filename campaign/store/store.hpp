#pragma once
/// @file
/// The campaign store, written by one rank (the master) through the MPI-IO driver: the campaign,
/// the job table, each job's rows and saved specimens (H5MD particle groups). Layout and the
/// reasoning behind a single writer: docs/store.md.

#include <string>
#include <vector>

#include "plan/campaign_plan.hpp"
#include "protocol/job.hpp"
#include "store/hdf5_handle.hpp"
#include "store/store_identity.hpp"
#include "store/store_layout.hpp"

namespace jam::campaign {

/// How a job ended, for the job table.
struct JobRecord {
  JobStatus status = JobStatus::pending;
  std::int32_t rank = -1;
  double wall_seconds =
      0.0;  ///< [s] of all its runs (a resumed job: earlier runs to their checkpoints)
  std::int64_t steps = 0;
  std::string failure;  ///< why it failed
};

/// A store written by this process. The file is open only while a job is being written, so a
/// kill between writes leaves it closed and consistent, and readers can look at it meanwhile.
class Store {
 public:
  /// Opens the store of plan at path, or creates it (atomically: a temporary file renamed) when
  /// there is none. A job group left half-written by an interrupted write is removed. Throws
  /// StoreMismatch for anything at path that is not a store of this campaign (inspect_store),
  /// StoreDamaged for a store of this campaign that cannot be opened or read.
  Store(const std::string& path, const CampaignPlan& plan);

  /// The status of each job, by campaign index.
  JobStatus status(std::size_t job) const { return entries_.at(job).status; }
  /// Why a failed job failed (truncated to the job table's width).
  std::string failure(std::size_t job) const { return entries_.at(job).failure; }

  /// Writes a finished job's rows, specimens and stage outcomes, flushes, then marks it done
  /// and flushes again. Throws StoreError when HDF5 fails (a store damaged by a kill).
  void write_done(const PlannedJob& job, const core::JobResult& result, const JobRecord& record);
  /// Marks a job failed with its reason (no numbers of a failed job are written), and flushes.
  void write_failed(const PlannedJob& job, const JobRecord& record);

  /// Makes a job pending again (its group removed), so that it runs again: its result file,
  /// which later jobs start from, was lost or damaged.
  void forget(const PlannedJob& job);

  const std::string& path() const { return path_; }

 private:
  void open();
  void close();                                 // flushes
  Handle new_job_group(const PlannedJob& job);  // emptied, with the job's identity attributes
  void write_entry(std::size_t job, const JobRecord& record);
  void remove_job_data(const PlannedJob& job);
  void flush();

  std::string path_;
  std::string hash_;  // the campaign's, written into the write marker
  Handle file_;
  std::vector<JobTableEntry> entries_;
};

}  // namespace jam::campaign
