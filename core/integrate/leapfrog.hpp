#pragma once
/// @file
/// Leapfrog (central-difference, PFC's scheme) update of grains in a deforming cell.

#include <Eigen/Core>

#include "particles/particles.hpp"

namespace jam::core {

/// What one leapfrog step reports.
struct LeapfrogResult {
  double largest_displacement = 0.0;  ///< max |v(t+Δt/2)|·Δt over grains [m]
  double translational_energy = 0.0;  ///< Σ ½m|v(t)|², on-step velocities, when asked [J]
  double rotational_energy = 0.0;     ///< Σ ½I|ω(t)|², when asked [J]
};

/// One step from the forces at t: v(t+Δt/2) = v(t−Δt/2) + F/m·Δt, ω likewise when spins are
/// integrated, x(t+Δt) = s∘x(t) + v(t+Δt/2)·Δt with s the cell's per-axis affine stretch of the
/// step. When energies are asked for, they use the on-step velocity v(t) = v(t−Δt/2) + F/m·Δt/2.
/// Velocities are fluctuating velocities: the affine field enters only through s (SPEC §2).
LeapfrogResult leapfrog_step(Particles& particles, double dt, const Eigen::Vector3d& stretch,
                             bool integrate_spins, bool measure_energy);

}  // namespace jam::core
