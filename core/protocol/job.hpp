#pragma once
/// @file
/// One specimen job: material, stepping options, recording and the stage pipeline.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "material/material.hpp"
#include "observe/observation.hpp"
#include "protocol/row.hpp"
#include "protocol/stage_outcome.hpp"
#include "protocol/stages.hpp"
#include "system/simulation.hpp"

namespace jam::core {

/// When rows are recorded: at the first check after any true strain component moved by
/// strain_interval, or time by time_interval (0 disables either), and at every stage's start and
/// end.
struct Recording {
  double strain_interval = 1e-3;  ///< [-]
  double time_interval = 0.0;     ///< [s]
  /// A job that would record more rows than this fails (about 170 bytes a row in memory): rows
  /// are kept whole until the job ends, and a tiny interval must not exhaust the memory.
  std::int64_t max_rows = 1'000'000;
};

/// Everything that defines a job.
struct Job {
  Material material;
  SimulationOptions options;
  Recording recording;
  std::vector<Stage> stages;
};

/// A saved specimen.
struct Specimen {
  std::string name;
  State state;
};

/// What a finished (or interrupted) job has produced.
struct JobResult {
  std::vector<Row> rows;
  std::vector<Specimen> specimens;
  std::vector<StageOutcome> outcomes;
  bool finished = false;
  std::int64_t steps = 0;  ///< steps of the whole job
};

}  // namespace jam::core
