#pragma once
/// @file
/// The pair loop: evaluates the contact law over the neighbour list, written once and compiled
/// per Scene (friction, damping, uniform grains) and per observe flag.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "cell/periodic_cell.hpp"
#include "contact/contact_law.hpp"
#include "contact/contact_record.hpp"
#include "contact/scene.hpp"
#include "neighbor/neighbor_list.hpp"
#include "particles/particles.hpp"

namespace jam::core {

/// Sums over contacts gathered on observed steps only.
struct ContactSums {
  Eigen::Matrix3d force_branch =
      Eigen::Matrix3d::Zero();   ///< Σ f_i·r_j [N·m], f on b, r from g to b
  double contact_force = 0.0;    ///< Σ |f_c| over contacts [N]
  double elastic_energy = 0.0;   ///< Σ ½k_n·δ² + |f_te|²/(2k_t) [J]
  double largest_overlap = 0.0;  ///< max δ/(R_g+R_b) [-]
  std::vector<std::pair<std::int32_t, std::int32_t>> contacts;  ///< pairs with δ > 0
  /// Unit normal n from g to b of contact c at normals[c], c < contacts.size(); the entries
  /// beyond are scratch (the loop sizes it to the list's pairs once, and writes in place).
  std::vector<Eigen::Vector3d> normals;
  /// When not null, also receives every contact's forces, in the order of contacts.
  std::vector<ContactRecord>* records = nullptr;

  /// Back to no contact, keeping the buffers (records is left as it is).
  void clear() {
    force_branch.setZero();
    contact_force = elastic_energy = largest_overlap = 0.0;
    contacts.clear();
  }
};

/// Everything the pair loop reads besides the grains and the list.
struct ForceLoopInput {
  const PeriodicCell& cell;
  const Material& material;
  PairConstants uniform_constants;  ///< used when scene.uniform
  double time_step = 0.0;           ///< [s], for the tangential spring increment
};

/// Overwrites particles.force (and torque when scene.friction) with the contact forces [N] and
/// torques [N·m] at the current positions, updates the tangential springs of the list, and fills
/// sums when it is not null. Relative contact velocity: v_b − v_g + ∇v·r − (a_g ω_g + a_b ω_b)×n,
/// with a = R − δ/2 the lever arm and ∇v the cell's velocity gradient (affine part, SPEC §2).
void compute_contact_forces(const Scene& scene, const ForceLoopInput& input, Particles& particles,
                            NeighborList& list, ContactSums* sums);

}  // namespace jam::core
