// The critical state line φ = φ_c + λ·p'^ξ fitted to synthetic critical states.

#include "critical/critical_state_line.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/gaussian_noise.hpp"

namespace jam::analysis {
namespace {

constexpr CriticalStateLaw truth{0.575, 0.25, 0.6};

// 12 states with p' log-spaced over 1e-4 … 0.02 (the campaign's range), φ on the line plus
// Gaussian noise.
struct States {
  std::vector<double> phi, pressure;
};

States states(double noise) {
  States s;
  test::GaussianNoise gauss(noise, 11);
  for (int k = 0; k < 12; ++k) {
    const double p = 1e-4 * std::pow(200.0, k / 11.0);
    s.pressure.push_back(p);
    s.phi.push_back(critical_state_solid_fraction(truth, p) + gauss());
  }
  return s;
}

TEST(CriticalStateLine, TheLawIsPhiCPlusLambdaPToTheXi) {
  EXPECT_NEAR(critical_state_solid_fraction(truth, 0.01), 0.575 + 0.25 * std::pow(0.01, 0.6),
              1e-15);
  EXPECT_NEAR(critical_state_solid_fraction(truth, 1e-300), truth.phi_c, 1e-15);
}

TEST(CriticalStateLine, ExactStatesGiveBackTheLaw) {
  const States s = states(0.0);
  const CriticalStateLineFit fit = fit_critical_state_line(s.phi, s.pressure);
  ASSERT_TRUE(fit.converged) << fit.reason;
  EXPECT_EQ(fit.points, 12u);
  EXPECT_NEAR(fit.law.phi_c, truth.phi_c, 1e-10);
  EXPECT_NEAR(fit.law.lambda, truth.lambda, 1e-9);
  EXPECT_NEAR(fit.law.xi, truth.xi, 1e-9);
  EXPECT_LT(fit.rms_residual, 1e-12);
}

TEST(CriticalStateLine, NoisyStatesGiveTheLawWithinItsErrors) {
  const double noise = 3e-4;
  const States s = states(noise);
  const CriticalStateLineFit fit = fit_critical_state_line(s.phi, s.pressure);
  ASSERT_TRUE(fit.converged) << fit.reason;
  EXPECT_LT(std::abs(fit.law.phi_c - truth.phi_c), 4.0 * fit.standard_error.phi_c);
  EXPECT_LT(std::abs(fit.law.lambda - truth.lambda), 4.0 * fit.standard_error.lambda);
  EXPECT_LT(std::abs(fit.law.xi - truth.xi), 4.0 * fit.standard_error.xi);
  EXPECT_LT(fit.standard_error.phi_c, 3e-3);
  EXPECT_GT(fit.rms_residual, 0.4 * noise);
  EXPECT_LT(fit.rms_residual, 1.5 * noise);
}

TEST(CriticalStateLine, TooFewStatesAndLiquefiedStatesAreRefused) {
  const CriticalStateLineFit few = fit_critical_state_line({0.58, 0.59, 0.6}, {1e-4, 1e-3, 1e-2});
  EXPECT_FALSE(few.converged);
  EXPECT_EQ(few.reason, "too few critical states (3)");
  EXPECT_THROW(fit_critical_state_line({0.58, 0.59, 0.6, 0.61}, {1e-4, 0.0, 1e-3, 1e-2}),
               std::invalid_argument);
  EXPECT_THROW(fit_critical_state_line({0.58}, {1e-4, 1e-3}), std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
