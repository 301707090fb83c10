#include "observe/fabric.hpp"

#include <cmath>

namespace jam::core {

Eigen::Matrix3d contact_fabric(const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts,
                               const std::vector<Eigen::Vector3d>& normals,
                               const std::vector<char>& load_bearing) {
  // The six distinct sums, each contact weighted 1 or 0 (no branch on which grains bear load).
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0, xz = 0.0, yz = 0.0, counted = 0.0;
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const auto [g, b] = contacts[c];
    const double kept =
        load_bearing[static_cast<std::size_t>(g)] & load_bearing[static_cast<std::size_t>(b)];
    const Eigen::Vector3d& n = normals[c];
    xx += kept * n[0] * n[0];
    yy += kept * n[1] * n[1];
    zz += kept * n[2] * n[2];
    xy += kept * n[0] * n[1];
    xz += kept * n[0] * n[2];
    yz += kept * n[1] * n[2];
    counted += kept;
  }
  Eigen::Matrix3d fabric;
  fabric << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  return counted > 0.0 ? Eigen::Matrix3d(fabric / counted) : Eigen::Matrix3d::Zero();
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
