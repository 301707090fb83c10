#pragma once
/// @file
/// Stable time step of the linear contact law (SPEC §1).

#include "material/material.hpp"
#include "particles/particles.hpp"

namespace jam::core {

/// Critical time step [s] of an isolated pair of the smallest grains, leapfrog scheme:
/// Δt_cr = 2/ω·(√(1+β²) − β) for the normal mode ω_n = √(k_n/m*) and, when friction is on, the
/// tangential–rotational mode ω_t = √(k_t·(1/m_g + 1/m_b + R_g²/I_g + R_b²/I_b)) (= √(7k_t/m) for
/// equal solid spheres); the smaller of the two. Several contacts per grain lower the true limit,
/// which is why a safety factor well below 1 is applied on top.
double critical_time_step(const Material& material, const Particles& particles, bool with_friction);

/// The same limit [s] for a pair of equal solid spheres of the given mass [kg] and radius [m].
double pair_critical_time_step(const Material& material, double mass, double radius,
                               bool with_friction);

}  // namespace jam::core
