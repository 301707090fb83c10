#pragma once
/// @file
/// A saved specimen as a LAMMPS data file (atom_style sphere, units si), which `read_data` loads
/// with its radii, masses, box and velocities, and which jamjob --start reads back.

#include <string>

#include "io/state.hpp"

namespace jam::analysis {

/// Writes state to path (atomically, full double precision) as a LAMMPS data file in SI units:
/// a title line, "N atoms", "1 atom types", the box 0 L_a [m] per axis, then
///   Atoms # sphere: id type diameter density x y z, with id = the grain's id + 1 (LAMMPS ids
///   start at 1), type 1, diameter 2R [m], density m/(π(2R)³/6) [kg/m³] (LAMMPS derives the
///   mass from it), the centre wrapped into [0, L) [m];
///   Velocities: id vx vy vz wx wy wz, the fluctuating velocity [m/s] and spin [rad/s] at t−Δt/2.
/// Read it with `units si`, `atom_style sphere`, `boundary p p p`, `read_data FILE`. Throws
/// std::runtime_error naming path when the file cannot be written, and what exported_grains
/// throws for an inconsistent state.
void write_lammps_data(const std::string& path, const core::State& state);

}  // namespace jam::analysis
