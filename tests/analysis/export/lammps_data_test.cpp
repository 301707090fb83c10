// The LAMMPS data export read back by core's reader (the file jamjob --start takes), and by
// LAMMPS itself (Debian's lmp; scripts/test installs it): read_data with radii, masses and box,
// and read_dump of the .dump with its 1-based ids.

#include "export/lammps_data.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>

#include "export/lammps_dump.hpp"
#include "io/lammps_data_file.hpp"
#include "specimen.hpp"

namespace jam::analysis {
namespace {

TEST(export_lammps_data, CoresReaderGetsTheGrainsBackExactly) {
  test::ScratchFolder folder("data_read_back");
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  write_lammps_data(folder.file("specimen.data"), specimen.state);
  EXPECT_EQ(folder.entries(), std::vector<std::string>{"specimen.data"});  // no temporary left
  const core::LammpsData data = core::read_lammps_data_file(folder.file("specimen.data"));
  const core::State& s = specimen.state;
  EXPECT_EQ(data.lengths, specimen.lengths);
  ASSERT_EQ(data.position.cols(), 8);
  const core::PeriodicCell cell(s.reference_lengths, s.strain);
  // Sorted by LAMMPS id = the grain's id + 1; the hand-built ids ascend with the grain order.
  for (Eigen::Index i = 0; i < 8; ++i) {
    EXPECT_EQ(data.id[static_cast<std::size_t>(i)], s.id[static_cast<std::size_t>(i)] + 1);
    EXPECT_EQ(data.diameter[i], 2.0 * s.radius[i]);
    const double volume = std::numbers::pi * std::pow(data.diameter[i], 3) / 6.0;
    EXPECT_NEAR(data.density[i] * volume, s.mass[i], 1e-15 * s.mass[i]);
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(data.position(a, i), cell.wrap(s.position(a, i), a));
      EXPECT_EQ(data.velocity(a, i), s.velocity(a, i));
      EXPECT_EQ(data.spin(a, i), s.spin(a, i));
    }
  }
}

TEST(export_lammps_data, CoresReaderRefusesWhatItCannotTake) {
  test::ScratchFolder folder("data_refusals");
  const auto refused = [&](const std::string& text, const std::string& expected) {
    const std::string path = folder.file("bad.data");
    std::ofstream(path) << text;
    try {
      core::read_lammps_data_file(path);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  const std::string box = "t\n\n1 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n";
  refused(box + "0 0 0 xy xz yz\n", "triclinic");
  refused(box + "\nAtoms # atomic\n\n1 1 0.5 0.5 0.5\n", "atom_style atomic");
  refused(box + "\nAtoms # sphere\n\n0 1 0.1 2650 0.5 0.5 0.5\n", "atom id");
  refused(box + "\nAtoms # sphere\n\n1 1 0 2650 0.5 0.5 0.5\n", "positive diameter");
  refused(
      "t\n\n2 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n"
      "1 1 0.1 2650 0.5 0.5 0.5\n",
      "announces 2 atoms");
}

// Runs lmp on input in folder and returns what its print commands wrote to out.txt.
std::string run_lammps(const test::ScratchFolder& folder, const std::string& input) {
  std::ofstream(folder.file("in.check")) << input;
  const std::string command = "cd '" + folder.file("") +
                              "' && lmp -in in.check -log none -screen lammps.out > /dev/null 2>&1";
  EXPECT_EQ(std::system(command.c_str()), 0) << test::read_text(folder.file("lammps.out"));
  return test::read_text(folder.file("out.txt"));
}

TEST(export_lammps_data, LammpsReadsTheDataFileAndTheDump) {
  const bool installed = std::system("command -v lmp > /dev/null 2>&1") == 0;
  if (!installed) {
    GTEST_SKIP() << "lmp not installed (apt-get install lammps, as scripts/test does): LAMMPS "
                    "check skipped";
  }
  test::ScratchFolder folder("data_lammps");
  const test::HandBuiltSpecimen specimen = test::hand_built_specimen();
  for (const char* file : {"specimen.data", "specimen.dump"}) {
    (std::string(file).ends_with(".data") ? write_lammps_data : write_lammps_dump)(
        folder.file(file), specimen.state);
  }
  const char* report =
      "print \"$(atoms) $(lx:%.17g) $(ly:%.17g) $(lz:%.17g) $(c_rmin:%.17g) $(c_rmax:%.17g) "
      "$(c_mmax:%.17g) $(x[108]:%.17g) $(vx[108]:%.17g)\" append out.txt\n";
  const std::string computes =
      "compute r all property/atom radius\ncompute rmin all reduce min c_r\n"
      "compute rmax all reduce max c_r\ncompute m all property/atom mass\n"
      "compute mmax all reduce max c_m\nthermo_style custom step c_rmin c_rmax c_mmax\nrun 0\n";
  const std::string out = run_lammps(
      folder, std::string("units si\natom_style sphere\natom_modify map array\nboundary p p p\n"
                          "read_data specimen.data\n") +
                  computes + report +
                  "clear\nunits si\natom_style sphere\natom_modify map array\nboundary p p p\n"
                  "region cell block 0 1e-3 0 1e-3 0 1e-3\ncreate_box 1 cell\n"
                  "read_dump specimen.dump 1234 x y z vx vy vz box yes add keep\n" +
                  computes + report);
  std::istringstream lines(out);
  const core::State& s = specimen.state;
  const core::PeriodicCell cell(s.reference_lengths, s.strain);
  for (const char* file : {"data", "dump"}) {
    double atoms = 0, lx = 0, ly = 0, lz = 0, rmin = 0, rmax = 0, mmax = 0, x = 0, vx = 0;
    ASSERT_TRUE(lines >> atoms >> lx >> ly >> lz >> rmin >> rmax >> mmax >> x >> vx)
        << file << ": " << out;
    EXPECT_EQ(atoms, 8) << file;
    EXPECT_DOUBLE_EQ(lx, specimen.lengths[0]) << file;
    EXPECT_DOUBLE_EQ(ly, specimen.lengths[1]) << file;
    EXPECT_DOUBLE_EQ(lz, specimen.lengths[2]) << file;
    // Atom 108 is grain 1 (id 107): its centre and velocity.
    EXPECT_DOUBLE_EQ(x, cell.wrap(s.position(0, 1), 0)) << file;
    EXPECT_DOUBLE_EQ(vx, s.velocity(0, 1)) << file;
    if (std::string(file) == "data") {  // read_dump takes no radius or mass
      EXPECT_DOUBLE_EQ(rmin, s.radius.minCoeff());
      EXPECT_DOUBLE_EQ(rmax, s.radius.maxCoeff());
      EXPECT_NEAR(mmax, s.mass.maxCoeff(), 1e-12 * s.mass.maxCoeff());
    }
  }
}

}  // namespace
}  // namespace jam::analysis
