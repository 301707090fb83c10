// The end-state detector of the shear stage on synthetic series.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "protocol/steadiness.hpp"

using jam::core::Steadiness;
using jam::core::steadiness;
using jam::core::window_statistics;

namespace {

// 50 samples over a window of 0.05 of axial strain.
std::vector<double> window_strain() {
  std::vector<double> e;
  for (int k = 0; k < 50; ++k) {
    e.push_back(0.3 + 0.001 * k);
  }
  return e;
}

}  // namespace

TEST(WindowStatistics, SeparatesTheTrendFromTheScatterAboutIt) {
  const std::vector<double> e = window_strain();
  std::vector<double> line, zigzag;
  for (std::size_t k = 0; k < e.size(); ++k) {
    line.push_back(0.01 * (1.0 + 2.0 * (e[k] - 0.3245)));  // +9.8 % over the window, exactly
    zigzag.push_back(0.01 * (1.0 + (k % 2 == 0 ? 0.04 : -0.04)));
  }
  const auto straight = window_statistics(e, line);
  EXPECT_NEAR(straight.mean, 0.01, 1e-15);
  EXPECT_NEAR(straight.relative_trend, 2.0 * 0.049, 1e-12);
  EXPECT_NEAR(straight.relative_scatter, 0.0, 1e-12);
  const auto rough = window_statistics(e, zigzag);
  EXPECT_NEAR(rough.relative_scatter, 0.04, 1e-3);  // ±4 % alternating: 4 % rms
  EXPECT_LT(rough.relative_trend, 0.005);
}

TEST(Steadiness, FindsAPlateauRefusesADriftAndRecognisesLiquefaction) {
  const std::vector<double> e = window_strain();
  std::vector<double> plateau_p, plateau_q, drift_p, noisy_p, rough_p, liquid_p, liquid_q;
  for (int k = 0; k < 50; ++k) {
    const double wiggle = std::sin(0.7 * k);
    plateau_p.push_back(0.01 * (1.0 + 0.01 * wiggle));
    plateau_q.push_back(0.008 * (1.0 - 0.01 * wiggle));
    drift_p.push_back(0.01 * (1.0 + 0.004 * k));      // +20 % over the window
    noisy_p.push_back(0.01 * (1.0 + 0.05 * wiggle));  // ±5 %, 3.5 % rms, no trend
    rough_p.push_back(0.01 * (1.0 + 0.12 * wiggle));  // ±12 %, 8.5 % rms
    liquid_p.push_back(1e-8 * (1.0 + std::sin(k)));   // p' ≈ 0, relatively very noisy
    liquid_q.push_back(2e-8 * (1.0 + std::cos(k)));
  }
  EXPECT_EQ(steadiness(e, plateau_p, plateau_q, 0.05, 1e-6), Steadiness::stationary);
  EXPECT_EQ(steadiness(e, noisy_p, plateau_q, 0.05, 1e-6), Steadiness::stationary);
  EXPECT_EQ(steadiness(e, rough_p, plateau_q, 0.05, 1e-6), Steadiness::drifting);
  EXPECT_EQ(steadiness(e, drift_p, plateau_q, 0.05, 1e-6), Steadiness::drifting);
  EXPECT_EQ(steadiness(e, plateau_q, drift_p, 0.05, 1e-6), Steadiness::drifting);  // q drifting
  EXPECT_EQ(steadiness(e, liquid_p, liquid_q, 0.05, 1e-6), Steadiness::liquefied);
  // A window that merely passes through p' ≈ 0 is not liquefied.
  liquid_p.back() = 1e-3;
  EXPECT_EQ(steadiness(e, liquid_p, liquid_q, 0.05, 1e-6), Steadiness::drifting);
  EXPECT_EQ(steadiness({}, {}, {}, 0.05, 1e-6), Steadiness::drifting);
}
