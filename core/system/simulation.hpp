#pragma once
/// @file
/// One specimen: grains in a periodic cell under the contact law, advanced step by step.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "cell/periodic_cell.hpp"
#include "contact/contact_law.hpp"
#include "contact/contact_record.hpp"
#include "contact/force_loop.hpp"
#include "contact/scene.hpp"
#include "health/blow_up.hpp"
#include "health/health_monitor.hpp"
#include "integrate/packing_time_step.hpp"
#include "io/state.hpp"
#include "material/material.hpp"
#include "neighbor/neighbor_list.hpp"
#include "observe/observation.hpp"
#include "particles/particles.hpp"
#include "system/results_version.hpp"

namespace jam::core {

/// How a simulation steps; every field has a default a user need not touch.
struct SimulationOptions {
  double time_step = 0.0;  ///< [s]; 0 chooses safety_factor × the pair's stable limit
  /// Fraction of the pair's stable limit used when time_step is 0.
  double safety_factor = default_safety_factor(results_version);
  /// Take time_step as given: allowed above the pair's limit, never lowered to the packing's.
  bool force_time_step = false;
  double skin = 0.05;        ///< neighbour-list skin as a fraction of the largest diameter
  bool spatial_sort = true;  ///< reorder grains along the cell-list bins at each build
  HealthLimits health;
};

/// A specimen advanced by the leapfrog scheme in a periodic cell with a diagonal velocity
/// gradient. Each step: rebuild the list if due, evaluate contacts at t with velocities at
/// t−Δt/2, kick and drift, deform the cell. The step in use is the requested one, lowered to the
/// packing's stable limit (packing_time_step, recomputed at each rebuild and friction change)
/// where grains with many contacts need it, unless the step was forced. Throws NumericalBlowUp,
/// CellTooSmall.
class Simulation {
 public:
  /// A simulation of the grains in the cell. Throws std::invalid_argument when the material is
  /// invalid or the time step is above the stable limit (the message gives the limit).
  Simulation(Particles particles, PeriodicCell cell, Material material,
             SimulationOptions options = {});
  /// Restores a saved state; the run continues bit for bit.
  explicit Simulation(const State& state);
  /// Everything needed to continue this run.
  State save() const;

  /// Advances by steps, checking health every options.health.interval steps.
  void run(std::int64_t steps);
  /// Advances by one step and returns the observables at its start; checks health.
  Observation step_observed();
  /// The contacts of the current state with the forces the next step's evaluation gives them,
  /// in the order step_observed sums them, without changing the simulation (a copy of the grains
  /// and the list is evaluated; when a rebuild is due the copy is rebuilt without reordering, so
  /// indices stay those of the storage order, and the step is that of the last build).
  std::vector<ContactRecord> contacts() const;

  /// Sets the true strain rate ε̇ [1/s], compression positive, for the following steps.
  void set_strain_rate(const Eigen::Vector3d& strain_rate);
  /// Sets μ; switching friction off drops the contact history. Re-checks the time step.
  void set_friction(double friction);
  /// Limits of the blow-up checks in force.
  const HealthLimits& health_limits() const { return health_.limits(); }
  /// Replaces the limits (a relaxation from a heavily overlapped insertion allows larger overlaps).
  void set_health_limits(const HealthLimits& limits);
  /// Grains, for a protocol that must change them (marks the state as loaded for the energy check).
  Particles& mutable_particles();

  const Particles& particles() const { return particles_; }
  const PeriodicCell& cell() const { return cell_; }
  const Material& material() const { return material_; }
  const NeighborList& neighbors() const { return neighbors_; }
  const Scene& scene() const { return scene_; }
  /// Time step in use [s]: the requested one, or the packing's limit where that is lower.
  double time_step() const { return time_step_; }
  /// Time step requested [s] (fixed, or safety_factor × the pair's limit).
  double requested_time_step() const { return requested_time_step_; }
  /// Stable limit of an isolated pair in the current scene [s] (see critical_time_step).
  double stable_time_step() const;
  /// Stable limit of the packing at the last neighbour rebuild [s] and the grain that sets it
  /// (infinite before the first rebuild or without contacts): the exact bound where it lowered
  /// the step, the cheap one (lower, still above the step) where it did not.
  const PackingTimeStep& packing_time_step() const { return packing_time_step_; }
  std::int64_t step_count() const { return step_; }
  /// Simulated time [s].
  double time() const { return time_; }

 private:
  template <bool Observe>
  void advance(Observation* observation);
  void configure_scene();
  void require_stable_time_step() const;
  void update_time_step();

  Particles particles_;
  PeriodicCell cell_;
  Material material_;
  NeighborList neighbors_;
  Scene scene_;
  PairConstants uniform_constants_;
  double requested_time_step_ = 0.0;
  double time_step_ = 0.0;
  bool forced_time_step_ = false;
  PackingTimeStep packing_time_step_;
  // Reused at every rebuild, not part of the state: the touching pairs and the grains' blocks.
  std::vector<std::pair<std::int32_t, std::int32_t>> touching_;
  PackingTimeStepWork packing_work_;
  // Reused at every observed step, not part of the state: the contacts and their normals, and
  // which grains bear load (their buffers keep their capacity from one observation to the next).
  ContactSums observed_sums_;
  std::vector<char> load_bearing_;
  bool spatial_sort_ = true;
  HealthMonitor health_;
  std::int64_t step_ = 0;
  double time_ = 0.0;
};

}  // namespace jam::core
