#pragma once
/// @file
/// A specimen job from JSON (nlohmann_json), validated field by field before anything runs.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "job/json_fields.hpp"
#include "protocol/job.hpp"

namespace jam::campaign {

/// A job description that cannot run (see SpecError).
using JobSpecError = SpecError;

/// The job described by a JSON object; source names it in errors. Unknown keys, wrong types and
/// out-of-range values throw JobSpecError.
core::Job parse_job(const nlohmann::json& description, const std::string& source);

/// Checks a job's settings without stages (material, time_step, neighbor, recording: a
/// campaign's defaults) as the object at path of source; throws JobSpecError at their own path.
void check_job_settings(const nlohmann::json& settings, const std::string& path,
                        const std::string& source);

/// Reads a job file's JSON; a file that cannot be read or is not JSON is a JobSpecError.
nlohmann::json read_job_description(const std::string& path);

/// Reads and parses a job file; a file that cannot be read or is not JSON is a JobSpecError too.
core::Job read_job_file(const std::string& path);

}  // namespace jam::campaign
