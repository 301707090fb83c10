// Love's stress σ_ij = (1/V)·Σ_c f_i·r_j (SPEC §3, Eq. 3) of hand-built lattices whose contact
// forces are known in closed form, through Simulation::step_observed.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

// Simple cubic lattice n1×n2×n3 with spacings a_k = D − δ_k in a periodic cuboid of sides n_k·a_k:
// every grain has 6 contacts, 2 along each axis, with force k_n·δ_k and branch a_k.
Observation observe_lattice(const Eigen::Vector3i& n, const Eigen::Vector3d& overlap,
                            bool make_non_uniform = false) {
  const Material material;  // paper's
  const Eigen::Vector3d spacing = Eigen::Vector3d::Constant(D) - overlap;
  Particles p = Particles::at_rest(test::simple_cubic_centres(n, spacing), material);
  if (make_non_uniform) {
    // One mass one ulp heavier: the general (per-pair constants) kernel; at rest the dashpots,
    // the only place the mass enters, do nothing.
    p.mass[3] = std::nextafter(p.mass[3], 1.0);
    p.update_inverses();
  }
  Simulation sim(p, PeriodicCell(n.cast<double>().cwiseProduct(spacing)), material);
  EXPECT_EQ(sim.scene().uniform, !make_non_uniform);
  return sim.step_observed();
}

TEST(LoveStress, CubicLatticeWithUniformOverlapIsIsotropicKnDeltaOverASquared) {
  const Material material;
  const double kn = material.normal_stiffness(D, D);
  const double delta = 1.0e-3 * D;
  const double a = D - delta;
  const Eigen::Vector3i n(4, 4, 4);
  const auto grains = static_cast<double>(n.prod());
  for (bool non_uniform : {false, true}) {
    const Observation o = observe_lattice(n, Eigen::Vector3d::Constant(delta), non_uniform);
    // σ_xx = (1/V)·Σ f_x r_x = N·k_n·δ·a / (N·a³), compressive positive.
    const double expected = kn * delta / (a * a);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (i == j) {
          EXPECT_NEAR(o.stress(i, j), expected, 1e-10 * expected) << i << j;
        } else {
          EXPECT_NEAR(o.stress(i, j), 0.0, 1e-10 * expected) << i << j;
        }
      }
    }
    EXPECT_NEAR(o.invariants.mean, expected, 1e-10 * expected);
    EXPECT_NEAR(o.invariants.deviatoric, 0.0, 1e-8 * expected);
    EXPECT_EQ(o.contacts, 3 * n.prod());
    EXPECT_NEAR(o.coordination.mean, 6.0, 1e-15);
    EXPECT_NEAR(o.coordination.non_rattler, 6.0, 1e-15);
    EXPECT_EQ(o.coordination.rattler_fraction, 0.0);
    EXPECT_NEAR(o.elastic_energy, 3.0 * grains * 0.5 * kn * delta * delta,
                1e-10 * o.elastic_energy);
    EXPECT_NEAR(o.largest_overlap, delta / D, 1e-9 * delta / D);
    EXPECT_NEAR(o.mean_contact_force, kn * delta, 1e-10 * kn * delta);
    EXPECT_LT(o.unbalanced_force_ratio, 1e-10);  // a perfect lattice is in equilibrium
    EXPECT_NEAR(o.solid_fraction,
                grains * std::numbers::pi * D * D * D / 6.0 / (grains * a * a * a), 1e-12);
    EXPECT_LT(o.kinetic_energy(), 1e-20 * o.elastic_energy);  // at rest: only round-off kicks
  }
}

TEST(LoveStress, CuboidLatticeWithAxisDependentOverlapsGivesTheAnisotropicStress) {
  const Material material;
  const double kn = material.normal_stiffness(D, D);
  const Eigen::Vector3d delta(3.0e-3 * D, 1.0e-3 * D, 0.5e-3 * D);
  const Eigen::Vector3d a = Eigen::Vector3d::Constant(D) - delta;
  const Eigen::Vector3i n(4, 5, 3);
  const Observation o = observe_lattice(n, delta);
  // σ_kk = N·k_n·δ_k·a_k / (N·a_1·a_2·a_3) = k_n·δ_k / (a_l·a_m).
  const Eigen::Vector3d expected(kn * delta[0] / (a[1] * a[2]), kn * delta[1] / (a[0] * a[2]),
                                 kn * delta[2] / (a[0] * a[1]));
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(o.stress(k, k), expected[k], 1e-10 * expected[k]) << "axis " << k;
  }
  EXPECT_NEAR((o.stress - Eigen::Matrix3d(expected.asDiagonal())).norm(), 0.0,
              1e-10 * expected.norm());
  // Principal stresses are the diagonal, in decreasing order, and p is their mean.
  EXPECT_NEAR(o.invariants.principal[0], expected[0], 1e-10 * expected[0]);
  EXPECT_NEAR(o.invariants.principal[1], expected[1], 1e-10 * expected[0]);
  EXPECT_NEAR(o.invariants.principal[2], expected[2], 1e-10 * expected[0]);
  EXPECT_NEAR(o.invariants.mean, expected.sum() / 3.0, 1e-10 * expected[0]);
  EXPECT_NEAR(o.largest_overlap, delta[0] / D, 1e-9 * delta[0] / D);
  EXPECT_NEAR(o.volume, n.cast<double>().prod() * a.prod(), 1e-12 * o.volume);
}

TEST(LoveStress, StretchedLatticeWithoutContactsHasZeroStress) {
  const Observation o =
      observe_lattice(Eigen::Vector3i(3, 3, 3), Eigen::Vector3d::Constant(-0.02 * D));
  EXPECT_EQ(o.contacts, 0);
  EXPECT_EQ(o.stress.norm(), 0.0);
  EXPECT_EQ(o.coordination.mean, 0.0);
  EXPECT_EQ(o.coordination.rattler_fraction, 1.0);
  EXPECT_EQ(o.unbalanced_force_ratio, 0.0);
}

}  // namespace
}  // namespace jam::core
