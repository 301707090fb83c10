#pragma once
/// @file
/// The specimen a single job starts from (jamjob --start): a saved state of this code, a
/// packing made elsewhere as centres in a cube, or a LAMMPS data file.

#include <string>

#include "io/state.hpp"
#include "protocol/job.hpp"

namespace jam::campaign {

/// Reads the starting specimen at path, whichever of the three formats it is (told by its
/// content, not its name):
/// - a saved state (.jamstate, starts with the bytes JAMSTATE): taken as it is;
/// - a packing text file (the format of bench/packings/: "# N L", "N L", then N lines "x y z"
///   [m]): grains of the job's material diameter at rest in a cube of side L;
/// - a LAMMPS data file (atom_style sphere, units si, orthogonal box: a header line "N atoms"):
///   grains of the file's diameters with its velocities and spins (fluctuating velocities,
///   [m/s] and [rad/s]), ids = LAMMPS ids − 1; its densities must be the job's
///   material.density (within 1e-9 relative), since the job's material sets every mass.
/// Packings and data files become a state of the job's material and options at step 0 and zero
/// strain. Throws std::runtime_error (or std::invalid_argument) naming path and what is wrong.
core::State read_starting_specimen(const std::string& path, const core::Job& job);

}  // namespace jam::campaign
