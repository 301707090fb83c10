#pragma once
/// @file
/// Triply periodic cuboid deformed by a diagonal velocity gradient (SPEC §2; Yade's Cell idea:
/// the cell changes only through its velocity gradient).

#include <Eigen/Core>
#include <stdexcept>
#include <string>

namespace jam::core {

/// Raised when a side would become too short for the minimum-image convention.
class CellTooSmall : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Cuboid [0,L1)×[0,L2)×[0,L3), periodic in all three axes. Strains are true strains,
/// compression positive: ε_i = ln(L_i⁰/L_i). The velocity gradient is diag(−ε̇_i).
class PeriodicCell {
 public:
  PeriodicCell() = default;
  /// A cell of the given side lengths [m], taken as the reference (zero strain) state.
  explicit PeriodicCell(const Eigen::Vector3d& lengths);
  /// A cell in a strained state: reference lengths [m] and accumulated true strain [-].
  PeriodicCell(const Eigen::Vector3d& reference_lengths, const Eigen::Vector3d& strain);

  /// Current side lengths L = L⁰·exp(−ε) [m].
  const Eigen::Vector3d& lengths() const { return lengths_; }
  /// Side lengths at zero strain [m].
  const Eigen::Vector3d& reference_lengths() const { return reference_lengths_; }
  /// Accumulated true strain ε_i = ln(L_i⁰/L_i), compression positive [-].
  const Eigen::Vector3d& strain() const { return strain_; }
  /// Current true strain rate ε̇ [1/s], compression positive.
  const Eigen::Vector3d& strain_rate() const { return strain_rate_; }
  /// Diagonal of the velocity gradient, −ε̇ [1/s]: the affine velocity at x is (−ε̇_i·x_i).
  Eigen::Vector3d velocity_gradient() const { return -strain_rate_; }
  /// Volume L1·L2·L3 [m³].
  double volume() const { return lengths_.prod(); }
  /// Volumetric true strain ε_1+ε_2+ε_3 = ln(V⁰/V) [-].
  double volumetric_strain() const { return strain_.sum(); }

  /// Sets the strain rate [1/s] used by subsequent advance() calls (compression positive).
  void set_strain_rate(const Eigen::Vector3d& strain_rate) { strain_rate_ = strain_rate; }
  /// Advances the cell by dt [s] at the current strain rate. Returns the per-axis factor
  /// L_new/L_old by which affine positions scale. Throws CellTooSmall (state unchanged) when a side
  /// would drop to or below minimum_side [m].
  Eigen::Vector3d advance(double dt, double minimum_side);

  /// Throws CellTooSmall naming the first side that is not above minimum_side [m].
  void require_sides_above(double minimum_side) const;
  /// Wraps a coordinate into [0, L_axis).
  double wrap(double x, int axis) const;

 private:
  Eigen::Vector3d reference_lengths_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d strain_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d strain_rate_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d lengths_ = Eigen::Vector3d::Ones();
};

}  // namespace jam::core
