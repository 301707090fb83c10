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
  visit_ranges(*this,
               [&](const char* field, double value, const auto& valid, const char* expected) {
                 if (!std::isfinite(value) || !valid(value)) {
                   throw std::invalid_argument(where + "." + field + ": expected " + expected);
                 }
               });
}

}  // namespace jam::core
