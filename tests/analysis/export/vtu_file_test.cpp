// The .vtu exports read back: grains, arrays and box of the hand-built specimen in appended
// binary form, the cell as a hexahedron, the collection, atomic writing, and ParaView's own
// readers when pvpython is installed.

#include "export/vtu_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "specimen.hpp"

namespace jam::analysis {
namespace {

TEST(export_vtu_file, GrainsArraysAndBoxReadBackExactly) {
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  const core::State& s = specimen.state;
  test::ScratchFolder folder("vtu_read_back");
  const std::string path = folder.file("specimen.vtu");
  write_vtu(path, s);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"specimen.vtu"});  // no temporary left
  const std::string text = test::read_text(path);

  EXPECT_EQ(text.rfind("<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\"", 0), 0u);
  EXPECT_EQ(test::attribute(text, "<VTKFile", "header_type"), "UInt64");
  EXPECT_EQ(test::attribute(text, "<Piece", "NumberOfPoints"), "8");
  EXPECT_EQ(test::attribute(text, "<Piece", "NumberOfCells"), "8");
  EXPECT_EQ(test::data_array<double>(text, "box"),
            (std::vector<double>{specimen.lengths[0], specimen.lengths[1], specimen.lengths[2]}));
  EXPECT_EQ(test::attribute(text, "Name=\"box\"", "NumberOfComponents"), "3");
  EXPECT_EQ(test::data_array<double>(text, "strain"), (std::vector<double>{0.01, -0.02, 0.03}));
  EXPECT_EQ(test::data_array<double>(text, "TimeValue"), std::vector<double>{5.5e-3});

  const auto position = test::data_array<double>(text, "position");
  const auto radius = test::data_array<double>(text, "radius");
  const auto velocity = test::data_array<double>(text, "velocity");
  const auto spin = test::data_array<double>(text, "spin");
  const auto id = test::data_array<std::int64_t>(text, "id");
  const auto coordination = test::data_array<std::int32_t>(text, "coordination");
  ASSERT_EQ(position.size(), 24u);
  ASSERT_EQ(velocity.size(), 24u);
  ASSERT_EQ(spin.size(), 24u);
  ASSERT_EQ(radius.size(), 8u);
  EXPECT_EQ(id, s.id);
  EXPECT_EQ(coordination, specimen.coordination);
  const core::PeriodicCell cell(s.reference_lengths, s.strain);
  for (std::size_t i = 0; i < 8; ++i) {
    const auto g = static_cast<Eigen::Index>(i);
    EXPECT_EQ(radius[i], s.radius[g]);
    for (int a = 0; a < 3; ++a) {
      const std::size_t k = 3 * i + static_cast<std::size_t>(a);
      EXPECT_EQ(position[k], cell.wrap(s.position(a, g), a));
      EXPECT_LT(position[k], specimen.lengths[a]);
      EXPECT_EQ(velocity[k], s.velocity(a, g));
      EXPECT_EQ(spin[k], s.spin(a, g));
    }
  }
  EXPECT_NEAR(position[3 * 6 + 2], 0.03e-3, 1e-15);  // grain 6 wrapped across the z face
  EXPECT_EQ(test::data_array<std::int64_t>(text, "connectivity"),
            (std::vector<std::int64_t>{0, 1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(test::data_array<std::int64_t>(text, "offsets"),
            (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7, 8}));
  EXPECT_EQ(test::data_array<std::uint8_t>(text, "types"),
            std::vector<std::uint8_t>(8, 1));  // VTK_VERTEX
}

TEST(export_vtu_file, AnExistingFileIsReplacedAndAnUnwritablePathIsNamed) {
  test::ScratchFolder folder("vtu_failures");
  const std::string path = folder.file("specimen.vtu");
  std::ofstream(path) << "old contents";
  write_vtu(path, test::hand_built_specimen().state);
  EXPECT_NE(test::read_text(path).find("<VTKFile"), std::string::npos);

  const std::string unwritable = folder.file("missing_folder/specimen.vtu");
  try {
    write_vtu(unwritable, test::hand_built_specimen().state);
    ADD_FAILURE() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"specimen.vtu"});
}

TEST(export_vtu_file, TheBoxIsOneHexahedronOnTheCellsCorners) {
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  test::ScratchFolder folder("vtu_box");
  const std::string path = folder.file("specimen.box.vtu");
  write_box_vtu(path, specimen.state);
  const std::string text = test::read_text(path);
  EXPECT_EQ(test::attribute(text, "<Piece", "NumberOfPoints"), "8");
  EXPECT_EQ(test::attribute(text, "<Piece", "NumberOfCells"), "1");
  EXPECT_EQ(test::data_array<std::uint8_t>(text, "types"), std::vector<std::uint8_t>{12});
  const auto corners = test::data_array<double>(text, "position");
  ASSERT_EQ(corners.size(), 24u);
  for (int a = 0; a < 3; ++a) {  // each coordinate is 0 or L_a, four corners each
    int low = 0, high = 0;
    for (std::size_t k = 0; k < 8; ++k) {
      const double x = corners[3 * k + static_cast<std::size_t>(a)];
      low += x == 0.0;
      high += x == specimen.lengths[a];
    }
    EXPECT_EQ(low, 4);
    EXPECT_EQ(high, 4);
  }
}

TEST(export_vtu_file, TheCollectionNamesEveryPart) {
  test::ScratchFolder folder("vtu_pvd");
  const std::string path = folder.file("specimens.pvd");
  write_pvd(path, {{"a.vtu", "a"}, {"a.box.vtu", "a box"}});
  const std::string text = test::read_text(path);
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("part=\"0\" name=\"a\" file=\"a.vtu\""), std::string::npos) << text;
  EXPECT_NE(text.find("part=\"1\" name=\"a box\" file=\"a.box.vtu\""), std::string::npos) << text;
}

// ParaView's own readers (pvpython, Debian's python3-paraview; scripts/test installs it): the
// grains with their arrays, the box's bounds and the collection of both. ParaView computes
// bounds in single precision: they are compared with a tolerance of 1e-6 of the side.
TEST(export_vtu_file, ParaViewsReadersOpenTheFiles) {
  if (std::system("command -v pvpython > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "pvpython not installed (apt-get install python3-paraview, as scripts/test "
                    "does); ParaView reader check skipped";
  }
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  test::ScratchFolder folder("vtu_paraview");
  write_vtu(folder.file("specimen.vtu"), specimen.state);
  write_box_vtu(folder.file("specimen.box.vtu"), specimen.state);
  write_pvd(folder.file("specimens.pvd"),
            {{"specimen.vtu", "specimen"}, {"specimen.box.vtu", "specimen box"}});
  const std::string script = folder.file("check.py");
  std::ofstream(script) << R"(import sys
from paraview.simple import XMLUnstructuredGridReader, PVDReader
from paraview import servermanager
folder, n, L = sys.argv[1], int(sys.argv[2]), [float(x) for x in sys.argv[3:6]]
grains = XMLUnstructuredGridReader(FileName=[folder + '/specimen.vtu'])
grains.UpdatePipeline()
data = servermanager.Fetch(grains)
radius = data.GetPointData().GetArray('radius')
ok = (data.GetNumberOfPoints() == n and radius is not None
      and data.GetPointData().GetArray('coordination') is not None
      and abs(radius.GetValue(0) - 1e-4) <= 1e-19)
box = XMLUnstructuredGridReader(FileName=[folder + '/specimen.box.vtu'])
box.UpdatePipeline()
bounds = box.GetDataInformation().GetBounds()
expected = [0.0, L[0], 0.0, L[1], 0.0, L[2]]
ok = ok and all(abs(b - e) <= 1e-6 * max(L) for b, e in zip(bounds, expected))
both = PVDReader(FileName=folder + '/specimens.pvd')
both.UpdatePipeline()
blocks = servermanager.Fetch(both).GetNumberOfBlocks()
points = both.GetDataInformation().GetNumberOfPoints()
print('points', data.GetNumberOfPoints(), 'bounds', bounds, 'blocks', blocks, 'all', points)
ok = ok and blocks == 2 and points == n + 8
sys.exit(0 if ok else 1)
)";
  std::ostringstream command;
  command.precision(17);
  command << "pvpython '" << script << "' '" << folder.file("") << "' 8 " << specimen.lengths[0]
          << ' ' << specimen.lengths[1] << ' ' << specimen.lengths[2];
  EXPECT_EQ(std::system(command.str().c_str()), 0) << command.str();
}

}  // namespace
}  // namespace jam::analysis
