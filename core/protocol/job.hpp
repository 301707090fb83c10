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

/// One recorded row (SPEC §3 quantities; stresses normalised by E, compression positive).
struct Row {
  std::int64_t step = 0;
  double time = 0.0;                                 ///< [s]
  Eigen::Vector3d strain = Eigen::Vector3d::Zero();  ///< true strains ε_1..3
  double solid_fraction = 0.0;                       ///< φ
  std::array<double, 6> stress{};         ///< σ/E: xx, yy, zz, xy, xz, yz (symmetric part)
  double pressure = 0.0;                  ///< p' = p/E
  double deviatoric = 0.0;                ///< q/E
  double coordination = 0.0;              ///< Z
  double non_rattler_coordination = 0.0;  ///< Z⁴
  double rattler_fraction = 0.0;
  double kinetic_energy = 0.0;          ///< [J]
  double unbalanced_force_ratio = 0.0;  ///< [-]
  double friction = 0.0;                ///< μ in force
  std::int32_t stage = 0;               ///< index of the stage that recorded it

  /// The row of an observation.
  static Row of(const Observation& o, double young_modulus, std::int32_t stage);
};

/// The store's name of the first column of r that is not finite (NaN or ±inf), or nullptr.
const char* first_non_finite(const Row& r);

/// How a stage ended.
struct StageOutcome {
  std::string stage;  ///< insert, relax, set_friction, isotropic, shear, save
  std::string
      outcome;  ///< e.g. "jammed", "unjammed", "step_limit", "target_pressure", "stationary"
  std::int64_t steps = 0;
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
