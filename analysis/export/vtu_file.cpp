#include "export/vtu_file.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <vector>

#include "cell/periodic_cell.hpp"
#include "export/atomic_text_file.hpp"
#include "export/exported_contacts.hpp"
#include "export/exported_grains.hpp"

namespace jam::analysis {

namespace {

// The arrays of a .vtu in appended form: each DataArray tag gives its offset into one raw block
// that follows the XML, where each array is its byte count (UInt64) then its bytes.
class AppendedArrays {
 public:
  // A DataArray tag for count tuples of components values each, stored contiguously; tuples of
  // field data carry their count.
  template <class Value>
  void add(std::ostream& out, const char* type, const char* name, const Value* values,
           Eigen::Index count, int components, bool field_data) {
    out << "        <DataArray type=\"" << type << "\" Name=\"" << name
        << "\" NumberOfComponents=\"" << components << "\"";
    if (field_data) {
      out << " NumberOfTuples=\"" << count << "\"";
    }
    out << " format=\"appended\" offset=\"" << block_.size() << "\"/>\n";
    const std::uint64_t bytes = static_cast<std::uint64_t>(count) * components * sizeof(Value);
    append(&bytes, sizeof bytes);
    append(values, bytes);
  }
  // The AppendedData element, after the last tag.
  void write(std::ostream& out) const {
    out << "  <AppendedData encoding=\"raw\">\n   _";
    out.write(block_.data(), static_cast<std::streamsize>(block_.size()));
    out << "\n  </AppendedData>\n";
  }

 private:
  void append(const void* data, std::uint64_t bytes) {
    const auto* first = static_cast<const char*>(data);
    block_.insert(block_.end(), first, first + bytes);
  }
  std::vector<char> block_;
};

const char* vtk_header =
    "<?xml version=\"1.0\"?>\n"
    "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
    "header_type=\"UInt64\">\n"
    "  <UnstructuredGrid>\n";

// The field data of a specimen's time and cell: box (the current sides), strain and TimeValue.
void add_specimen_fields(std::ostream& out, AppendedArrays& arrays, const Eigen::Vector3d& lengths,
                         const core::State& state) {
  const double time = state.time;
  arrays.add(out, "Float64", "box", lengths.data(), 1, 3, true);
  arrays.add(out, "Float64", "strain", state.strain.data(), 1, 3, true);
  arrays.add(out, "Float64", "TimeValue", &time, 1, 1, true);
}

// A piece's points and cells after its data arrays, then the appended block and the file's end.
void finish_piece(std::ostream& out, AppendedArrays& arrays, const double* points,
                  Eigen::Index point_count, const std::int64_t* connectivity,
                  const std::int64_t* offsets, const std::uint8_t* types, Eigen::Index cells) {
  out << "      <Points>\n";
  arrays.add(out, "Float64", "position", points, point_count, 3, false);
  out << "      </Points>\n      <Cells>\n";
  arrays.add(out, "Int64", "connectivity", connectivity, cells > 0 ? offsets[cells - 1] : 0, 1,
             false);
  arrays.add(out, "Int64", "offsets", offsets, cells, 1, false);
  arrays.add(out, "UInt8", "types", types, cells, 1, false);
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  arrays.write(out);
  out << "</VTKFile>\n";
}

}  // namespace

void write_vtu(const std::string& path, const core::State& state) {
  const ExportedGrains grains = exported_grains(state);
  const Eigen::Index n = grains.position.cols();
  std::vector<std::int64_t> connectivity(static_cast<std::size_t>(n)), offsets(connectivity.size());
  for (std::size_t i = 0; i < connectivity.size(); ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i) + 1;
  }
  const std::vector<std::uint8_t> vertex_types(connectivity.size(), 1);  // VTK_VERTEX

  write_text_file_atomically(path, [&](std::ostream& out) {
    AppendedArrays arrays;
    out << vtk_header << "    <FieldData>\n";
    add_specimen_fields(out, arrays, grains.lengths, state);
    out << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << n << "\">\n"
        << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    arrays.add(out, "Float64", "radius", state.radius.data(), n, 1, false);
    arrays.add(out, "Float64", "velocity", state.velocity.data(), n, 3, false);
    arrays.add(out, "Float64", "spin", state.spin.data(), n, 3, false);
    arrays.add(out, "Int64", "id", state.id.data(), n, 1, false);
    arrays.add(out, "Int32", "coordination", grains.coordination.data(), n, 1, false);
    out << "      </PointData>\n";
    finish_piece(out, arrays, grains.position.data(), n, connectivity.data(), offsets.data(),
                 vertex_types.data(), n);
  });
}

void write_contacts_vtu(const std::string& path, const core::State& state) {
  const ExportedGrains grains = exported_grains(state);
  const std::vector<core::ContactRecord> contacts = exported_contacts(state);
  const auto m = static_cast<Eigen::Index>(contacts.size());
  Eigen::Matrix3Xd ends(3, 2 * m), force(3, m), normal(3, m);
  std::vector<double> normal_force(contacts.size()), tangential_force(contacts.size()),
      overlap(contacts.size());
  std::vector<std::uint8_t> sliding(contacts.size()), line_types(contacts.size(), 3);  // VTK_LINE
  std::vector<std::int64_t> id1(contacts.size()), id2(contacts.size()),
      connectivity(2 * contacts.size()), offsets(contacts.size());
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const core::ContactRecord& k = contacts[c];
    const auto e = static_cast<Eigen::Index>(c);
    ends.col(2 * e) = grains.position.col(k.first);
    ends.col(2 * e + 1) = grains.position.col(k.first) + k.branch;
    force.col(e) = k.normal_force + k.tangential_force;
    normal.col(e) = k.branch.normalized();
    normal_force[c] = k.normal_force.norm();
    tangential_force[c] = k.tangential_force.norm();
    overlap[c] = k.overlap;
    sliding[c] = k.sliding ? 1 : 0;
    id1[c] = state.id[static_cast<std::size_t>(k.first)];
    id2[c] = state.id[static_cast<std::size_t>(k.second)];
    connectivity[2 * c] = 2 * static_cast<std::int64_t>(c);
    connectivity[2 * c + 1] = 2 * static_cast<std::int64_t>(c) + 1;
    offsets[c] = 2 * static_cast<std::int64_t>(c) + 2;
  }
  const core::PeriodicCell cell(state.reference_lengths, state.strain);
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> stress =
      contact_stress(contacts, cell.volume());

  write_text_file_atomically(path, [&](std::ostream& out) {
    AppendedArrays arrays;
    out << vtk_header << "    <FieldData>\n";
    add_specimen_fields(out, arrays, grains.lengths, state);
    arrays.add(out, "Float64", "stress", stress.data(), 1, 9, true);
    out << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << 2 * m << "\" NumberOfCells=\"" << m << "\">\n"
        << "      <CellData Scalars=\"normal_force\" Vectors=\"force\">\n";
    arrays.add(out, "Float64", "normal_force", normal_force.data(), m, 1, false);
    arrays.add(out, "Float64", "tangential_force", tangential_force.data(), m, 1, false);
    arrays.add(out, "Float64", "force", force.data(), m, 3, false);
    arrays.add(out, "Float64", "normal", normal.data(), m, 3, false);
    arrays.add(out, "Float64", "overlap", overlap.data(), m, 1, false);
    arrays.add(out, "UInt8", "sliding", sliding.data(), m, 1, false);
    arrays.add(out, "Int64", "id1", id1.data(), m, 1, false);
    arrays.add(out, "Int64", "id2", id2.data(), m, 1, false);
    out << "      </CellData>\n";
    finish_piece(out, arrays, ends.data(), 2 * m, connectivity.data(), offsets.data(),
                 line_types.data(), m);
  });
}

void write_box_vtu(const std::string& path, const core::State& state) {
  const Eigen::Vector3d lengths =
      core::PeriodicCell(state.reference_lengths, state.strain).lengths();
  // The corners in VTK_HEXAHEDRON order: the z = 0 face counter-clockwise, then z = L3.
  Eigen::Matrix<double, 3, 8> corners;
  const int x[8] = {0, 1, 1, 0, 0, 1, 1, 0}, y[8] = {0, 0, 1, 1, 0, 0, 1, 1};
  for (int k = 0; k < 8; ++k) {
    corners.col(k) << x[k] * lengths[0], y[k] * lengths[1], (k < 4 ? 0.0 : lengths[2]);
  }
  const std::int64_t connectivity[8] = {0, 1, 2, 3, 4, 5, 6, 7}, offsets[1] = {8};
  const std::uint8_t types[1] = {12};  // VTK_HEXAHEDRON
  write_text_file_atomically(path, [&](std::ostream& out) {
    AppendedArrays arrays;
    out << vtk_header << "    <FieldData>\n";
    arrays.add(out, "Float64", "box", lengths.data(), 1, 3, true);
    out << "    </FieldData>\n    <Piece NumberOfPoints=\"8\" NumberOfCells=\"1\">\n";
    finish_piece(out, arrays, corners.data(), 8, connectivity, offsets, types, 1);
  });
}

void write_pvd(const std::string& path, const std::vector<CollectionEntry>& entries) {
  write_text_file_atomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (std::size_t k = 0; k < entries.size(); ++k) {
      out << "    <DataSet timestep=\"0\" part=\"" << k << "\" name=\"" << entries[k].name
          << "\" file=\"" << entries[k].file << "\"/>\n";
    }
    out << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace jam::analysis
