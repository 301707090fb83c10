#pragma once
/// @file
/// The fabric of the load-bearing contact network: how contact normals are oriented.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

namespace jam::core {

/// Fabric tensor φ_ij = (1/M)·Σ_c n_i·n_j (trace 1) over the M contacts whose two grains are
/// both load-bearing (load_bearing[g] != 0, see coordination), n the unit normal of each contact
/// (normals[c] belongs to contacts[c]; its sign does not matter). The zero matrix when M = 0.
Eigen::Matrix3d contact_fabric(const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts,
                               const std::vector<Eigen::Vector3d>& normals,
                               const std::vector<char>& load_bearing);

/// Deviatoric invariant of the fabric, F_a = √(3/2·a_ij·a_ij) (the form of q) with
/// a = (15/2)·(φ/tr φ − I/3): a is the second-order anisotropy of the normals' density
/// E(n) = (1 + a_ij·n_i·n_j)/(4π) that has the fabric φ. 0 for isotropic normals, 15/4 when
/// every normal lies evenly in one plane, 15/2 when all are parallel; 0 for a fabric of zero
/// trace (no load-bearing contact).
double fabric_anisotropy(const Eigen::Matrix3d& fabric);

}  // namespace jam::core
