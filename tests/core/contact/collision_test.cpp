// A head-on collision of two equal spheres in a large periodic cell, stepped by the full
// Simulation: restitution and contact duration of the damped linear oscillator (SPEC §1, Eq. 1).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "integrate/time_step.hpp"
#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

struct Collision {
  double restitution = 0.0;         // separation speed / approach speed
  double duration = 0.0;            // time with positive overlap [s], interpolated at both ends
  double largest_attraction = 0.0;  // max normal force pulling the grains together [N]
  double largest_repulsion = 0.0;   // max normal force pushing them apart [N]
  double momentum_error = 0.0;      // |p_after| / (m·v)
  double time_step = 0.0;
};

// Grain 0 at the left moves at +v, grain 1 at the right at −v, along x; no spin, μ = 0.
Collision collide(const Material& material, double speed, double fraction_of_limit = 0.01) {
  const double d = material.diameter;
  const double side = 20.0 * d;
  Eigen::Matrix3Xd centres(3, 2);
  const double gap = 1.0e-3 * d;
  centres.col(0) = Eigen::Vector3d(0.5 * side - 0.5 * (d + gap), 0.5 * side, 0.5 * side);
  centres.col(1) = Eigen::Vector3d(0.5 * side + 0.5 * (d + gap), 0.5 * side, 0.5 * side);
  Particles grains = Particles::at_rest(centres, material);
  SimulationOptions options;
  options.time_step = fraction_of_limit * critical_time_step(material, grains, false);
  Simulation sim(grains, PeriodicCell(Eigen::Vector3d::Constant(side)), material, options);
  EXPECT_FALSE(sim.scene().friction);
  EXPECT_NEAR(sim.time_step(), fraction_of_limit * sim.stable_time_step(), 1e-20);
  {
    Particles& p = sim.mutable_particles();
    const auto index = test::index_by_id(p);
    p.velocity.col(index.at(0)) = Eigen::Vector3d(speed, 0.0, 0.0);
    p.velocity.col(index.at(1)) = Eigen::Vector3d(-speed, 0.0, 0.0);
  }
  Collision out;
  out.time_step = sim.time_step();
  const double dt = sim.time_step();
  double previous_overlap = 0.0;
  bool touched = false, separated = false;
  double start = 0.0, end = 0.0;
  for (int s = 0; s < 100000 && !separated; ++s) {
    const auto index = test::index_by_id(sim.particles());
    const Eigen::Index left = index.at(0), right = index.at(1);
    const double t = sim.time();
    const double overlap =
        d - (sim.particles().position.col(right) - sim.particles().position.col(left)).norm();
    if (s > 0 && previous_overlap <= 0.0 && overlap > 0.0) {
      touched = true;
      start = t - dt * overlap / (overlap - previous_overlap);
    }
    if (touched && previous_overlap > 0.0 && overlap <= 0.0) {
      separated = true;
      end = t - dt * overlap / (overlap - previous_overlap);
    }
    previous_overlap = overlap;
    sim.step_observed();
    const double on_left = sim.particles().force(0, sim.particles().id[0] == 0 ? 0 : 1);
    // The force on the left grain is −x when repulsive, +x when attractive.
    out.largest_attraction = std::max(out.largest_attraction, on_left);
    out.largest_repulsion = std::max(out.largest_repulsion, -on_left);
  }
  EXPECT_TRUE(separated) << "the grains never separated";
  const auto index = test::index_by_id(sim.particles());
  const Eigen::Vector3d v0 = sim.particles().velocity.col(index.at(0));
  const Eigen::Vector3d v1 = sim.particles().velocity.col(index.at(1));
  out.restitution = (v1 - v0).dot(Eigen::Vector3d::UnitX()) / (2.0 * speed);
  out.duration = end - start;
  out.momentum_error = (v0 + v1).norm() / speed;
  return out;
}

double oscillator_frequency(const Material& m) {
  const double mass = m.grain_mass(m.diameter);
  return std::sqrt(m.normal_stiffness(m.diameter, m.diameter) / (0.5 * mass));  // ω = √(k_n/m*)
}

TEST(Collision, RestitutionAndDurationOfTheDampedOscillatorWithoutTensionClip) {
  Material m;
  m.friction = 0.0;
  m.no_tension = false;  // the pure linear oscillator
  const double beta = m.normal_damping;
  const Collision c = collide(m, 0.05);
  const double expected_restitution =
      std::exp(-std::numbers::pi * beta / std::sqrt(1.0 - beta * beta));
  EXPECT_NEAR(expected_restitution, 0.527, 0.0005);
  EXPECT_NEAR(c.restitution, expected_restitution, 0.01 * expected_restitution);
  const double expected_duration =
      std::numbers::pi / (oscillator_frequency(m) * std::sqrt(1.0 - beta * beta));
  EXPECT_NEAR(c.duration, expected_duration, 0.01 * expected_duration)
      << "dt = " << c.time_step << " s, " << c.duration / c.time_step << " steps in contact";
  // Without the clip the dashpot pulls the grains together near the end of the contact.
  EXPECT_GT(c.largest_attraction, 0.0);
  EXPECT_LT(c.momentum_error, 1e-12);
  // The leapfrog error vanishes with the step (measured: 0.6% at 0.01, 0.04% at 0.0025 of the
  // limit, i.e. second order): at a quarter of the step the restitution is within 0.1%.
  const Collision fine = collide(m, 0.05, 0.0025);
  EXPECT_NEAR(fine.restitution, expected_restitution, 0.001 * expected_restitution);
  EXPECT_NEAR(fine.duration, expected_duration, 0.001 * expected_duration);
}

TEST(Collision, NoTensionClipNeverPullsAndRestitutionIsNotBelowTheOscillators) {
  Material m;
  m.friction = 0.0;
  ASSERT_TRUE(m.no_tension);  // the default
  const double beta = m.normal_damping;
  const Collision clipped = collide(m, 0.05);
  EXPECT_EQ(clipped.largest_attraction, 0.0) << "a clipped normal force went negative";
  EXPECT_GT(clipped.largest_repulsion, 0.0);
  const double pure = std::exp(-std::numbers::pi * beta / std::sqrt(1.0 - beta * beta));
  EXPECT_GE(clipped.restitution, pure * (1.0 - 0.01));
  // and it is higher than the unclipped run of the same code (the attraction is what is removed).
  m.no_tension = false;
  const Collision unclipped = collide(m, 0.05);
  EXPECT_GT(clipped.restitution, unclipped.restitution);
  EXPECT_LT(clipped.restitution, 1.0);
  EXPECT_LT(clipped.momentum_error, 1e-12);
}

TEST(Collision, UndampedCollisionIsElasticAndLastsHalfAPeriod) {
  Material m;
  m.friction = 0.0;
  m.normal_damping = 0.0;
  m.tangential_damping = 0.0;
  const Collision c = collide(m, 0.05);
  EXPECT_NEAR(c.restitution, 1.0, 1e-3);
  const double expected_duration = std::numbers::pi / oscillator_frequency(m);
  EXPECT_NEAR(c.duration, expected_duration, 1e-3 * expected_duration);
  EXPECT_EQ(c.largest_attraction, 0.0);
}

}  // namespace
}  // namespace jam::core
