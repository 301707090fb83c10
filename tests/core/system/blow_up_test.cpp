// Numerical blow-up detection: non-finite state, overlaps beyond the limit, and energy growth
// without any load all stop the run with NumericalBlowUp at the next health check.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

// A 4×4×4 simple cubic lattice with overlap 1e-3 D and a small random jitter: contacts, no
// equilibrium, no load.
Simulation jittered_lattice(SimulationOptions options, std::uint64_t seed = 71) {
  const Eigen::Vector3i n(4, 4, 4);
  const double a = D - 1e-3 * D;
  Eigen::Matrix3Xd c = test::simple_cubic_centres(n, Eigen::Vector3d::Constant(a));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-2e-4 * D, 2e-4 * D);
  for (Eigen::Index i = 0; i < c.cols(); ++i) {
    c.col(i) += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  }
  return Simulation(Particles::at_rest(c, Material{}), PeriodicCell(n.cast<double>() * a),
                    Material{}, options);
}

TEST(BlowUp, NaNVelocityIsCaughtAtTheNextHealthCheck) {
  SimulationOptions options;
  options.health.interval = 100;
  Simulation sim = jittered_lattice(options);
  sim.run(30);
  sim.mutable_particles().velocity(0, 17) = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.run(500);
    ADD_FAILURE() << "a NaN velocity went unnoticed for 500 steps";
  } catch (const NumericalBlowUp& e) {
    // Checks fall on steps 0 (a run starts with one), 100, 200, …: the first one after the
    // injection at step 30 is step 100.
    EXPECT_EQ(e.step(), 100) << e.what();
    EXPECT_NE(std::string(e.what()).find("non-finite"), std::string::npos) << e.what();
  }
}

TEST(BlowUp, NaNVelocityIsANumericalBlowUpEvenWhenANeighbourRebuildComesFirst) {
  // Under fast shear the list is rebuilt before the next health check; the NaN position must
  // still be reported as a NumericalBlowUp (the documented error of Simulation), not as another
  // exception type.
  SimulationOptions options;
  options.health.interval = 1000;
  Simulation sim = jittered_lattice(options);
  sim.set_strain_rate(Eigen::Vector3d(3000.0, 0.0, -3000.0));
  sim.run(10);
  const std::int64_t builds = sim.neighbors().build_count();
  sim.mutable_particles().velocity(1, 5) = std::numeric_limits<double>::quiet_NaN();
  try {
    sim.run(990);  // the check is at step 999
    ADD_FAILURE() << "a NaN velocity went unnoticed";
  } catch (const NumericalBlowUp& e) {
    EXPECT_LE(e.step(), 999) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected NumericalBlowUp, got another exception at step " << sim.step_count()
                  << " (" << sim.neighbors().build_count() - builds
                  << " rebuilds since the injection at step 10): " << e.what();
  }
}

TEST(BlowUp, OverlapBeyondTheLimitIsCaught) {
  const Material m;
  const double limit = HealthLimits{}.largest_overlap;
  for (double fraction : {0.5 * limit, 1.5 * limit}) {  // δ/(R_g + R_b) against the default
    Eigen::Matrix3Xd c(3, 2);
    c.col(0) = Eigen::Vector3d(2.0 * D, 2.5 * D, 2.5 * D);
    c.col(1) = c.col(0) + Eigen::Vector3d((1.0 - fraction) * D, 0.0, 0.0);
    Simulation sim(Particles::at_rest(c, m), PeriodicCell(Eigen::Vector3d::Constant(5.0 * D)), m);
    if (fraction < limit) {
      const Observation o = sim.step_observed();
      EXPECT_NEAR(o.largest_overlap, fraction, 1e-9);
      continue;
    }
    try {
      sim.step_observed();
      ADD_FAILURE() << "an overlap of " << fraction << " was accepted";
    } catch (const NumericalBlowUp& e) {
      EXPECT_EQ(e.step(), 0);
      const std::string what = e.what();
      EXPECT_NE(what.find("overlap"), std::string::npos) << what;
      EXPECT_NE(what.find("0.45"), std::string::npos) << what;  // 1.5 × the default 0.3
    }
  }
}

TEST(BlowUp, EnergyGrowthWithoutLoadIsCaught) {
  // dt forced to 3× the stable limit; the overlap limit is lifted so that only the energy check
  // can fire. No strain rate, no change of the law: energy may only decay.
  SimulationOptions probe_options;
  const double limit = jittered_lattice(probe_options).stable_time_step();
  SimulationOptions options;
  options.time_step = 3.0 * limit;
  options.force_time_step = true;
  options.health.interval = 20;
  options.health.largest_overlap = std::numeric_limits<double>::max();
  Simulation sim = jittered_lattice(options);
  try {
    sim.run(2000);
    ADD_FAILURE() << "unstable run not detected";
  } catch (const NumericalBlowUp& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("grew"), std::string::npos) << what;
    EXPECT_LT(e.step(), 200) << what;  // the instability grows by orders of magnitude per check
  }
  // Control: the same specimen at the default stable step runs without complaint, and its
  // energy does decay (dashpots on).
  SimulationOptions stable = options;
  stable.time_step = 0.0;
  stable.force_time_step = false;
  Simulation calm = jittered_lattice(stable);
  const Observation first = calm.step_observed();
  EXPECT_NO_THROW(calm.run(2000));
  const Observation last = calm.step_observed();
  EXPECT_LE(last.kinetic_energy() + last.elastic_energy,
            first.kinetic_energy() + first.elastic_energy);
}

}  // namespace
}  // namespace jam::core
