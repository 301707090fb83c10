#pragma once
/// @file
/// Grains as structure of arrays: one contiguous 3×N column-major array per vector field, which is
/// the memory order of an H5MD [N][3] dataset.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "material/material.hpp"

namespace jam::core {

/// The per-grain fields a saved state carries (State) and a running simulation (Particles) share,
/// so that saving and restoring copy them as one. Velocities are the fluctuating part (lab
/// velocity minus the affine field of the cell, SPEC §2) at the half step t−Δt/2 of the leapfrog
/// scheme; spins likewise.
struct GrainFields {
  Eigen::Matrix3Xd position;  ///< centre [m], in the cell's frame [0, L) after each neighbour build
  Eigen::Matrix3Xd velocity;  ///< fluctuating velocity [m/s]
  Eigen::Matrix3Xd spin;      ///< angular velocity [rad/s]
  Eigen::VectorXd radius;     ///< [m]
  Eigen::VectorXd mass;       ///< [kg]
  std::vector<std::int64_t> id;  ///< stable identity; storage order may change (spatial sort)
};

/// Per-grain state of a running simulation: the saved fields, and what each step derives from
/// them (forces, torques, inverses).
struct Particles : GrainFields {
  Eigen::Matrix3Xd force;           ///< net contact force [N] of the last force evaluation
  Eigen::Matrix3Xd torque;          ///< net contact torque [N·m] of the last force evaluation
  Eigen::VectorXd inverse_mass;     ///< 1/m [1/kg]
  Eigen::VectorXd inverse_inertia;  ///< 1/I with I = 0.4·m·R² (solid sphere) [1/(kg·m²)]

  /// Number of grains.
  std::int64_t size() const { return position.cols(); }

  /// Grains of one material at the given centres [m], at rest, ids 0..N−1.
  static Particles at_rest(const Eigen::Matrix3Xd& centres, const Material& material);
  /// Grains with individual radii [m] at rest; masses from the material's density.
  static Particles at_rest(const Eigen::Matrix3Xd& centres, const Eigen::VectorXd& radii,
                           const Material& material);

  /// Recomputes inverse_mass and inverse_inertia from mass and radius.
  void update_inverses();
  /// True when every grain has the same radius and mass (bitwise), the paper's case.
  bool uniform() const;
  /// Total solid volume Σ 4/3·π·R³ [m³].
  double solid_volume() const;
  /// Reorders every per-grain array: new slot k holds old grain order[k].
  void permute(const std::vector<std::int32_t>& order);
};

}  // namespace jam::core
