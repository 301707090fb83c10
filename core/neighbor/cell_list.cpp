#include "neighbor/cell_list.hpp"

#include <algorithm>
#include <cmath>

namespace jam::core {

CellList::CellList(const Eigen::Matrix3Xd& wrapped_positions, const Eigen::Vector3d& lengths,
                   double range) {
  Eigen::Vector3d inverse_bin_width;
  for (int a = 0; a < 3; ++a) {
    bins_[a] = std::max(1, static_cast<std::int32_t>(std::floor(lengths[a] / range)));
    inverse_bin_width[a] = bins_[a] / lengths[a];
  }
  const auto n = static_cast<std::size_t>(wrapped_positions.cols());
  const auto bin_count = static_cast<std::size_t>(bins_[0]) * bins_[1] * bins_[2];
  bin_of_.resize(n);
  bin_start_.assign(bin_count + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<std::int32_t, 3> c{};
    for (int a = 0; a < 3; ++a) {
      const double x = wrapped_positions(a, static_cast<Eigen::Index>(i));
      c[a] = std::min(bins_[a] - 1, static_cast<std::int32_t>(x * inverse_bin_width[a]));
    }
    bin_of_[i] = (c[0] * bins_[1] + c[1]) * bins_[2] + c[2];
    ++bin_start_[static_cast<std::size_t>(bin_of_[i]) + 1];
  }
  for (std::size_t b = 0; b < bin_count; ++b) {
    bin_start_[b + 1] += bin_start_[b];
  }
  members_.resize(n);
  std::vector<std::int32_t> fill(bin_start_.begin(), bin_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    members_[static_cast<std::size_t>(fill[static_cast<std::size_t>(bin_of_[i])]++)] =
        static_cast<std::int32_t>(i);
  }
}

namespace {
// Interleaves the bits of three 10-bit bin coordinates into one Morton key.
std::uint32_t spread_bits(std::uint32_t v) {
  v &= 0x3ffu;
  v = (v | (v << 16)) & 0x30000ffu;
  v = (v | (v << 8)) & 0x300f00fu;
  v = (v | (v << 4)) & 0x30c30c3u;
  v = (v | (v << 2)) & 0x9249249u;
  return v;
}
}  // namespace

std::vector<std::int32_t> CellList::order_along_curve() const {
  const auto bin_count = bin_start_.size() - 1;
  std::vector<std::pair<std::uint32_t, std::int32_t>> keyed(bin_count);
  for (std::size_t b = 0; b < bin_count; ++b) {
    const auto bin = static_cast<std::int32_t>(b);
    const auto x = static_cast<std::uint32_t>(bin / (bins_[1] * bins_[2]));
    const auto y = static_cast<std::uint32_t>((bin / bins_[2]) % bins_[1]);
    const auto z = static_cast<std::uint32_t>(bin % bins_[2]);
    keyed[b] = {(spread_bits(x) << 2) | (spread_bits(y) << 1) | spread_bits(z), bin};
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<std::int32_t> order;
  order.reserve(members_.size());
  for (const auto& [key, bin] : keyed) {
    const auto b = static_cast<std::size_t>(bin);
    order.insert(order.end(), members_.begin() + bin_start_[b],
                 members_.begin() + bin_start_[b + 1]);
  }
  return order;
}

std::vector<std::int32_t> CellList::stencil(std::int32_t b) const {
  const std::array<std::int32_t, 3> c{b / (bins_[1] * bins_[2]), (b / bins_[2]) % bins_[1],
                                      b % bins_[2]};
  std::array<std::vector<std::int32_t>, 3> axis;
  for (int a = 0; a < 3; ++a) {
    for (int d = -1; d <= 1; ++d) {
      const std::int32_t k = ((c[a] + d) % bins_[a] + bins_[a]) % bins_[a];
      if (std::find(axis[a].begin(), axis[a].end(), k) == axis[a].end()) {
        axis[a].push_back(k);
      }
    }
  }
  std::vector<std::int32_t> out;
  out.reserve(27);
  for (std::int32_t x : axis[0]) {
    for (std::int32_t y : axis[1]) {
      for (std::int32_t z : axis[2]) {
        out.push_back((x * bins_[1] + y) * bins_[2] + z);
      }
    }
  }
  return out;
}

}  // namespace jam::core
