#include "observe/fabric.hpp"

#include <cmath>

namespace jam::core {

Eigen::Matrix3d contact_fabric(const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts,
                               const std::vector<Eigen::Vector3d>& normals,
                               const std::vector<char>& load_bearing) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  std::int64_t counted = 0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const auto [g, b] = contacts[c];
    if (load_bearing[static_cast<std::size_t>(g)] && load_bearing[static_cast<std::size_t>(b)]) {
      sum += normals[c] * normals[c].transpose();
      ++counted;
    }
  }
  return counted > 0 ? Eigen::Matrix3d(sum / static_cast<double>(counted)) : sum;
}

double fabric_anisotropy(const Eigen::Matrix3d& fabric) {
  const double trace = fabric.trace();
  if (!(trace > 0.0)) {
    return 0.0;
  }
  const Eigen::Matrix3d deviator = 7.5 * (fabric / trace - Eigen::Matrix3d::Identity() / 3.0);
  return std::sqrt(1.5 * deviator.cwiseAbs2().sum());
}

}  // namespace jam::core
