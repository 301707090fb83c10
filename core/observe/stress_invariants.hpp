#pragma once
/// @file
/// Invariants of a stress tensor, compression positive.

#include <Eigen/Core>

namespace jam::core {

/// p, q, principal stresses and Lode angle of a symmetric stress [any stress unit].
struct StressInvariants {
  double mean = 0.0;                                    ///< p = tr σ / 3
  double deviatoric = 0.0;                              ///< q = √(3 J₂)
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();  ///< σ_1 ≥ σ_2 ≥ σ_3
  double lode_angle = 0.0;  ///< θ = ⅓·acos(3√3/2·J₃/J₂^{3/2}) in [0, π/3]; 0 = triaxial compression
  double intermediate_ratio = 0.0;  ///< b = (σ_2 − σ_3)/(σ_1 − σ_3), 0 when σ_1 = σ_3
};

/// Invariants of the symmetric part of sigma (Eigen's self-adjoint eigen solver).
StressInvariants stress_invariants(const Eigen::Matrix3d& sigma);

}  // namespace jam::core
