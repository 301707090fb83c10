#pragma once
/// @file
/// Stable time step of a packing from what each grain carries (SPEC §1; the idea of PFC's and
/// Yade's GlobalStiffnessTimeStepper, made a bound).
///
/// Linearised about the current contacts, the grains obey M ẍ + C ẋ + K x = 0 with x the 6N
/// translations and rotations, K = Σ_c B_cᵀ D_c B_c and C likewise with the dashpots. The
/// leapfrog scheme with the dashpot on the half-step velocity is stable for a mode of stiffness
/// k_x = xᵀKx/xᵀMx and damping c_x = xᵀCx/xᵀMx when Δt²·k_x + 2Δt·c_x < 4. Each contact couples
/// two grains, so (Cauchy–Schwarz) xᵀKx ≤ 2 Σ_i x_iᵀ G_i x_i with G_i the grain's own 6×6 sum of
/// its contacts: k_x ≤ K̄ = 2 max_i λ_max(M_i^-½ G_i M_i^-½), and c_x ≤ C̄ likewise. Then
/// Δt < (√(C̄² + 4K̄) − C̄)/K̄. For an isolated pair this is exactly the pair limit of both modes
/// (normal, and tangential–rotational with 1/m_eff = 1/m_g + 1/m_b + R_g²/I_g + R_b²/I_b); for a
/// grain with many contacts it is lower. The 6×6 eigenvalue is bounded through its translation,
/// rotation and coupling blocks, so the bound never exceeds the true limit.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "material/material.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particles.hpp"

namespace jam::core {

/// One grain's 6×6 sum of its contacts for one kind of coefficient (springs [N/m] or dashpots
/// [N·s/m]), kept as its translation block, rotation block and the vector w of the coupling
/// block −[w]×; n is the unit normal from the grain towards its partner, a the lever arm [m].
struct GrainBlocks {
  Eigen::Matrix3d translation = Eigen::Matrix3d::Zero();  ///< Σ k_n·nnᵀ + k_t·(I − nnᵀ)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Zero();     ///< Σ k_t·a²·(I − nnᵀ)
  Eigen::Vector3d coupling = Eigen::Vector3d::Zero();     ///< Σ k_t·a·n
  std::int64_t contacts = 0;                              ///< contacts added

  /// Adds a contact of normal n, normal and tangential coefficients and lever arm [m].
  void add(const Eigen::Vector3d& n, double normal, double tangential, double arm);
  /// Upper bound of λ_max(M^-½ G M^-½) [1/s² for springs, 1/s for dashpots] for a grain of mass
  /// [kg] and inertia [kg·m²]; each block's eigenvalue exact, or bounded in a few flops.
  double largest_eigenvalue_bound(double mass, double inertia, bool exact_blocks) const;
};

/// The grains' blocks packing_time_step works in (public only so that a caller can keep them). A
/// caller that computes the limit at every neighbour rebuild keeps one, so that no call
/// allocates and faults in fresh memory (2.8 MB for 8000 grains; docs/physics.md gives its cost).
struct PackingTimeStepWork {
  std::vector<GrainBlocks> stiffness;  ///< springs of each grain
  std::vector<GrainBlocks> damping;    ///< dashpots of each grain (damped materials)
};

/// The packing's stable step and the grain that sets it.
struct PackingTimeStep {
  double limit = std::numeric_limits<double>::infinity();  ///< [s]; infinite without contacts
  std::int64_t grain = -1;    ///< storage index of the stiffest grain, −1 without contacts
  std::int64_t contacts = 0;  ///< contacts of that grain
};

/// Stable time step [s] of the grains (radii, masses, inertias from particles) at positions [m]
/// in a periodic cuboid of side lengths [m], with the given touching pairs (storage indices,
/// compared through the minimum image). Lever arms are taken as the radii (the true arm R − δ/2
/// is shorter, so the bound stays safe); friction off drops the tangential springs and dashpots.
/// Each block's largest eigenvalue is first bounded from its trace and spread in a few flops
/// (a limit up to about 15 % lower); only when that limit is below exact_below [s] are the
/// eigenvalues computed (infinity: always exact; the step in use: exact only where it would be
/// lowered). Undamped materials skip the dashpot blocks.
PackingTimeStep packing_time_step(
    const Material& material, const Particles& particles, const Eigen::Matrix3Xd& positions,
    const Eigen::Vector3d& lengths,
    const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts, bool with_friction,
    double exact_below = std::numeric_limits<double>::infinity());
/// The same limit, computed in work's blocks (the result does not depend on what they held).
PackingTimeStep packing_time_step(
    const Material& material, const Particles& particles, const Eigen::Matrix3Xd& positions,
    const Eigen::Vector3d& lengths,
    const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts, bool with_friction,
    double exact_below, PackingTimeStepWork& work);

/// Pairs of the list whose grains of the given radii [m] overlap at positions [m] in a cuboid of
/// side lengths [m] (storage indices, g < b), by the minimum image.
std::vector<std::pair<std::int32_t, std::int32_t>> touching_pairs(const Eigen::Matrix3Xd& positions,
                                                                  const Eigen::VectorXd& radius,
                                                                  const Eigen::Vector3d& lengths,
                                                                  const NeighborList& list);
/// The same pairs, written into pairs (cleared first; its capacity is kept).
void touching_pairs(const Eigen::Matrix3Xd& positions, const Eigen::VectorXd& radius,
                    const Eigen::Vector3d& lengths, const NeighborList& list,
                    std::vector<std::pair<std::int32_t, std::int32_t>>& pairs);

}  // namespace jam::core
