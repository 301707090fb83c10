#pragma once
/// @file
/// Reader for a LAMMPS data file of atom_style sphere in SI units (what `write_data` writes with
/// `units si`, and what jamanalyze --export writes): an orthogonal box, the Atoms section
/// "id type diameter density x y z [ix iy iz]" and an optional Velocities section
/// "id vx vy vz wx wy wz".

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace jam::core {

/// The grains of a LAMMPS data file, sorted by atom id.
struct LammpsData {
  Eigen::Vector3d lengths = Eigen::Vector3d::Zero();  ///< box sides xhi − xlo, ... [m]
  Eigen::Matrix3Xd position;     ///< centres relative to (xlo, ylo, zlo), image flags unfolded [m]
  Eigen::Matrix3Xd velocity;     ///< [m/s]; zero without a Velocities section
  Eigen::Matrix3Xd spin;         ///< angular velocity [rad/s]; zero without a Velocities section
  Eigen::VectorXd diameter;      ///< [m]
  Eigen::VectorXd density;       ///< [kg/m³]
  std::vector<std::int64_t> id;  ///< LAMMPS atom ids (≥ 1), ascending
};

/// Reads path. Throws std::runtime_error naming the file, the line and what was expected: a
/// triclinic box (a tilt line), an Atoms section of another style, a missing or repeated id, a
/// non-finite or non-positive diameter or density, or a count that differs from the header's.
LammpsData read_lammps_data_file(const std::string& path);

}  // namespace jam::core
