// The LAMMPS dump export read back: header, box bounds and one line per grain of the hand-built
// specimen, an empty specimen, and atomic writing.

#include "export/lammps_dump.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "specimen.hpp"

namespace jam::analysis {
namespace {

// The lines of a text.
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    out.push_back(line);
  }
  return out;
}

TEST(export_lammps_dump, HeaderBoxAndGrainsReadBackExactly) {
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  const core::State& s = specimen.state;
  test::ScratchFolder folder("dump_read_back");
  const std::string path = folder.file("specimen.dump");
  write_lammps_dump(path, s);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"specimen.dump"});  // no temporary left
  const std::vector<std::string> lines = lines_of(test::read_text(path));
  ASSERT_EQ(lines.size(), 9u + 8u);
  EXPECT_EQ(lines[0], "ITEM: TIMESTEP");
  EXPECT_EQ(lines[1], "1234");
  EXPECT_EQ(lines[2], "ITEM: NUMBER OF ATOMS");
  EXPECT_EQ(lines[3], "8");
  EXPECT_EQ(lines[4], "ITEM: BOX BOUNDS pp pp pp");
  for (int a = 0; a < 3; ++a) {
    std::istringstream bounds(lines[5 + static_cast<std::size_t>(a)]);
    double low = -1.0, high = -1.0;
    bounds >> low >> high;
    EXPECT_TRUE(bounds.eof() && !bounds.fail()) << lines[5 + static_cast<std::size_t>(a)];
    EXPECT_EQ(low, 0.0);
    EXPECT_EQ(high, specimen.lengths[a]);
  }
  EXPECT_EQ(lines[8],
            "ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz c_coordination");

  const core::PeriodicCell cell(s.reference_lengths, s.strain);
  for (Eigen::Index i = 0; i < 8; ++i) {
    const std::string& line = lines[9 + static_cast<std::size_t>(i)];
    std::istringstream atom(line);
    std::int64_t id = -1;
    int type = 0, coordination = -1;
    Eigen::Vector3d x, v, w;
    double radius = 0.0;
    atom >> id >> type >> x[0] >> x[1] >> x[2] >> radius >> v[0] >> v[1] >> v[2] >> w[0] >> w[1] >>
        w[2] >> coordination;
    ASSERT_TRUE(atom.eof() && !atom.fail()) << line;
    EXPECT_EQ(id, s.id[static_cast<std::size_t>(i)] + 1);  // LAMMPS ids start at 1
    EXPECT_EQ(type, 1);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(x[a], cell.wrap(s.position(a, i), a));
      EXPECT_GE(x[a], 0.0);
      EXPECT_LT(x[a], specimen.lengths[a]);
    }
    EXPECT_EQ(radius, s.radius[i]);
    EXPECT_EQ(v, Eigen::Vector3d(s.velocity.col(i)));
    EXPECT_EQ(w, Eigen::Vector3d(s.spin.col(i)));
    EXPECT_EQ(coordination, specimen.coordination[static_cast<std::size_t>(i)]) << "grain " << i;
  }
}

TEST(export_lammps_dump, AnEmptySpecimenHasAHeaderAndNoAtoms) {
  core::State state;
  state.time_step = 1e-8;
  state.reference_lengths = Eigen::Vector3d(1.0, 2.0, 3.0);
  test::ScratchFolder folder("dump_empty");
  const std::string path = folder.file("empty.dump");
  write_lammps_dump(path, state);
  EXPECT_EQ(test::read_text(path),
            "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n0\nITEM: BOX BOUNDS pp pp pp\n0 1\n0 2\n0 "
            "3\nITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz c_coordination\n");
}

TEST(export_lammps_dump, AnUnwritablePathIsNamed) {
  test::ScratchFolder folder("dump_failures");
  const std::string unwritable = folder.file("missing_folder/specimen.dump");
  try {
    write_lammps_dump(unwritable, test::hand_built_specimen().state);
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
  EXPECT_TRUE(folder.entries().empty());
}

}  // namespace
}  // namespace jam::analysis
