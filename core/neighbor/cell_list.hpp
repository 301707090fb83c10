#pragma once
/// @file
/// Uniform binning of the periodic cell into bins no narrower than the list range.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace jam::core {

/// Bins of side ≥ range along each axis; grains sorted into bins by counting sort.
class CellList {
 public:
  /// Bins the (wrapped, in [0,L)) positions for pairs closer than range [m].
  CellList(const Eigen::Matrix3Xd& wrapped_positions, const Eigen::Vector3d& lengths, double range);

  /// Bin index of grain i.
  std::int32_t bin_of(std::int64_t i) const { return bin_of_[static_cast<std::size_t>(i)]; }
  /// Grains of bin b: members()[bin_start()[b] .. bin_start()[b+1]), in increasing grain order.
  const std::vector<std::int32_t>& bin_start() const { return bin_start_; }
  const std::vector<std::int32_t>& members() const { return members_; }
  /// The distinct bins within one bin of b along every axis (periodic), b included.
  std::vector<std::int32_t> stencil(std::int32_t b) const;
  /// Grain indices ordered along the Morton (Z-order) curve through the bins, stable within a
  /// bin: grains close in space end up close in memory, for every axis at once.
  std::vector<std::int32_t> order_along_curve() const;

 private:
  std::array<std::int32_t, 3> bins_{};
  std::vector<std::int32_t> bin_of_, bin_start_, members_;
};

}  // namespace jam::core
