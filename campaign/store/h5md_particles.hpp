#pragma once
/// @file
/// A saved specimen as an H5MD 1.1 particles group that H5MD readers (MDAnalysis, h5py, h5dump)
/// open: the view of each specimen in the store, and the standalone .h5md file of an export.

#include <hdf5.h>

#include <string>

#include "io/state.hpp"

namespace jam::campaign {

/// Writes the H5MD 1.1 root metadata into file: /h5md (version 1 1), /h5md/author and
/// /h5md/creator (name jamcampaign, the project's version), and /h5md/modules/units (version
/// 1 0), which declares that every element's `unit` attribute (a variable-length string) gives
/// its unit.
void write_h5md_metadata(hid_t file);

/// Writes state as the H5MD particles group at path (created with its parents), one frame at
/// the state's step and time [s]:
///   box: dimension 3, boundary periodic ×3, edges/{step,time,value} with value [1][3][3] the
///     diagonal matrix of the current sides [nm];
///   position/{step,time,value}: centres wrapped into the cell, [1][N][3] [nm];
///   velocity/{step,time,value}: fluctuating velocities at t−Δt/2, [1][N][3] [m s-1];
///   radius [N] [nm], mass [N] [kg], spin [N][3] [rad s-1], id [N] (time-independent).
/// Lengths are in nm, not m, because MDAnalysis knows no metre (it reads Å, nm, pm, fm).
/// step and time are written once, under position, and hard-linked into the other elements.
/// Throws StoreError naming the object that cannot be written.
void write_h5md_particles(hid_t file, const std::string& path, const core::State& state);

/// Writes state as a standalone H5MD file at path (atomically: path + ".tmp", then renamed):
/// the metadata and the particles group /particles/trajectory (the name MDAnalysis opens
/// without a topology: `MDAnalysis.Universe(path)`), whose attribute `specimen` names it.
/// Throws StoreError naming path on failure.
void write_h5md_file(const std::string& path, const core::State& state,
                     const std::string& specimen);

}  // namespace jam::campaign
