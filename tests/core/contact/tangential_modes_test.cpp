// Kinematics of the tangential contact (spin lever arms, torque signs) through the normal modes of
// a periodic chain of four grains in a stuck frictional state (μ huge, no damping):
//   - alternate transverse velocities ±u: no torque, Ω_t = 2·√((k_t − f_n/a)/m), where f_n/a is
//     the geometric softening of the compressed chain (the tilted normal forces push sideways);
//   - equal spins ω: no net force, Ω_r = 2·ℓ·√(k_t/I), ℓ = R − δ/2 the lever arm.
// A wrong sign in the spin term or in the torque turns the rotational oscillation into an
// exponential growth; a wrong lever arm changes Ω_r.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "integrate/time_step.hpp"
#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

struct Oscillation {
  double period = 0.0;           // from the zero crossings [s]
  double amplitude_ratio = 0.0;  // largest |x| in the last period / in the first
};

Oscillation measure(const std::vector<double>& x, double dt) {
  std::vector<double> crossings;
  for (std::size_t k = 1; k < x.size(); ++k) {
    if ((x[k - 1] < 0.0) != (x[k] < 0.0)) {
      crossings.push_back(dt * (static_cast<double>(k - 1) + x[k - 1] / (x[k - 1] - x[k])));
    }
  }
  Oscillation o;
  if (crossings.size() < 3) {
    return o;
  }
  o.period =
      2.0 * (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  const auto per_period = static_cast<std::size_t>(o.period / dt);
  double first = 0.0, last = 0.0;
  for (std::size_t k = 0; k < per_period && k < x.size(); ++k) {
    first = std::max(first, std::abs(x[k]));
    last = std::max(last, std::abs(x[x.size() - 1 - k]));
  }
  o.amplitude_ratio = last / first;
  return o;
}

TEST(TangentialModes, PeriodicChainOscillatesAtTheStuckContactFrequencies) {
  Material m;
  m.normal_damping = 0.0;
  m.tangential_damping = 0.0;
  m.friction = 1.0e6;  // never slides
  const double overlap =
      1.0e-2 * D;  // large enough that the lever arm R − δ/2 differs from R by 0.5%
  const double a = D - overlap;  // centre spacing
  Eigen::Matrix3Xd c(3, 4);
  for (int k = 0; k < 4; ++k) {
    c.col(k) = Eigen::Vector3d((k + 0.5) * a, 1.5 * D, 1.5 * D);
  }
  Particles p = Particles::at_rest(c, m);
  const double u = 1.0e-3;  // m/s
  const double w = 10.0;    // rad/s
  for (int k = 0; k < 4; ++k) {
    p.velocity(1, k) = (k % 2 == 0 ? 1.0 : -1.0) * u;
    p.spin(2, k) = w;
  }
  SimulationOptions options;
  options.time_step = 0.01 * critical_time_step(m, p, true);
  Simulation sim(p, PeriodicCell(Eigen::Vector3d(4.0 * a, 3.0 * D, 3.0 * D)), m, options);
  const double dt = sim.time_step();
  const double mass = m.grain_mass(D);
  const double inertia = 0.4 * mass * 0.25 * D * D;
  const double kt = m.tangential_stiffness(D, D);
  const double lever = 0.5 * D - 0.5 * overlap;
  const double fn = m.normal_stiffness(D, D) * overlap;
  const double translational = 2.0 * std::sqrt((kt - fn / a) / mass);
  const double rotational = 2.0 * lever * std::sqrt(kt / inertia);
  const int steps = static_cast<int>(6.0 * 2.0 * std::numbers::pi / translational / dt);
  std::vector<double> vy, wz;
  double largest_net_x = 0.0;
  for (int s = 0; s < steps; ++s) {
    const Observation o = sim.step_observed();
    ASSERT_EQ(o.contacts, 4);
    const auto index = test::index_by_id(sim.particles());
    vy.push_back(sim.particles().velocity(1, index.at(0)));
    wz.push_back(sim.particles().spin(2, index.at(0)));
    largest_net_x = std::max(largest_net_x, std::abs(sim.particles().force(0, index.at(0))));
  }
  const Oscillation t = measure(vy, dt), r = measure(wz, dt);
  const double expected_t = 2.0 * std::numbers::pi / translational;
  const double expected_r = 2.0 * std::numbers::pi / rotational;
  EXPECT_NEAR(t.period, expected_t, 5e-4 * expected_t);
  EXPECT_NEAR(r.period, expected_r, 5e-4 * expected_r);
  // Undamped and stuck: the amplitudes neither grow nor decay.
  EXPECT_NEAR(t.amplitude_ratio, 1.0, 0.01);
  EXPECT_NEAR(r.amplitude_ratio, 1.0, 0.01);
  // The two normal forces on each grain balance (equal overlaps); what is left is the tangential
  // force (≈ 3e-5 N) times the tilt of the normal by the transverse motion (≈ 1e-6): ≈ 1e-10 N,
  // i.e. ≈ 1e-8 of the normal force.
  EXPECT_LT(largest_net_x, 1e-7 * m.normal_stiffness(D, D) * overlap);
}

}  // namespace
}  // namespace jam::core
