#pragma once
/// @file
/// The complete state of a simulation: what a restored run needs to continue bit for bit.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "health/health_limits.hpp"
#include "material/material.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particles.hpp"

namespace jam::core {

/// Every field of a saved simulation. Forces are not state: each step recomputes them.
/// visit() names each field once, so every format (the binary file here, HDF5 in the campaign
/// store) writes the same list.
struct State : GrainFields {
  Material material;
  double time_step = 0.0;         ///< [s]
  bool forced_time_step = false;  ///< the step was allowed above the stable limit
  bool spatial_sort = true;       ///< reorder grains along the bins at each build
  HealthLimits health;

  Eigen::Vector3d reference_lengths = Eigen::Vector3d::Ones();  ///< [m]
  Eigen::Vector3d strain = Eigen::Vector3d::Zero();             ///< true strain, compression +
  Eigen::Vector3d strain_rate = Eigen::Vector3d::Zero();        ///< [1/s], compression +

  // position, velocity, spin, radius, mass, id: GrainFields

  NeighborList::Snapshot neighbors;  ///< pairs, images, tangential springs [N], build reference

  std::int64_t step = 0;
  double time = 0.0;  ///< [s]

  HealthHistory health_history;  ///< what the health checks carry from one to the next

  /// Calls v(name, field) for every field, in a fixed order.
  template <class Visitor>
  void visit(Visitor&& v) {
    v("material/diameter", material.diameter);
    v("material/density", material.density);
    v("material/young_modulus", material.young_modulus);
    v("material/stiffness_ratio", material.stiffness_ratio);
    v("material/normal_damping", material.normal_damping);
    v("material/tangential_damping", material.tangential_damping);
    v("material/friction", material.friction);
    v("material/no_tension", material.no_tension);
    v("options/time_step", time_step);
    v("options/forced_time_step", forced_time_step);
    v("options/spatial_sort", spatial_sort);
    v("options/health_interval", health.interval);
    v("options/health_largest_overlap", health.largest_overlap);
    v("options/health_energy_growth", health.energy_growth);
    v("options/health_energy_growth_checks", health.energy_growth_checks);
    v("options/health_energy_jump", health.energy_jump);
    v("cell/reference_lengths", reference_lengths);
    v("cell/strain", strain);
    v("cell/strain_rate", strain_rate);
    v("particles/position", position);
    v("particles/velocity", velocity);
    v("particles/spin", spin);
    v("particles/radius", radius);
    v("particles/mass", mass);
    v("particles/id", id);
    v("neighbors/skin", neighbors.skin);
    v("neighbors/row_start", neighbors.row_start);
    v("neighbors/partner", neighbors.partner);
    v("neighbors/image", neighbors.image);
    v("neighbors/tangential_spring", neighbors.tangential_spring);
    v("neighbors/build_position", neighbors.build_position);
    v("neighbors/build_lengths", neighbors.build_lengths);
    v("neighbors/displacement_bound", neighbors.displacement_bound);
    v("neighbors/build_count", neighbors.build_count);
    v("clock/step", step);
    v("clock/time", time);
    v("health/reference_energy", health_history.reference_energy);
    v("health/has_reference_energy", health_history.has_reference_energy);
    v("health/loaded_since_check", health_history.loaded_since_check);
    v("health/steps_since_check", health_history.steps_since_check);
    v("health/growing_checks", health_history.growing_checks);
  }

  /// Throws std::invalid_argument naming the first field whose size is inconsistent.
  void validate() const;
};

}  // namespace jam::core
