#include "store/hdf5_fields.hpp"

namespace jam::campaign {

namespace {

void write_scalar(hid_t group, const std::string& name, hid_t type, const void* value) {
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar dataspace");
  Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property list");
  H5Pset_create_intermediate_group(links.get(), 1);
  const Handle dataset(
      H5Dcreate2(group, name.c_str(), type, space.get(), links.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, "cannot create dataset " + name);
  if (H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value) < 0) {
    throw StoreError("cannot write dataset " + name);
  }
}

hid_t native_type(core::FieldKind kind) {
  switch (kind) {
    case core::FieldKind::f64:
      return H5T_NATIVE_DOUBLE;
    case core::FieldKind::i64:
      return H5T_NATIVE_INT64;
    case core::FieldKind::i32:
      return H5T_NATIVE_INT32;
    case core::FieldKind::u8:
      break;
  }
  return H5T_NATIVE_UINT8;
}

}  // namespace

void Hdf5FieldWriter::add(const std::string& name, const core::FieldSpan& span) {
  const hid_t type = native_type(span.kind);
  if (span.shape == core::FieldShape::scalar) {
    write_scalar(group_, name, type, span.data);
  } else {
    const bool triples = span.shape == core::FieldShape::triples;
    write_dataset(group_, name, type, span.count, triples ? 3 : 0, span.data);
  }
}

std::uint64_t Hdf5FieldReader::extent(const std::string& name, core::FieldKind,
                                      core::FieldShape shape) const {
  if (!link_exists(group_, name)) {
    throw StoreError(where_ + ": missing field " + name);
  }
  const auto [rows, cols] = dataset_shape(group_, name);
  switch (shape) {
    case core::FieldShape::scalar:
      return 1;
    case core::FieldShape::triple:
      if (rows != 3 || cols != 0) {
        throw StoreError(where_ + ": field " + name + " is not a 3-vector");
      }
      return 3;
    case core::FieldShape::list:
      if (cols != 0) {
        throw StoreError(where_ + ": field " + name + " is not one-dimensional");
      }
      return rows;
    case core::FieldShape::triples:
      break;
  }
  if (cols != 3) {
    throw StoreError(where_ + ": field " + name + " is not an [N][3] array");
  }
  return rows;
}

void Hdf5FieldReader::fill(const std::string& name, const core::FieldSpan& span) const {
  read_dataset(group_, name, native_type(span.kind), span.data);
}

}  // namespace jam::campaign
