#pragma once
/// @file
/// A State's fields (State::visit) as HDF5 datasets under one group, and back: the specimens of
/// the store restore bit for bit. Scalars are scalar datasets, Vector3d a [3] dataset, a
/// Matrix3Xd an [N][3] dataset (its column-major memory is that row-major order).

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "io/field_span.hpp"
#include "store/hdf5_handle.hpp"

namespace jam::campaign {

/// Writes each visited field as a dataset at its name (slashes make subgroups) under group.
class Hdf5FieldWriter {
 public:
  explicit Hdf5FieldWriter(hid_t group) : group_(group) {}
  /// Visits one field (the types of core/io/field_span.hpp).
  template <class T>
  void operator()(const std::string& name, T& x) {
    core::write_field(*this, name, x);
  }
  /// Writes the field as a scalar, [3], [N] or [N][3] dataset; throws StoreError naming it.
  void add(const std::string& name, const core::FieldSpan& span);

 private:
  hid_t group_;
};

/// Reads each visited field from the dataset at its name under group; throws StoreError naming
/// the field when it is missing or has the wrong shape.
class Hdf5FieldReader {
 public:
  Hdf5FieldReader(hid_t group, std::string where) : group_(group), where_(std::move(where)) {}
  /// Fills one visited field (the types of core/io/field_span.hpp) from its dataset.
  template <class T>
  void operator()(const std::string& name, T& x) {
    core::read_field(*this, name, x);
  }
  /// The dataset's count (elements, or rows of an [N][3] dataset) once its shape matches.
  std::uint64_t extent(const std::string& name, core::FieldKind kind, core::FieldShape shape) const;
  /// Reads the dataset into span (sized by extent), converting to its element type.
  void fill(const std::string& name, const core::FieldSpan& span) const;

 private:
  hid_t group_;
  std::string where_;
};

}  // namespace jam::campaign
