// The packing's stable time step: exact for an isolated pair, and never above the true limit of
// the leapfrog scheme on a dense random packing, found from the spectral radius of the scheme's
// amplification matrix over the assembled 6N×6N stiffness and damping matrices (a second,
// brute-force implementation).
#include "integrate/packing_time_step.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "contact/contact_law.hpp"
#include "integrate/time_step.hpp"
#include "neighbor/neighbor_list.hpp"
#include "support/configurations.hpp"

namespace jam::core {
namespace {

using Pairs = std::vector<std::pair<std::int32_t, std::int32_t>>;

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& n) {
  Eigen::Matrix3d m;
  m << 0, -n.z(), n.y(), n.z(), 0, -n.x(), -n.y(), n.x(), 0;
  return m;
}

struct Linearised {
  Eigen::MatrixXd stiffness, damping;
  Eigen::VectorXd inverse_mass;
};

// K = Σ_c B_cᵀ D_c B_c over the relative displacement at each contact point, u = x_b − x_g +
// a_g n×θ_g + a_b n×θ_b (n from g to b), D = k_n nnᵀ + k_t (I − nnᵀ); C likewise.
Linearised assemble(const Material& material, const Particles& p, const Eigen::Vector3d& lengths,
                    const Pairs& contacts, bool friction) {
  const Eigen::Index dof = 6 * p.size();
  Linearised sys{Eigen::MatrixXd::Zero(dof, dof), Eigen::MatrixXd::Zero(dof, dof),
                 Eigen::VectorXd(dof)};
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    sys.inverse_mass.segment<3>(6 * i).setConstant(p.inverse_mass[i]);
    sys.inverse_mass.segment<3>(6 * i + 3).setConstant(p.inverse_inertia[i]);
  }
  // A tether of 1e-4 k_n on every degree of freedom removes the rigid-body modes (eigenvalue 1 with
  // a Jordan block, which no tolerance separates from a growing mode) and moves no limit visibly.
  const double tether = 1e-4 * material.stiffness_per_reduced_diameter() * p.radius[0];
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      sys.stiffness(6 * i + k, 6 * i + k) += tether;
      sys.stiffness(6 * i + 3 + k, 6 * i + 3 + k) += tether * p.radius[i] * p.radius[i];
    }
  }
  for (const auto& [g, b] : contacts) {
    const Eigen::Vector3d n =
        test::minimum_image(p.position.col(b) - p.position.col(g), lengths).normalized();
    const PairConstants c =
        pair_constants(material, p.radius[g], p.radius[b], p.mass[g], p.mass[b]);
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(3, dof);
    B.block<3, 3>(0, 6 * g) = -Eigen::Matrix3d::Identity();
    B.block<3, 3>(0, 6 * g + 3) = p.radius[g] * cross_matrix(n);
    B.block<3, 3>(0, 6 * b) = Eigen::Matrix3d::Identity();
    B.block<3, 3>(0, 6 * b + 3) = p.radius[b] * cross_matrix(n);
    const Eigen::Matrix3d nn = n * n.transpose(), across = Eigen::Matrix3d::Identity() - nn;
    const double kt = friction ? c.tangential_stiffness : 0.0;
    const double ct = friction ? c.tangential_dashpot : 0.0;
    sys.stiffness += B.transpose() * (c.normal_stiffness * nn + kt * across) * B;
    sys.damping += B.transpose() * (c.normal_dashpot * nn + ct * across) * B;
  }
  return sys;
}

// Spectral radius of one leapfrog step with the dashpots on the half-step velocity,
// v' = v − Δt M⁻¹(K x + C v), x' = x + Δt v', written in the mass-scaled state (M^½ x, Δt M^½ v)
// so that every block is of order one.
double spectral_radius(const Linearised& sys, double dt) {
  const Eigen::Index dof = sys.stiffness.rows();
  const Eigen::VectorXd s = sys.inverse_mass.cwiseSqrt();
  const Eigen::MatrixXd kick = dt * dt * (s.asDiagonal() * sys.stiffness * s.asDiagonal());
  const Eigen::MatrixXd drag =
      Eigen::MatrixXd::Identity(dof, dof) - dt * (s.asDiagonal() * sys.damping * s.asDiagonal());
  Eigen::MatrixXd step(2 * dof, 2 * dof);
  step.topLeftCorner(dof, dof) = Eigen::MatrixXd::Identity(dof, dof) - kick;
  step.topRightCorner(dof, dof) = drag;
  step.bottomLeftCorner(dof, dof) = -kick;
  step.bottomRightCorner(dof, dof) = drag;
  return Eigen::EigenSolver<Eigen::MatrixXd>(step, false).eigenvalues().cwiseAbs().maxCoeff();
}

constexpr double kUnitCircle = 1.0 + 1e-8;  // an undamped mode sits on the unit circle

// The largest step in [below, above] whose spectral radius stays at 1, for a stable `below`.
double true_limit(const Linearised& sys, double below, double above) {
  for (int i = 0; i < 16; ++i) {
    const double mid = 0.5 * (below + above);
    (spectral_radius(sys, mid) <= kUnitCircle ? below : above) = mid;
  }
  return below;
}

// Undamped: 2/ω_max with ω_max² the largest eigenvalue of M^-½ K M^-½.
double undamped_limit(const Linearised& sys) {
  const Eigen::VectorXd s = sys.inverse_mass.cwiseSqrt();
  const Eigen::MatrixXd scaled = s.asDiagonal() * sys.stiffness * s.asDiagonal();
  return 2.0 /
         std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(scaled, Eigen::EigenvaluesOnly)
                       .eigenvalues()
                       .maxCoeff());
}

Particles two_grains(const Material& material) {
  Eigen::Matrix3Xd centres(3, 2);
  centres << 1e-3, 1e-3 + 0.99 * test::kDiameter, 1e-3, 1e-3, 1e-3, 1e-3;
  return Particles::at_rest(centres, material);
}

double damped(double frequency, double ratio) {
  return 2.0 / frequency * (std::sqrt(1.0 + ratio * ratio) - ratio);
}

TEST(PackingTimeStep, IsThePairLimitOfBothModesForAnIsolatedPair) {
  Material material;
  const Particles p = two_grains(material);
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(4e-3);
  const double m = p.mass[0];
  const PairConstants c = pair_constants(material, p.radius[0], p.radius[1], m, m);
  // Normal mode: ω = √(k_n/m*), damping ratio β_n.
  const double normal = damped(std::sqrt(c.normal_stiffness / (0.5 * m)), material.normal_damping);
  EXPECT_NEAR(packing_time_step(material, p, p.position, lengths, {{0, 1}}, false).limit, normal,
              1e-12 * normal);
  // Tangential–rotational mode: 1/m_eff = 7/m, damping ratio β_t·√(m*/m_eff) = β_t·√3.5.
  const double tangential = damped(std::sqrt(7.0 * c.tangential_stiffness / m),
                                   material.tangential_damping * std::sqrt(3.5));
  const PackingTimeStep step = packing_time_step(material, p, p.position, lengths, {{0, 1}}, true);
  EXPECT_NEAR(step.limit, std::min(normal, tangential), 1e-12 * tangential);
  EXPECT_EQ(step.contacts, 1);
  EXPECT_TRUE(std::isinf(packing_time_step(material, p, p.position, lengths, {}, true).limit));
}

struct RandomPacking {
  Particles particles;
  Pairs contacts;
};

// n overlapping grains of diameters 0.8–1.2 D at random in the cube, and their touching pairs.
RandomPacking random_packing(std::mt19937_64& rng, int n, const Eigen::Vector3d& lengths,
                             const Material& material) {
  std::uniform_real_distribution<double> size(0.8, 1.2);
  Eigen::Matrix3Xd centres(3, n);
  Eigen::VectorXd radii(n);
  for (int i = 0; i < n; ++i) {
    centres.col(i) = test::random_point(rng, lengths);
    radii[i] = 0.5 * test::kDiameter * size(rng);
  }
  RandomPacking packing{Particles::at_rest(centres, radii, material), {}};
  const Particles& p = packing.particles;
  for (int g = 0; g < n; ++g) {
    for (int b = g + 1; b < n; ++b) {
      const double gap = test::minimum_image(p.position.col(b) - p.position.col(g), lengths).norm();
      if (gap < p.radius[g] + p.radius[b])
        packing.contacts.emplace_back(g, b);
    }
  }
  return packing;
}

TEST(PackingTimeStep, NeverExceedsTheTrueLimitOfADenseRandomPacking) {
  std::mt19937_64 rng(7);
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(2.6 * test::kDiameter);
  for (const bool friction : {false, true}) {
    for (const double damping : {0.0, 0.2}) {
      Material material;
      material.normal_damping = material.tangential_damping = damping;
      const int n = 24;  // φ ≈ 0.7 of overlapping random grains
      const auto [p, contacts] = random_packing(rng, n, lengths, material);
      ASSERT_GT(contacts.size(), 2u * n);  // Z > 4
      const PackingTimeStep bound =
          packing_time_step(material, p, p.position, lengths, contacts, friction);
      const Linearised sys = assemble(material, p, lengths, contacts, friction);
      EXPECT_LE(spectral_radius(sys, bound.limit), kUnitCircle);
      const double exact = true_limit(sys, bound.limit, 4.0 * bound.limit);
      if (damping == 0.0) {
        EXPECT_NEAR(exact, undamped_limit(sys), 1e-4 * exact);  // the two ways agree
      }
      EXPECT_LE(bound.limit, exact) << "friction " << friction << ", damping " << damping;
      EXPECT_GE(bound.limit, 0.4 * exact) << "friction " << friction << ", damping " << damping;
      EXPECT_GE(bound.contacts, 6);
    }
  }
}

// The work a simulation keeps from one rebuild to the next carries nothing over: a larger damped
// packing, then a smaller undamped one, then the first again give what fresh work gives.
TEST(PackingTimeStep, ReusedWorkGivesWhatFreshWorkGives) {
  std::mt19937_64 rng(11);
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(2.6 * test::kDiameter);
  const Eigen::Vector3d small_lengths = Eigen::Vector3d::Constant(2.0 * test::kDiameter);
  Material damped, undamped;
  damped.normal_damping = damped.tangential_damping = 0.2;
  undamped.normal_damping = undamped.tangential_damping = 0.0;
  const RandomPacking large = random_packing(rng, 24, lengths, damped);
  const RandomPacking small = random_packing(rng, 12, small_lengths, undamped);  // φ ≈ 0.8
  struct Case {
    const Material* material;
    const RandomPacking* packing;
    Eigen::Vector3d lengths;
  };
  PackingTimeStepWork work;
  for (const Case& c : {Case{&damped, &large, lengths}, Case{&undamped, &small, small_lengths},
                        Case{&damped, &large, lengths}}) {
    const Particles& p = c.packing->particles;
    for (const double exact_below : {0.0, std::numeric_limits<double>::infinity()}) {
      const PackingTimeStep fresh = packing_time_step(*c.material, p, p.position, c.lengths,
                                                      c.packing->contacts, true, exact_below);
      const PackingTimeStep reused = packing_time_step(
          *c.material, p, p.position, c.lengths, c.packing->contacts, true, exact_below, work);
      EXPECT_EQ(reused.limit, fresh.limit);
      EXPECT_EQ(reused.grain, fresh.grain);
      EXPECT_EQ(reused.contacts, fresh.contacts);
      EXPECT_TRUE(std::isfinite(fresh.limit));
    }
  }
}

// The touching pairs from the list (the minimum image of each listed pair) are the brute-force
// pairs of the packing, in both forms; the form that fills a vector clears it first.
TEST(TouchingPairs, AreTheBruteForcePairs) {
  std::mt19937_64 rng(5);
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(4.0 * test::kDiameter);
  Particles p = Particles::at_rest(
      test::random_centres(rng, Eigen::VectorXd::Constant(60, 0.5 * test::kDiameter), lengths, 0.9),
      Material{});
  NeighborList list(0.1 * test::kDiameter);
  list.build(p, PeriodicCell(lengths), /*spatial_sort=*/false);
  Pairs brute;
  for (std::int32_t g = 0; g < 60; ++g) {
    for (std::int32_t b = g + 1; b < 60; ++b) {
      if (test::minimum_image(p.position.col(b) - p.position.col(g), lengths).norm() <
          p.radius[g] + p.radius[b]) {
        brute.emplace_back(g, b);
      }
    }
  }
  ASSERT_GT(brute.size(), 30u);
  Pairs listed = touching_pairs(p.position, p.radius, lengths, list);
  std::sort(listed.begin(), listed.end());
  EXPECT_EQ(listed, brute);
  Pairs refilled = {{1, 2}, {3, 4}};
  touching_pairs(p.position, p.radius, lengths, list, refilled);
  std::sort(refilled.begin(), refilled.end());
  EXPECT_EQ(refilled, brute);
}

// The limits of one seeded damped frictional packing, to the bit, as the code before the kept
// work (commit 439c1a2) gave them: the cheap bound, and the exact one (57 contacts, grain 6 with
// 5).
TEST(PackingTimeStep, ASeededPackingGivesTheLimitsOfBefore) {
  std::mt19937_64 rng(11);
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(2.6 * test::kDiameter);
  Material damped;
  damped.normal_damping = damped.tangential_damping = 0.2;
  const auto [p, contacts] = random_packing(rng, 24, lengths, damped);
  ASSERT_EQ(contacts.size(), 57u);
  const PackingTimeStep cheap =
      packing_time_step(damped, p, p.position, lengths, contacts, true, 0.0);
  const PackingTimeStep exact = packing_time_step(damped, p, p.position, lengths, contacts, true);
  EXPECT_EQ(cheap.limit, 0x1.cb1e9c94cc64bp-26);
  EXPECT_EQ(exact.limit, 0x1.ed2011fe7e985p-26);
  EXPECT_EQ(exact.grain, 6);
  EXPECT_EQ(exact.contacts, 5);
}

}  // namespace
}  // namespace jam::core
