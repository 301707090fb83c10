#pragma once
/// @file
/// What a job costs before it runs: grains, steps and core-hours, for --dry-run and for handing
/// out the longest jobs first.

#include <cstdint>

#include "protocol/job.hpp"

namespace jam::campaign {

/// Particle-steps per second of one core running a frictional, damped jammed packing (μ = 0.5),
/// measured with bench/throughput-study.sh on the Release build (AVX2) at N = 2000 and 14000:
/// 1.7e7 to 1.9e7 (docs/performance.md). The lower end, so estimates err on the long side.
inline constexpr double measured_particle_steps_per_second = 1.7e7;

/// Assumptions where a stage's length depends on the physics.
struct CostModel {
  double relax_steps = 2e5;             ///< a relaxation, unless its max_steps is lower
  double jammed_solid_fraction = 0.64;  ///< where a compression to a target p' is assumed to end
  double expansion_strain = 0.02;       ///< volumetric strain of an expansion to a target p'
};

/// N = round(φ_0·L³/V_grain) of an insertion.
std::int64_t inserted_grains(const core::InsertStage& stage, const core::Material& material);

/// The time step a job will use [s]: the fixed step, or the safety factor times the tangential
/// stable limit of two grains.
double planned_time_step(const core::Job& job);

/// Expected steps of a job that starts at solid fraction start_solid_fraction (ignored when the
/// job inserts its own grains): shear to its minimum axial strain, compressions to their first
/// target, relaxations at the model's count.
double estimated_steps(const core::Job& job, double start_solid_fraction,
                       const CostModel& model = {});

/// The solid fraction a job is expected to end at (what a job starting from its specimen
/// starts at).
double estimated_final_solid_fraction(const core::Job& job, double start_solid_fraction,
                                      const CostModel& model = {});

/// Rows a job is expected to record: two per stage, and the rows its recording intervals ask for
/// along the expected length of each stage, at most one per check.
double estimated_rows(const core::Job& job, double start_solid_fraction,
                      const CostModel& model = {});

}  // namespace jam::campaign
