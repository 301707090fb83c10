// The fabric of contact normals and its deviatoric invariant: closed forms for parallel, planar
// and isotropic normals, rattlers left out, and lattices through Simulation::step_observed.

#include "observe/fabric.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "observe/coordination.hpp"
#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

using Contacts = std::vector<std::pair<std::int32_t, std::int32_t>>;

TEST(Fabric, ParallelPlanarAndCubicNormalsGiveFifteenHalvesFifteenQuartersAndZero) {
  const std::vector<char> all(4, 1);
  const Contacts pairs = {{0, 1}, {1, 2}, {2, 3}, {0, 3}};
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  // Signs of a normal do not matter: n·nᵀ.
  EXPECT_NEAR(fabric_anisotropy(contact_fabric(pairs, {x, -x, x, x}, all)), 7.5, 1e-14);
  EXPECT_NEAR(fabric_anisotropy(contact_fabric(pairs, {x, y, -x, -y}, all)), 3.75, 1e-14);
  const Contacts three = {{0, 1}, {1, 2}, {2, 3}};
  const Eigen::Matrix3d cubic = contact_fabric(three, {x, y, z}, all);
  EXPECT_NEAR((cubic - Eigen::Matrix3d::Identity() / 3.0).norm(), 0.0, 1e-15);
  EXPECT_NEAR(fabric_anisotropy(cubic), 0.0, 1e-14);
  // Planar at 45° in the x–y plane is as anisotropic as along the axes.
  const Eigen::Vector3d d1 = (x + y).normalized(), d2 = (x - y).normalized();
  EXPECT_NEAR(fabric_anisotropy(contact_fabric(pairs, {d1, d2, d1, d2}, all)), 3.75, 1e-13);
}

TEST(Fabric, ContactsOfARattlerAreLeftOutAndNoneLeftGivesZero) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  const Contacts pairs = {{0, 1}, {1, 2}, {2, 3}};
  std::vector<char> load_bearing = {1, 1, 1, 0};  // grain 3 a rattler: its contact along y out
  const Eigen::Matrix3d f = contact_fabric(pairs, {x, x, y}, load_bearing);
  EXPECT_NEAR(f(0, 0), 1.0, 1e-15);
  EXPECT_NEAR(f(1, 1), 0.0, 1e-15);
  EXPECT_NEAR(fabric_anisotropy(f), 7.5, 1e-14);
  const std::vector<char> none(4, 0);
  EXPECT_EQ(contact_fabric(pairs, {x, x, y}, none), Eigen::Matrix3d::Zero());
  EXPECT_EQ(fabric_anisotropy(Eigen::Matrix3d::Zero()), 0.0);
}

TEST(Fabric, CoordinationMarksTheLoadBearingGrains) {
  // A tetrahedron of 4 mutual contacts is not load-bearing at 4 (3 each); with a fifth grain
  // touching all four, those four have 4 and the fifth 4: every grain is kept.
  Contacts pairs = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  std::vector<char> kept;
  coordination(5, pairs, 4, &kept);
  EXPECT_EQ(kept, std::vector<char>(5, 0));
  for (std::int32_t g = 0; g < 4; ++g) {
    pairs.emplace_back(g, 4);
  }
  const Coordination c = coordination(5, pairs, 4, &kept);
  EXPECT_EQ(kept, std::vector<char>(5, 1));
  EXPECT_EQ(c.non_rattlers, 5);
}

// A simple cubic lattice with overlap δ_k along axis k (a negative δ is a gap).
Observation observe_lattice(const Eigen::Vector3d& overlap) {
  const double D = test::kDiameter;
  const Eigen::Vector3i n(4, 4, 4);
  const Eigen::Vector3d spacing = Eigen::Vector3d::Constant(D) - overlap;
  Simulation sim(Particles::at_rest(test::simple_cubic_centres(n, spacing), Material{}),
                 PeriodicCell(n.cast<double>().cwiseProduct(spacing)), Material{});
  return sim.step_observed();
}

TEST(Fabric, LatticesThroughTheEngine) {
  const double d = 1e-3 * test::kDiameter;
  // Contacts along all three axes: isotropic.
  EXPECT_NEAR(observe_lattice(Eigen::Vector3d(d, 2 * d, d)).fabric_anisotropy, 0.0, 1e-12);
  // Along x and y only (a gap along z): 4 contacts each, every grain load-bearing, planar.
  EXPECT_NEAR(observe_lattice(Eigen::Vector3d(d, d, -d)).fabric_anisotropy, 3.75, 1e-12);
  // Along x only: 2 contacts each, every grain a rattler, no load-bearing fabric.
  const Observation chains = observe_lattice(Eigen::Vector3d(d, -d, -d));
  EXPECT_EQ(chains.contacts, 64);
  EXPECT_EQ(chains.fabric_anisotropy, 0.0);
}

}  // namespace
}  // namespace jam::core
