// The contact law as pure functions (SPEC §1, Eq. 1 and 2): spring–dashpot normal force with the
// no-tension clip, incremental tangential spring with the Coulomb slider (LAMMPS
// gran/hooke/history's reset rule), and the carrying of the spring into a new tangent plane.

#include "contact/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "material/material.hpp"

namespace jam::core {
namespace {

PairConstants paper_constants() {
  const Material m;
  const double mass = m.grain_mass(m.diameter);
  return pair_constants(m, 0.5 * m.diameter, 0.5 * m.diameter, mass, mass);
}

TEST(ContactLaw, PairConstantsAreSpringsAndCriticalDashpotFractions) {
  const Material m;
  const double mass = m.grain_mass(m.diameter);
  const PairConstants c = paper_constants();
  const double reduced = 0.5 * mass;  // m* = m/2 for equal grains
  EXPECT_NEAR(c.normal_stiffness, 66758.84, 66758.84 * 1e-6);
  EXPECT_NEAR(c.tangential_stiffness, 2.0 * c.normal_stiffness, 1e-9);
  EXPECT_NEAR(c.normal_dashpot, 2.0 * 0.2 * std::sqrt(reduced * c.normal_stiffness),
              1e-12 * c.normal_dashpot);
  EXPECT_NEAR(c.tangential_dashpot, 2.0 * 0.2 * std::sqrt(reduced * c.tangential_stiffness),
              1e-12 * c.tangential_dashpot);
}

TEST(ContactLaw, NormalForceIsSpringPlusDashpotAndNoTensionClipsAtZero) {
  const PairConstants c = paper_constants();
  const double overlap = 1.0e-7;
  // Approaching: spring and dashpot both repel.
  EXPECT_NEAR(normal_force<true>(overlap, 0.01, c, true),
              c.normal_stiffness * overlap + c.normal_dashpot * 0.01, 1e-15);
  EXPECT_NEAR(normal_force<false>(overlap, 0.01, c, true), c.normal_stiffness * overlap, 1e-15);
  // Separating fast: the dashpot wins; the total would be attractive.
  const double rate = -2.0 * c.normal_stiffness * overlap / c.normal_dashpot;
  const double raw = c.normal_stiffness * overlap + c.normal_dashpot * rate;
  ASSERT_LT(raw, 0.0);
  EXPECT_EQ(normal_force<true>(overlap, rate, c, true), 0.0);
  EXPECT_NEAR(normal_force<true>(overlap, rate, c, false), raw, 1e-15);
  // Separating slowly: still repulsive, nothing clipped.
  EXPECT_NEAR(normal_force<true>(overlap, -1.0e-4, c, true),
              c.normal_stiffness * overlap - c.normal_dashpot * 1.0e-4, 1e-15);
}

TEST(ContactLaw, RotateIntoTangentPlaneKeepsMagnitudeAndMakesSpringOrthogonal) {
  const Eigen::Vector3d original(0.3, -1.2, 0.7);
  for (const Eigen::Vector3d& direction :
       {Eigen::Vector3d(1.0, 0.2, -0.1), Eigen::Vector3d(0.0, 0.0, 1.0),
        Eigen::Vector3d(-0.4, 0.9, 0.05)}) {
    const Eigen::Vector3d normal = direction.normalized();
    Eigen::Vector3d spring = original;
    rotate_into_tangent_plane(spring, normal);
    EXPECT_NEAR(spring.norm(), original.norm(), 1e-14 * original.norm());
    EXPECT_NEAR(spring.dot(normal), 0.0, 1e-14 * original.norm());
    // The carried spring stays in the plane of the old spring and the normal, on the same side.
    EXPECT_NEAR(spring.dot(original.cross(normal)), 0.0, 1e-14);
    EXPECT_GT(spring.dot(original), 0.0);
  }
  // A spring already in the tangent plane is not changed.
  const Eigen::Vector3d n(0.0, 0.0, 1.0);
  Eigen::Vector3d planar(0.5, -0.25, 0.0);
  rotate_into_tangent_plane(planar, n);
  EXPECT_EQ(planar, Eigen::Vector3d(0.5, -0.25, 0.0));
  Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  rotate_into_tangent_plane(zero, n);
  EXPECT_EQ(zero, Eigen::Vector3d::Zero());
}

TEST(ContactLaw, UndampedSpringSticksLinearlyThenSlidesExactlyAtMuFn) {
  const PairConstants c = paper_constants();
  const Eigen::Vector3d normal(0.0, 0.0, 1.0);
  const Eigen::Vector3d velocity(2.0e-3, -1.0e-3, 0.0);  // tangential [m/s]
  const double fn = 1.0e-3, mu = 0.5, dt = 1.0e-8;
  const double cap = mu * fn;
  const double increment = c.tangential_stiffness * velocity.norm() * dt;
  const int stick_steps = static_cast<int>(std::floor(cap / increment));
  ASSERT_GT(stick_steps, 10);
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  for (int s = 1; s <= stick_steps + 50; ++s) {
    const Eigen::Vector3d f = tangential_force<false>(spring, normal, velocity, fn, mu, dt, c);
    if (s <= stick_steps) {
      // Sticking: f = k_t·v·dt·n along +v (the force on g follows b's relative motion).
      EXPECT_NEAR(f.norm(), s * increment, 1e-12 * s * increment) << "step " << s;
      EXPECT_NEAR(f.normalized().dot(velocity.normalized()), 1.0, 1e-14);
    } else {
      // Sliding: exactly on the cap, and the stored spring is the capped force.
      EXPECT_NEAR(f.norm(), cap, 1e-12 * cap) << "step " << s;
      EXPECT_NEAR((spring - f).norm(), 0.0, 1e-12 * cap);
      EXPECT_NEAR(f.normalized().dot(velocity.normalized()), 1.0, 1e-14);
    }
    EXPECT_LE(f.norm(), cap * (1.0 + 1e-12));
    EXPECT_NEAR(f.dot(normal), 0.0, 1e-15 * cap);
  }
  // Reversing the sliding unloads the spring elastically from the cap, by k_t·v·dt per step.
  const Eigen::Vector3d before = spring;
  const Eigen::Vector3d reversed = -velocity;
  const Eigen::Vector3d f = tangential_force<false>(spring, normal, reversed, fn, mu, dt, c);
  EXPECT_NEAR(f.norm(), cap - increment, 1e-12 * cap);
  EXPECT_NEAR((spring - (before - c.tangential_stiffness * dt * velocity)).norm(), 0.0,
              1e-12 * cap);
}

TEST(ContactLaw, DampedSliderResetsSpringSoThatSpringPlusDashpotIsTheCappedForce) {
  const PairConstants c = paper_constants();
  const Eigen::Vector3d normal = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const Eigen::Vector3d velocity(-1.0e-3, 1.0e-3, 2.0e-3);  // ⟂ normal
  ASSERT_NEAR(velocity.dot(normal), 0.0, 1e-18);
  const double fn = 2.0e-3, mu = 0.5, dt = 1.0e-8;
  const double cap = mu * fn;
  const Eigen::Vector3d dashpot = c.tangential_dashpot * velocity;
  ASSERT_LT(dashpot.norm(), cap);  // the dashpot alone does not saturate the slider
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();
  bool slid = false;
  for (int s = 1; s <= 4000; ++s) {
    const Eigen::Vector3d f = tangential_force<true>(spring, normal, velocity, fn, mu, dt, c);
    EXPECT_LE(f.norm(), cap * (1.0 + 1e-12));
    if (f.norm() >= cap * (1.0 - 1e-12)) {
      slid = true;
      EXPECT_NEAR(f.norm(), cap, 1e-12 * cap);
      EXPECT_NEAR((spring + dashpot - f).norm(), 0.0, 1e-12 * cap) << "step " << s;
    } else {
      // Sticking: spring k_t·v·dt·n plus dashpot.
      EXPECT_NEAR((f - (c.tangential_stiffness * dt * s * velocity + dashpot)).norm(), 0.0,
                  1e-12 * cap);
    }
  }
  EXPECT_TRUE(slid);
}

TEST(ContactLaw, StoredSpringIsRotatedIntoTheCurrentTangentPlaneBeforeTheIncrement) {
  const PairConstants c = paper_constants();
  Eigen::Vector3d spring(1.0e-4, 0.0, 0.0);  // tangent to the old normal z
  const Eigen::Vector3d tilted = Eigen::Vector3d(0.1, 0.0, 1.0).normalized();
  const Eigen::Vector3d at_rest = Eigen::Vector3d::Zero();
  const Eigen::Vector3d f = tangential_force<false>(spring, tilted, at_rest, 1.0, 0.5, 1e-8, c);
  EXPECT_NEAR(f.norm(), 1.0e-4, 1e-18);
  EXPECT_NEAR(f.dot(tilted), 0.0, 1e-19);
  // Friction 0: no tangential force at all.
  Eigen::Vector3d s2(1.0e-4, 0.0, 0.0);
  const Eigen::Vector3d z(0.0, 0.0, 1.0), along_x(1.0, 0.0, 0.0);
  const Eigen::Vector3d f0 = tangential_force<false>(s2, z, along_x, 1.0, 0.0, 1e-8, c);
  EXPECT_EQ(f0.norm(), 0.0);
}

}  // namespace
}  // namespace jam::core
