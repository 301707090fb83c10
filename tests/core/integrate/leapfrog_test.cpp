// One leapfrog step (central differences, velocities at half steps) in a deforming cell.

#include "integrate/leapfrog.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace jam::core {
namespace {

TEST(Leapfrog, KickDriftWithAffineStretchAndOnStepEnergies) {
  const Material m;
  Eigen::Matrix3Xd c(3, 2);
  c << 1.0e-3, 2.0e-3, 1.5e-3, 0.5e-3, 2.0e-3, 1.0e-3;
  Particles p = Particles::at_rest(c, m);
  p.velocity.col(0) = Eigen::Vector3d(0.1, -0.2, 0.05);
  p.velocity.col(1) = Eigen::Vector3d(-0.3, 0.0, 0.2);
  p.spin.col(0) = Eigen::Vector3d(10.0, 0.0, -5.0);
  p.force.col(0) = Eigen::Vector3d(1.0e-6, 2.0e-6, -1.0e-6);
  p.force.col(1) = Eigen::Vector3d(0.0, -3.0e-6, 0.0);
  p.torque.col(0) = Eigen::Vector3d(0.0, 1.0e-12, 0.0);
  const Particles before = p;
  const double dt = 2.0e-8;
  const Eigen::Vector3d stretch(1.0 - 1e-8, 1.0, 1.0 + 2e-8);
  const LeapfrogResult r = leapfrog_step(p, dt, stretch, true, true);
  double translational = 0.0, rotational = 0.0, fastest = 0.0;
  for (Eigen::Index i = 0; i < 2; ++i) {
    const double mass = before.mass[i];
    const double inertia = 0.4 * mass * before.radius[i] * before.radius[i];
    const Eigen::Vector3d v_half = before.velocity.col(i) + before.force.col(i) / mass * dt;
    const Eigen::Vector3d w_half = before.spin.col(i) + before.torque.col(i) / inertia * dt;
    EXPECT_LT((p.velocity.col(i) - v_half).norm(), 1e-15 * v_half.norm());
    EXPECT_LT((p.spin.col(i) - w_half).norm(), 1e-14 * std::max(w_half.norm(), 1.0));
    // x(t+Δt) = s∘x(t) + v(t+Δt/2)·Δt: fluctuating velocities, affine motion through s.
    const Eigen::Vector3d x = stretch.cwiseProduct(before.position.col(i)) + v_half * dt;
    EXPECT_LT((p.position.col(i) - x).norm(), 1e-18);
    // Energies use the on-step velocity v(t) = v(t−Δt/2) + F/m·Δt/2.
    const Eigen::Vector3d v_on = before.velocity.col(i) + 0.5 * before.force.col(i) / mass * dt;
    const Eigen::Vector3d w_on = before.spin.col(i) + 0.5 * before.torque.col(i) / inertia * dt;
    translational += 0.5 * mass * v_on.squaredNorm();
    rotational += 0.5 * inertia * w_on.squaredNorm();
    fastest = std::max(fastest, v_half.norm());
  }
  EXPECT_NEAR(r.translational_energy, translational, 1e-14 * translational);
  EXPECT_NEAR(r.rotational_energy, rotational, 1e-14 * rotational);
  EXPECT_NEAR(r.largest_displacement, fastest * dt, 1e-15 * fastest * dt);

  // Without spin integration spins are left alone but still counted in the energy.
  Particles q = before;
  const LeapfrogResult r2 = leapfrog_step(q, dt, stretch, false, true);
  EXPECT_EQ(q.spin, before.spin);
  const double inertia0 = 0.4 * before.mass[0] * before.radius[0] * before.radius[0];
  EXPECT_NEAR(r2.rotational_energy, 0.5 * inertia0 * before.spin.col(0).squaredNorm(),
              1e-14 * r2.rotational_energy);
}

TEST(Leapfrog, ConstantForceIsIntegratedExactly) {
  // Central differences are exact for constant acceleration: x_n = x_0 + v_{1/2}·nΔt +
  // a·Δt²·n(n−1)/2.
  const Material m;
  Eigen::Matrix3Xd c = Eigen::Matrix3Xd::Zero(3, 1);
  Particles p = Particles::at_rest(c, m);
  const double a = 2.0;  // m/s²
  p.force(0, 0) = a * p.mass[0];
  const double dt = 1.0e-3;
  const int n = 1000;
  for (int s = 0; s < n; ++s) {
    leapfrog_step(p, dt, Eigen::Vector3d::Ones(), false, false);
  }
  const double expected = a * dt * dt * n * (n + 1) / 2.0;  // v_{1/2} = a·Δt after the first kick
  EXPECT_NEAR(p.position(0, 0), expected, 1e-12 * expected);
  EXPECT_NEAR(p.velocity(0, 0), a * n * dt, 1e-12 * a * n * dt);
}

}  // namespace
}  // namespace jam::core
