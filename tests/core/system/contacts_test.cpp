// Simulation::contacts: the contacts of a state with the forces of its next evaluation, as the
// exports write them. They must sum to the stress and the net forces step_observed finds, obey
// the law's geometry (normal along the branch, tangential across it, within the Coulomb cap),
// match a brute-force search of touching pairs, and leave the simulation unchanged.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

// A jittered, overlapped cubic lattice sheared isochorically at low friction for a while, so
// that springs are loaded and some contacts slide.
Simulation sheared_lattice(double friction) {
  const Eigen::Vector3i n(4, 4, 4);
  const double overlap = 2e-3 * D;
  Eigen::Matrix3Xd c = test::simple_cubic_centres(n, Eigen::Vector3d::Constant(D - overlap));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e-3 * D, 1e-3 * D);
  for (Eigen::Index i = 0; i < c.cols(); ++i) {
    c.col(i) += Eigen::Vector3d(u(rng), u(rng), u(rng));
  }
  Material material;
  material.friction = friction;
  Simulation sim(Particles::at_rest(c, material), PeriodicCell(n.cast<double>() * (D - overlap)),
                 material);
  sim.set_strain_rate(Eigen::Vector3d(200.0, 0.0, -200.0));
  sim.run(400);
  return sim;
}

Eigen::Matrix3d love_stress(const std::vector<ContactRecord>& contacts, double volume) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const ContactRecord& c : contacts) {
    sum += (c.normal_force + c.tangential_force) * c.branch.transpose();
  }
  return sum / volume;
}

TEST(Contacts, SumToTheStressAndTheNetForcesOfTheNextStep) {
  Simulation sim = sheared_lattice(0.05);
  const State before = sim.save();
  const std::vector<ContactRecord> contacts = sim.contacts();
  const State after = sim.save();
  // Unchanged: the springs and the grains are those of before.
  EXPECT_EQ(after.step, before.step);
  EXPECT_EQ(after.neighbors.tangential_spring, before.neighbors.tangential_spring);
  EXPECT_EQ(after.position, before.position);

  const Observation o = sim.step_observed();
  ASSERT_EQ(static_cast<std::int64_t>(contacts.size()), o.contacts);
  const Eigen::Matrix3d stress = love_stress(contacts, o.volume);
  EXPECT_LE((stress - o.stress).norm(), 1e-13 * o.stress.norm());
  EXPECT_GT(o.stress.trace(), 0.0);

  // Each grain's net force is the sum over its contacts: +f on b, −f on g.
  Eigen::Matrix3Xd net = Eigen::Matrix3Xd::Zero(3, sim.particles().size());
  for (const ContactRecord& c : contacts) {
    const Eigen::Vector3d f = c.normal_force + c.tangential_force;
    net.col(c.second) += f;
    net.col(c.first) -= f;
  }
  const double scale = o.mean_contact_force;
  EXPECT_LE((net - sim.particles().force).cwiseAbs().maxCoeff(), 1e-12 * scale);
}

TEST(Contacts, NormalAlongTheBranchTangentialAcrossItWithinTheCoulombCap) {
  const double friction = 0.05;
  Simulation sim = sheared_lattice(friction);
  const std::vector<ContactRecord> contacts = sim.contacts();
  ASSERT_FALSE(contacts.empty());
  int sliding = 0, sticking_with_force = 0;
  for (const ContactRecord& c : contacts) {
    const Eigen::Vector3d n = c.branch.normalized();
    const double fn = c.normal_force.dot(n);
    EXPECT_GT(c.overlap, 0.0);
    EXPECT_NEAR(c.overlap, D - c.branch.norm(), 1e-15 * D);
    EXPECT_LE(c.normal_force.cross(n).norm(), 1e-12 * c.normal_force.norm());
    EXPECT_LE(std::abs(c.tangential_force.dot(n)), 1e-12 * c.normal_force.norm());
    EXPECT_LE(c.tangential_force.norm(), friction * fn * (1.0 + 1e-12));
    if (c.sliding) {
      ++sliding;
      EXPECT_NEAR(c.tangential_force.norm(), friction * fn, 1e-12 * fn);
    } else if (c.tangential_force.norm() > 0.0) {
      ++sticking_with_force;
      EXPECT_LT(c.tangential_force.norm(), friction * fn);
    }
  }
  EXPECT_GT(sliding, 0);
  EXPECT_GT(sticking_with_force, 0);
}

TEST(Contacts, ArePreciselyTheTouchingPairsOfABruteForceSearch) {
  Simulation sim = sheared_lattice(0.5);
  const std::vector<ContactRecord> contacts = sim.contacts();
  const Particles& p = sim.particles();
  std::set<test::IdPair> found;
  for (const ContactRecord& c : contacts) {
    found.insert(test::id_pair(p.id[static_cast<std::size_t>(c.first)],
                               p.id[static_cast<std::size_t>(c.second)]));
    const Eigen::Vector3d r = test::minimum_image(
        p.position.col(c.second) - p.position.col(c.first), sim.cell().lengths());
    EXPECT_LE((r - c.branch).norm(), 1e-15 * D);
  }
  EXPECT_EQ(found.size(), contacts.size());
  EXPECT_EQ(found, test::brute_force_pairs(p, sim.cell().lengths(), 0.0));
}

TEST(Contacts, WithoutFrictionHaveNoTangentialForceAndNeverSlide) {
  Simulation sim = sheared_lattice(0.0);
  for (const ContactRecord& c : sim.contacts()) {
    EXPECT_EQ(c.tangential_force, Eigen::Vector3d::Zero());
    EXPECT_FALSE(c.sliding);
  }
}

}  // namespace
}  // namespace jam::core
