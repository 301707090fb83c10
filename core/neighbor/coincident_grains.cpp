#include "neighbor/coincident_grains.hpp"

#include <algorithm>
#include <cmath>

#include "neighbor/cell_list.hpp"

namespace jam::core {

std::optional<std::pair<Eigen::Index, Eigen::Index>> coincident_grains(
    const Eigen::Matrix3Xd& positions, const Eigen::Vector3d& lengths, double distance) {
  const Eigen::Index n = positions.cols();
  if (n < 2) {
    return std::nullopt;
  }
  Eigen::Matrix3Xd wrapped = positions;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      wrapped(a, i) -= lengths[a] * std::floor(wrapped(a, i) / lengths[a]);
      wrapped(a, i) = std::min(wrapped(a, i), std::nextafter(lengths[a], 0.0));
    }
  }
  // About one grain per bin, never a bin narrower than the distance sought.
  const double per_axis = std::max(1.0, std::floor(std::cbrt(static_cast<double>(n))));
  const CellList bins(wrapped, lengths, std::max(distance, lengths.minCoeff() / per_axis));
  std::optional<std::pair<Eigen::Index, Eigen::Index>> first;
  for (Eigen::Index i = 0; i < n; ++i) {
    for (const std::int32_t b : bins.stencil(bins.bin_of(i))) {
      for (std::int32_t k = bins.bin_start()[static_cast<std::size_t>(b)];
           k < bins.bin_start()[static_cast<std::size_t>(b) + 1]; ++k) {
        const Eigen::Index j = bins.members()[static_cast<std::size_t>(k)];
        if (j <= i || (first && std::make_pair(i, j) >= *first)) {
          continue;
        }
        Eigen::Vector3d branch = wrapped.col(j) - wrapped.col(i);
        for (int a = 0; a < 3; ++a) {
          branch[a] -= lengths[a] * std::round(branch[a] / lengths[a]);
        }
        if (branch.norm() < distance) {
          first = std::make_pair(i, j);
        }
      }
    }
    if (first) {
      return first;
    }
  }
  return std::nullopt;
}

}  // namespace jam::core
