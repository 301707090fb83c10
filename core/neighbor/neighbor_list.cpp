#include "neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "neighbor/cell_list.hpp"

namespace jam::core {

std::array<Eigen::Vector3d, 27> image_offsets(const Eigen::Vector3d& lengths) {
  std::array<Eigen::Vector3d, 27> offsets;
  for (int sx = -1; sx <= 1; ++sx) {
    for (int sy = -1; sy <= 1; ++sy) {
      for (int sz = -1; sz <= 1; ++sz) {
        offsets[static_cast<std::size_t>(9 * (sx + 1) + 3 * (sy + 1) + (sz + 1))] =
            Eigen::Vector3d(sx * lengths[0], sy * lengths[1], sz * lengths[2]);
      }
    }
  }
  return offsets;
}

namespace {

struct CarriedSpring {
  std::int32_t partner;
  Eigen::Vector3d spring;
};

// Springs of the old list that are non-zero (live contacts), keyed by the new indices, stored on
// the row of the lower index and oriented as the force on that grain.
std::vector<std::vector<CarriedSpring>> carry_springs(const std::vector<std::int32_t>& row_start,
                                                      const std::vector<std::int32_t>& partner,
                                                      const Eigen::Matrix3Xd& spring,
                                                      const std::vector<std::int32_t>& new_of_old) {
  std::vector<std::vector<CarriedSpring>> carried(new_of_old.size());
  if (row_start.empty()) {
    return carried;
  }
  for (std::size_t i = 0; i + 1 < row_start.size(); ++i) {
    for (std::int32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      const Eigen::Vector3d s = spring.col(k);
      if (s.isZero(0.0)) {
        continue;
      }
      std::int32_t a = new_of_old[i];
      std::int32_t b = new_of_old[static_cast<std::size_t>(partner[static_cast<std::size_t>(k)])];
      // The stored spring is the force on the first grain; on the second it is −spring.
      const bool swapped = a > b;
      if (swapped) {
        std::swap(a, b);
      }
      carried[static_cast<std::size_t>(a)].push_back({b, swapped ? Eigen::Vector3d(-s) : s});
    }
  }
  return carried;
}

}  // namespace

void NeighborList::set_contact_distances(const Particles& particles) {
  largest_contact_distance_ = particles.size() > 0 ? 2.0 * particles.radius.maxCoeff() : 0.0;
}

void NeighborList::build(Particles& particles, const PeriodicCell& cell, bool spatial_sort) {
  if (!particles.position.allFinite()) {
    throw std::runtime_error("neighbour build: a grain position is not finite");
  }
  set_contact_distances(particles);
  cell.require_sides_above(minimum_side());
  const Eigen::Vector3d lengths = cell.lengths();
  const auto n = static_cast<std::size_t>(particles.size());
  for (Eigen::Index i = 0; i < particles.position.cols(); ++i) {
    for (int a = 0; a < 3; ++a) {
      particles.position(a, i) = cell.wrap(particles.position(a, i), a);
    }
  }
  const double range = largest_contact_distance_ + saved_.skin;

  std::vector<std::int32_t> new_of_old(n);
  for (std::size_t i = 0; i < n; ++i) {
    new_of_old[i] = static_cast<std::int32_t>(i);
  }
  if (spatial_sort) {
    const CellList unsorted(particles.position, lengths, range);
    const std::vector<std::int32_t> order = unsorted.order_along_curve();
    particles.permute(order);
    for (std::size_t k = 0; k < n; ++k) {
      new_of_old[static_cast<std::size_t>(order[k])] = static_cast<std::int32_t>(k);
    }
  }
  const auto carried =
      built_ ? carry_springs(saved_.row_start, saved_.partner, saved_.tangential_spring, new_of_old)
             : std::vector<std::vector<CarriedSpring>>(n);

  const CellList grid(particles.position, lengths, range);
  std::vector<std::vector<std::int32_t>> stencils(grid.bin_start().size() - 1);
  for (std::size_t b = 0; b < stencils.size(); ++b) {
    stencils[b] = grid.stencil(static_cast<std::int32_t>(b));
  }

  saved_.row_start.assign(n + 1, 0);
  saved_.partner.clear();
  saved_.image.clear();
  std::vector<std::pair<std::int32_t, ImageCode>> row;
  const Eigen::Vector3d half = 0.5 * lengths;
  for (std::size_t i = 0; i < n; ++i) {
    const auto ie = static_cast<Eigen::Index>(i);
    const Eigen::Vector3d xi = particles.position.col(ie);
    row.clear();
    for (std::int32_t b : stencils[static_cast<std::size_t>(grid.bin_of(ie))]) {
      for (std::int32_t m = grid.bin_start()[static_cast<std::size_t>(b)];
           m < grid.bin_start()[static_cast<std::size_t>(b) + 1]; ++m) {
        const std::int32_t j = grid.members()[static_cast<std::size_t>(m)];
        if (j <= static_cast<std::int32_t>(i)) {
          continue;
        }
        Eigen::Vector3d r = particles.position.col(j) - xi;
        int code = 0;
        for (int a = 0; a < 3; ++a) {
          int s = 0;
          if (r[a] > half[a]) {
            s = -1;
          } else if (r[a] < -half[a]) {
            s = 1;
          }
          r[a] += s * lengths[a];
          code = 3 * code + (s + 1);
        }
        const double reach = particles.radius[ie] + particles.radius[j] + saved_.skin;
        if (r.squaredNorm() < reach * reach) {
          row.emplace_back(j, static_cast<ImageCode>(code));
        }
      }
    }
    std::sort(row.begin(), row.end());
    for (const auto& [j, code] : row) {
      saved_.partner.push_back(j);
      saved_.image.push_back(code);
    }
    saved_.row_start[i + 1] = static_cast<std::int32_t>(saved_.partner.size());
  }

  saved_.tangential_spring =
      Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(saved_.partner.size()));
  for (std::size_t i = 0; i < n; ++i) {
    for (const CarriedSpring& c : carried[i]) {
      const auto first = saved_.partner.begin() + saved_.row_start[i];
      const auto last = saved_.partner.begin() + saved_.row_start[i + 1];
      const auto hit = std::lower_bound(first, last, c.partner);
      if (hit != last && *hit == c.partner) {
        saved_.tangential_spring.col(hit - saved_.partner.begin()) = c.spring;
      }
    }
  }

  saved_.build_position = particles.position;
  saved_.build_lengths = lengths;
  saved_.displacement_bound = 0.0;
  ++saved_.build_count;
  built_ = true;
}

double NeighborList::rebuild_margin(const PeriodicCell& cell) const {
  // An unlisted pair had |r0| ≥ R_i+R_j+skin. Now |r| ≥ f_min·|r0| − |u_i| − |u_j| with f the
  // per-axis stretch since the build and u the non-affine displacements, so contact is impossible
  // while 2·u_max < f_min·skin − max(0, 1 − f_min)·(R_i+R_j).
  const double stretch = cell.lengths().cwiseQuotient(saved_.build_lengths).minCoeff();
  return stretch * saved_.skin - std::max(0.0, 1.0 - stretch) * largest_contact_distance_;
}

double NeighborList::exact_largest_displacement(const Particles& particles,
                                                const PeriodicCell& cell) const {
  const Eigen::Vector3d stretch = cell.lengths().cwiseQuotient(saved_.build_lengths);
  double largest_squared = 0.0;
  for (Eigen::Index i = 0; i < particles.position.cols(); ++i) {
    const Eigen::Vector3d u =
        particles.position.col(i) - stretch.cwiseProduct(saved_.build_position.col(i));
    largest_squared = std::max(largest_squared, u.squaredNorm());
  }
  return std::sqrt(largest_squared);
}

bool NeighborList::needs_rebuild(const Particles& particles, const PeriodicCell& cell) {
  if (!built_) {
    return true;
  }
  const double margin = rebuild_margin(cell);
  if (2.0 * saved_.displacement_bound < margin) {
    return false;
  }
  const double exact = exact_largest_displacement(particles, cell);
  if (2.0 * exact < margin) {
    saved_.displacement_bound = exact;
    return false;
  }
  return true;
}

void NeighborList::advance_bound(double largest_displacement, const Eigen::Vector3d& scale) {
  saved_.displacement_bound = saved_.displacement_bound * scale.maxCoeff() + largest_displacement;
}

NeighborList::Snapshot NeighborList::snapshot() const {
  return saved_;
}

NeighborList NeighborList::from_snapshot(const Snapshot& s, const Particles& particles) {
  NeighborList list(s.skin);
  list.set_contact_distances(particles);
  list.saved_ = s;
  list.built_ = !s.row_start.empty();
  return list;
}

}  // namespace jam::core
