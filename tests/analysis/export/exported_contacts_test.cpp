// The contacts exports read back: the hand-built specimen's five contacts as a LAMMPS dump local
// and as VTK lines, their forces summing to the stress the next step records, and ParaView's
// reader on the lines when pvpython is installed.

#include "export/exported_contacts.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "export/lammps_dump.hpp"
#include "export/vtu_file.hpp"
#include "specimen.hpp"
#include "system/simulation.hpp"

namespace jam::analysis {
namespace {

// Ids + 1 of the hand-built specimen's contacts, as pairs (the dump's ids start at 1).
std::set<std::pair<std::int64_t, std::int64_t>> expected_pairs(const core::State& s) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  for (const auto& [a, b] : {std::pair{0, 1}, {2, 3}, {3, 4}, {6, 7}}) {
    const std::int64_t x = s.id[static_cast<std::size_t>(a)] + 1;
    const std::int64_t y = s.id[static_cast<std::size_t>(b)] + 1;
    out.insert({std::min(x, y), std::max(x, y)});
  }
  return out;
}

TEST(export_contacts, SumToTheStressTheNextStepRecords) {
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  const std::vector<core::ContactRecord> contacts = exported_contacts(specimen.state);
  ASSERT_EQ(contacts.size(), 4u);
  core::Simulation sim(specimen.state);
  const core::Observation o = sim.step_observed();
  EXPECT_EQ(o.contacts, 4);
  const Eigen::Matrix3d stress = contact_stress(contacts, o.volume);
  EXPECT_LE((stress - o.stress).norm(), 1e-14 * o.stress.norm());
  EXPECT_GT(o.stress.norm(), 0.0);
  EXPECT_TRUE(exported_contacts(core::State{}).empty());
}

TEST(export_contacts, TheDumpLocalReadsBackToTheRecordedStress) {
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  const core::State& s = specimen.state;
  test::ScratchFolder folder("contacts_dump");
  const std::string path = folder.file("specimen.contacts.dump");
  write_lammps_contacts_dump(path, s);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"specimen.contacts.dump"});
  std::istringstream in(test::read_text(path));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ITEM: TIMESTEP");
  std::getline(in, line);
  EXPECT_EQ(line, "1234");
  std::getline(in, line);
  EXPECT_EQ(line, "ITEM: NUMBER OF ENTRIES");
  std::getline(in, line);
  EXPECT_EQ(line, "4");
  std::getline(in, line);
  EXPECT_EQ(line, "ITEM: BOX BOUNDS pp pp pp");
  Eigen::Vector3d lengths;
  for (int a = 0; a < 3; ++a) {
    std::getline(in, line);
    std::istringstream bounds(line);
    double low = -1.0;
    bounds >> low >> lengths[a];
    EXPECT_EQ(low, 0.0);
    EXPECT_EQ(lengths[a], specimen.lengths[a]);
  }
  std::getline(in, line);
  EXPECT_EQ(line,
            "ITEM: ENTRIES index id1 id2 fx fy fz fnx fny fnz ftx fty ftz rx ry rz overlap "
            "sliding");
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  std::set<std::pair<std::int64_t, std::int64_t>> pairs;
  int index = 0;
  while (std::getline(in, line)) {
    std::istringstream entry(line);
    int k = 0, sliding = -1;
    std::int64_t id1 = 0, id2 = 0;
    Eigen::Vector3d f, fn, ft, r;
    double overlap = 0.0;
    entry >> k >> id1 >> id2 >> f[0] >> f[1] >> f[2] >> fn[0] >> fn[1] >> fn[2] >> ft[0] >> ft[1] >>
        ft[2] >> r[0] >> r[1] >> r[2] >> overlap >> sliding;
    ASSERT_TRUE(entry.eof() && !entry.fail()) << line;
    EXPECT_EQ(k, ++index);
    pairs.insert({std::min(id1, id2), std::max(id1, id2)});
    EXPECT_LE((fn + ft - f).norm(), 1e-15 * f.norm());
    EXPECT_GT(overlap, 0.0);
    EXPECT_TRUE(sliding == 0 || sliding == 1);
    sum += f * r.transpose();
  }
  EXPECT_EQ(index, 4);
  EXPECT_EQ(pairs, expected_pairs(s));
  core::Simulation sim(s);
  const core::Observation o = sim.step_observed();
  EXPECT_LE((sum / lengths.prod() - o.stress).norm(), 1e-13 * o.stress.norm());
}

TEST(export_contacts, TheLinesRunFromTheFirstCentreToItsPartnersImage) {
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  const core::State& s = specimen.state;
  test::ScratchFolder folder("contacts_vtu");
  const std::string path = folder.file("specimen.contacts.vtu");
  write_contacts_vtu(path, s);
  const std::string text = test::read_text(path);
  EXPECT_NE(text.find("NumberOfPoints=\"8\" NumberOfCells=\"4\""), std::string::npos);
  const std::vector<core::ContactRecord> contacts = exported_contacts(s);
  const auto ends = test::data_array<double>(text, "position");
  const auto normal_force = test::data_array<double>(text, "normal_force");
  const auto force = test::data_array<double>(text, "force");
  const auto types = test::data_array<std::uint8_t>(text, "types");
  const auto id1 = test::data_array<std::int64_t>(text, "id1");
  const auto stress = test::data_array<double>(text, "stress");
  ASSERT_EQ(ends.size(), 24u);
  ASSERT_EQ(normal_force.size(), 4u);
  EXPECT_EQ(types, std::vector<std::uint8_t>(4, 3));  // VTK_LINE
  for (std::size_t c = 0; c < 4; ++c) {
    const core::ContactRecord& k = contacts[c];
    const Eigen::Vector3d from(ends[6 * c], ends[6 * c + 1], ends[6 * c + 2]);
    const Eigen::Vector3d to(ends[6 * c + 3], ends[6 * c + 4], ends[6 * c + 5]);
    EXPECT_EQ(to - from, k.branch);
    for (int a = 0; a < 3; ++a) {  // the first grain's centre, wrapped into the cell
      EXPECT_GE(from[a], 0.0);
      EXPECT_LT(from[a], specimen.lengths[a]);
    }
    EXPECT_EQ(normal_force[c], k.normal_force.norm());
    EXPECT_EQ(force[3 * c], k.normal_force[0] + k.tangential_force[0]);
    EXPECT_EQ(id1[c], s.id[static_cast<std::size_t>(k.first)]);
  }
  // The contact across the z face reaches out of the cell.
  bool leaves_the_cell = false;
  for (std::size_t p = 2; p < ends.size(); p += 3) {
    leaves_the_cell = leaves_the_cell || ends[p] >= specimen.lengths[2] || ends[p] < 0.0;
  }
  EXPECT_TRUE(leaves_the_cell);
  const core::PeriodicCell cell(s.reference_lengths, s.strain);
  const Eigen::Matrix3d expected = contact_stress(contacts, cell.volume());
  ASSERT_EQ(stress.size(), 9u);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_EQ(stress[static_cast<std::size_t>(3 * i + j)], expected(i, j));
    }
  }
}

TEST(export_contacts, ParaViewReadsTheLinesAndTheirForces) {
  if (std::system("command -v pvpython > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "pvpython not installed (apt-get install python3-paraview, as scripts/test "
                    "does); ParaView reader check skipped";
  }
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  test::ScratchFolder folder("contacts_paraview");
  write_contacts_vtu(folder.file("specimen.contacts.vtu"), specimen.state);
  const std::string script = folder.file("check.py");
  std::ofstream(script) << R"(import sys
from paraview.simple import XMLUnstructuredGridReader, ExtractSurface, Tube
from paraview import servermanager
lines = XMLUnstructuredGridReader(FileName=[sys.argv[1] + '/specimen.contacts.vtu'])
lines.UpdatePipeline()
data = servermanager.Fetch(lines)
force = data.GetCellData().GetArray('normal_force')
ok = data.GetNumberOfCells() == 4 and force is not None and force.GetValue(0) > 0
ok = ok and data.GetCellType(0) == 3
tubes = Tube(Input=ExtractSurface(Input=lines))
tubes.UpdatePipeline()
ok = ok and tubes.GetDataInformation().GetNumberOfPoints() > 8
print('cells', data.GetNumberOfCells(), 'tube points', tubes.GetDataInformation().GetNumberOfPoints())
sys.exit(0 if ok else 1)
)";
  const std::string command = "pvpython '" + script + "' '" + folder.file("") + "'";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
}

}  // namespace
}  // namespace jam::analysis
