#pragma once
/// @file
/// One contact as a force evaluation finds it: what the exports write and fabric is made of.

#include <Eigen/Core>
#include <cstdint>

namespace jam::core {

/// A touching pair (g, b) of the neighbour list, g the grain whose row lists b. Forces are those
/// acting on b (the reaction on g is their negative), so the Love stress is
/// σ = (1/V)·Σ (normal_force + tangential_force)·branchᵀ, compression positive.
struct ContactRecord {
  std::int32_t first = 0;   ///< g, a grain index in storage order
  std::int32_t second = 0;  ///< b
  Eigen::Vector3d branch =
      Eigen::Vector3d::Zero();  ///< centre of g to centre of b, minimum image [m]
  double overlap = 0.0;         ///< δ = R_g + R_b − |branch| > 0 [m]
  /// Normal force on b [N]: f_n·n with n = branch/|branch|, along +n while repulsive.
  Eigen::Vector3d normal_force = Eigen::Vector3d::Zero();
  Eigen::Vector3d tangential_force = Eigen::Vector3d::Zero();  ///< on b, ⊥ n [N] (0 at μ = 0)
  bool sliding = false;  ///< |f_t| at the Coulomb cap μ·f_n (the slider acted this step)
};

}  // namespace jam::core
