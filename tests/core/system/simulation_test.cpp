// Simulation set-up contracts: the stable-step guard (SPEC §1), option validation, friction
// switching, and the minimum-side stop under loading (SPEC §2).

#include "system/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "integrate/time_step.hpp"
#include "support/configurations.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

Particles lattice(const Eigen::Vector3i& n, double overlap, double jitter = 0.0) {
  Eigen::Matrix3Xd c = test::simple_cubic_centres(n, Eigen::Vector3d::Constant(D - overlap));
  std::mt19937_64 rng(81);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (Eigen::Index i = 0; i < c.cols(); ++i) {
    c.col(i) += Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  return Particles::at_rest(c, Material{});
}

PeriodicCell lattice_cell(const Eigen::Vector3i& n, double overlap) {
  return PeriodicCell(n.cast<double>() * (D - overlap));
}

TEST(Simulation, TimeStepAboveTheLimitIsRefusedWithTheLimitInTheMessage) {
  const Eigen::Vector3i n(4, 4, 4);
  for (double friction : {0.5, 0.0}) {
    Material m;
    m.friction = friction;
    const Particles p = lattice(n, 1e-3 * D);
    const double limit = critical_time_step(m, p, friction > 0.0);
    SimulationOptions options;
    options.time_step = 1.01 * limit;
    try {
      Simulation sim(p, lattice_cell(n, 1e-3 * D), m, options);
      ADD_FAILURE() << "a step above the limit was accepted";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      const auto at = what.find("stable limit ");
      ASSERT_NE(at, std::string::npos) << what;
      const double quoted = std::stod(what.substr(at + 13));
      EXPECT_NEAR(quoted, limit, 1e-5 * limit) << what;  // printed with 6 significant digits
    }
    // Forcing it is allowed and keeps the step as given.
    options.force_time_step = true;
    const Simulation forced(p, lattice_cell(n, 1e-3 * D), m, options);
    EXPECT_EQ(forced.time_step(), 1.01 * limit);
    EXPECT_EQ(forced.stable_time_step(), limit);
    // Exactly at the limit is allowed.
    options.force_time_step = false;
    options.time_step = limit;
    EXPECT_NO_THROW(Simulation(p, lattice_cell(n, 1e-3 * D), m, options));
  }
}

TEST(Simulation, DefaultStepIsTheSafetyFactorTimesTheTangentialLimitEvenWithoutFriction) {
  const Eigen::Vector3i n(3, 3, 3);
  Material frictionless;
  frictionless.friction = 0.0;
  const Particles p = lattice(n, 0.0);
  const Simulation sim(p, lattice_cell(n, 0.0), frictionless);
  // The default 0.4 of the limit (docs/studies/accuracy-cost.md). μ = 0 now, but a protocol may
  // switch friction on: the step honours the stiffer mode.
  EXPECT_NEAR(sim.time_step(), 0.4 * critical_time_step(frictionless, p, true), 1e-24);
  EXPECT_LT(sim.time_step(), sim.stable_time_step());
  SimulationOptions half;
  half.safety_factor = 0.5;
  const Simulation other(p, lattice_cell(n, 0.0), Material{}, half);
  EXPECT_NEAR(other.time_step(), 0.5 * critical_time_step(Material{}, p, true), 1e-24);
}

TEST(Simulation, InvalidOptionsAndMaterialsAreRejected) {
  const Eigen::Vector3i n(3, 3, 3);
  const Particles p = lattice(n, 0.0);
  const PeriodicCell cell = lattice_cell(n, 0.0);
  SimulationOptions bad_skin;
  bad_skin.skin = -0.1;
  EXPECT_THROW(Simulation(p, cell, Material{}, bad_skin), std::invalid_argument);
  SimulationOptions bad_safety;
  bad_safety.safety_factor = 1.5;
  EXPECT_THROW(Simulation(p, cell, Material{}, bad_safety), std::invalid_argument);
  SimulationOptions bad_interval;
  bad_interval.health.interval = 0;
  EXPECT_THROW(Simulation(p, cell, Material{}, bad_interval), std::invalid_argument);
  Material bad;
  bad.normal_damping = 1.0;
  try {
    Simulation sim(p, cell, bad);
    ADD_FAILURE() << "an invalid material was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("normal_damping"), std::string::npos) << e.what();
  }
  Simulation sim(p, cell, Material{});
  EXPECT_THROW(sim.set_friction(-0.1), std::invalid_argument);
  EXPECT_THROW(sim.set_strain_rate(Eigen::Vector3d(1.0, std::nan(""), 0.0)), std::invalid_argument);
}

TEST(Simulation, SwitchingFrictionOffDropsTheHistoryAndTheTangentialForces) {
  // A sheared, jittered lattice builds tangential springs (a perfect cubic lattice would not:
  // a diagonal ∇v moves its contacts only normally); μ → 0 clears them.
  const Eigen::Vector3i n(4, 4, 4);
  Simulation sim(lattice(n, 2e-3 * D, 1e-3 * D), lattice_cell(n, 2e-3 * D), Material{});
  sim.set_strain_rate(Eigen::Vector3d(100.0, 0.0, -100.0));
  sim.run(50);
  EXPECT_GT(sim.neighbors().tangential_spring().norm(), 0.0);
  sim.set_friction(0.0);
  EXPECT_FALSE(sim.scene().friction);
  EXPECT_EQ(sim.neighbors().tangential_spring().norm(), 0.0);
  const Observation o = sim.step_observed();
  EXPECT_EQ(o.friction, 0.0);
  EXPECT_EQ(sim.neighbors().tangential_spring().norm(), 0.0);
  // Back on: springs grow again from zero, at most μ·f_n each.
  sim.set_friction(0.5);
  sim.run(5);
  EXPECT_GT(sim.neighbors().tangential_spring().norm(), 0.0);
}

TEST(Simulation, RefusedFrictionSwitchLeavesTheSimulationUnchanged) {
  // A frictionless run may use a step between the tangential (1.4e-7 s) and the normal
  // (3.7e-7 s) limits; switching friction on must then be refused — and, being refused, must
  // not leave μ = 0.5 in force with an unstable step.
  const Eigen::Vector3i n(3, 3, 3);
  Material frictionless;
  frictionless.friction = 0.0;
  const Particles p = lattice(n, 1e-3 * D);
  SimulationOptions options;
  options.time_step = 0.5 * (critical_time_step(frictionless, p, false) +
                             critical_time_step(frictionless, p, true));
  Simulation sim(p, lattice_cell(n, 1e-3 * D), frictionless, options);
  EXPECT_THROW(sim.set_friction(0.5), std::invalid_argument);
  EXPECT_EQ(sim.material().friction, 0.0) << "the refused friction is in force";
  EXPECT_FALSE(sim.scene().friction);
  EXPECT_LE(sim.time_step(), sim.stable_time_step());
}

TEST(Simulation, LoadingThatWouldShrinkASideBelowTwiceTheRangeStopsNamingTheSide) {
  // 3 grains per side, each side ≈ 3 D; the minimum side is 2·(D + skin) = 2.1 D. Compressing
  // axis 2 at 2e4 s⁻¹ crosses it after ln(3.15/2.1)/2e4 s ≈ 2e-5 s (≈ 700 steps).
  const Eigen::Vector3i n(3, 3, 3);
  Simulation sim(lattice(n, -0.05 * D), lattice_cell(n, -0.05 * D), Material{});
  sim.set_strain_rate(Eigen::Vector3d(0.0, 2.0e4, 0.0));
  sim.run(1);  // the first step builds the list, which fixes the range
  const double minimum = sim.neighbors().minimum_side();
  bool stopped = false;
  for (int s = 0; s < 100000 && !stopped; ++s) {
    const std::int64_t steps_before = sim.step_count();
    const Eigen::Vector3d lengths_before = sim.cell().lengths();
    try {
      sim.run(1);
    } catch (const CellTooSmall& e) {
      stopped = true;
      const std::string what = e.what();
      EXPECT_NE(what.find("L2"), std::string::npos) << what;
      EXPECT_EQ(sim.step_count(), steps_before);  // the refused step did not happen
      EXPECT_EQ(sim.cell().lengths(), lengths_before);
      EXPECT_GT(sim.cell().lengths()[1], minimum);
      EXPECT_LE(sim.cell().lengths()[1] * std::exp(-2.0e4 * sim.time_step()), minimum);
    }
  }
  EXPECT_TRUE(stopped);
  EXPECT_NEAR(minimum, 2.0 * (D + 0.05 * D), 1e-12 * D);
}

}  // namespace
}  // namespace jam::core
