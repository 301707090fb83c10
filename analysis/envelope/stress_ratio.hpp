#pragma once
/// @file
/// The stress ratio M(b) = q/p on a failure envelope at intermediate principal stress ratio
/// b = (σ2 − σ3)/(σ1 − σ3): the critical q/p' of a shear test at that b when the envelope is
/// fitted to the critical states. The Lode angle of b is tan θ = √3·b/(2 − b)
/// (octahedral_plane.hpp) and q/p = √(3/2)·ρ/p with ρ/p = envelope_radius(criterion, constant, θ).
/// For Mohr–Coulomb with sin φ = s this is M(b) = 6·s·√(1 − b + b²)/(3 + (2b − 1)·s):
/// 6s/(3 − s) at b = 0 (triaxial compression) and 6s/(3 + s) at b = 1 (triaxial extension).

#include "envelope/failure_criteria.hpp"

namespace jam::analysis {

/// The Lode angle θ [rad, in [0, π/3]] of the intermediate ratio b ∈ [0, 1]: tan θ = √3·b/(2 − b).
/// Throws std::invalid_argument for b outside [0, 1].
double lode_angle_of_intermediate_ratio(double b);

/// q/p [-] on the criterion's envelope of the given constant (sin φ, η_LD or η_MN) at
/// intermediate ratio b ∈ [0, 1]; compression positive, q = √(3·J₂) ≥ 0. Throws
/// std::invalid_argument for b outside [0, 1] or a constant outside admissible_constants.
double critical_stress_ratio(FailureCriterion criterion, double constant, double b);

}  // namespace jam::analysis
