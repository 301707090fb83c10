#pragma once
/// @file
/// A saved specimen as one frame of a LAMMPS text dump, read by OVITO (and LAMMPS's rerun), and
/// its contacts as a LAMMPS dump local.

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

/// Writes the contacts of state (exported_contacts) to path (atomically, full double precision)
/// as one frame of a LAMMPS `dump local` in SI units:
///   ITEM: TIMESTEP / ITEM: NUMBER OF ENTRIES / ITEM: BOX BOUNDS pp pp pp (0 L_a [m]) /
///   ITEM: ENTRIES index id1 id2 fx fy fz fnx fny fnz ftx fty ftz rx ry rz overlap sliding,
/// one line per contact in the order of the list: the grains' ids + 1 (as in write_lammps_dump),
/// the force on id2 by id1 [N], its normal and tangential parts [N], the branch from id1's centre
/// to id2's (minimum image) [m], the overlap [m] and 1 when the contact slides. Σ f·rᵀ over the
/// lines divided by the box volume is the Love stress [Pa]. The layout is the one LAMMPS's own
/// `dump local` writes (of `compute pair/local`, say), so readers of that format take it. Throws
/// std::runtime_error naming path when the file cannot be written, and what exported_contacts
/// throws.
void write_lammps_contacts_dump(const std::string& path, const core::State& state);

}  // namespace jam::analysis
