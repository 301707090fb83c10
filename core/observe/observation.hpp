#pragma once
/// @file
/// Observables of one instant, computed only on the steps that ask for them.

#include <Eigen/Core>
#include <cstdint>

#include "observe/coordination.hpp"
#include "observe/stress_invariants.hpp"

namespace jam::core {

/// The state of a specimen at the start of an observed step (time t). SI units; stresses
/// compression positive.
struct Observation {
  std::int64_t step = 0;
  double time = 0.0;                                  ///< [s]
  Eigen::Vector3d strain = Eigen::Vector3d::Zero();   ///< true strains ε_i, compression positive
  Eigen::Vector3d lengths = Eigen::Vector3d::Zero();  ///< cell sides [m]
  double volume = 0.0;                                ///< [m³]
  double solid_fraction = 0.0;                        ///< φ = V_solid/V
  /// Love stress σ_ij = (1/V)·Σ_c f_i·r_j [Pa], f the force on b from g, r the branch g→b.
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();
  StressInvariants invariants;  ///< of the symmetric part of stress [Pa]
  std::int64_t contacts = 0;    ///< pairs with positive overlap
  Coordination coordination;
  /// Deviatoric invariant F_a of the load-bearing contacts' normals (fabric_anisotropy) [-].
  double fabric_anisotropy = 0.0;
  double translational_energy = 0.0;  ///< [J], on-step velocities
  double rotational_energy = 0.0;     ///< [J]
  double elastic_energy = 0.0;        ///< springs, normal and tangential [J]
  double largest_overlap = 0.0;       ///< max δ/(R_g+R_b) [-]
  double mean_contact_force = 0.0;    ///< mean |f_c| over contacts [N]
  /// Mean |net force| over grains / mean |contact force| over contacts (PFC's ratio); 0 without
  /// contacts.
  double unbalanced_force_ratio = 0.0;
  double friction = 0.0;  ///< μ in force at this step

  /// Kinetic energy, translational plus rotational [J].
  double kinetic_energy() const { return translational_energy + rotational_energy; }
};

}  // namespace jam::core
