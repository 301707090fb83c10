#pragma once
/// @file
/// The paper's reference values (X. He, Appl. Sci. 13:1361, 2023; SPEC §4), in one place for the
/// report's table, the figures and the comparison of stores.

#include <array>

namespace jam::analysis::paper {

/// The two compression tests the paper reports (Fig. 1): φ_0 and the φ_j of its Eq. 4 fit.
struct ReferenceCompression {
  double phi_0;
  double phi_j;
};
inline constexpr std::array<ReferenceCompression, 2> reference_compressions = {
    {{0.5233, 0.5779}, {0.5762, 0.5924}}};

/// The friction coefficient of the grains while compressed and sheared (μ = 0.5).
inline constexpr double loading_friction = 0.5;
/// The minimal jamming density φ_jm.
inline constexpr double minimal_jamming_density = 0.575;
/// The densest jamming density (the densest insertion's).
inline constexpr double densest_jamming_density = 0.63;
/// The octahedral envelope: Mohr–Coulomb with sin φ = 0.358, about 21°.
inline constexpr double sin_friction_angle = 0.358;
inline constexpr double friction_angle_deg = 21.0;
/// The critical stress ratio M = q/p' at b = 0 and at b = 1.
inline constexpr double stress_ratio_b0 = 0.814;
inline constexpr double stress_ratio_b1 = 0.640;

}  // namespace jam::analysis::paper
