#include "cell/periodic_cell.hpp"

#include <cmath>
#include <sstream>

namespace jam::core {

PeriodicCell::PeriodicCell(const Eigen::Vector3d& lengths)
    : PeriodicCell(lengths, Eigen::Vector3d::Zero()) {}

PeriodicCell::PeriodicCell(const Eigen::Vector3d& reference_lengths, const Eigen::Vector3d& strain)
    : reference_lengths_(reference_lengths), strain_(strain) {
  for (int a = 0; a < 3; ++a) {
    if (!(reference_lengths[a] > 0.0) || !std::isfinite(reference_lengths[a])) {
      throw std::invalid_argument("PeriodicCell: side lengths must be positive and finite");
    }
    lengths_[a] = reference_lengths_[a] * std::exp(-strain_[a]);
  }
}

Eigen::Vector3d PeriodicCell::advance(double dt, double minimum_side) {
  // Lengths follow from the accumulated strain, never from repeated products, so that an
  // isochoric path keeps V = V⁰·exp(−Σε) to the round-off of one sum.
  const Eigen::Vector3d new_strain = strain_ + strain_rate_ * dt;
  Eigen::Vector3d new_lengths;
  for (int a = 0; a < 3; ++a) {
    new_lengths[a] = reference_lengths_[a] * std::exp(-new_strain[a]);
  }
  for (int a = 0; a < 3; ++a) {
    if (!(new_lengths[a] > minimum_side)) {
      std::ostringstream msg;
      msg << "periodic cell side L" << (a + 1) << " would shrink to " << new_lengths[a]
          << " m, at or below twice the interaction range (" << minimum_side
          << " m): the minimum-image convention would fail; stop the loading earlier or use a "
             "larger cell";
      throw CellTooSmall(msg.str());
    }
  }
  const Eigen::Vector3d scale = new_lengths.cwiseQuotient(lengths_);
  strain_ = new_strain;
  lengths_ = new_lengths;
  return scale;
}

void PeriodicCell::require_sides_above(double minimum_side) const {
  for (int a = 0; a < 3; ++a) {
    if (!(lengths_[a] > minimum_side)) {
      std::ostringstream msg;
      msg << "periodic cell side L" << (a + 1) << " = " << lengths_[a]
          << " m is not above twice the interaction range (" << minimum_side
          << " m): the minimum-image convention would fail";
      throw CellTooSmall(msg.str());
    }
  }
}

double PeriodicCell::wrap(double x, int axis) const {
  const double length = lengths_[axis];
  double wrapped = x - length * std::floor(x / length);
  if (wrapped >= length) {  // x/length just below an integer rounds up
    wrapped -= length;
  }
  return wrapped;
}

}  // namespace jam::core
