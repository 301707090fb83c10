// The tangential spring of each contact is carried through neighbour-list rebuilds, even when the
// spatial sort renumbers the grains and a pair's order flips (the spring is then negated), and a
// contact that opens forgets its history (SPEC §1).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "contact/force_loop.hpp"
#include "contact/scene.hpp"
#include "neighbor/neighbor_list.hpp"
#include "support/configurations.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

// Spring of each listed pair, oriented as the force on the grain with the smaller id.
std::map<test::IdPair, Eigen::Vector3d> springs_by_id(const NeighborList& list, const Particles& p,
                                                      int* swapped_rows) {
  std::map<test::IdPair, Eigen::Vector3d> out;
  for (std::size_t i = 0; i + 1 < list.row_start().size(); ++i) {
    for (std::int32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const std::int64_t a = p.id[i];
      const std::int64_t b =
          p.id[static_cast<std::size_t>(list.partner()[static_cast<std::size_t>(k)])];
      const Eigen::Vector3d s = list.tangential_spring().col(k);
      if (a > b && swapped_rows != nullptr && !s.isZero(0.0)) {
        ++*swapped_rows;
      }
      out[test::id_pair(a, b)] = a < b ? s : Eigen::Vector3d(-s);
    }
  }
  return out;
}

struct Bench {
  Material material;
  PeriodicCell cell;
  PairConstants constants;
  double dt = 2.0e-8;
  void forces(Particles& p, NeighborList& list, ContactSums* sums = nullptr) const {
    compute_contact_forces(Scene::of(material, p), ForceLoopInput{cell, material, constants, dt}, p,
                           list, sums);
  }
};

Bench paper_bench(const Eigen::Vector3d& lengths) {
  Bench b{Material{}, PeriodicCell(lengths), PairConstants{}};
  const double m = b.material.grain_mass(D);
  b.constants = pair_constants(b.material, 0.5 * D, 0.5 * D, m, m);
  return b;
}

TEST(ContactHistory, SpringsSurviveRebuildsThatRenumberGrainsAndForcesByIdAreUnchanged) {
  std::mt19937_64 rng(41);
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(6.5 * D);
  const int n = 200;
  // Random order in space, overlaps up to 6% of D.
  Particles p = Particles::at_rest(
      test::random_centres(rng, Eigen::VectorXd::Constant(n, 0.5 * D), lengths, 0.94), Material{});
  const Bench bench = paper_bench(lengths);
  NeighborList list(0.1 * D);
  list.build(p, bench.cell, /*spatial_sort=*/false);

  // A known spring on every contact: tangent to the contact, 10% of μ·f_n (the slider stays
  // inactive), in a direction that depends on the ids.
  const auto offsets = image_offsets(lengths);
  int contacts = 0;
  for (std::size_t i = 0; i + 1 < list.row_start().size(); ++i) {
    for (std::int32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const auto j = list.partner()[static_cast<std::size_t>(k)];
      const Eigen::Vector3d r = p.position.col(j) - p.position.col(static_cast<Eigen::Index>(i)) +
                                offsets[list.image()[static_cast<std::size_t>(k)]];
      const double overlap = D - r.norm();
      if (overlap <= 0.0) {
        continue;
      }
      ++contacts;
      const Eigen::Vector3d nrm = r.normalized();
      const double angle =
          0.37 * static_cast<double>(p.id[i] + 3 * p.id[static_cast<std::size_t>(j)]);
      Eigen::Vector3d t = nrm.cross(Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.3));
      t.normalize();
      list.tangential_spring().col(k) =
          0.1 * bench.material.friction * bench.constants.normal_stiffness * overlap * t;
    }
  }
  ASSERT_GT(contacts, 50);

  // At rest and without strain, the tangential force of a contact is its spring.
  bench.forces(p, list);
  const test::ForcesById before = test::forces_by_id(p);
  const auto springs_before = springs_by_id(list, p, nullptr);

  // Rebuild with the spatial sort: grains are renumbered, some pairs flip order.
  const std::vector<std::int64_t> ids_before = p.id;
  list.build(p, bench.cell, /*spatial_sort=*/true);
  int moved = 0;
  for (std::size_t i = 0; i < p.id.size(); ++i) {
    moved += p.id[i] != ids_before[i] ? 1 : 0;
  }
  EXPECT_GT(moved, n / 2) << "the sort did not renumber the grains";
  int swapped = 0;
  const auto springs_after = springs_by_id(list, p, &swapped);
  EXPECT_GT(swapped, 10) << "no pair flipped order: the negation is not tested";
  int carried = 0;
  for (const auto& [pair, s] : springs_before) {
    if (s.isZero(0.0)) {
      continue;
    }
    ASSERT_TRUE(springs_after.count(pair));
    EXPECT_EQ(springs_after.at(pair), s) << pair.first << "-" << pair.second;  // exact carry
    ++carried;
  }
  EXPECT_EQ(carried, contacts);

  // The physical statement: every grain feels the same force and torque as before.
  bench.forces(p, list);
  const test::ForcesById after = test::forces_by_id(p);
  for (const auto& [id, f] : before.force) {
    EXPECT_LT((after.force.at(id) - f).norm(), 1e-12 * std::max(f.norm(), 1e-3)) << "id " << id;
    const Eigen::Vector3d& t = before.torque.at(id);
    EXPECT_LT((after.torque.at(id) - t).norm(), 1e-12 * std::max(t.norm(), 1e-3 * D))
        << "id " << id;
  }

  // A slightly perturbed configuration, rebuilt again: the carried springs are still exact, and
  // after the force evaluation they have only been turned into the new tangent planes.
  std::normal_distribution<double> jitter(0.0, 1.0e-6 * D);
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    p.position.col(i) += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  }
  const auto springs_again = springs_by_id(list, p, nullptr);
  list.build(p, bench.cell, true);
  const auto springs_rebuilt = springs_by_id(list, p, nullptr);
  for (const auto& [pair, s] : springs_again) {
    if (!s.isZero(0.0)) {
      EXPECT_EQ(springs_rebuilt.at(pair), s);
    }
  }
  bench.forces(p, list);
  const auto springs_turned = springs_by_id(list, p, nullptr);
  for (const auto& [pair, s] : springs_again) {
    if (!s.isZero(0.0)) {
      EXPECT_NEAR(springs_turned.at(pair).norm(), s.norm(), 1e-13 * s.norm());
      EXPECT_LT((springs_turned.at(pair) - s).norm(), 1e-4 * s.norm());
    }
  }
  const test::ForcesById perturbed = test::forces_by_id(p);
  for (const auto& [id, f] : before.force) {
    // Jitter of 1e-6 D against overlaps of order 1e-2 D.
    EXPECT_LT((perturbed.force.at(id) - f).norm(), 1e-3 * std::max(f.norm(), 1e-3)) << "id " << id;
  }
}

TEST(ContactHistory, AContactThatOpensLosesItsHistory) {
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(5.0 * D);
  const Bench bench = paper_bench(lengths);
  Eigen::Matrix3Xd c(3, 2);
  c.col(0) = Eigen::Vector3d(2.0 * D, 2.5 * D, 2.5 * D);
  c.col(1) = c.col(0) + Eigen::Vector3d(0.99 * D, 0.0, 0.0);
  Particles p = Particles::at_rest(c, bench.material);
  NeighborList list(0.1 * D);
  list.build(p, bench.cell, true);
  ASSERT_EQ(list.pair_count(), 1);
  const double fn = bench.constants.normal_stiffness * 0.01 * D;
  const Eigen::Vector3d spring(0.0, 0.2 * bench.material.friction * fn, 0.0);
  list.tangential_spring().col(0) = spring;

  bench.forces(p, list);
  EXPECT_EQ(list.tangential_spring().col(0), spring);  // closed contact at rest: unchanged
  EXPECT_NEAR(p.force.col(0).y(), spring.y(), 1e-15);  // the spring acts on the first grain

  // Open the contact (gap 5% of D, inside the 10% skin: the pair stays listed).
  p.position(0, 1) = p.position(0, 0) + 1.05 * D;
  EXPECT_FALSE(list.needs_rebuild(p, bench.cell));
  bench.forces(p, list);
  EXPECT_EQ(list.pair_count(), 1);
  EXPECT_TRUE(list.tangential_spring().col(0).isZero(0.0));
  EXPECT_TRUE(p.force.isZero(0.0));

  // Closing it again starts from an empty spring: no tangential force at rest.
  p.position(0, 1) = p.position(0, 0) + 0.99 * D;
  bench.forces(p, list);
  EXPECT_TRUE(list.tangential_spring().col(0).isZero(0.0));
  EXPECT_NEAR(p.force.col(0).norm(), fn, 1e-12 * fn);  // normal force only
  EXPECT_NEAR(p.force(1, 0), 0.0, 0.0);
  EXPECT_NEAR(p.torque.col(0).norm(), 0.0, 0.0);

  // A rebuild does not resurrect the forgotten spring either.
  list.build(p, bench.cell, true);
  EXPECT_TRUE(list.tangential_spring().col(0).isZero(0.0));
}

}  // namespace
}  // namespace jam::core
