#pragma once
/// @file
/// A job's recorded rows as one dataset per column under a group `rows/`, each with its unit and
/// meaning as attributes (h5py: f["sets/dense/00003/rows/p"][:]). Each column is one chunk with
/// a Fletcher-32 checksum, which HDF5 checks on every read: a flipped bit is an error, not a
/// number.

#include <vector>

#include "protocol/job.hpp"
#include "store/hdf5_handle.hpp"

namespace jam::campaign {

/// Writes the rows under group (creating `rows/`); step and stage as int64, the rest as double;
/// the group's attribute `format` is core::row_format_version.
void write_rows(hid_t group, const std::vector<core::Row>& rows);

/// Reads the rows written by write_rows; a column added after the group's format (1 when the
/// attribute is absent) reads as NaN. Throws StoreError naming a missing or short column.
std::vector<core::Row> read_rows(hid_t group, const std::string& where);

}  // namespace jam::campaign
