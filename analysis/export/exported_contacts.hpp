#pragma once
/// @file
/// The contacts of a saved state as the viewers show them: each pair with its forces, branch and
/// sliding state (force chains in ParaView, a LAMMPS dump local for OVITO).

#include <Eigen/Core>
#include <vector>

#include "contact/contact_record.hpp"
#include "io/state.hpp"

namespace jam::analysis {

/// The contacts of a state: core::Simulation(state).contacts(), the pairs with overlap > 0 and
/// the forces the state's next step gives them (forces are not saved; they follow from the
/// positions, velocities, spins and springs). Σ (normal + tangential force)·branchᵀ / V is the
/// stress that step records. Throws what core::Simulation's restoring constructor throws for an
/// inconsistent state.
std::vector<core::ContactRecord> exported_contacts(const core::State& state);

/// The Love stress of contacts in a cell of volume [m³]: (1/V)·Σ f·rᵀ [Pa], f on the second
/// grain, r from the first to the second, compression positive.
Eigen::Matrix3d contact_stress(const std::vector<core::ContactRecord>& contacts, double volume);

}  // namespace jam::analysis
