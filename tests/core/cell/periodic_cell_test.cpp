// The periodic cell under a diagonal velocity gradient (SPEC §2): true strains, isochoric paths,
// the minimum-side guard.

#include "cell/periodic_cell.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace jam::core {
namespace {

// SPEC §2: ε̇_1 = 1, b = (ε̇_2 − ε̇_3)/(ε̇_1 − ε̇_3), ε̇_3 = −ε̇_1(1+b)/(2−b), ε̇_2 = ε̇_1(2b−1)/(2−b).
Eigen::Vector3d b_path_rate(double e1, double b) {
  return Eigen::Vector3d(e1, e1 * (2.0 * b - 1.0) / (2.0 - b), -e1 * (1.0 + b) / (2.0 - b));
}

TEST(PeriodicCell, BPathRatesAreIsochoricWithTheRequestedB) {
  for (double b : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const Eigen::Vector3d r = b_path_rate(1.0, b);
    EXPECT_NEAR(r.sum(), 0.0, 1e-15) << "b = " << b;
    EXPECT_NEAR((r[1] - r[2]) / (r[0] - r[2]), b, 1e-15);
  }
  // b = 0.5 is the plane-strain path (1, 0, −1).
  EXPECT_NEAR(b_path_rate(1.0, 0.5)[1], 0.0, 1e-15);
  EXPECT_NEAR(b_path_rate(1.0, 0.5)[2], -1.0, 1e-15);
}

TEST(PeriodicCell, IsochoricDeformationKeepsVolumeToRoundOffAndStrainIsRateTimesTime) {
  const Eigen::Vector3d l0(3.1e-3, 2.7e-3, 4.3e-3);
  const double v0 = l0.prod();
  std::vector<Eigen::Vector3d> rates = {Eigen::Vector3d(1.0, 0.0, -1.0)};
  for (double b : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    rates.push_back(b_path_rate(1.0, b));
  }
  const int steps = 100000;
  const double dt = 3.0e-6;  // ε_1 reaches 0.3, the paper's end of shear
  for (const Eigen::Vector3d& rate : rates) {
    PeriodicCell cell(l0);
    cell.set_strain_rate(rate);
    double worst_volume_error = 0.0;
    for (int s = 0; s < steps; ++s) {
      const Eigen::Vector3d before = cell.lengths();
      const Eigen::Vector3d scale = cell.advance(dt, 1.0e-4);
      // The returned factor is L_new/L_old, the factor by which affine positions scale.
      if (s % 9973 == 0) {
        for (int a = 0; a < 3; ++a) {
          ASSERT_NEAR(scale[a], cell.lengths()[a] / before[a], 1e-15);
        }
      }
      worst_volume_error = std::max(worst_volume_error, std::abs(cell.volume() - v0) / v0);
    }
    EXPECT_LT(worst_volume_error, 1e-12) << "rate " << rate.transpose();
    const double time = steps * dt;
    for (int a = 0; a < 3; ++a) {
      // True strain ε = ε̇·t (relative 1e-10: the accumulated round-off of 1e5 additions).
      EXPECT_NEAR(cell.strain()[a], rate[a] * time, 1e-10 * std::abs(rate[a] * time) + 1e-15)
          << "axis " << a;
      // and L = L⁰·exp(−ε): compression positive shortens the axis.
      EXPECT_NEAR(cell.lengths()[a], l0[a] * std::exp(-rate[a] * time), 1e-10 * l0[a]);
    }
    EXPECT_NEAR(cell.volumetric_strain(), 0.0, 1e-12);
    EXPECT_NEAR(cell.strain()[0], 0.3, 1e-10);
    EXPECT_LT(cell.lengths()[0], l0[0]);  // ε̇_1 > 0 compresses axis 1
  }
}

TEST(PeriodicCell, IsotropicCompressionChangesVolumeAsExpOfMinusVolumetricStrain) {
  const Eigen::Vector3d l0(2.0e-3, 2.0e-3, 2.0e-3);
  PeriodicCell cell(l0);
  cell.set_strain_rate(Eigen::Vector3d::Constant(1.0));
  for (int s = 0; s < 1000; ++s) {
    cell.advance(1.0e-4, 1.0e-4);
  }
  // ε_v = 3·0.1; V = V⁰·exp(−ε_v).
  EXPECT_NEAR(cell.volumetric_strain(), 0.3, 1e-12);
  EXPECT_NEAR(cell.volume() / l0.prod(), std::exp(-0.3), 1e-12);
  EXPECT_NEAR(cell.velocity_gradient()[1], -1.0, 0.0);  // ∇v = diag(−ε̇)
  // A cell built from reference lengths and strain is the same cell.
  const PeriodicCell again(l0, cell.strain());
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(again.lengths()[a], cell.lengths()[a]);
  }
}

TEST(PeriodicCell, CellTooSmallNamesTheSideAndLeavesTheCellUnchanged) {
  const double minimum = 1.0e-3;
  for (int axis = 0; axis < 3; ++axis) {
    PeriodicCell cell(Eigen::Vector3d(2.0e-3, 2.1e-3, 2.2e-3));
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();
    rate[axis] = 100.0;  // shortens only this axis: L = L⁰·e^{−100 t}
    cell.set_strain_rate(rate);
    const std::string side{'L', static_cast<char>('1' + axis)};
    int advanced = 0;
    bool thrown = false;
    for (int s = 0; s < 100000 && !thrown; ++s) {
      const Eigen::Vector3d before = cell.lengths();
      const Eigen::Vector3d strain_before = cell.strain();
      try {
        cell.advance(1.0e-4, minimum);
        ++advanced;
      } catch (const CellTooSmall& e) {
        thrown = true;
        const std::string what = e.what();
        EXPECT_NE(what.find(side), std::string::npos) << what;
        // State unchanged by the failed step.
        EXPECT_EQ(cell.lengths(), before);
        EXPECT_EQ(cell.strain(), strain_before);
        EXPECT_GT(cell.lengths()[axis], minimum);
        // The side would have gone to or below the minimum in the refused step.
        EXPECT_LE(before[axis] * std::exp(-100.0 * 1.0e-4), minimum * (1.0 + 1e-12));
      }
    }
    ASSERT_TRUE(thrown) << side;
    // L⁰·e^{−0.01·k} > 1e-3 holds for k up to ln(L⁰/1e-3)/0.01.
    const double l0 = 2.0e-3 + 0.1e-3 * axis;
    EXPECT_EQ(advanced, static_cast<int>(std::floor(std::log(l0 / minimum) / 0.01)));
    try {
      cell.require_sides_above(cell.lengths()[axis]);
      ADD_FAILURE() << "require_sides_above accepted a side equal to the minimum";
    } catch (const CellTooSmall& e) {
      EXPECT_NE(std::string(e.what()).find(side), std::string::npos) << e.what();
    }
  }
}

TEST(PeriodicCell, WrapMapsIntoTheHalfOpenCell) {
  const PeriodicCell cell(Eigen::Vector3d(1.0, 2.0, 3.0));
  EXPECT_DOUBLE_EQ(cell.wrap(1.25, 0), 0.25);
  EXPECT_DOUBLE_EQ(cell.wrap(-0.25, 0), 0.75);
  EXPECT_DOUBLE_EQ(cell.wrap(-4.5, 1), 1.5);
  // Just below an integer multiple: the result must stay below L, never equal it.
  const double x = -1e-18;
  const double w = cell.wrap(x, 2);
  EXPECT_GE(w, 0.0);
  EXPECT_LT(w, 3.0);
  EXPECT_THROW(PeriodicCell(Eigen::Vector3d(1.0, 0.0, 1.0)), std::invalid_argument);
}

}  // namespace
}  // namespace jam::core
