#include "observe/stress_invariants.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace jam::core {

StressInvariants stress_invariants(const Eigen::Matrix3d& sigma) {
  const Eigen::Matrix3d symmetric = 0.5 * (sigma + sigma.transpose());
  StressInvariants out;
  out.mean = symmetric.trace() / 3.0;
  const Eigen::Matrix3d deviator = symmetric - out.mean * Eigen::Matrix3d::Identity();
  const double j2 = 0.5 * (deviator.array().square()).sum();
  const double j3 = deviator.determinant();
  out.deviatoric = std::sqrt(3.0 * j2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(symmetric, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ascending = solver.eigenvalues();
  out.principal = Eigen::Vector3d(ascending[2], ascending[1], ascending[0]);
  if (j2 > 0.0) {
    const double c = std::clamp(1.5 * std::sqrt(3.0) * j3 / std::pow(j2, 1.5), -1.0, 1.0);
    out.lode_angle = std::acos(c) / 3.0;
  }
  const double spread = out.principal[0] - out.principal[2];
  if (spread > 0.0) {
    out.intermediate_ratio = (out.principal[1] - out.principal[2]) / spread;
  }
  return out;
}

}  // namespace jam::core
