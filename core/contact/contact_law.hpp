#pragma once
/// @file
/// Linear spring–dashpot contact with a Coulomb slider, as pure functions over one contact.
///
/// X. He (2023), Appl. Sci. 13:1361, Eq. 1 and 2 (PFC3D's linear model):
///   normal      f_n = k_n·δ + 2β_n·√(m*·k_n)·δ̇,  no tension: f_n ← max(f_n, 0)
///   tangential  f_te ← rot(f_te) + k_t·v_t·Δt,    f_t = f_te + 2β_t·√(m*·k_t)·v_t
///   slider      |f_t| ≤ μ·f_n; when exceeded f_t is scaled onto the cap and the spring reset to
///               f_te = f_t − dashpot (LAMMPS gran/hooke/history's rule)
/// with δ the overlap, v_t the tangential velocity of grain b relative to grain g at the contact
/// point, m* = m_g·m_b/(m_g+m_b), k_n = (π/2)·E·D*, k_t = k_n/κ. Forces are those acting on g,
/// whose outward normal towards b is n: the normal part acts along −n, f_t along +v_t.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "material/material.hpp"

namespace jam::core {

/// Stiffnesses and dashpot coefficients of one pair.
struct PairConstants {
  double normal_stiffness = 0.0;      ///< k_n [N/m]
  double tangential_stiffness = 0.0;  ///< k_t [N/m]
  double normal_dashpot = 0.0;        ///< 2β_n√(m* k_n) [N·s/m]
  double tangential_dashpot = 0.0;    ///< 2β_t√(m* k_t) [N·s/m]
};

/// Constants of a pair of grains of radii [m] and masses [kg].
inline PairConstants pair_constants(const Material& material, double radius_g, double radius_b,
                                    double mass_g, double mass_b) {
  const double reduced_mass = mass_g * mass_b / (mass_g + mass_b);
  PairConstants c;
  c.normal_stiffness = material.normal_stiffness(2.0 * radius_g, 2.0 * radius_b);
  c.tangential_stiffness = c.normal_stiffness / material.stiffness_ratio;
  c.normal_dashpot = 2.0 * material.normal_damping * std::sqrt(reduced_mass * c.normal_stiffness);
  c.tangential_dashpot =
      2.0 * material.tangential_damping * std::sqrt(reduced_mass * c.tangential_stiffness);
  return c;
}

/// Eq. 1: magnitude of the normal force on g [N] (positive = repulsive) for overlap δ [m] and
/// overlap rate δ̇ [m/s] (positive while approaching); clipped at zero when no_tension.
template <bool Damped>
inline double normal_force(double overlap, double overlap_rate, const PairConstants& c,
                           bool no_tension) {
  double f = c.normal_stiffness * overlap;
  if constexpr (Damped) {
    f += c.normal_dashpot * overlap_rate;
  }
  return (no_tension && f < 0.0) ? 0.0 : f;
}

/// Carries a stored spring [N] into the tangent plane of the unit normal n: removes its normal
/// part and restores its magnitude.
inline void rotate_into_tangent_plane(Eigen::Vector3d& spring, const Eigen::Vector3d& normal) {
  const double before = spring.squaredNorm();
  if (before == 0.0) {
    return;
  }
  spring -= spring.dot(normal) * normal;
  const double after = spring.squaredNorm();
  if (after > 0.0) {
    spring *= std::sqrt(before / after);
  }
}

/// Eq. 2 with the slider: updates the spring [N] of a contact with normal n by the tangential
/// velocity v_t [m/s] over dt [s] and returns the total tangential force on g [N], |f_t| ≤ μ·f_n.
template <bool Damped>
inline Eigen::Vector3d tangential_force(Eigen::Vector3d& spring, const Eigen::Vector3d& normal,
                                        const Eigen::Vector3d& tangential_velocity,
                                        double normal_force_magnitude, double friction, double dt,
                                        const PairConstants& c) {
  rotate_into_tangent_plane(spring, normal);
  spring += (c.tangential_stiffness * dt) * tangential_velocity;
  Eigen::Vector3d force = spring;
  if constexpr (Damped) {
    force += c.tangential_dashpot * tangential_velocity;
  }
  const double cap = friction * normal_force_magnitude;
  const double magnitude_squared = force.squaredNorm();
  if (magnitude_squared > cap * cap) {
    force *= cap / std::sqrt(magnitude_squared);
    spring = force;
    if constexpr (Damped) {
      spring -= c.tangential_dashpot * tangential_velocity;
    }
  }
  return force;
}

}  // namespace jam::core
