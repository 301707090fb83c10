// The end-state detector of the shear stage on synthetic series.

#include <gtest/gtest.h>

#include <cmath>

#include "protocol/steadiness.hpp"

using jam::core::Steadiness;
using jam::core::steadiness;

TEST(Steadiness, FindsAPlateauRefusesADriftAndRecognisesLiquefaction) {
  std::vector<double> plateau_p, plateau_q, drift_p, drift_q, liquid_p, liquid_q;
  for (int k = 0; k < 50; ++k) {
    const double wiggle = 0.01 * std::sin(0.7 * k);  // ±1 % noise
    plateau_p.push_back(0.01 * (1.0 + wiggle));
    plateau_q.push_back(0.008 * (1.0 - wiggle));
    drift_p.push_back(0.01 * (1.0 + 0.004 * k));  // +20 % over the window
    drift_q.push_back(0.008 * (1.0 + wiggle));
    liquid_p.push_back(1e-8 * (1.0 + std::sin(k)));  // p' ≈ 0, relatively very noisy
    liquid_q.push_back(2e-8 * (1.0 + std::cos(k)));
  }
  EXPECT_EQ(steadiness(plateau_p, plateau_q, 0.05, 1e-6), Steadiness::stationary);
  EXPECT_EQ(steadiness(drift_p, drift_q, 0.05, 1e-6), Steadiness::drifting);
  EXPECT_EQ(steadiness(drift_q, drift_p, 0.05, 1e-6), Steadiness::drifting);  // q drifting
  EXPECT_EQ(steadiness(liquid_p, liquid_q, 0.05, 1e-6), Steadiness::liquefied);
  // A window that merely passes through p' ≈ 0 is not liquefied.
  liquid_p.back() = 1e-3;
  EXPECT_EQ(steadiness(liquid_p, liquid_q, 0.05, 1e-6), Steadiness::drifting);
  EXPECT_EQ(steadiness({}, {}, 0.05, 1e-6), Steadiness::drifting);
}
