#pragma once
/// @file
/// Reader for the benchmark packing format: "# N L", "N L", then N lines "x y z" [m].

#include <Eigen/Core>
#include <string>

namespace jam::core {

/// Centres of a cubic periodic packing.
struct Packing {
  double side = 0.0;         ///< cube side L [m]
  Eigen::Matrix3Xd centres;  ///< [m], in [0, L)
};

/// Reads a packing file. Throws std::runtime_error naming the file and the line on bad input.
Packing read_packing_file(const std::string& path);

}  // namespace jam::core
