#pragma once
/// @file
/// What a job costs before it runs: grains, steps and core-hours, for --dry-run and for handing
/// out the longest jobs first. The model follows what each stage does (a relaxation that
/// reaches force balance stops early, a gas of inserted grains runs to its cap, loading runs
/// along its strain path) with constants fitted to measured campaigns (calibrate_cost_model).

#include <cstdint>
#include <functional>

#include "protocol/job.hpp"

namespace jam::campaign {

/// Particle-steps per second of one core running a frictional, damped jammed packing (μ = 0.5),
/// measured with bench/throughput-study.sh on the Release build (AVX2) at N = 2000 and 14000:
/// 1.7e7 to 1.9e7 (docs/performance.md). The lower end, so estimates err on the long side.
inline constexpr double measured_particle_steps_per_second = 1.7e7;

/// Particle-steps per second of one core relaxing a gas (grains with few contacts, no network):
/// the quick campaign's compression tests, 500 grains, ran at 4.5e7 to 4.6e7 per worker
/// (docs/performance.md).
inline constexpr double measured_gas_particle_steps_per_second = 4.5e7;

/// What a stage is expected to do, as the cost model classes it.
enum class StageKind {
  none,           ///< no steps: insert, set_friction, save
  relax_balance,  ///< relaxation of a jammed packing: ends at force balance, early
  relax_gas,      ///< relaxation of a gas (grains that found no load-bearing network): its cap
  compression,    ///< isotropic compression, along its strain path
  expansion,      ///< isotropic expansion
  shear,          ///< isochoric shear
};

/// The stage kind's name, as in --calibrate's table: "relax_balance", "compression", ...
const char* stage_kind_name(StageKind kind);

/// The model's constants. A relaxation is of a jammed packing when the grains were inserted
/// with overlaps or jammed before, at a solid fraction above the jamming point of its friction,
/// and (after loading to a target p') when that p' holds the network through the relaxation;
/// else of a gas, which runs a fraction of its max_steps. Loading stages run their strain path's
/// steps at the planned time step times a factor (the step in use can be lower, shear runs past
/// its minimum strain until it is stationary).
struct CostModel {
  double relax_balance_steps = 2e5;  ///< [steps] a relaxation that ends in force balance
  double relax_gas_fraction = 1.0;   ///< of its max_steps, a relaxation of a gas
  double compression_factor = 1.0;   ///< measured / strain-path steps of a compression
  double expansion_factor = 1.0;     ///< the same for an expansion
  double shear_factor = 1.0;         ///< the same for shear (its path: the minimum strain)
  /// Solid fractions above which a relaxation at μ ≤ 0.01 and at μ ≥ 0.5 holds a jammed
  /// packing (between, linear in log10 μ).
  double frictionless_jamming = 0.64, frictional_jamming = 0.575;
  /// A relaxation after loading to a target p' below this unjams (the loading's kinetic
  /// pressure decays) and runs as a gas.
  double relax_holds_above_pressure = 1e-3;
  /// A compression to a target p' ends at max(φ at its start, frictional_jamming) +
  /// compression_stiffness·√p'.
  double compression_stiffness = 0.35;
  /// The step a loaded packing runs at, as a fraction of the pair's stable limit: the packing's
  /// own limit, which lowers a larger requested step (unless it is forced). Loading stages run
  /// at min(planned step, this × the pair's limit). The laptop's shear sets requested 0.4 and
  /// ran at a mean 3.83e-8 s, 0.27 of the pair's 1.40e-7 s; their compressions at 4.2e-8 s (a
  /// gas at first), so this errs on the long side for those (docs/performance.md).
  double loaded_time_step_fraction = 0.27;
  /// Of one core: on a packing that carries load (every stage but a gas's relaxation), and
  /// relaxing a gas.
  double particle_steps_per_second = measured_particle_steps_per_second;
  double gas_particle_steps_per_second = measured_gas_particle_steps_per_second;
};

/// The model fitted to the quick and laptop campaigns (docs/performance.md, "The dry-run's
/// cost model"): the stages' lengths on the quick store, the two throughputs on a laptop store
/// run on one quiet core (2.66e7 and 6.1e7 particle-steps/s, 2026-12-17); CostModel{} is the
/// unfitted one.
CostModel calibrated_cost_model();

/// One stage's expected length: its steps, the strain along its most loaded axis, and its
/// check interval [steps] (0 for a stage without steps).
struct StageLength {
  StageKind kind = StageKind::none;
  double steps = 0.0, strain = 0.0;
  std::int64_t check_interval = 0;
  /// The relaxation an isotropic stage ends with (relax_after): its kind and its steps, which
  /// steps includes.
  StageKind relax_after = StageKind::none;
  double relax_after_steps = 0.0;
};

/// Calls visit(stage index, length, solid fraction after the stage, its time step [s]) for each
/// stage of a job that starts at start_solid_fraction (ignored when it inserts its grains).
void walk_stages(const core::Job& job, double start_solid_fraction, const CostModel& model,
                 const std::function<void(std::size_t, const StageLength&, double, double)>& visit);

/// The solid fraction above which a packing at friction μ is jammed (the model's).
double jamming_solid_fraction(double friction, const CostModel& model);

/// N = round(φ_0·L³/V_grain) of an insertion.
std::int64_t inserted_grains(const core::InsertStage& stage, const core::Material& material);

/// The time step a job requests [s]: the fixed step, or the safety factor times the tangential
/// stable limit of two grains.
double planned_time_step(const core::Job& job);

/// The time step a job's loading stages are expected to run at [s]: the requested one, lowered
/// to model.loaded_time_step_fraction of the pair's stable limit unless the step is forced.
double loaded_time_step(const core::Job& job, const CostModel& model);

/// Expected steps of a job that starts at start_solid_fraction (ignored when the job inserts
/// its own grains).
double estimated_steps(const core::Job& job, double start_solid_fraction,
                       const CostModel& model = calibrated_cost_model());

/// A job's expected steps, and how many of them relax a gas.
struct JobSteps {
  double all = 0.0, gas = 0.0;
};

/// The same as estimated_steps, with the gas's share.
JobSteps estimated_job_steps(const core::Job& job, double start_solid_fraction,
                             const CostModel& model = calibrated_cost_model());

/// [s] of one core for a job of this many grains: its gas steps at the gas's throughput, the
/// others at the packing's.
double core_seconds(const JobSteps& steps, std::int64_t grains, const CostModel& model);

/// The solid fraction a job is expected to end at (what a job starting from its specimen
/// starts at).
double estimated_final_solid_fraction(const core::Job& job, double start_solid_fraction,
                                      const CostModel& model = calibrated_cost_model());

/// Rows a job is expected to record: two per stage, and the rows its recording intervals ask for
/// along the expected length of each stage, at most one per check.
double estimated_rows(const core::Job& job, double start_solid_fraction,
                      const CostModel& model = calibrated_cost_model());

}  // namespace jam::campaign
