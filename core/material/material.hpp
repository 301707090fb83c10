#pragma once
/// @file
/// Grain material and contact-law parameters (paper Table 1; SPEC §1). SI units throughout.

#include <string>

namespace jam::core {

/// Material of the grains and parameters of the linear spring–dashpot–slider contact law.
/// Defaults are the paper's (X. He 2023, Table 1), κ read literally as k_n/k_t = 0.5.
struct Material {
  double diameter = 1.7e-4;         ///< grain diameter D [m] (monodisperse default)
  double density = 2650.0;          ///< grain density ρ [kg/m³]
  double young_modulus = 0.5e9;     ///< E [Pa]; stresses are reported as σ/E
  double stiffness_ratio = 0.5;     ///< κ = k_n/k_t [-]
  double normal_damping = 0.2;      ///< β_n, damping ratio of the normal dashpot [-]
  double tangential_damping = 0.2;  ///< β_t, damping ratio of the tangential dashpot [-]
  double friction = 0.5;            ///< μ, Coulomb slider |f_t| ≤ μ|f_n| [-]
  bool no_tension = true;           ///< clip a negative total normal force (spring + dashpot) to 0

  /// Normal stiffness k_n = (π/2)·E·D* [N/m] for a pair of diameters, D* = D_g·D_b/(D_g+D_b).
  double normal_stiffness(double diameter_g, double diameter_b) const;
  /// (π/2)·E [Pa]: k_n per unit reduced diameter.
  double stiffness_per_reduced_diameter() const;
  /// Tangential stiffness k_t = k_n/κ [N/m].
  double tangential_stiffness(double diameter_g, double diameter_b) const;
  /// Mass of a sphere of diameter d, ρπd³/6 [kg].
  double grain_mass(double d) const;
  /// True when any dashpot is active.
  bool damped() const { return normal_damping > 0.0 || tangential_damping > 0.0; }

  /// Calls v(name, field, valid, expected) for every numeric field, valid(x) its range and
  /// expected its description: the one list of the material's ranges, which validate() and the
  /// job reader check. Self is Material or const Material.
  template <class Self, class Visitor>
  static void visit_ranges(Self& m, Visitor&& v) {
    const auto positive = [](double x) { return x > 0.0; };
    const auto damping = [](double x) { return x >= 0.0 && x < 1.0; };
    v("diameter", m.diameter, positive, "a positive length in m");
    v("density", m.density, positive, "a positive density in kg/m^3");
    v("young_modulus", m.young_modulus, positive, "a positive modulus in Pa");
    v("stiffness_ratio", m.stiffness_ratio, positive, "kappa = k_n/k_t > 0");
    v("normal_damping", m.normal_damping, damping, "a damping ratio in [0, 1)");
    v("tangential_damping", m.tangential_damping, damping, "a damping ratio in [0, 1)");
    v(
        "friction", m.friction, [](double x) { return x >= 0.0; }, "a coefficient >= 0");
  }
  /// Throws std::invalid_argument naming the first field out of range (prefix: where it came from).
  void validate(const std::string& where = "material") const;
};

}  // namespace jam::core
