#include "health/health_monitor.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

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

}  // namespace
}  // namespace jam::core
