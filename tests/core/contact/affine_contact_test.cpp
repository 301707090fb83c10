// The affine velocity ∇v·r of the deforming cell enters the contact (SPEC §2, fluctuating
// velocities): grains at rest in a straining cell feel the dashpot of the affine approach and the
// tangential spring of the affine sliding, with the signs of the force-on-g convention.

#include <gtest/gtest.h>

#include <cmath>

#include "contact/force_loop.hpp"
#include "support/configurations.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

struct PairAtRest {
  Material material;
  PeriodicCell cell{Eigen::Vector3d::Constant(6.0 * D)};
  Particles grains;
  NeighborList list{0.1 * D};
  PairConstants constants;

  explicit PairAtRest(const Eigen::Vector3d& branch) {
    Eigen::Matrix3Xd c(3, 2);
    c.col(0) = Eigen::Vector3d::Constant(2.5 * D);
    c.col(1) = c.col(0) + branch;
    grains = Particles::at_rest(c, material);
    list.build(grains, cell, false);
    const double m = material.grain_mass(D);
    constants = pair_constants(material, 0.5 * D, 0.5 * D, m, m);
  }
  void evaluate(double dt) {
    compute_contact_forces(Scene::of(material, grains),
                           ForceLoopInput{cell, material, constants, dt}, grains, list, nullptr);
  }
};

TEST(AffineContact, CompressionAlongTheBranchLoadsTheNormalDashpot) {
  const double delta = 1e-3 * D, a = D - delta, rate = 100.0;  // ε̇_1 > 0 shortens axis 1
  PairAtRest pair(Eigen::Vector3d(a, 0.0, 0.0));
  pair.cell.set_strain_rate(Eigen::Vector3d(rate, 0.0, 0.0));
  pair.evaluate(2e-8);
  // Approach rate ε̇·a: f_n = k_n·δ + c_n·ε̇·a, pushing grain 0 towards −x.
  const double fn =
      pair.constants.normal_stiffness * delta + pair.constants.normal_dashpot * rate * a;
  EXPECT_NEAR(pair.grains.force(0, 0), -fn, 1e-12 * fn);
  EXPECT_NEAR(pair.grains.force(0, 1), fn, 1e-12 * fn);
  // Extension instead: the dashpot now pulls, f_n = k_n·δ − c_n·ε̇·a (still positive here).
  pair.cell.set_strain_rate(Eigen::Vector3d(-rate, 0.0, 0.0));
  pair.evaluate(2e-8);
  const double pulled =
      pair.constants.normal_stiffness * delta - pair.constants.normal_dashpot * rate * a;
  ASSERT_GT(pulled, 0.0);
  EXPECT_NEAR(pair.grains.force(0, 0), -pulled, 1e-12 * pulled);
}

TEST(AffineContact, IsochoricShearAcrossADiagonalContactLoadsTheTangentialSpring) {
  const double delta = 1e-3 * D, a = D - delta, rate = 100.0, dt = 2e-8;
  const Eigen::Vector3d n = Eigen::Vector3d(1.0, 0.0, 1.0).normalized();
  PairAtRest pair(a * n);
  pair.cell.set_strain_rate(Eigen::Vector3d(rate, 0.0, -rate));  // x shortens, z lengthens
  // ∇v·r = diag(−ε̇)·r = ε̇·a/√2·(−1, 0, 1): purely tangential, |v_t| = ε̇·a.
  const Eigen::Vector3d vt = rate * a / std::sqrt(2.0) * Eigen::Vector3d(-1.0, 0.0, 1.0);
  const double fn = pair.constants.normal_stiffness * delta;
  const int steps = 3;
  for (int s = 1; s <= steps; ++s) {
    pair.evaluate(dt);
    const Eigen::Vector3d spring = pair.constants.tangential_stiffness * dt * s * vt;
    const Eigen::Vector3d expected = -fn * n + spring + pair.constants.tangential_dashpot * vt;
    ASSERT_LT((spring + pair.constants.tangential_dashpot * vt).norm(),
              pair.material.friction * fn);  // sticking
    EXPECT_LT((pair.grains.force.col(0) - expected).norm(), 1e-12 * expected.norm())
        << "step " << s;
    EXPECT_LT((pair.list.tangential_spring().col(0) - spring).norm(), 1e-12 * spring.norm());
    // Torque on g: (R − δ/2)·n × f_t, the same on b.
    const Eigen::Vector3d ft = spring + pair.constants.tangential_dashpot * vt;
    const Eigen::Vector3d torque = (0.5 * D - 0.5 * delta) * n.cross(ft);
    EXPECT_LT((pair.grains.torque.col(0) - torque).norm(), 1e-12 * torque.norm());
    EXPECT_LT((pair.grains.torque.col(1) - torque).norm(), 1e-12 * torque.norm());
  }
}

}  // namespace
}  // namespace jam::core
