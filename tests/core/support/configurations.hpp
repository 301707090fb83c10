#pragma once
/// @file
/// Shared helpers of the core test suite: random and lattice configurations, minimum-image
/// geometry written independently of core/, and comparisons by grain id.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

#include "neighbor/neighbor_list.hpp"
#include "particles/particles.hpp"

namespace jam::test {

/// The paper's grain diameter D [m] (SPEC §1).
inline constexpr double kDiameter = 1.7e-4;

/// |a − b| / |b| (or |a − b| when b = 0).
inline double relative_difference(double a, double b) {
  return b == 0.0 ? std::abs(a - b) : std::abs(a - b) / std::abs(b);
}

/// Minimum-image branch vector of a separation r in a cuboid of sides lengths (second
/// implementation, independent of the neighbour list's image codes).
inline Eigen::Vector3d minimum_image(Eigen::Vector3d r, const Eigen::Vector3d& lengths) {
  for (int a = 0; a < 3; ++a) {
    r[a] -= lengths[a] * std::round(r[a] / lengths[a]);
  }
  return r;
}

/// Uniform random point in [0, L1)×[0, L2)×[0, L3).
inline Eigen::Vector3d random_point(std::mt19937_64& rng, const Eigen::Vector3d& lengths) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  return Eigen::Vector3d(u(rng) * lengths[0], u(rng) * lengths[1], u(rng) * lengths[2]);
}

/// Random sequential addition: centres whose pairwise minimum-image distance is at least
/// min_gap_factor·(R_i + R_j). Throws if it cannot place a grain after many tries.
inline Eigen::Matrix3Xd random_centres(std::mt19937_64& rng, const Eigen::VectorXd& radii,
                                       const Eigen::Vector3d& lengths, double min_gap_factor) {
  const Eigen::Index n = radii.size();
  Eigen::Matrix3Xd centres(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    bool placed = false;
    for (int attempt = 0; attempt < 100000 && !placed; ++attempt) {
      const Eigen::Vector3d x = random_point(rng, lengths);
      placed = true;
      for (Eigen::Index j = 0; j < i; ++j) {
        const double reach = min_gap_factor * (radii[i] + radii[j]);
        if (minimum_image(centres.col(j) - x, lengths).squaredNorm() < reach * reach) {
          placed = false;
          break;
        }
      }
      if (placed) {
        centres.col(i) = x;
      }
    }
    if (!placed) {
      throw std::runtime_error("random_centres: could not place a grain");
    }
  }
  return centres;
}

/// Face-centred cubic lattice of cells³ unit cells of side a [m]: 4·cells³ centres.
inline Eigen::Matrix3Xd fcc_centres(int cells, double a) {
  const Eigen::Vector3d basis[4] = {
      Eigen::Vector3d(0.25, 0.25, 0.25), Eigen::Vector3d(0.75, 0.75, 0.25),
      Eigen::Vector3d(0.75, 0.25, 0.75), Eigen::Vector3d(0.25, 0.75, 0.75)};
  Eigen::Matrix3Xd centres(3, 4 * cells * cells * cells);
  Eigen::Index k = 0;
  for (int x = 0; x < cells; ++x) {
    for (int y = 0; y < cells; ++y) {
      for (int z = 0; z < cells; ++z) {
        for (const Eigen::Vector3d& b : basis) {
          centres.col(k++) = a * (Eigen::Vector3d(x, y, z) + b);
        }
      }
    }
  }
  return centres;
}

/// Simple cubic lattice n1×n2×n3 with spacings a (per axis) [m], centres at (i + ½)·a.
inline Eigen::Matrix3Xd simple_cubic_centres(const Eigen::Vector3i& n, const Eigen::Vector3d& a) {
  Eigen::Matrix3Xd centres(3, n.prod());
  Eigen::Index k = 0;
  for (int x = 0; x < n[0]; ++x) {
    for (int y = 0; y < n[1]; ++y) {
      for (int z = 0; z < n[2]; ++z) {
        centres.col(k++) = (Eigen::Vector3d(x, y, z).array() + 0.5).matrix().cwiseProduct(a);
      }
    }
  }
  return centres;
}

using IdPair = std::pair<std::int64_t, std::int64_t>;

/// Unordered pair of ids, stored (smaller, larger).
inline IdPair id_pair(std::int64_t a, std::int64_t b) {
  return a < b ? IdPair{a, b} : IdPair{b, a};
}

/// Index of each id in the current storage order.
inline std::map<std::int64_t, Eigen::Index> index_by_id(const core::Particles& p) {
  std::map<std::int64_t, Eigen::Index> out;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    out[p.id[static_cast<std::size_t>(i)]] = i;
  }
  return out;
}

/// The pairs a neighbour list holds, as unordered id pairs.
inline std::set<IdPair> listed_pairs(const core::NeighborList& list, const core::Particles& p) {
  std::set<IdPair> out;
  for (std::size_t i = 0; i + 1 < list.row_start().size(); ++i) {
    for (std::int32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      out.insert(id_pair(
          p.id[i], p.id[static_cast<std::size_t>(list.partner()[static_cast<std::size_t>(k)])]));
    }
  }
  return out;
}

/// O(N²) minimum-image search: id pairs with |r| < R_i + R_j + extra.
inline std::set<IdPair> brute_force_pairs(const core::Particles& p, const Eigen::Vector3d& lengths,
                                          double extra) {
  std::set<IdPair> out;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    for (Eigen::Index j = i + 1; j < p.size(); ++j) {
      const double reach = p.radius[i] + p.radius[j] + extra;
      const Eigen::Vector3d r = minimum_image(p.position.col(j) - p.position.col(i), lengths);
      if (r.squaredNorm() < reach * reach) {
        out.insert(id_pair(p.id[static_cast<std::size_t>(i)], p.id[static_cast<std::size_t>(j)]));
      }
    }
  }
  return out;
}

/// Net force and torque of each grain, keyed by id.
struct ForcesById {
  std::map<std::int64_t, Eigen::Vector3d> force, torque;
};

inline ForcesById forces_by_id(const core::Particles& p) {
  ForcesById out;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    out.force[p.id[static_cast<std::size_t>(i)]] = p.force.col(i);
    out.torque[p.id[static_cast<std::size_t>(i)]] = p.torque.col(i);
  }
  return out;
}

}  // namespace jam::test
