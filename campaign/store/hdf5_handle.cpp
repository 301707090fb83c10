#include "store/hdf5_handle.hpp"

#include <algorithm>
#include <array>

namespace jam::campaign {

Handle::Handle(hid_t id, Close close, const std::string& what) : id_(id), close_(close) {
  if (id < 0) {
    throw StoreError(what);
  }
}

Handle& Handle::operator=(Handle&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0) {
      close_(id_);
    }
    id_ = std::exchange(other.id_, -1);
    close_ = other.close_;
  }
  return *this;
}

Handle::~Handle() {
  if (id_ >= 0) {
    close_(id_);
  }
}

void silence_hdf5_errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

bool link_exists(hid_t location, const std::string& path) {
  // H5Lexists needs each intermediate link to exist: walk the path.
  std::string prefix;
  std::size_t start = 0;
  if (!path.empty() && path.front() == '/') {
    prefix = "/";
    start = 1;
  }
  while (start <= path.size()) {
    const std::size_t end = path.find('/', start);
    prefix += path.substr(start, end - start);
    if (H5Lexists(location, prefix.c_str(), H5P_DEFAULT) <= 0) {
      return false;
    }
    if (end == std::string::npos) {
      return true;
    }
    prefix += '/';
    start = end + 1;
  }
  return true;
}

Handle open_group(hid_t location, const std::string& path, bool create) {
  if (!create || link_exists(location, path)) {
    return Handle(H5Gopen2(location, path.c_str(), H5P_DEFAULT), H5Gclose,
                  "cannot open group " + path);
  }
  Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property list");
  H5Pset_create_intermediate_group(links.get(), 1);
  return Handle(H5Gcreate2(location, path.c_str(), links.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                "cannot create group " + path);
}

Handle string_type(std::size_t n) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  H5Tset_size(type.get(), std::max<std::size_t>(n, 1));
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

namespace {

void write_raw_attribute(hid_t object, const std::string& name, hid_t type, hid_t space,
                         const void* data) {
  if (H5Aexists(object, name.c_str()) > 0) {
    H5Adelete(object, name.c_str());
  }
  Handle attribute(H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                   H5Aclose, "cannot create attribute " + name);
  if (H5Awrite(attribute.get(), type, data) < 0) {
    throw StoreError("cannot write attribute " + name);
  }
}

Handle scalar_space() {
  return Handle(H5Screate(H5S_SCALAR), H5Sclose, "scalar dataspace");
}

Handle vector_space(std::size_t n) {
  const std::array<hsize_t, 1> dims = {n};
  return Handle(H5Screate_simple(1, dims.data(), nullptr), H5Sclose, "dataspace");
}

Handle open_attribute(hid_t object, const std::string& name) {
  return Handle(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "missing attribute " + name);
}

}  // namespace

void write_attribute(hid_t object, const std::string& name, const std::string& value) {
  const Handle type = string_type(value.size() + 1);
  write_raw_attribute(object, name, type.get(), scalar_space().get(), value.c_str());
}

void write_attribute(hid_t object, const std::string& name, double value) {
  write_raw_attribute(object, name, H5T_NATIVE_DOUBLE, scalar_space().get(), &value);
}

void write_attribute(hid_t object, const std::string& name, std::int64_t value) {
  write_raw_attribute(object, name, H5T_NATIVE_INT64, scalar_space().get(), &value);
}

void write_attribute(hid_t object, const std::string& name,
                     const std::vector<std::int64_t>& value) {
  write_raw_attribute(object, name, H5T_NATIVE_INT64, vector_space(value.size()).get(),
                      value.data());
}

void write_attribute(hid_t object, const std::string& name, const std::vector<std::string>& value) {
  std::size_t width = 1;
  for (const auto& s : value) {
    width = std::max(width, s.size() + 1);
  }
  std::vector<char> packed(width * value.size(), '\0');
  for (std::size_t k = 0; k < value.size(); ++k) {
    value[k].copy(packed.data() + k * width, value[k].size());
  }
  const Handle type = string_type(width);
  write_raw_attribute(object, name, type.get(), vector_space(value.size()).get(), packed.data());
}

bool has_attribute(hid_t object, const std::string& name) {
  return H5Aexists(object, name.c_str()) > 0;
}

namespace {

// A fixed-length string of the stored type, read by read(memory type, buffer) (what names the
// attribute or dataset in messages); the value ends at its first NUL.
template <class Read>
std::string read_fixed_string(hid_t stored, const std::string& what, Read read) {
  if (H5Tget_class(stored) != H5T_STRING || H5Tis_variable_str(stored) > 0) {
    throw StoreError(what + " is not a fixed-length string");
  }
  const std::size_t n = H5Tget_size(stored);
  std::string value(n, '\0');
  const Handle type = string_type(n);
  if (read(type.get(), value.data()) < 0) {
    throw StoreError("cannot read " + what);
  }
  value.resize(value.find('\0') == std::string::npos ? n : value.find('\0'));
  return value;
}

}  // namespace

std::string read_string_attribute(hid_t object, const std::string& name) {
  const Handle attribute = open_attribute(object, name);
  const Handle stored(H5Aget_type(attribute.get()), H5Tclose, "attribute type " + name);
  return read_fixed_string(stored.get(), "attribute " + name, [&](hid_t type, char* buffer) {
    return H5Aread(attribute.get(), type, buffer);
  });
}

double read_double_attribute(hid_t object, const std::string& name) {
  double value = 0.0;
  if (H5Aread(open_attribute(object, name).get(), H5T_NATIVE_DOUBLE, &value) < 0) {
    throw StoreError("cannot read attribute " + name);
  }
  return value;
}

std::int64_t read_integer_attribute(hid_t object, const std::string& name) {
  std::int64_t value = 0;
  if (H5Aread(open_attribute(object, name).get(), H5T_NATIVE_INT64, &value) < 0) {
    throw StoreError("cannot read attribute " + name);
  }
  return value;
}

void write_string_dataset(hid_t location, const std::string& path, const std::string& value) {
  const Handle type = string_type(value.size() + 1);
  Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property list");
  H5Pset_create_intermediate_group(links.get(), 1);
  const Handle dataset(H5Dcreate2(location, path.c_str(), type.get(), scalar_space().get(),
                                  links.get(), H5P_DEFAULT, H5P_DEFAULT),
                       H5Dclose, "cannot create dataset " + path);
  if (H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()) < 0) {
    throw StoreError("cannot write dataset " + path);
  }
}

std::string read_string_dataset(hid_t location, const std::string& path) {
  const Handle dataset(H5Dopen2(location, path.c_str(), H5P_DEFAULT), H5Dclose,
                       "missing dataset " + path);
  const Handle stored(H5Dget_type(dataset.get()), H5Tclose, "dataset type " + path);
  return read_fixed_string(stored.get(), "dataset " + path, [&](hid_t type, char* buffer) {
    return H5Dread(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer);
  });
}

void write_text(hid_t group, const std::string& name, const std::string& value) {
  if (H5Aexists(group, name.c_str()) > 0) {
    H5Adelete(group, name.c_str());
  }
  if (H5Lexists(group, name.c_str(), H5P_DEFAULT) > 0) {
    H5Ldelete(group, name.c_str(), H5P_DEFAULT);
  }
  if (value.size() <= text_attribute_limit) {
    write_attribute(group, name, value);
  } else {
    write_string_dataset(group, name, value);
  }
}

std::string read_text(hid_t group, const std::string& name) {
  if (has_attribute(group, name)) {
    return read_string_attribute(group, name);
  }
  return read_string_dataset(group, name);
}

Handle write_dataset(hid_t location, const std::string& path, hid_t type, std::uint64_t rows,
                     std::uint64_t cols, const void* data) {
  const std::array<hsize_t, 2> dims = {rows, cols};
  const Handle space(H5Screate_simple(cols == 0 ? 1 : 2, dims.data(), nullptr), H5Sclose,
                     "dataspace of " + path);
  Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property list");
  H5Pset_create_intermediate_group(links.get(), 1);
  Handle dataset(
      H5Dcreate2(location, path.c_str(), type, space.get(), links.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, "cannot create dataset " + path);
  if (rows * std::max<std::uint64_t>(cols, 1) > 0 &&
      H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    throw StoreError("cannot write dataset " + path);
  }
  return dataset;
}

Handle write_checked_dataset(hid_t location, const std::string& path, hid_t type, std::uint64_t n,
                             const void* data) {
  const std::array<hsize_t, 1> dims = {n}, chunk = {std::max<hsize_t>(n, 1)};
  const Handle space(H5Screate_simple(1, dims.data(), nullptr), H5Sclose, "dataspace of " + path);
  Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose, "link property list");
  H5Pset_create_intermediate_group(links.get(), 1);
  const Handle create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dataset creation property list");
  if (H5Pset_chunk(create.get(), 1, chunk.data()) < 0 || H5Pset_fletcher32(create.get()) < 0) {
    throw StoreError("cannot set the checksum of dataset " + path);
  }
  Handle dataset(
      H5Dcreate2(location, path.c_str(), type, space.get(), links.get(), create.get(), H5P_DEFAULT),
      H5Dclose, "cannot create dataset " + path);
  // Parallel HDF5 writes filtered datasets collectively only (trivially so on MPI_COMM_SELF).
  const Handle transfer(H5Pcreate(H5P_DATASET_XFER), H5Pclose, "transfer property list");
#ifdef H5_HAVE_PARALLEL
  const Handle file(H5Iget_file_id(location), H5Fclose, "file of " + path);
  const Handle access(H5Fget_access_plist(file.get()), H5Pclose, "file access of " + path);
  if (H5Pget_driver(access.get()) == H5FD_MPIO) {
    H5Pset_dxpl_mpio(transfer.get(), H5FD_MPIO_COLLECTIVE);
  }
#endif
  if (n > 0 && H5Dwrite(dataset.get(), type, H5S_ALL, H5S_ALL, transfer.get(), data) < 0) {
    throw StoreError("cannot write dataset " + path);
  }
  return dataset;
}

std::pair<std::uint64_t, std::uint64_t> dataset_shape(hid_t location, const std::string& path) {
  const Handle dataset(H5Dopen2(location, path.c_str(), H5P_DEFAULT), H5Dclose,
                       "missing dataset " + path);
  const Handle space(H5Dget_space(dataset.get()), H5Sclose, "dataspace of " + path);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::array<hsize_t, 2> dims = {0, 0};
  if (rank < 0 || rank > 2) {
    throw StoreError("dataset " + path + " has an unexpected rank");
  }
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {dims[0], rank == 2 ? dims[1] : 0};
}

void read_dataset(hid_t location, const std::string& path, hid_t type, void* data) {
  const Handle dataset(H5Dopen2(location, path.c_str(), H5P_DEFAULT), H5Dclose,
                       "missing dataset " + path);
  if (H5Dread(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    throw StoreError("cannot read dataset " + path);
  }
}

}  // namespace jam::campaign
