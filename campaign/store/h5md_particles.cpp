#include "store/h5md_particles.hpp"

#include <cstdio>
#include <vector>

#include "cell/periodic_cell.hpp"
#include "store/hdf5_handle.hpp"
#include "version/build_info.hpp"

namespace jam::campaign {

namespace {

constexpr double nanometres_per_metre = 1e9;

// A variable-length string type (h5py reads its values as str, not bytes).
Handle variable_string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// Attribute name on object: the strings values, a scalar when scalar is true.
void write_string_attribute(hid_t object, const std::string& name,
                            const std::vector<std::string>& values, bool scalar) {
  const Handle type = variable_string_type();
  const hsize_t count = values.size();
  const Handle space(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr),
                     H5Sclose, "attribute space " + name);
  if (H5Aexists(object, name.c_str()) > 0) {
    H5Adelete(object, name.c_str());
  }
  const Handle attribute(
      H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
      "cannot create attribute " + name);
  std::vector<const char*> pointers;
  for (const auto& v : values) {
    pointers.push_back(v.c_str());
  }
  if (H5Awrite(attribute.get(), type.get(), pointers.data()) < 0) {
    throw StoreError("cannot write attribute " + name);
  }
}

void write_unit(hid_t object, const std::string& unit) {
  write_string_attribute(object, "unit", {unit}, true);
}

// A dataset of the given shape and memory type, written whole.
Handle write_array(hid_t location, const std::string& path, hid_t type,
                   const std::vector<hsize_t>& shape, const void* data) {
  const Handle space(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr),
                     H5Sclose, "dataspace of " + path);
  Handle set(
      H5Dcreate2(location, path.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose, "cannot create " + path);
  if (H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
    throw StoreError("cannot write " + path);
  }
  return set;
}

void link(hid_t file, const std::string& from, const std::string& to) {
  if (H5Lcreate_hard(file, from.c_str(), file, to.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0) {
    throw StoreError("cannot link " + to + " to " + from);
  }
}

}  // namespace

void write_h5md_metadata(hid_t file) {
  const Handle h5md = open_group(file, "/h5md", true);
  write_attribute(h5md.get(), "version", std::vector<std::int64_t>{1, 1});
  for (const char* who : {"/h5md/author", "/h5md/creator"}) {
    const Handle group = open_group(file, who, true);
    write_string_attribute(group.get(), "name", {"jamcampaign"}, true);
  }
  const Handle creator = open_group(file, "/h5md/creator", false);
  write_string_attribute(creator.get(), "version", {core::project_version()}, true);
  const Handle units = open_group(file, "/h5md/modules/units", true);
  write_attribute(units.get(), "version", std::vector<std::int64_t>{1, 0});
}

void write_h5md_particles(hid_t file, const std::string& path, const core::State& state) {
  const core::PeriodicCell cell(state.reference_lengths, state.strain);
  const auto n = static_cast<hsize_t>(state.position.cols());
  const Handle group = open_group(file, path, true);

  // One frame: step and time under position, linked into velocity and box/edges.
  const Handle position = open_group(file, path + "/position", true);
  const std::int64_t step = state.step;
  write_array(file, path + "/position/step", H5T_NATIVE_INT64, {1}, &step);
  const Handle time =
      write_array(file, path + "/position/time", H5T_NATIVE_DOUBLE, {1}, &state.time);
  write_unit(time.get(), "s");
  Eigen::Matrix3Xd wrapped(3, state.position.cols());
  for (Eigen::Index i = 0; i < state.position.cols(); ++i) {
    for (int a = 0; a < 3; ++a) {
      wrapped(a, i) = cell.wrap(state.position(a, i), a) * nanometres_per_metre;
    }
  }
  const Handle value =
      write_array(file, path + "/position/value", H5T_NATIVE_DOUBLE, {1, n, 3}, wrapped.data());
  write_unit(value.get(), "nm");

  open_group(file, path + "/velocity", true);
  for (const char* clock : {"step", "time"}) {
    link(file, path + "/position/" + clock, path + "/velocity/" + clock);
  }
  const Handle velocity = write_array(file, path + "/velocity/value", H5T_NATIVE_DOUBLE, {1, n, 3},
                                      state.velocity.data());
  write_unit(velocity.get(), "m s-1");

  const Handle box = open_group(file, path + "/box", true);
  write_attribute(box.get(), "dimension", std::int64_t{3});
  write_string_attribute(box.get(), "boundary", {"periodic", "periodic", "periodic"}, false);
  open_group(file, path + "/box/edges", true);
  for (const char* clock : {"step", "time"}) {
    link(file, path + "/position/" + clock, path + "/box/edges/" + clock);
  }
  Eigen::Matrix3d edges = Eigen::Matrix3d::Zero();
  for (int a = 0; a < 3; ++a) {
    edges(a, a) = cell.lengths()[a] * nanometres_per_metre;
  }
  const Handle edge_value =
      write_array(file, path + "/box/edges/value", H5T_NATIVE_DOUBLE, {1, 3, 3}, edges.data());
  write_unit(edge_value.get(), "nm");

  const Eigen::VectorXd radius = state.radius * nanometres_per_metre;
  write_unit(write_array(file, path + "/radius", H5T_NATIVE_DOUBLE, {n}, radius.data()).get(),
             "nm");
  write_unit(write_array(file, path + "/mass", H5T_NATIVE_DOUBLE, {n}, state.mass.data()).get(),
             "kg");
  write_unit(write_array(file, path + "/spin", H5T_NATIVE_DOUBLE, {n, 3}, state.spin.data()).get(),
             "rad s-1");
  write_array(file, path + "/id", H5T_NATIVE_INT64, {n}, state.id.data());
}

void write_h5md_file(const std::string& path, const core::State& state,
                     const std::string& specimen) {
  silence_hdf5_errors();
  const std::string temporary = path + ".tmp";
  try {
    {
      const Handle file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                        H5Fclose, path + ": cannot create " + temporary);
      write_h5md_metadata(file.get());
      write_h5md_particles(file.get(), "/particles/trajectory", state);
      const Handle group = open_group(file.get(), "/particles/trajectory", false);
      write_string_attribute(group.get(), "specimen", {specimen}, true);
    }
    if (std::rename(temporary.c_str(), path.c_str()) != 0) {
      throw StoreError(path + ": cannot rename " + temporary + " over it");
    }
  } catch (const StoreError& e) {
    std::remove(temporary.c_str());
    throw StoreError(path + ": " + e.what());
  }
}

}  // namespace jam::campaign
