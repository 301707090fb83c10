#pragma once
/// @file
/// Which parts of the contact law a scene needs; each combination is its own compiled kernel.

#include "material/material.hpp"
#include "particles/particles.hpp"

namespace jam::core {

/// The parts of the force computation a scene switches on.
struct Scene {
  bool friction = true;  ///< μ > 0: tangential springs, torques, spin integration
  bool damped = true;    ///< β_n or β_t > 0: dashpots
  bool uniform = true;   ///< one radius and mass for all grains: pair constants computed once

  /// The scene of a material and a set of grains.
  static Scene of(const Material& material, const Particles& particles) {
    return {material.friction > 0.0, material.damped(), particles.uniform()};
  }
};

}  // namespace jam::core
