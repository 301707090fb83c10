#pragma once
/// @file
/// What a set's jobs are for in the paper's campaign: stated in the campaign file (a set's
/// optional "role") or derived once from the stages, kept with the jobs in the store, and what
/// the analysis and the figures look up.

#include <optional>
#include <string>

#include "protocol/job.hpp"

namespace jam::campaign {

/// The part a job plays in the campaign (paper §3–5).
enum class JobRole {
  compression_test,  ///< inserted, compressed isotropically, saves nothing: a φ_j measurement
  dense_specimen,    ///< inserted, compressed to a target and saved
  varying_friction,  ///< inserted, relaxed at μ_0, then at another μ, not loaded: the μ_0 map
  loose_specimen,    ///< inserted, prepared with friction, expanded to a target and saved
  shear_test,        ///< sheared isochorically to its end state
  other,             ///< none of these: the analysis leaves it out (its saved specimens stay)
};

/// The role's name: "compression_test", "dense_specimen", "varying_friction",
/// "loose_specimen", "shear_test", "other".
const char* role_name(JobRole role);

/// The role of a name, or none.
std::optional<JobRole> role_named(const std::string& name);

/// Every role name, quoted and comma-separated (for error messages).
std::string role_names();

/// The role a job's stages show: a shear stage makes a shear test; an insertion then an
/// isotropic compression a compression test, or a dense specimen when it saves; an insertion
/// then an expansion and a save a loose specimen; an insertion, no loading, and a first
/// relaxation at μ_0 > 0 followed by another a varying-friction point.
JobRole derived_role(const core::Job& job);

/// Why job cannot play role (the stage the analysis of that role reads is missing), or "".
std::string role_mismatch(JobRole role, const core::Job& job);

}  // namespace jam::campaign
