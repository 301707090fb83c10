#pragma once
/// @file
/// Grains whose centres (nearly) coincide: a pair no contact law can give a normal to.

#include <Eigen/Core>
#include <optional>
#include <utility>

namespace jam::core {

/// The first pair (i < j, by i then j) of grains whose centres lie closer than distance [m],
/// measured by the minimum image across the periodic cell of side lengths [m]; none when every
/// pair is at least distance apart. Positions may lie outside the cell (they are wrapped).
std::optional<std::pair<Eigen::Index, Eigen::Index>> coincident_grains(
    const Eigen::Matrix3Xd& positions, const Eigen::Vector3d& lengths, double distance);

}  // namespace jam::core
