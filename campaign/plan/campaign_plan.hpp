#pragma once
/// @file
/// A campaign file expanded into its jobs: sets of stage pipelines whose parameters are fixed,
/// listed, swept or drawn from the campaign's seed, possibly starting from another set's
/// specimens. Everything is validated before anything runs.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "job/json_fields.hpp"
#include "plan/job_role.hpp"
#include "protocol/job.hpp"
#include "system/results_version.hpp"

namespace jam::campaign {

/// A campaign that cannot run; the message names the file, the JSON path and what was expected.
using CampaignSpecError = SpecError;

/// The saved specimen a job starts from.
struct SpecimenSource {
  std::size_t job = 0;   ///< campaign-wide index of the job that saves it
  std::string specimen;  ///< the name of its save stage
};

/// One job of the campaign.
struct PlannedJob {
  std::size_t index = 0;  ///< campaign-wide, in the order of the file's sets
  std::string set;
  std::size_t set_index = 0;
  JobRole role = JobRole::other;  ///< its set's
  nlohmann::json parameters;      ///< this job's parameter values, by name
  nlohmann::json description;     ///< the job's JSON, as the single-job runner reads it
  core::Job job;
  std::optional<SpecimenSource> source;
  /// content_hash of the canonical JSON of {job description, source job's hash and specimen,
  /// results version}: the identity by which a resumed campaign recognises finished work.
  std::string hash;
  std::int64_t grains = 0;       ///< N
  double estimated_steps = 0.0;  ///< see cost_estimate.hpp
};

/// A named set of jobs.
struct JobSet {
  std::string name;
  std::string description;
  JobRole role = JobRole::other;  ///< stated in the file, or derived from its first job
  std::vector<std::size_t> jobs;  ///< campaign-wide indices
};

/// The expanded campaign.
struct CampaignPlan {
  std::string name;
  std::string description;
  std::string source_file;
  std::string canonical;  ///< the campaign file as canonical JSON (sorted keys, no spaces)
  std::string hash;       ///< content_hash of {canonical, results_version}
  /// The engine's results version the plan is of: this engine's for a campaign to run, the
  /// store's for a stored campaign being read (core/system/results_version.hpp).
  int results_version = core::results_version;
  std::uint64_t seed = 1;
  std::vector<JobSet> sets;
  std::vector<PlannedJob> jobs;
};

/// Expands and validates a campaign; source names it in errors. Throws CampaignSpecError.
/// check_memory refuses specimens that do not fit in this machine's memory (off when a stored
/// campaign is only being analysed). results_version is the engine's whose jobs to plan: a
/// stored campaign is re-planned at its store's version, so that its jobs and hashes are the
/// ones it ran (version 1: hashes without the version, the step 0.2 of the pair's limit where
/// the file names none); a version newer than this engine's is refused.
CampaignPlan plan_campaign(const nlohmann::json& campaign, const std::string& source,
                           bool check_memory = true, int results_version = core::results_version);

/// The identity of a campaign file (its canonical JSON) as planned by the engine of the given
/// results version: content_hash of {canonical, version}, or of canonical alone for version 1.
std::string campaign_hash(const std::string& canonical, int results_version);

/// Reads, expands and validates a campaign file. Throws CampaignSpecError.
CampaignPlan read_campaign_file(const std::string& path);

}  // namespace jam::campaign
