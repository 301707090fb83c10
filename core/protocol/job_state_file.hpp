#pragma once
/// @file
/// A stopped job in one file (the field-file format of saved states): the simulation state, the
/// stage progress, the rows, stage outcomes and saved specimens so far.

#include <string>

#include "protocol/job_runner.hpp"

namespace jam::core {

/// Writes the job state atomically. Throws std::runtime_error naming the path on failure.
void write_job_state_file(const std::string& path, JobState state);

/// Reads a job state written by write_job_state_file; throws std::runtime_error naming the path
/// and the field on a damaged or foreign file.
JobState read_job_state_file(const std::string& path);

}  // namespace jam::core
