// The coincident-grain search against a brute-force O(N²) minimum-image search: random centres
// with pairs planted at one place, across the cell's faces and just beyond the distance.

#include "neighbor/coincident_grains.hpp"

#include <gtest/gtest.h>

#include <random>

namespace jam::core {
namespace {

std::optional<std::pair<Eigen::Index, Eigen::Index>> brute_force(const Eigen::Matrix3Xd& x,
                                                                 const Eigen::Vector3d& lengths,
                                                                 double distance) {
  for (Eigen::Index i = 0; i < x.cols(); ++i) {
    for (Eigen::Index j = i + 1; j < x.cols(); ++j) {
      Eigen::Vector3d branch = x.col(j) - x.col(i);
      for (int a = 0; a < 3; ++a) {
        branch[a] -= lengths[a] * std::round(branch[a] / lengths[a]);
      }
      if (branch.norm() < distance) {
        return std::make_pair(i, j);
      }
    }
  }
  return std::nullopt;
}

TEST(CoincidentGrains, AgreesWithEveryPairSearchedByBruteForce) {
  std::mt19937_64 rng(11);
  const Eigen::Vector3d lengths(1e-3, 1.3e-3, 0.8e-3);
  const double distance = 1e-10;
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 1 + trial * 7;
    Eigen::Matrix3Xd x(3, n);
    std::uniform_real_distribution<double> unit(-0.2, 1.2);  // some outside the cell
    for (int i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        x(a, i) = unit(rng) * lengths[a];
      }
    }
    if (n > 3 && trial % 4 != 0) {
      std::uniform_int_distribution<int> pick(0, n - 1);
      const int i = pick(rng);
      const int j = pick(rng);
      if (i != j) {
        x.col(j) = x.col(i);
        if (trial % 4 == 2) {  // the same place seen through a face: one image away
          x(0, j) += lengths[0];
        }
        if (trial % 4 == 3) {  // just beyond the distance: not coincident
          x(1, j) += 2.0 * distance;
        }
      }
    }
    EXPECT_EQ(coincident_grains(x, lengths, distance), brute_force(x, lengths, distance))
        << "trial " << trial;
  }
}

TEST(CoincidentGrains, NamesTheFirstPairAndNoneInAPackingApart) {
  Eigen::Matrix3Xd x(3, 4);
  x << 0.1, 0.5, 0.9, 0.5,  //
      0.1, 0.5, 0.9, 0.5,   //
      0.1, 0.5, 0.9, 0.5;
  const Eigen::Vector3d lengths = Eigen::Vector3d::Ones();
  const auto pair = coincident_grains(x, lengths, 1e-6);
  ASSERT_TRUE(pair);
  EXPECT_EQ(*pair, std::make_pair(Eigen::Index{1}, Eigen::Index{3}));
  x(2, 3) = 0.6;
  EXPECT_FALSE(coincident_grains(x, lengths, 1e-6));
  EXPECT_FALSE(coincident_grains(x.leftCols(1), lengths, 1e-6));
}

}  // namespace
}  // namespace jam::core
