// The step in use follows the packing (SPEC §1): a step that an isolated pair allows but a grain
// with twelve contacts does not is lowered to the packing's limit, the lowered step survives a
// save and restore bit for bit, and the same step forced on the packing is unstable: its
// tangential–rotational mode grows until the contacts slide, where the slider holds it and no
// energy check would see it, so the asymmetry of the stress names it (the reason the step is
// lowered rather than trusted); a forced step the packing can take runs on.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "health/blow_up.hpp"
#include "integrate/packing_time_step.hpp"
#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

// A face-centred cubic crystal of 4·3³ grains, nearest neighbours overlapping by 1 % of D, every
// grain with 12 contacts, jittered so that the grains move; undamped so that nothing hides a
// growing mode.
Simulation crystal(double requested_fraction_of_pair_limit, bool force) {
  const double a = std::sqrt(2.0) * 0.99 * D;
  Eigen::Matrix3Xd centres = test::fcc_centres(3, a);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1e-4 * D, 1e-4 * D);
  for (Eigen::Index i = 0; i < centres.cols(); ++i) {
    centres.col(i) += Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  Material material;
  material.normal_damping = material.tangential_damping = 0.0;
  Simulation probe(Particles::at_rest(centres, material),
                   PeriodicCell(Eigen::Vector3d::Constant(3 * a)), material);
  SimulationOptions options;
  options.time_step = requested_fraction_of_pair_limit * probe.stable_time_step();
  options.force_time_step = force;
  return Simulation(Particles::at_rest(centres, material),
                    PeriodicCell(Eigen::Vector3d::Constant(3 * a)), material, options);
}

TEST(PackingTimeStep, AStepThePairAllowsIsLoweredToTheLimitOfTwelveContacts) {
  Simulation sim = crystal(0.9, false);
  EXPECT_EQ(sim.time_step(), sim.requested_time_step());  // no list yet: nothing known
  sim.run(1);
  EXPECT_EQ(sim.packing_time_step().contacts, 12);
  EXPECT_LT(sim.packing_time_step().limit, 0.5 * sim.requested_time_step());
  EXPECT_EQ(sim.time_step(), sim.packing_time_step().limit);
  // Stable: without damping or load the energy stays where it was (the health check would stop a
  // growing run).
  const Observation start = sim.step_observed();
  sim.run(20000);
  const Observation end = sim.step_observed();
  const double e0 = start.kinetic_energy() + start.elastic_energy;
  EXPECT_LT(std::abs(end.kinetic_energy() + end.elastic_energy - e0), 0.05 * e0);
}

TEST(PackingTimeStep, ALoweredStepIsRestoredBitForBit) {
  Simulation sim = crystal(0.9, false);
  sim.run(777);
  Simulation restored(sim.save());
  EXPECT_EQ(restored.time_step(), sim.time_step());
  sim.run(500);
  restored.run(500);
  EXPECT_TRUE((sim.particles().position.array() == restored.particles().position.array()).all());
  EXPECT_TRUE((sim.particles().spin.array() == restored.particles().spin.array()).all());
}

TEST(PackingTimeStep, TheSameStepForcedIsUnstableAndTheStressAsymmetryNamesIt) {
  Simulation forced = crystal(0.9, true);
  forced.run(1);
  EXPECT_EQ(forced.time_step(), forced.requested_time_step());
  EXPECT_GT(forced.time_step(), 2.0 * forced.packing_time_step().limit);
  std::string reason;
  try {
    for (int chunk = 0; chunk < 40; ++chunk) {  // 4000 steps
      forced.run(99);
      forced.step_observed();
    }
  } catch (const NumericalBlowUp& e) {
    reason = e.what();
  }
  EXPECT_NE(reason.find("the contact stress is asymmetric"), std::string::npos) << reason;
  EXPECT_NE(reason.find("do not force the step"), std::string::npos) << reason;
}

TEST(PackingTimeStep, AForcedStepThePackingCanTakeRunsOn) {
  Simulation lowered = crystal(0.9, false);
  lowered.run(1);
  const double stable = lowered.time_step();  // the exact bound: a stable step
  Simulation probe = crystal(0.9, false);
  Material material = probe.material();
  const double a = std::sqrt(2.0) * 0.99 * D;
  SimulationOptions options;
  options.time_step = stable;
  options.force_time_step = true;
  Eigen::Matrix3Xd centres = probe.particles().position;
  Simulation forced(Particles::at_rest(centres, material),
                    PeriodicCell(Eigen::Vector3d::Constant(3 * a)), material, options);
  for (int chunk = 0; chunk < 40; ++chunk) {
    ASSERT_NO_THROW(forced.run(99));
    ASSERT_NO_THROW(forced.step_observed());
  }
  EXPECT_EQ(forced.time_step(), stable);
}

}  // namespace
}  // namespace jam::core
