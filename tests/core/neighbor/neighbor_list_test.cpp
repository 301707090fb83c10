// The Verlet list against a second, brute-force O(N²) minimum-image search, and its rebuild
// criterion against the contacts that actually form under random moves and cell deformation.

#include "neighbor/neighbor_list.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "cell/periodic_cell.hpp"
#include "support/configurations.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;
const Material kMaterial;

Particles random_grains(std::mt19937_64& rng, int n, const Eigen::Vector3d& lengths,
                        double polydispersity) {
  std::uniform_real_distribution<double> size(1.0 - polydispersity, 1.0 + polydispersity);
  Eigen::VectorXd radii(n);
  for (int i = 0; i < n; ++i) {
    radii[i] = 0.5 * D * size(rng);
  }
  Eigen::Matrix3Xd centres(3, n);
  for (int i = 0; i < n; ++i) {
    centres.col(i) = test::random_point(rng, lengths);
  }
  return Particles::at_rest(centres, radii, kMaterial);
}

// Every listed pair's image code must give the minimum-image branch vector.
void expect_images_are_minimum(const NeighborList& list, const Particles& p,
                               const Eigen::Vector3d& lengths) {
  const auto offsets = image_offsets(lengths);
  for (std::size_t i = 0; i + 1 < list.row_start().size(); ++i) {
    for (std::int32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const auto j = list.partner()[static_cast<std::size_t>(k)];
      ASSERT_GT(j, static_cast<std::int32_t>(i));  // half list, i < j
      const Eigen::Vector3d r = p.position.col(j) - p.position.col(static_cast<Eigen::Index>(i)) +
                                offsets[list.image()[static_cast<std::size_t>(k)]];
      const Eigen::Vector3d expected = test::minimum_image(
          p.position.col(j) - p.position.col(static_cast<Eigen::Index>(i)), lengths);
      ASSERT_LT((r - expected).norm(), 1e-12 * D) << "pair " << i << "-" << j;
    }
  }
}

void expect_same_pairs_as_brute_force(const NeighborList& list, const Particles& p,
                                      const PeriodicCell& cell, const char* what) {
  const std::set<test::IdPair> listed = test::listed_pairs(list, p);
  const std::set<test::IdPair> brute = test::brute_force_pairs(p, cell.lengths(), list.skin());
  EXPECT_EQ(static_cast<std::size_t>(list.pair_count()), listed.size()) << what << ": duplicates";
  std::vector<test::IdPair> missing, extra;
  std::set_difference(brute.begin(), brute.end(), listed.begin(), listed.end(),
                      std::back_inserter(missing));
  std::set_difference(listed.begin(), listed.end(), brute.begin(), brute.end(),
                      std::back_inserter(extra));
  EXPECT_TRUE(missing.empty()) << what << ": " << missing.size() << " pairs missing, e.g. "
                               << (missing.empty() ? -1 : missing[0].first) << "-"
                               << (missing.empty() ? -1 : missing[0].second);
  EXPECT_TRUE(extra.empty()) << what << ": " << extra.size() << " pairs too many";
  EXPECT_GT(brute.size(), 0u) << what;
  expect_images_are_minimum(list, p, cell.lengths());
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      ASSERT_GE(p.position(a, i), 0.0);
      ASSERT_LT(p.position(a, i), cell.lengths()[a]);
    }
  }
}

TEST(NeighborList, FindsExactlyTheBruteForcePairsOnRandomConfigurations) {
  struct Case {
    const char* name;
    int n;
    Eigen::Vector3d lengths;
    double polydispersity;
    double skin;
  };
  const std::vector<Case> cases = {
      {"monodisperse cube", 300, Eigen::Vector3d::Constant(7.3 * D), 0.0, 0.05 * D},
      {"monodisperse cuboid, wide skin", 300, Eigen::Vector3d(5.1 * D, 7.7 * D, 9.4 * D), 0.0,
       0.4 * D},
      {"polydisperse ±40%", 300, Eigen::Vector3d::Constant(7.3 * D), 0.4, 0.1 * D},
      // 2–3 bins per side: each bin's stencil wraps onto the same bins.
      {"small box, 2 bins", 40, Eigen::Vector3d::Constant(2.5 * 1.05 * D), 0.0, 0.05 * D},
      {"small box, 2×3×3 bins", 60, Eigen::Vector3d(2.2 * 1.1 * D, 3.3 * 1.1 * D, 3.9 * 1.1 * D),
       0.0, 0.1 * D},
  };
  for (const Case& c : cases) {
    for (std::uint64_t seed : {11u, 12u, 13u}) {
      std::mt19937_64 rng(seed);
      Particles p = random_grains(rng, c.n, c.lengths, c.polydispersity);
      const PeriodicCell cell(c.lengths);
      for (bool sort : {false, true}) {
        Particles q = p;
        NeighborList list(c.skin);
        list.build(q, cell, sort);
        EXPECT_EQ(list.build_count(), 1);
        expect_same_pairs_as_brute_force(list, q, cell, c.name);
        if (sort) {
          // Sorting permutes the grains but keeps every grain's data together.
          const auto index = test::index_by_id(q);
          for (Eigen::Index i = 0; i < p.size(); ++i) {
            const Eigen::Index k = index.at(p.id[static_cast<std::size_t>(i)]);
            ASSERT_EQ(q.position.col(k), p.position.col(i));
            ASSERT_EQ(q.radius[k], p.radius[i]);
            ASSERT_EQ(q.inverse_mass[k], p.inverse_mass[i]);
          }
        }
      }
    }
  }
}

TEST(NeighborList, RebuildsAfterAffineDeformationAndRandomDisplacementsStayExact) {
  for (std::uint64_t seed : {21u, 22u}) {
    std::mt19937_64 rng(seed);
    const Eigen::Vector3d l0(7.0 * D, 7.5 * D, 8.0 * D);
    PeriodicCell cell(l0);
    Particles p = random_grains(rng, 300, l0, seed == 22u ? 0.3 : 0.0);
    NeighborList list(0.1 * D);
    list.build(p, cell, true);
    std::normal_distribution<double> kick(0.0, 0.2 * D);
    // Compression along x, extension along z (and the reverse), large enough to move grains
    // across the periodic faces and to change the bin counts.
    const std::vector<Eigen::Vector3d> rates = {Eigen::Vector3d(2.0, 0.0, -1.5),
                                                Eigen::Vector3d(-1.0, 1.0, 0.5)};
    for (int round = 0; round < 8; ++round) {
      cell.set_strain_rate(rates[static_cast<std::size_t>(round % 2)]);
      const Eigen::Vector3d scale = cell.advance(0.05, list.minimum_side());
      for (Eigen::Index i = 0; i < p.size(); ++i) {
        p.position.col(i) = scale.cwiseProduct(p.position.col(i)) +
                            Eigen::Vector3d(kick(rng), kick(rng), kick(rng));
      }
      list.build(p, cell, true);
      expect_same_pairs_as_brute_force(list, p, cell, "after deformation");
    }
    EXPECT_EQ(list.build_count(), 9);
  }
}

// Random walks and drifts, cell deformation, and the list's rebuild criterion: whenever the list
// says no rebuild is due, every pair in contact must be listed (with the right image).
TEST(NeighborList, NeedsRebuildNeverMissesANewContact) {
  for (std::uint64_t seed : {31u, 32u}) {
    std::mt19937_64 rng(seed);
    const Eigen::Vector3d l0 = Eigen::Vector3d::Constant(7.3 * D);
    PeriodicCell cell(l0);
    Particles p = random_grains(rng, 300, l0, seed == 32u ? 0.3 : 0.0);
    NeighborList list(0.05 * D);
    list.build(p, cell, true);
    std::normal_distribution<double> gauss(0.0, 1.0);
    Eigen::Matrix3Xd drift(3, p.size());
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      drift.col(i) = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * 2.0e-3 * D;
    }
    int kept = 0, rebuilt = 0, checked_contacts = 0;
    const double dt = 1.0e-3;
    for (int move = 0; move < 600; ++move) {
      if (move % 150 == 0) {
        const double sign = (move / 150) % 2 == 0 ? 1.0 : -1.0;
        cell.set_strain_rate(sign * Eigen::Vector3d(3.0, -1.0, -2.0));
      }
      const Eigen::Vector3d scale = cell.advance(dt, list.minimum_side());
      double largest = 0.0;
      for (Eigen::Index i = 0; i < p.size(); ++i) {
        const Eigen::Vector3d u =
            drift.col(i) + Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)) * 1.0e-3 * D;
        p.position.col(i) = scale.cwiseProduct(p.position.col(i)) + u;
        largest = std::max(largest, u.norm());
      }
      list.advance_bound(largest, scale);
      if (list.needs_rebuild(p, cell)) {
        list.build(p, cell, true);
        ++rebuilt;
        continue;
      }
      ++kept;
      const auto offsets = image_offsets(cell.lengths());
      const std::set<test::IdPair> listed = test::listed_pairs(list, p);
      const std::set<test::IdPair> touching = test::brute_force_pairs(p, cell.lengths(), 0.0);
      for (const test::IdPair& pair : touching) {
        ASSERT_TRUE(listed.count(pair)) << "move " << move << ": contact " << pair.first << "-"
                                        << pair.second << " formed but no rebuild was asked";
      }
      checked_contacts += static_cast<int>(touching.size());
      // The listed image of each pair is still its minimum image.
      for (std::size_t i = 0; i + 1 < list.row_start().size(); ++i) {
        for (std::int32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
          const auto j = list.partner()[static_cast<std::size_t>(k)];
          const Eigen::Vector3d d =
              p.position.col(j) - p.position.col(static_cast<Eigen::Index>(i));
          const Eigen::Vector3d r = d + offsets[list.image()[static_cast<std::size_t>(k)]];
          ASSERT_LT((r - test::minimum_image(d, cell.lengths())).norm(), 1e-12 * D);
        }
      }
    }
    // Both answers occurred often: the test exercised the criterion, not just rebuilds.
    EXPECT_GT(kept, 100);
    EXPECT_GT(rebuilt, 10);
    EXPECT_GT(checked_contacts, 1000);
  }
}

// Two grains on a line along x from x0 [m], their surfaces 1.001 skins apart (just outside the
// list range), listed in a cube of side 6 D.
struct PairOutsideTheList {
  PeriodicCell cell;
  Particles particles;
  NeighborList list;
};

PairOutsideTheList pair_outside_the_list(double x0, double skin) {
  Eigen::Matrix3Xd c(3, 2);
  c.col(0) = Eigen::Vector3d(x0, 3.0 * D, 3.0 * D);
  c.col(1) = c.col(0) + Eigen::Vector3d(D + 1.001 * skin, 0.0, 0.0);
  PairOutsideTheList pair{PeriodicCell(Eigen::Vector3d::Constant(6.0 * D)),
                          Particles::at_rest(c, kMaterial), NeighborList(skin)};
  pair.list.build(pair.particles, pair.cell, true);
  return pair;
}

TEST(NeighborList, AnApproachingPairTriggersARebuildBeforeContact) {
  const double skin = 0.05 * D;
  auto [cell, p, list] = pair_outside_the_list(2.0 * D, skin);
  ASSERT_EQ(list.pair_count(), 0);
  const auto index = test::index_by_id(p);
  const double step = 1.0e-3 * skin;
  bool asked = false;
  for (int s = 0; s < 2000 && !asked; ++s) {
    p.position(0, index.at(0)) += step;
    p.position(0, index.at(1)) -= step;
    list.advance_bound(step, Eigen::Vector3d::Ones());
    asked = list.needs_rebuild(p, cell);
    const double gap = (p.position.col(index.at(1)) - p.position.col(index.at(0))).norm() - D;
    ASSERT_TRUE(asked || gap > 0.0) << "contact at step " << s << " without a rebuild";
  }
  EXPECT_TRUE(asked);
}

// The same pair at rest, brought together only by compressing the cell along x.
TEST(NeighborList, AnAffineCompressionTriggersARebuildBeforeContact) {
  auto [cell, p, list] = pair_outside_the_list(1.0 * D, 0.05 * D);
  ASSERT_EQ(list.pair_count(), 0);
  cell.set_strain_rate(Eigen::Vector3d(1.0, 0.0, 0.0));
  bool asked = false;
  for (int s = 0; s < 100000 && !asked; ++s) {
    const Eigen::Vector3d scale = cell.advance(1.0e-6, list.minimum_side());
    for (Eigen::Index i = 0; i < 2; ++i) {
      p.position.col(i) = scale.cwiseProduct(p.position.col(i));
    }
    list.advance_bound(0.0, scale);
    asked = list.needs_rebuild(p, cell);
    const double gap =
        test::minimum_image(p.position.col(1) - p.position.col(0), cell.lengths()).norm() - D;
    ASSERT_TRUE(asked || gap > 0.0) << "contact at step " << s << " without a rebuild";
  }
  EXPECT_TRUE(asked);
}

TEST(NeighborList, BuildRejectsNonFinitePositionsAndTooSmallCells) {
  Eigen::Matrix3Xd c(3, 2);
  c << 1e-4, 2e-4, 1e-4, 2e-4, 1e-4, 2e-4;
  Particles p = Particles::at_rest(c, kMaterial);
  NeighborList list(0.05 * D);
  // minimum side = 2·(2R + skin) = 2.1 D.
  EXPECT_THROW(list.build(p, PeriodicCell(Eigen::Vector3d(2.0 * D, 5 * D, 5 * D)), true),
               CellTooSmall);
  EXPECT_NEAR(list.minimum_side(), 2.1 * D, 1e-12 * D);
  EXPECT_NO_THROW(list.build(p, PeriodicCell(Eigen::Vector3d(2.2 * D, 5 * D, 5 * D)), true));
  p.position(1, 0) = std::nan("");
  EXPECT_THROW(list.build(p, PeriodicCell(Eigen::Vector3d::Constant(5 * D)), true),
               std::runtime_error);
}

}  // namespace
}  // namespace jam::core
