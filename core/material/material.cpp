#include "material/material.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace jam::core {

double Material::stiffness_per_reduced_diameter() const {
  return 0.5 * std::numbers::pi * young_modulus;
}

double Material::normal_stiffness(double diameter_g, double diameter_b) const {
  return stiffness_per_reduced_diameter() * (diameter_g * diameter_b / (diameter_g + diameter_b));
}

double Material::tangential_stiffness(double diameter_g, double diameter_b) const {
  return normal_stiffness(diameter_g, diameter_b) / stiffness_ratio;
}

double Material::grain_mass(double d) const {
  return density * std::numbers::pi * d * d * d / 6.0;
}

void Material::validate(const std::string& where) const {
  auto require = [&](bool ok, const char* field, const char* expected) {
    if (!ok) {
      throw std::invalid_argument(where + "." + field + ": expected " + expected);
    }
  };
  require(std::isfinite(diameter) && diameter > 0.0, "diameter", "a positive length in m");
  require(std::isfinite(density) && density > 0.0, "density", "a positive density in kg/m^3");
  require(std::isfinite(young_modulus) && young_modulus > 0.0, "young_modulus",
          "a positive modulus in Pa");
  require(std::isfinite(stiffness_ratio) && stiffness_ratio > 0.0, "stiffness_ratio",
          "kappa = k_n/k_t > 0");
  require(std::isfinite(normal_damping) && normal_damping >= 0.0 && normal_damping < 1.0,
          "normal_damping", "a damping ratio in [0, 1)");
  require(
      std::isfinite(tangential_damping) && tangential_damping >= 0.0 && tangential_damping < 1.0,
      "tangential_damping", "a damping ratio in [0, 1)");
  require(std::isfinite(friction) && friction >= 0.0, "friction", "a coefficient >= 0");
}

}  // namespace jam::core
