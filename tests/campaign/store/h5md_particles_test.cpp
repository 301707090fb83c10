// The H5MD view of a specimen: its layout read back with HDF5, and MDAnalysis's own H5MD reader
// (Debian's python3-mdanalysis; scripts/test installs it) on a standalone file and on a file of
// several particles groups, as the store is.

#include "store/h5md_particles.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cell/periodic_cell.hpp"
#include "store/hdf5_handle.hpp"
#include "system/simulation.hpp"

namespace jam::campaign {
namespace {

// Five grains of two sizes in a cell at a non-zero strain, one centre outside the cell.
core::State five_grains() {
  Eigen::Matrix3Xd centres(3, 5);
  centres << 0.1, 0.5, 0.9, 0.3, 0.7,  //
      0.2, 0.4, 0.6, 0.8, 0.5,         //
      0.3, 0.5, 0.7, 1.15, 0.1;
  centres *= 1e-3;
  Eigen::VectorXd radii(5);
  radii << 0.08e-3, 0.08e-3, 0.1e-3, 0.1e-3, 0.09e-3;
  core::Particles particles = core::Particles::at_rest(centres, radii, core::Material{});
  for (Eigen::Index i = 0; i < 5; ++i) {
    particles.velocity.col(i) << 1e-3 * static_cast<double>(i), -2e-3, 0.5e-3;
  }
  const Eigen::Vector3d strain(0.01, -0.02, 0.03);
  const Eigen::Vector3d reference =
      Eigen::Vector3d(1.0e-3, 1.1e-3, 1.2e-3).array() * strain.array().exp();
  core::State state =
      core::Simulation(particles, core::PeriodicCell(reference, strain), core::Material{}).save();
  state.step = 4321;
  state.time = 2.5e-3;
  return state;
}

std::string scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("jam_h5md_" + name + "_" + std::to_string(::getpid()) + ".h5md"))
      .string();
}

// Runs Debian's python3 on script with args; skips the test when module is not installed.
int run_python(const std::string& module, const std::string& script, const std::string& args) {
  const std::string python = "/usr/bin/python3";
  if (std::system((python + " -c 'import " + module + "' > /dev/null 2>&1").c_str()) != 0) {
    return -1;
  }
  const std::string file = scratch("check") + ".py";
  std::ofstream(file) << script;
  const int status = std::system((python + " '" + file + "' " + args).c_str());
  std::filesystem::remove(file);
  return status;
}

TEST(h5md_particles, AStandaloneFileHoldsOneFrameInNanometres) {
  const core::State state = five_grains();
  const std::string path = scratch("layout");
  write_h5md_file(path, state, "dense/0/dense");
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  silence_hdf5_errors();
  const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  for (const char* object :
       {"/h5md/author", "/h5md/creator", "/h5md/modules/units",
        "/particles/trajectory/position/value", "/particles/trajectory/velocity/time",
        "/particles/trajectory/box/edges/step"}) {
    EXPECT_TRUE(link_exists(file.get(), object)) << object;
  }
  const core::PeriodicCell cell(state.reference_lengths, state.strain);
  Eigen::Matrix3Xd position(3, 5);
  read_dataset(file.get(), "/particles/trajectory/position/value", H5T_NATIVE_DOUBLE,
               position.data());
  EXPECT_EQ(position(2, 3), cell.wrap(state.position(2, 3), 2) * 1e9);  // wrapped across z
  EXPECT_LT(position(2, 3), cell.lengths()[2] * 1e9);
  std::int64_t step = 0;
  read_dataset(file.get(), "/particles/trajectory/velocity/step", H5T_NATIVE_INT64, &step);
  EXPECT_EQ(step, 4321);
  std::filesystem::remove(path);
}

TEST(h5md_particles, AnUnwritablePathIsNamed) {
  const std::string path = "/nonexistent-folder/specimen.h5md";
  try {
    write_h5md_file(path, five_grains(), "s");
    ADD_FAILURE() << "expected StoreError";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// Positions (Å, single precision), box and time as MDAnalysis reads them, against the state.
const char* mdanalysis_check = R"(import sys, numpy as np
import MDAnalysis as mda
from MDAnalysis.coordinates.H5MD import H5MDReader
path, standalone = sys.argv[1], sys.argv[2] == '1'
expected = np.loadtxt(sys.argv[3])  # L1 L2 L3 [m], then the wrapped centres [m]
if standalone:
    u = mda.Universe(path)  # no topology: particles/trajectory
    ts, n = u.trajectory.ts, u.atoms.n_atoms
else:
    reader = H5MDReader(path)  # the first particles group of a store
    ts, n = reader.ts, reader.n_atoms
box, centres = expected[0], expected[1:]
ok = (n == len(centres)
      and np.allclose(ts.dimensions[:3], box * 1e10, rtol=1e-6)
      and np.allclose(ts.dimensions[3:], 90)
      and np.allclose(ts.positions, centres * 1e10, rtol=1e-6)
      and abs(ts.time - 2.5e-3 * 1e12) < 1e-3)  # MDAnalysis's time is in ps
print(n, ts.dimensions, ts.positions[0], ts.time)
sys.exit(0 if ok else 1)
)";

// The expected values for mdanalysis_check.
std::string expected_file(const core::State& state) {
  const core::PeriodicCell cell(state.reference_lengths, state.strain);
  const std::string path = scratch("expected") + ".txt";
  std::ofstream out(path);
  out.precision(17);
  out << cell.lengths().transpose() << '\n';
  for (Eigen::Index i = 0; i < state.position.cols(); ++i) {
    for (int a = 0; a < 3; ++a) {
      out << cell.wrap(state.position(a, i), a) << ' ';
    }
    out << '\n';
  }
  return path;
}

// Runs mdanalysis_check on the file at path (removed afterwards); skips without MDAnalysis.
void expect_mdanalysis_reads(const std::string& path, bool standalone, const core::State& state) {
  const std::string expected = expected_file(state);
  const int status =
      run_python("MDAnalysis", mdanalysis_check,
                 "'" + path + "' " + (standalone ? "1" : "0") + " '" + expected + "'");
  std::filesystem::remove(path);
  std::filesystem::remove(expected);
  if (status < 0) {
    GTEST_SKIP() << "MDAnalysis not installed for /usr/bin/python3 (apt-get install "
                    "python3-mdanalysis, as scripts/test does): check skipped";
  }
  EXPECT_EQ(status, 0);
}

TEST(h5md_particles, MDAnalysisLoadsAStandaloneFileWithoutATopology) {
  const core::State state = five_grains();
  const std::string path = scratch("mdanalysis");
  write_h5md_file(path, state, "dense/0/dense");
  expect_mdanalysis_reads(path, true, state);
}

TEST(h5md_particles, MDAnalysisReadsTheFirstOfSeveralParticlesGroups) {
  const core::State state = five_grains();
  const std::string path = scratch("groups");
  {
    silence_hdf5_errors();
    const Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                      "create");
    write_h5md_metadata(file.get());
    write_h5md_particles(file.get(), "/particles/a.00000.dense", state);
    core::State other = state;
    other.position.array() *= 0.5;
    write_h5md_particles(file.get(), "/particles/b.00000.dense", other);
  }
  expect_mdanalysis_reads(path, false, state);
}

}  // namespace
}  // namespace jam::campaign
