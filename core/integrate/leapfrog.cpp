#include "integrate/leapfrog.hpp"

#include <algorithm>
#include <cmath>

namespace jam::core {

namespace {

/// Kinetic energy ½·m·|u|² [J] of one grain at the whole step, u = v + ½·kick·f with v at t−Δt/2
/// (translation: v, f, 1/m; rotation: ω, torque, 1/I).
inline double on_step_energy(const double* v, const double* f, double kick, double inverse) {
  double on_step = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double u = v[a] + 0.5 * kick * f[a];
    on_step += u * u;
  }
  return 0.5 * on_step / inverse;
}

/// v += kick·f on the three components of one grain.
inline void apply_kick(double* v, const double* f, double kick) {
  v[0] += kick * f[0];
  v[1] += kick * f[1];
  v[2] += kick * f[2];
}

template <bool Spins, bool Energy>
LeapfrogResult step(Particles& p, double dt, const Eigen::Vector3d& stretch) {
  const Eigen::Index n = p.size();
  double* x = p.position.data();
  double* v = p.velocity.data();
  double* w = p.spin.data();
  const double* f = p.force.data();
  const double* t = p.torque.data();
  const double* inverse_mass = p.inverse_mass.data();
  const double* inverse_inertia = p.inverse_inertia.data();
  const double sx = stretch[0], sy = stretch[1], sz = stretch[2];
  LeapfrogResult result;
  double largest_speed_squared = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index k = 3 * i;
    const double kick = inverse_mass[i] * dt;
    if constexpr (Energy) {
      result.translational_energy += on_step_energy(v + k, f + k, kick, inverse_mass[i]);
    }
    apply_kick(v + k, f + k, kick);
    x[k] = sx * x[k] + v[k] * dt;
    x[k + 1] = sy * x[k + 1] + v[k + 1] * dt;
    x[k + 2] = sz * x[k + 2] + v[k + 2] * dt;
    largest_speed_squared =
        std::max(largest_speed_squared, v[k] * v[k] + v[k + 1] * v[k + 1] + v[k + 2] * v[k + 2]);
    if constexpr (Spins) {
      const double spin_kick = inverse_inertia[i] * dt;
      if constexpr (Energy) {
        result.rotational_energy += on_step_energy(w + k, t + k, spin_kick, inverse_inertia[i]);
      }
      apply_kick(w + k, t + k, spin_kick);
    } else if constexpr (Energy) {
      const double wa = w[k] * w[k] + w[k + 1] * w[k + 1] + w[k + 2] * w[k + 2];
      result.rotational_energy += 0.5 * wa / inverse_inertia[i];
    }
  }
  result.largest_displacement = std::sqrt(largest_speed_squared) * dt;
  return result;
}

}  // namespace

LeapfrogResult leapfrog_step(Particles& particles, double dt, const Eigen::Vector3d& stretch,
                             bool integrate_spins, bool measure_energy) {
  if (integrate_spins) {
    return measure_energy ? step<true, true>(particles, dt, stretch)
                          : step<true, false>(particles, dt, stretch);
  }
  return measure_energy ? step<false, true>(particles, dt, stretch)
                        : step<false, false>(particles, dt, stretch);
}

}  // namespace jam::core
