// The starting specimens jamjob --start takes: a saved state, a packing text file and a LAMMPS
// data file, told apart by their content, and the refusals.

#include "job/starting_specimen.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "io/state_file.hpp"
#include "system/simulation.hpp"

namespace jam::campaign {
namespace {

std::string scratch(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("jam_start_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

core::Job paper_job() {
  core::Job job;
  job.options.skin = 0.05;
  return job;
}

TEST(starting_specimen, APackingBecomesGrainsOfTheJobsMaterialAtRest) {
  const std::string path = scratch("packing.txt",
                                   "# N L\n3 0.001\n0.0001 0.0002 0.0003\n"
                                   "0.0005 0.0005 0.0005\n0.0009 0.0001 0.00099\n");
  const core::Job job = paper_job();
  const core::State state = read_starting_specimen(path, job);
  ASSERT_EQ(state.position.cols(), 3);
  EXPECT_EQ(state.reference_lengths, Eigen::Vector3d::Constant(0.001));
  EXPECT_EQ(state.strain, Eigen::Vector3d::Zero());
  EXPECT_EQ(state.step, 0);
  EXPECT_TRUE((state.radius.array() == job.material.diameter / 2).all());
  EXPECT_TRUE(state.velocity.isZero());
  EXPECT_EQ(state.material.friction, job.material.friction);
  std::filesystem::remove(path);
}

const char* two_grains =
    "from elsewhere\n\n2 atoms\n1 atom types\n\n-0.0005 0.0005 xlo xhi\n0 0.001 ylo yhi\n"
    "0 0.0012 zlo zhi\n\nAtoms # sphere\n\n7 1 0.00017 2650 0.0 0.0005 0.0006\n"
    "3 1 0.0002 2650 0.0004 0.0001 0.0002 0 0 1\n\nVelocities\n\n"
    "3 0.1 0.2 0.3 1 2 3\n7 -0.1 -0.2 -0.3 -1 -2 -3\n";

TEST(starting_specimen, ALammpsDataFileKeepsItsRadiiVelocitiesAndIds) {
  const std::string path = scratch("grains.data", two_grains);
  const core::State state = read_starting_specimen(path, paper_job());
  ASSERT_EQ(state.position.cols(), 2);
  EXPECT_EQ(state.reference_lengths, Eigen::Vector3d(0.001, 0.001, 0.0012));
  // Ids are LAMMPS's − 1; the grains may be reordered along the bins, so each is found by id.
  std::vector<std::int64_t> ids = state.id;
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(ids, (std::vector<std::int64_t>{2, 6}));
  const Eigen::Index a = state.id[0] == 2 ? 0 : 1, b = 1 - a;
  // x relative to xlo; z unfolded by its image flag, then wrapped into the cell.
  EXPECT_DOUBLE_EQ(state.position(0, a), 0.0009);
  EXPECT_NEAR(std::fmod(state.position(2, a), 0.0012), 0.0002, 1e-15);
  EXPECT_EQ(state.radius[a], 0.0001);
  EXPECT_EQ(state.radius[b], 0.000085);
  EXPECT_EQ(Eigen::Vector3d(state.velocity.col(b)), Eigen::Vector3d(-0.1, -0.2, -0.3));
  EXPECT_EQ(Eigen::Vector3d(state.spin.col(a)), Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(state.mass[a], 2650 * std::numbers::pi * std::pow(0.0002, 3) / 6);
  std::filesystem::remove(path);
}

TEST(starting_specimen, ASavedStateIsTakenAsItIs) {
  const std::string packing = scratch("packing2.txt",
                                      "2 0.001\n0.0001 0.0002 0.0003\n"
                                      "0.0005 0.0005 0.0005\n");
  core::State saved = read_starting_specimen(packing, paper_job());
  saved.step = 99;
  const std::string path = scratch("saved.jamstate", "");
  core::write_state_file(path, saved);
  const core::State state = read_starting_specimen(path, paper_job());
  EXPECT_EQ(state.step, 99);
  EXPECT_EQ(state.position, saved.position);
  std::filesystem::remove(packing);
  std::filesystem::remove(path);
}

TEST(starting_specimen, ADensityOtherThanTheMaterialsIsRefused) {
  std::string text = two_grains;
  text.replace(text.find("2650 0.0 "), 4, "2500");
  const std::string path = scratch("dense.data", text);
  try {
    read_starting_specimen(path, paper_job());
    ADD_FAILURE() << "a density of 2500 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("material.density"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(starting_specimen, ABrokenPackingNamesItsLine) {
  const std::string path = scratch("broken.txt", "2 0.001\n0.0001 0.0002\n");
  try {
    read_starting_specimen(path, paper_job());
    ADD_FAILURE() << "a broken packing was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

// The message of what read_starting_specimen throws for this text ("" when it reads).
std::string refusal_of(const std::string& name, const std::string& text) {
  const std::string path = scratch(name, text);
  std::string message;
  try {
    read_starting_specimen(path, paper_job());
  } catch (const std::exception& e) {
    message = e.what();
  }
  std::filesystem::remove(path);
  return message;
}

TEST(starting_specimen, TwoGrainsAtOnePlaceAreRefusedByNameNotRunIntoABlowUp) {
  // The third centre is the first's; the fourth is the second's seen through the cell's face.
  const std::string packing =
      "4 0.001\n0.0001 0.0001 0.0001\n0.0005 0.0005 0.0005\n0.0001 0.0001 0.0001\n"
      "0.0015 0.0005 0.0005\n";
  const std::string message = refusal_of("coincident.txt", packing);
  EXPECT_NE(message.find("coincident.txt: grain 1 (of the centre lines) and grain 3"),
            std::string::npos)
      << message;
  std::string lammps = two_grains;
  lammps.replace(lammps.find("0.0004 0.0001 0.0002 0 0 1"), 26, "0.0 0.0005 0.0006 0 0 0");
  EXPECT_NE(refusal_of("coincident.data", lammps).find("atom 3 and atom 7"), std::string::npos)
      << refusal_of("coincident.data", lammps);
  EXPECT_EQ(refusal_of("apart.txt", "2 0.001\n0.0001 0.0001 0.0001\n0.0001 0.0001 0.0002\n"), "");
}

TEST(starting_specimen, AnAtomTypeBeyondTheHeadersTypesIsRefusedWithItsLine) {
  std::string text = two_grains;
  text.replace(text.find("7 1 0.00017"), 11, "7 2 0.00017");
  const std::string message = refusal_of("type2.data", text);
  EXPECT_NE(message.find("type2.data:12: expected an atom type from 1 to 1"), std::string::npos)
      << message;
  text.replace(text.find("1 atom types"), 12, "2 atom types");
  EXPECT_EQ(refusal_of("types2.data", text), "");
}

}  // namespace
}  // namespace jam::campaign
