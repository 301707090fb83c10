// p, q, principal stresses, Lode angle and b of known stress tensors (SPEC §3).

#include "observe/stress_invariants.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace jam::core {
namespace {

// An arbitrary rotation, so that the principal axes are not the cell axes.
Eigen::Matrix3d rotated(const Eigen::Vector3d& principal) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1.0, 2.0, -0.5).normalized()) *
                             Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.3, -0.2, 1.0).normalized()))
                                .toRotationMatrix();
  return r * principal.asDiagonal() * r.transpose();
}

// The Lode angle from the principal stresses by the textbook formula:
// tan θ_L = (2σ_2 − σ_1 − σ_3)/(√3(σ_1 − σ_3)), θ_L ∈ [−30°, 30°], and θ = θ_L + 30° ∈ [0°, 60°].
double lode_from_principal(const Eigen::Vector3d& s) {
  return std::atan((2.0 * s[1] - s[0] - s[2]) / (std::sqrt(3.0) * (s[0] - s[2]))) +
         std::numbers::pi / 6.0;
}

TEST(StressInvariants, TriaxialCompressionHasLodeAngleZeroAndBZero) {
  const StressInvariants inv = stress_invariants(rotated(Eigen::Vector3d(3.0, 1.0, 1.0)));
  EXPECT_NEAR(inv.mean, 5.0 / 3.0, 1e-14);
  EXPECT_NEAR(inv.deviatoric, 2.0, 1e-14);  // q = σ_1 − σ_3 for axisymmetric states
  EXPECT_NEAR(inv.principal[0], 3.0, 1e-14);
  EXPECT_NEAR(inv.principal[1], 1.0, 1e-14);
  EXPECT_NEAR(inv.principal[2], 1.0, 1e-14);
  EXPECT_NEAR(inv.lode_angle, 0.0, 1e-6);  // acos near 1: √(round-off)
  EXPECT_NEAR(inv.intermediate_ratio, 0.0, 1e-14);
}

TEST(StressInvariants, TriaxialExtensionHasLodeAngleSixtyDegreesAndBOne) {
  const StressInvariants inv = stress_invariants(rotated(Eigen::Vector3d(3.0, 3.0, 1.0)));
  EXPECT_NEAR(inv.mean, 7.0 / 3.0, 1e-14);
  EXPECT_NEAR(inv.deviatoric, 2.0, 1e-14);
  EXPECT_NEAR(inv.lode_angle, std::numbers::pi / 3.0, 1e-6);
  EXPECT_NEAR(inv.intermediate_ratio, 1.0, 1e-14);
}

TEST(StressInvariants, GeneralStateMatchesHandComputedInvariants) {
  // Principal (5, 3, 2) given in scrambled order and rotated.
  const StressInvariants inv = stress_invariants(rotated(Eigen::Vector3d(2.0, 5.0, 3.0)));
  EXPECT_NEAR(inv.mean, 10.0 / 3.0, 1e-14);
  // q = √(½((σ1−σ2)² + (σ2−σ3)² + (σ1−σ3)²)) = √7.
  EXPECT_NEAR(inv.deviatoric, std::sqrt(7.0), 1e-14);
  EXPECT_NEAR(inv.principal[0], 5.0, 1e-14);
  EXPECT_NEAR(inv.principal[1], 3.0, 1e-14);
  EXPECT_NEAR(inv.principal[2], 2.0, 1e-14);
  EXPECT_NEAR(inv.intermediate_ratio, 1.0 / 3.0, 1e-14);
  EXPECT_NEAR(inv.lode_angle, lode_from_principal(Eigen::Vector3d(5.0, 3.0, 2.0)), 1e-12);
  EXPECT_NEAR(inv.lode_angle * 180.0 / std::numbers::pi, 19.1066, 1e-4);
  // Pure shear (b = ½): θ = 30°.
  const StressInvariants shear = stress_invariants(rotated(Eigen::Vector3d(4.0, 3.0, 2.0)));
  EXPECT_NEAR(shear.lode_angle, std::numbers::pi / 6.0, 1e-12);
  EXPECT_NEAR(shear.intermediate_ratio, 0.5, 1e-14);
}

TEST(StressInvariants, UsesTheSymmetricPartAndHandlesIsotropicStress) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity() * 2.0;
  s(0, 1) = 1.0;   // antisymmetric part ±1 …
  s(1, 0) = -1.0;  // … is dropped: symmetric part is 2·I
  const StressInvariants inv = stress_invariants(s);
  EXPECT_NEAR(inv.mean, 2.0, 1e-15);
  EXPECT_NEAR(inv.deviatoric, 0.0, 1e-15);
  EXPECT_EQ(inv.lode_angle, 0.0);
  EXPECT_EQ(inv.intermediate_ratio, 0.0);
  // Scaling: p and q scale, the angle and b do not.
  const StressInvariants big = stress_invariants(1e6 * rotated(Eigen::Vector3d(5.0, 3.0, 2.0)));
  EXPECT_NEAR(big.mean, 1e6 * 10.0 / 3.0, 1e-8);
  EXPECT_NEAR(big.intermediate_ratio, 1.0 / 3.0, 1e-12);
}

}  // namespace
}  // namespace jam::core
