#pragma once
/// @file
/// A saved specimen as one frame of a LAMMPS text dump, read by OVITO (and LAMMPS's rerun).

#include <string>

#include "io/state.hpp"

namespace jam::analysis {

/// Writes state to path (atomically, full double precision) as a LAMMPS text dump in SI units:
///   ITEM: TIMESTEP (the state's step) / ITEM: NUMBER OF ATOMS / ITEM: BOX BOUNDS pp pp pp with
///   0 L_a [m] per axis / ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz
///   c_coordination,
/// one line per grain in the state's order: its id + 1 (LAMMPS ids start at 1), type 1, centre
/// wrapped into [0, L) [m], radius [m], fluctuating velocity at t−Δt/2 [m/s], spin at t−Δt/2
/// [rad/s], and the number of contacts with overlap > 0 (see exported_grains). OVITO maps the
/// columns to Particle Identifier, Particle Type, Position, Radius, Velocity, Angular Velocity
/// and a c_coordination property, and draws the periodic cell from the box bounds. LAMMPS reads
/// it with `read_dump FILE STEP x y z vx vy vz box yes add keep` (read_dump takes no radius: the
/// .data file carries it). Throws std::runtime_error naming path when the file cannot be
/// written, and what exported_grains throws for an inconsistent state.
void write_lammps_dump(const std::string& path, const core::State& state);

}  // namespace jam::analysis
