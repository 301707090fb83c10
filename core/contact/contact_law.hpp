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
///
/// Real is double (one contact) or Lanes (four contacts side by side); Vector is Eigen::Vector3d
/// or Triple<Real>. Every operation is element-wise, so both give the same bits per contact.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "contact/lanes.hpp"
#include "contact/triple.hpp"
#include "material/material.hpp"

namespace jam::core {

/// Stiffnesses and dashpot coefficients of one pair (or of four, Real = Lanes).
template <class Real>
struct PairConstantsOf {
  Real normal_stiffness{};      ///< k_n [N/m]
  Real tangential_stiffness{};  ///< k_t [N/m]
  Real normal_dashpot{};        ///< 2β_n√(m* k_n) [N·s/m]
  Real tangential_dashpot{};    ///< 2β_t√(m* k_t) [N·s/m]
};
using PairConstants = PairConstantsOf<double>;

/// Constants of pairs of grains of radii [m] and masses [kg].
template <class Real>
inline PairConstantsOf<Real> pair_constants(const Material& material, Real radius_g, Real radius_b,
                                            Real mass_g, Real mass_b) {
  const Real reduced_mass = mass_g * mass_b / (mass_g + mass_b);
  const Real reduced_diameter = broadcast<Real>(2.0) * radius_g * radius_b / (radius_g + radius_b);
  PairConstantsOf<Real> c;
  c.normal_stiffness =
      broadcast<Real>(material.stiffness_per_reduced_diameter()) * reduced_diameter;
  c.tangential_stiffness = c.normal_stiffness / broadcast<Real>(material.stiffness_ratio);
  c.normal_dashpot = broadcast<Real>(2.0 * material.normal_damping) *
                     square_root(reduced_mass * c.normal_stiffness);
  c.tangential_dashpot = broadcast<Real>(2.0 * material.tangential_damping) *
                         square_root(reduced_mass * c.tangential_stiffness);
  return c;
}

/// The same constants in every lane.
inline PairConstantsOf<Lanes> broadcast_constants(const PairConstants& c) {
  return {broadcast<Lanes>(c.normal_stiffness), broadcast<Lanes>(c.tangential_stiffness),
          broadcast<Lanes>(c.normal_dashpot), broadcast<Lanes>(c.tangential_dashpot)};
}

/// Element-wise choice for Eigen vectors (one contact).
inline Eigen::Vector3d select(bool mask, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return mask ? a : b;
}
/// Element-wise "and" of two masks.
inline bool both(bool a, bool b) {
  return a && b;
}
inline LaneMask both(LaneMask a, LaneMask b) {
  return a & b;
}

/// Eq. 1: magnitude of the normal force on g [N] (positive = repulsive) for overlap δ [m] and
/// overlap rate δ̇ [m/s] (positive while approaching); clipped at zero when no_tension.
template <bool Damped, class Real>
inline Real normal_force(Real overlap, Real overlap_rate, const PairConstantsOf<Real>& c,
                         bool no_tension) {
  Real f = c.normal_stiffness * overlap;
  if constexpr (Damped) {
    f += c.normal_dashpot * overlap_rate;
  }
  if (no_tension) {
    f = select(f < Real{}, Real{}, f);
  }
  return f;
}

/// Carries a stored spring [N] into the tangent plane of the unit normal n: removes its normal
/// part and restores its magnitude. The restoring factor √(|s|²/(|s|²−(s·n)²)) rounds to exactly 1
/// in double precision while (s·n)² < 1e-16·|s|², which is nearly every step of a persistent
/// contact (the normal turns by ~|v_t|·Δt/R per step), so it is only computed beyond that.
template <class Vector>
inline void rotate_into_tangent_plane(Vector& spring, const Vector& normal) {
  using Real = decltype(spring.dot(normal));
  const Real normal_part = spring.dot(normal);
  const Real before = spring.squaredNorm();
  spring -= normal_part * normal;
  const auto turned = normal_part * normal_part > broadcast<Real>(1e-16) * before;
  if (any(turned)) {
    const Real after = spring.squaredNorm();
    const auto restore = both(turned, after > Real{});
    const Real one = broadcast<Real>(1.0);
    spring *= select(restore, square_root(before / select(restore, after, one)), one);
  }
}

/// Eq. 2 with the slider: updates the spring [N] of a contact with normal n by the tangential
/// velocity v_t [m/s] over dt [s] and returns the total tangential force on g [N], |f_t| ≤ μ·f_n.
template <bool Damped, class Vector, class Real>
inline Vector tangential_force(Vector& spring, const Vector& normal,
                               const Vector& tangential_velocity, Real normal_force_magnitude,
                               double friction, double dt, const PairConstantsOf<Real>& c) {
  rotate_into_tangent_plane(spring, normal);
  spring += (c.tangential_stiffness * broadcast<Real>(dt)) * tangential_velocity;
  Vector force = spring;
  if constexpr (Damped) {
    force += c.tangential_dashpot * tangential_velocity;
  }
  const Real cap = broadcast<Real>(friction) * normal_force_magnitude;
  const Real magnitude_squared = force.squaredNorm();
  const auto sliding = magnitude_squared > cap * cap;
  if (any(sliding)) {
    const Real one = broadcast<Real>(1.0);
    force *= select(sliding, cap / square_root(select(sliding, magnitude_squared, one)), one);
    Vector reset = force;
    if constexpr (Damped) {
      reset -= c.tangential_dashpot * tangential_velocity;
    }
    spring = select(sliding, reset, spring);
  }
  return force;
}

}  // namespace jam::core
