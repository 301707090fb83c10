#include "health/health_monitor.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace jam::core {
namespace {

// Two grains at rest, touching nowhere.
Particles two_grains() {
  Eigen::Matrix3Xd centres(3, 2);
  centres << 0.0, 1e-3, 0.0, 0.0, 0.0, 0.0;
  return Particles::at_rest(centres, Material{});
}

Observation with_energy(double kinetic) {
  Observation o;
  o.translational_energy = kinetic;
  return o;
}

TEST(HealthMonitor, RefusesLimitsOutOfRange) {
  HealthLimits limits;
  limits.interval = 0;
  EXPECT_THROW(HealthMonitor{limits}, std::invalid_argument);
  HealthMonitor monitor;
  limits = {};
  limits.largest_overlap = 0.0;
  EXPECT_THROW(monitor.set_limits(limits), std::invalid_argument);
}

TEST(HealthMonitor, IsDueFirstThenEveryInterval) {
  HealthLimits limits;
  limits.interval = 3;
  HealthMonitor monitor(limits);
  EXPECT_TRUE(monitor.check_due());  // no reference energy yet
  const Particles p = two_grains();
  monitor.check(with_energy(1.0), p, Material{}, false);
  EXPECT_FALSE(monitor.check_due());
  monitor.count_unchecked_step();
  EXPECT_FALSE(monitor.check_due());
  monitor.count_unchecked_step();
  EXPECT_TRUE(monitor.check_due());
}

TEST(HealthMonitor, EnergyGrowingWithoutLoadStopsTheRunButNotUnderLoad) {
  HealthLimits limits;
  limits.energy_growth_checks = 2;
  const Particles p = two_grains();
  HealthMonitor unloaded(limits);
  unloaded.check(with_energy(1.0), p, Material{}, false);
  unloaded.check(with_energy(2.0), p, Material{}, false);
  EXPECT_THROW(unloaded.check(with_energy(4.0), p, Material{}, false), NumericalBlowUp);

  HealthMonitor loaded(limits);
  loaded.check(with_energy(1.0), p, Material{}, true);
  loaded.check(with_energy(2.0), p, Material{}, true);
  EXPECT_NO_THROW(loaded.check(with_energy(4.0), p, Material{}, true));
  loaded.mark_loaded();
  EXPECT_NO_THROW(loaded.check(with_energy(100.0), p, Material{}, false));
  EXPECT_THROW(loaded.check(with_energy(1e4), p, Material{}, false), NumericalBlowUp);
}

TEST(HealthMonitor, ANonFiniteEnergyStopsTheRun) {
  HealthMonitor monitor;
  EXPECT_THROW(monitor.check(with_energy(std::numeric_limits<double>::quiet_NaN()), two_grains(),
                             Material{}, false),
               NumericalBlowUp);
}

// A forced step is stopped once the stress's antisymmetric part passes 1e-3 of the mean stress:
// σ = −p·I + a symmetric shear + (a/2)·(e_xy − e_yx), whose ‖σ − σᵀ‖_F/√2 is a.
TEST(HealthMonitor, AForcedStepStopsWhenTheStressTurnsAsymmetric) {
  const auto stress = [](double pressure, double asymmetry) {
    Observation o;
    o.step = 42;
    o.stress = -pressure * Eigen::Matrix3d::Identity();
    o.stress(0, 1) = o.stress(1, 0) = 0.3 * pressure;  // symmetric shear: allowed
    o.stress(0, 1) += 0.5 * asymmetry;
    o.stress(1, 0) -= 0.5 * asymmetry;
    return o;
  };
  EXPECT_NO_THROW(HealthMonitor::check_forced_step(stress(1e5, 0.0), 5e-8, 3e-8));
  EXPECT_NO_THROW(HealthMonitor::check_forced_step(stress(1e5, 0.9e-3 * 1e5), 5e-8, 3e-8));
  EXPECT_NO_THROW(HealthMonitor::check_forced_step(stress(0.0, 0.0), 5e-8, 3e-8));  // no contacts
  try {
    HealthMonitor::check_forced_step(stress(1e5, 1.1e-3 * 1e5), 5e-8, 3e-8);
    ADD_FAILURE() << "an asymmetric stress passed";
  } catch (const NumericalBlowUp& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("at step 42"), std::string::npos) << what;
    EXPECT_NE(what.find("asymmetric (0.0011 of the mean stress)"), std::string::npos) << what;
    EXPECT_NE(what.find("5e-08 s, above the packing's stable bound 3e-08 s"), std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace jam::core
