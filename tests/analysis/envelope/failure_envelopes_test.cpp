// Each envelope fitted to critical states generated on its own surface, with and without noise.

#include "envelope/failure_envelopes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "envelope/octahedral_plane.hpp"

#include "support/gaussian_noise.hpp"

namespace jam::analysis {
namespace {

constexpr double pi = std::numbers::pi;

struct Case {
  FailureCriterion criterion;
  double constant;
};
const Case cases[] = {{FailureCriterion::mohr_coulomb, std::sin(21.0 * pi / 180.0)},
                      {FailureCriterion::lade_duncan, 35.0},
                      {FailureCriterion::matsuoka_nakai, 10.5}};

// 20 critical states on the envelope, b spread over [0, 1] and p' over 1e-4 … 0.02, with
// relative noise on the radius.
std::vector<Eigen::Vector3d> states(const Case& c, double noise, std::uint64_t seed = 5) {
  test::GaussianNoise gauss(noise, seed);
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < 20; ++k) {
    const double b = k / 19.0;
    const double theta = std::atan(std::sqrt(3.0) * b / (2.0 - b));
    const double p = 1e-4 * std::pow(200.0, k % 7 / 6.0);
    const double r = envelope_radius(c.criterion, c.constant, theta) * (1.0 + gauss());
    out.push_back(p * principal_stress_ratios(r, theta));
  }
  return out;
}

TEST(FailureEnvelopes, ExactStatesGiveBackEachConstant) {
  for (const Case& c : cases) {
    const EnvelopeFit fit = fit_failure_envelope(c.criterion, states(c, 0.0));
    ASSERT_TRUE(fit.converged) << fit.reason;
    EXPECT_EQ(fit.criterion, c.criterion);
    EXPECT_EQ(fit.points, 20u);
    EXPECT_NEAR(fit.constant, c.constant, 1e-8 * c.constant);
    EXPECT_LT(fit.rms_radial_residual, 1e-9);
  }
}

TEST(FailureEnvelopes, NoisyStatesGiveEachConstantWithinItsErrorAndTheirOwnCriterionFitsBest) {
  const double noise = 0.02;
  for (const Case& c : cases) {
    const std::vector<Eigen::Vector3d> s = states(c, noise);
    const EnvelopeFit own = fit_failure_envelope(c.criterion, s);
    ASSERT_TRUE(own.converged) << own.reason;
    EXPECT_GT(own.standard_error, 0.0);
    EXPECT_LT(std::abs(own.constant - c.constant), 4.0 * own.standard_error);
    // The rms radial residual is the noise: 2 % of a radius of about 0.5.
    EXPECT_GT(own.rms_radial_residual, 0.5 * noise * 0.4);
    EXPECT_LT(own.rms_radial_residual, 2.0 * noise * 0.7);
    for (const Case& other : cases) {
      if (other.criterion != c.criterion) {
        EXPECT_LT(own.rms_radial_residual,
                  fit_failure_envelope(other.criterion, s).rms_radial_residual);
      }
    }
  }
}

TEST(FailureEnvelopes, FrictionAngleOfTheMohrCoulombFit) {
  const EnvelopeFit exact =
      fit_failure_envelope(FailureCriterion::mohr_coulomb, states(cases[0], 0.0));
  EXPECT_NEAR(friction_angle(exact).degrees, 21.0, 1e-6);
  const EnvelopeFit noisy =
      fit_failure_envelope(FailureCriterion::mohr_coulomb, states(cases[0], 0.02));
  const FrictionAngle angle = friction_angle(noisy);
  EXPECT_NEAR(angle.degrees, std::asin(noisy.constant) * 180.0 / pi, 1e-12);
  EXPECT_NEAR(angle.standard_error,
              noisy.standard_error / std::sqrt(1.0 - noisy.constant * noisy.constant) * 180.0 / pi,
              1e-12);
  EXPECT_LT(std::abs(angle.degrees - 21.0), 4.0 * angle.standard_error);
  const EnvelopeFit ld = fit_failure_envelope(FailureCriterion::lade_duncan, states(cases[1], 0.0));
  EXPECT_THROW(friction_angle(ld), std::invalid_argument);
}

TEST(FailureEnvelopes, TooFewOrTensileStatesAreRefused) {
  const EnvelopeFit one =
      fit_failure_envelope(FailureCriterion::matsuoka_nakai, {Eigen::Vector3d(3.0, 2.0, 1.0)});
  EXPECT_FALSE(one.converged);
  EXPECT_EQ(one.reason, "too few critical states (1)");
  EXPECT_THROW(
      fit_failure_envelope(FailureCriterion::lade_duncan,
                           {Eigen::Vector3d(3.0, 2.0, 1.0), Eigen::Vector3d(3.0, 1.0, 0.0)}),
      std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
