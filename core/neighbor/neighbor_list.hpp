#pragma once
/// @file
/// Verlet half list with a skin, built from a cell list, carrying each pair's tangential spring.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

#include "cell/periodic_cell.hpp"
#include "particles/particles.hpp"

namespace jam::core {

/// Image code of a pair: r = x_j − x_i + (s_x·L_1, s_y·L_2, s_z·L_3) with s ∈ {−1,0,1}³,
/// code = 9(s_x+1) + 3(s_y+1) + (s_z+1); 13 is the pair inside the cell.
using ImageCode = std::uint8_t;

/// Offsets of the 27 images for the current side lengths [m], indexed by ImageCode.
std::array<Eigen::Vector3d, 27> image_offsets(const Eigen::Vector3d& lengths);

/// Candidate pairs (i < j) whose surfaces are closer than the skin, in compressed-row form, with
/// the contact history of each pair. The list stays valid while no unlisted pair can have come
/// into contact: it tracks a bound on each grain's non-affine displacement and the cell's
/// deformation since the last build, and says when a rebuild is due.
class NeighborList {
 public:
  NeighborList() = default;
  /// A list with the given skin [m] (extra range beyond R_i + R_j).
  explicit NeighborList(double skin) { saved_.skin = skin; }

  /// Wraps positions into the cell, optionally reorders the grains along the cell-list bins
  /// (better memory locality), rebuilds the pairs and carries each surviving pair's tangential
  /// spring over (negated when i and j swap). Throws CellTooSmall if a side is not above twice
  /// the list range, std::runtime_error if a position is not finite.
  void build(Particles& particles, const PeriodicCell& cell, bool spatial_sort);

  /// True when an unlisted pair could now be in contact. Cheap while the running bound is far
  /// from the limit; computes the exact non-affine displacements when it is not.
  bool needs_rebuild(const Particles& particles, const PeriodicCell& cell);
  /// Adds one step to the displacement bound: the largest grain speed times dt [m], and the
  /// per-axis affine scale factor of the step.
  void advance_bound(double largest_displacement, const Eigen::Vector3d& scale);

  /// Twice the largest list range, 2·(2·R_max + skin) [m]: the shortest side allowed.
  double minimum_side() const { return 2.0 * (largest_contact_distance_ + saved_.skin); }
  double skin() const { return saved_.skin; }
  std::int64_t pair_count() const { return static_cast<std::int64_t>(saved_.partner.size()); }
  std::int64_t build_count() const { return saved_.build_count; }

  // Compressed rows: partners of grain i are partner()[row_start()[i] .. row_start()[i+1]).
  const std::vector<std::int32_t>& row_start() const { return saved_.row_start; }
  const std::vector<std::int32_t>& partner() const { return saved_.partner; }
  const std::vector<ImageCode>& image() const { return saved_.image; }
  /// Positions [m] and cell side lengths [m] at the last build.
  const Eigen::Matrix3Xd& build_position() const { return saved_.build_position; }
  const Eigen::Vector3d& build_lengths() const { return saved_.build_lengths; }
  /// Elastic tangential force on grain i of each pair (the stored spring f_te) [N].
  Eigen::Matrix3Xd& tangential_spring() { return saved_.tangential_spring; }
  const Eigen::Matrix3Xd& tangential_spring() const { return saved_.tangential_spring; }
  /// Forgets all contact history (friction switched off).
  void clear_history() { saved_.tangential_spring.setZero(); }

  /// Everything needed to continue bit for bit, for saving and restoring.
  struct Snapshot {
    double skin = 0.0;
    std::vector<std::int32_t> row_start, partner;
    std::vector<ImageCode> image;
    Eigen::Matrix3Xd tangential_spring, build_position;
    Eigen::Vector3d build_lengths = Eigen::Vector3d::Zero();
    double displacement_bound = 0.0;
    std::int64_t build_count = 0;
  };
  Snapshot snapshot() const;
  /// Restores a list saved with snapshot() for the same particles.
  static NeighborList from_snapshot(const Snapshot& snapshot, const Particles& particles);

 private:
  double rebuild_margin(const PeriodicCell& cell) const;
  double exact_largest_displacement(const Particles& particles, const PeriodicCell& cell) const;
  void set_contact_distances(const Particles& particles);

  Snapshot saved_;                         // the pairs and what a restored run needs of them
  double largest_contact_distance_ = 0.0;  // max R_i + R_j
  bool built_ = false;
};

}  // namespace jam::core
