// Without dashpots and friction the leapfrog scheme conserves kinetic + elastic energy (to its
// bounded O(Δt²) error) below the stable step, and loses it above (SPEC §1, time step).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "integrate/time_step.hpp"
#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

Material elastic_frictionless() {
  Material m;
  m.normal_damping = 0.0;
  m.tangential_damping = 0.0;
  m.friction = 0.0;
  return m;
}

// 108 grains on a jittered FCC lattice at φ = 0.5 (no overlaps: nearest centres ≥ 1.03 D) with
// random velocities of 0.05 m/s per component: grains collide all the time.
struct Gas {
  Particles grains;
  PeriodicCell cell;
};

Gas dense_gas(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double a = std::cbrt(4.0 * std::numbers::pi / 6.0 / 0.5) * D;  // φ = 4·V_g/a³ = 0.5
  Eigen::Matrix3Xd c = test::fcc_centres(3, a);
  std::uniform_real_distribution<double> jitter(-0.03 * D, 0.03 * D);
  for (Eigen::Index i = 0; i < c.cols(); ++i) {
    c.col(i) += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  }
  Gas gas{Particles::at_rest(c, elastic_frictionless()),
          PeriodicCell(Eigen::Vector3d::Constant(3 * a))};
  std::normal_distribution<double> speed(0.0, 0.05);
  for (Eigen::Index i = 0; i < c.cols(); ++i) {
    gas.grains.velocity.col(i) = Eigen::Vector3d(speed(rng), speed(rng), speed(rng));
  }
  EXPECT_NEAR(gas.grains.solid_volume() / gas.cell.volume(), 0.5, 1e-12);
  EXPECT_EQ(test::brute_force_pairs(gas.grains, gas.cell.lengths(), 0.0).size(), 0u);
  return gas;
}

struct EnergyRun {
  double initial = 0.0;
  double largest_drift = 0.0;  // max |E − E0| / E0 over the samples
  double largest_elastic_share = 0.0;
  std::int64_t most_contacts = 0;
  bool blew_up = false;
  std::string reason;
};

EnergyRun run_energy(double dt_fraction, std::int64_t blocks, bool force) {
  const Gas gas = dense_gas(51);
  const Material m = elastic_frictionless();
  SimulationOptions options;
  options.time_step = dt_fraction * critical_time_step(m, gas.grains, false);
  options.force_time_step = force;
  Simulation sim(gas.grains, gas.cell, m, options);
  EXPECT_FALSE(sim.scene().friction);
  EXPECT_FALSE(sim.scene().damped);
  EXPECT_NEAR(sim.time_step() / sim.stable_time_step(), dt_fraction, 1e-12);
  EnergyRun out;
  try {
    const Observation first = sim.step_observed();
    out.initial = first.kinetic_energy() + first.elastic_energy;
    for (std::int64_t b = 0; b < blocks; ++b) {
      sim.run(999);
      const Observation o = sim.step_observed();
      const double e = o.kinetic_energy() + o.elastic_energy;
      out.largest_drift = std::max(out.largest_drift, std::abs(e - out.initial) / out.initial);
      out.largest_elastic_share = std::max(out.largest_elastic_share, o.elastic_energy / e);
      out.most_contacts = std::max(out.most_contacts, o.contacts);
    }
  } catch (const NumericalBlowUp& e) {
    out.blew_up = true;
    out.reason = e.what();
  }
  return out;
}

TEST(EnergyConservation, UndampedFrictionlessGasConservesEnergyOverOneHundredThousandSteps) {
  const EnergyRun run = run_energy(0.1, 100, false);  // 1e5 steps at 0.1 × the stable limit
  ASSERT_FALSE(run.blew_up) << run.reason;
  // Contacts did form and hold a measurable share of the energy at the sampled instants.
  EXPECT_GT(run.most_contacts, 0);
  EXPECT_GT(run.largest_elastic_share, 1e-3);
  // Each collision of the piecewise-linear contact force leaves an O((ωΔt)²) error in the pair's
  // energy (ωΔt = 0.2 here), and these errors random-walk: measured 3.9e-3 after 1e5 steps
  // (≈ 0.1 s of 108 grains, a few hundred collisions). Asserted with a 2.5× margin.
  EXPECT_LT(run.largest_drift, 1e-2) << "relative energy drift " << run.largest_drift;
  RecordProperty("relative_energy_drift", std::to_string(run.largest_drift));
}

TEST(EnergyConservation, EnergyErrorShrinksAsTheSquareOfTheTimeStep) {
  // The same physical time with Δt and Δt/2: second order predicts a 4× smaller error
  // (measured ≈ 5×; asserted > 2.5×, as the collision sequences differ between the runs).
  const EnergyRun coarse = run_energy(0.1, 50, false);
  const EnergyRun fine = run_energy(0.05, 100, false);
  ASSERT_FALSE(coarse.blew_up || fine.blew_up);
  EXPECT_GT(coarse.largest_drift, 2.5 * fine.largest_drift)
      << coarse.largest_drift << " vs " << fine.largest_drift;
}

TEST(EnergyConservation, StepAboveTheStableLimitDoesNotConserveEnergy) {
  const EnergyRun stable = run_energy(0.1, 20, false);
  ASSERT_FALSE(stable.blew_up);
  const EnergyRun unstable = run_energy(1.5, 20, true);  // forced above the limit
  RecordProperty("outcome", unstable.blew_up ? "NumericalBlowUp: " + unstable.reason
                                             : "drift " + std::to_string(unstable.largest_drift));
  // Either the health check stops the run, or the energy has changed by far more than the
  // stable run's bounded error.
  if (unstable.blew_up) {
    EXPECT_NE(unstable.reason.find("numerical blow-up"), std::string::npos) << unstable.reason;
  } else {
    EXPECT_GT(unstable.largest_drift, 1000.0 * std::max(stable.largest_drift, 1e-9))
        << "stable drift " << stable.largest_drift;
  }
}

}  // namespace
}  // namespace jam::core
