#pragma once
/// @file
/// A saved specimen for ParaView: the grains as a VTK XML UnstructuredGrid (.vtu) in appended
/// binary form, the periodic cell as a drawable box, and a .pvd collection of several
/// specimens.

#include <string>
#include <vector>

#include "io/state.hpp"

namespace jam::analysis {

/// Writes state to path as a .vtu with its arrays in one raw appended block (little-endian,
/// UInt64 byte counts, full double precision; written atomically): one VTK_VERTEX cell per
/// grain at its centre wrapped into [0, L) [m], in the state's grain order, with point data
/// radius [m], velocity [m/s] (the fluctuating velocity at t−Δt/2, without the cell's affine
/// field), spin [rad/s] (at t−Δt/2), id, and coordination (contacts with overlap > 0, see
/// exported_grains). Field data: box, the current sides L1 L2 L3 [m]; strain, the true strains
/// ε_a (compression positive); TimeValue, the simulated time [s].
/// Spheres in ParaView: Glyph filter, Glyph Type Sphere, Scale Array radius, Scale Factor 2.
/// Throws std::runtime_error naming path when the file cannot be written, and what
/// exported_grains throws for an inconsistent state.
void write_vtu(const std::string& path, const core::State& state);

/// Writes the periodic cell [0, L1]×[0, L2]×[0, L3] [m] of state to path as a .vtu of one
/// VTK_HEXAHEDRON (8 corners), which ParaView draws as the box (representation Outline or
/// Wireframe). Throws std::runtime_error naming path when the file cannot be written.
void write_box_vtu(const std::string& path, const core::State& state);

/// Writes the contacts of state (exported_contacts) to path as a .vtu of one VTK_LINE cell per
/// contact, in the order of the list: from the first grain's centre wrapped into [0, L) to that
/// centre plus the branch [m], so a contact across a face reaches out of the cell to the image
/// it touches. Cell data: normal_force |f_n| [N], tangential_force |f_t| [N], force (f_n + f_t
/// on the second grain) [N], normal (unit branch), overlap [m], sliding (1 at the Coulomb cap),
/// id1 and id2 (the grains' ids). Field data: box, strain and TimeValue as write_vtu, and stress,
/// the 3×3 Love stress of these contacts [Pa] (row-major, compression positive). Force chains in
/// ParaView: Cell Data to Point Data, Extract Surface, then Tube (or a Line Width), coloured and
/// sized by normal_force (scripts/force-chains).
/// Throws std::runtime_error naming path when the file cannot be written, and what
/// exported_contacts throws.
void write_contacts_vtu(const std::string& path, const core::State& state);

/// One file of a .pvd collection: its path relative to the .pvd and its block name.
struct CollectionEntry {
  std::string file;
  std::string name;
};

/// Writes a ParaView collection (.pvd) at path that opens every entry at once, one block (part)
/// each, named by entry.name. Throws std::runtime_error naming path when it cannot be written.
void write_pvd(const std::string& path, const std::vector<CollectionEntry>& entries);

}  // namespace jam::analysis
