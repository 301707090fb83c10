// M(b) = q/p on an envelope against the closed forms of Mohr–Coulomb.

#include "envelope/stress_ratio.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "envelope/octahedral_plane.hpp"

namespace jam::analysis {
namespace {

const double sin_phi = std::sin(21.0 * std::numbers::pi / 180.0);

TEST(StressRatio, MohrCoulombAtTriaxialCompressionAndExtension) {
  EXPECT_NEAR(critical_stress_ratio(FailureCriterion::mohr_coulomb, sin_phi, 0.0),
              6.0 * sin_phi / (3.0 - sin_phi), 1e-12);
  EXPECT_NEAR(critical_stress_ratio(FailureCriterion::mohr_coulomb, sin_phi, 1.0),
              6.0 * sin_phi / (3.0 + sin_phi), 1e-12);
  // The paper's sin φ = 0.358: M = 0.814 at b = 0 (0.8130 from that sin φ) and 0.640 at b = 1.
  EXPECT_NEAR(critical_stress_ratio(FailureCriterion::mohr_coulomb, 0.358, 0.0), 0.814, 1.5e-3);
  EXPECT_NEAR(critical_stress_ratio(FailureCriterion::mohr_coulomb, 0.358, 1.0), 0.640, 5e-4);
}

TEST(StressRatio, MohrCoulombAtIntermediateRatios) {
  // σ1 − σ3 = s(σ1 + σ3), σ2 = σ3 + b(σ1 − σ3): M = 6s√(1 − b + b²)/(3 + (2b − 1)s).
  for (const double b : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    const double closed =
        6.0 * sin_phi * std::sqrt(1.0 - b + b * b) / (3.0 + (2.0 * b - 1.0) * sin_phi);
    EXPECT_NEAR(critical_stress_ratio(FailureCriterion::mohr_coulomb, sin_phi, b), closed, 1e-12)
        << b;
  }
}

TEST(StressRatio, StateOnTheEnvelopeHasTheIntermediateRatioAsked) {
  for (const double b : {0.0, 0.3, 0.5, 1.0}) {
    const double theta = lode_angle_of_intermediate_ratio(b);
    const double m = critical_stress_ratio(FailureCriterion::matsuoka_nakai, 10.5, b);
    const OctahedralPoint point =
        octahedral_point(principal_stress_ratios(m / std::sqrt(1.5), theta));
    EXPECT_NEAR(point.intermediate_ratio, b, 1e-12);
    EXPECT_NEAR(failure_measure(FailureCriterion::matsuoka_nakai,
                                principal_stress_ratios(m / std::sqrt(1.5), theta)),
                10.5, 1e-9);
  }
}

TEST(StressRatio, RefusesAnIntermediateRatioOutsideZeroToOne) {
  EXPECT_THROW(critical_stress_ratio(FailureCriterion::mohr_coulomb, sin_phi, 1.5),
               std::invalid_argument);
  EXPECT_THROW(critical_stress_ratio(FailureCriterion::mohr_coulomb, sin_phi, NAN),
               std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
