#pragma once
/// @file
/// A specimen job from JSON (nlohmann_json), validated field by field before anything runs.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "protocol/job.hpp"

namespace jam::campaign {

/// A job description that cannot run; the message names the source, the JSON path and what was
/// expected, e.g. "job.json: stages[2].isotropic.strain_rate: expected a non-zero number [1/s]".
class JobSpecError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The job described by a JSON object; source names it in errors. Unknown keys, wrong types and
/// out-of-range values throw JobSpecError.
core::Job parse_job(const nlohmann::json& description, const std::string& source);

/// Reads a job file's JSON; a file that cannot be read or is not JSON is a JobSpecError.
nlohmann::json read_job_description(const std::string& path);

/// Reads and parses a job file; a file that cannot be read or is not JSON is a JobSpecError too.
core::Job read_job_file(const std::string& path);

}  // namespace jam::campaign
