// A saved and restored state continues bit for bit (SPEC §1: the contact history is part of
// every saved state), a run is reproducible, and broken files are refused naming the path.

#include "io/state_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

std::filesystem::path temp_dir() {
  const auto dir =
      std::filesystem::path(testing::TempDir()) /
      ("jam_state_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
       ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir;
}

// 300 grains of the paper's material (μ = 0.5, β = 0.2), random with overlaps up to 3% of D at
// φ = 0.35, compressed fast (3000 s⁻¹, 2000 steps) to φ ≈ 0.58 (Z ≈ 4.7, ≈ 700 contacts), then
// under an isochoric strain rate: the cell deforms, the list is rebuilt every few hundred steps
// and the tangential springs carry history.
Simulation sheared_specimen() {
  std::mt19937_64 rng(61);
  const int n = 300;
  const double side = std::cbrt(n * std::numbers::pi / 6.0 / 0.35) * D;
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(side);
  Particles p = Particles::at_rest(
      test::random_centres(rng, Eigen::VectorXd::Constant(n, 0.5 * D), lengths, 0.97), Material{});
  // The strains below are set in steps, so the step is fixed: 0.2 of the pair's limit.
  SimulationOptions options;
  options.safety_factor = 0.2;
  Simulation sim(p, PeriodicCell(lengths), Material{}, options);
  sim.set_strain_rate(Eigen::Vector3d::Constant(3000.0));
  sim.run(2000);
  sim.set_strain_rate(Eigen::Vector3d(200.0, -50.0, -150.0));
  return sim;
}

void expect_identical(const Simulation& a, const Simulation& b) {
  const State sa = a.save(), sb = b.save();
  EXPECT_EQ(sa.step, sb.step);
  EXPECT_EQ(sa.time, sb.time);
  EXPECT_EQ(sa.strain, sb.strain);
  EXPECT_EQ(sa.id, sb.id);
  EXPECT_TRUE(sa.position == sb.position) << "positions differ";
  EXPECT_TRUE(sa.velocity == sb.velocity) << "velocities differ";
  EXPECT_TRUE(sa.spin == sb.spin) << "spins differ";
  EXPECT_EQ(sa.neighbors.row_start, sb.neighbors.row_start);
  EXPECT_EQ(sa.neighbors.partner, sb.neighbors.partner);
  EXPECT_EQ(sa.neighbors.image, sb.neighbors.image);
  EXPECT_TRUE(sa.neighbors.tangential_spring == sb.neighbors.tangential_spring) << "springs differ";
  EXPECT_EQ(sa.neighbors.build_count, sb.neighbors.build_count);
  EXPECT_EQ(sa.neighbors.displacement_bound, sb.neighbors.displacement_bound);
  EXPECT_EQ(sa.health_history.reference_energy, sb.health_history.reference_energy);
  EXPECT_EQ(sa.health_history.steps_since_check, sb.health_history.steps_since_check);
}

TEST(StateFile, RestoredRunContinuesBitForBitAcrossRebuilds) {
  const auto dir = temp_dir();
  const std::string path = (dir / "state.jam").string();
  Simulation original = sheared_specimen();
  original.run(1500);
  write_state_file(path, original.save());
  Simulation restored(read_state_file(path));
  expect_identical(original, restored);
  // The saved state has live contact history: the test covers the springs.
  int springs = 0;
  for (Eigen::Index k = 0; k < original.neighbors().tangential_spring().cols(); ++k) {
    springs += original.neighbors().tangential_spring().col(k).isZero(0.0) ? 0 : 1;
  }
  EXPECT_GT(springs, 300);

  const std::int64_t builds = original.neighbors().build_count();
  for (int block = 0; block < 3; ++block) {
    original.run(1000);
    restored.run(1000);
    const Observation oa = original.step_observed();
    const Observation ob = restored.step_observed();
    EXPECT_TRUE(oa.stress == ob.stress);
    EXPECT_EQ(oa.elastic_energy, ob.elastic_energy);
    EXPECT_EQ(oa.kinetic_energy(), ob.kinetic_energy());
    expect_identical(original, restored);
  }
  EXPECT_GE(original.neighbors().build_count() - builds, 3) << "too few rebuilds to test";
  EXPECT_GT(original.cell().strain()[0], original.cell().strain()[1]);  // sheared
  std::filesystem::remove_all(dir);
}

TEST(StateFile, StateSavedBeforeTheFirstStepRestoresToo) {
  // No list has been built yet: the restored run must build it the same way.
  const auto dir = temp_dir();
  const std::string path = (dir / "fresh.jam").string();
  std::mt19937_64 rng(62);
  const Eigen::Vector3d lengths = Eigen::Vector3d::Constant(6.0 * D);
  Particles p = Particles::at_rest(
      test::random_centres(rng, Eigen::VectorXd::Constant(150, 0.5 * D), lengths, 0.97),
      Material{});
  Simulation original(p, PeriodicCell(lengths), Material{});
  original.set_strain_rate(Eigen::Vector3d(-300.0, 100.0, 200.0));
  write_state_file(path, original.save());
  Simulation restored(read_state_file(path));
  EXPECT_EQ(restored.neighbors().build_count(), 0);
  original.run(1500);
  restored.run(1500);
  EXPECT_GT(original.neighbors().build_count(), 1);
  expect_identical(original, restored);
  std::filesystem::remove_all(dir);
}

TEST(StateFile, TheSameRunTwiceGivesIdenticalBits) {
  Simulation a = sheared_specimen();
  Simulation b = sheared_specimen();
  a.run(2500);
  b.run(2500);
  EXPECT_GT(a.neighbors().build_count(), 3);
  expect_identical(a, b);
}

TEST(StateFile, WriteReadRoundTripKeepsEveryField) {
  const auto dir = temp_dir();
  const std::string path = (dir / "round.jam").string();
  Simulation sim = sheared_specimen();
  sim.run(10);
  State s = sim.save();
  s.material.no_tension = false;
  s.health.energy_growth = 0.25;
  write_state_file(path, s);
  const State r = read_state_file(path);
  EXPECT_EQ(r.material.friction, s.material.friction);
  EXPECT_EQ(r.material.no_tension, false);
  EXPECT_EQ(r.health.energy_growth, 0.25);
  EXPECT_EQ(r.health.interval, s.health.interval);
  EXPECT_EQ(r.time_step, s.time_step);
  EXPECT_EQ(r.reference_lengths, s.reference_lengths);
  EXPECT_EQ(r.strain_rate, s.strain_rate);
  EXPECT_TRUE(r.radius == s.radius);
  EXPECT_TRUE(r.mass == s.mass);
  EXPECT_TRUE(r.neighbors.build_position == s.neighbors.build_position);
  EXPECT_EQ(r.neighbors.build_lengths, s.neighbors.build_lengths);
  EXPECT_EQ(r.neighbors.skin, s.neighbors.skin);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));  // written atomically
  std::filesystem::remove_all(dir);
}

void expect_runtime_error_naming(const std::string& path, const std::string& also = "") {
  try {
    (void)read_state_file(path);
    ADD_FAILURE() << "read_state_file accepted " << path;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    if (!also.empty()) {
      EXPECT_NE(what.find(also), std::string::npos) << what;
    }
  }
}

TEST(StateFile, GarbageTruncatedAndMissingFilesThrowNamingThePath) {
  const auto dir = temp_dir();
  const std::string good = (dir / "good.jam").string();
  Simulation sim = sheared_specimen();
  sim.run(5);
  write_state_file(good, sim.save());
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  ASSERT_GT(bytes.size(), 1000u);

  const std::string garbage = (dir / "garbage.jam").string();
  {
    std::ofstream out(garbage, std::ios::binary);
    std::mt19937_64 rng(3);
    for (int i = 0; i < 4096; ++i) {
      out.put(static_cast<char>(rng() & 0xff));
    }
  }
  expect_runtime_error_naming(garbage, "not a jamcampaign state file");

  // Truncated anywhere: inside the header, a field name, a shape, the data, the last byte.
  for (std::size_t length : {std::size_t{4}, std::size_t{10}, std::size_t{14}, std::size_t{40},
                             bytes.size() / 2, bytes.size() - 1}) {
    const std::string cut = (dir / ("cut_" + std::to_string(length) + ".jam")).string();
    {
      std::ofstream out(cut, std::ios::binary);
      out.write(bytes.data(), static_cast<std::streamsize>(length));
    }
    expect_runtime_error_naming(cut);
  }
  // A good magic but a wrong version.
  std::string versioned = bytes;
  versioned[8] = 7;
  const std::string wrong_version = (dir / "version.jam").string();
  {
    std::ofstream out(wrong_version, std::ios::binary);
    out.write(versioned.data(), static_cast<std::streamsize>(versioned.size()));
  }
  expect_runtime_error_naming(wrong_version, "version");
  expect_runtime_error_naming((dir / "missing.jam").string(), "cannot open");
  // Writing into a directory that does not exist fails naming the path.
  const std::string nowhere = (dir / "no" / "such" / "dir" / "s.jam").string();
  try {
    write_state_file(nowhere, sim.save());
    ADD_FAILURE() << "write_state_file wrote into a missing directory";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(nowhere), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(StateFile, CorruptShapeWithAnImpossibleByteCountIsAFileError) {
  const auto dir = temp_dir();
  // A valid file header: magic, format version 1, one field.
  std::string bytes = "JAMSTATE";
  const std::uint32_t version = 1, fields = 1;
  bytes.append(reinterpret_cast<const char*>(&version), sizeof version);
  bytes.append(reinterpret_cast<const char*>(&fields), sizeof fields);
  // A corrupt shape whose rows and columns are each "possible" (≤ 2^40) but whose product is
  // not: 2^30 × 2^30 doubles = 2^63 bytes. It must be refused as a bad file (runtime_error naming
  // the path), not escape as another exception type. (No memory is allocated: a vector of 2^63
  // bytes exceeds max_size() and is refused before any allocation.)
  {
    std::string crafted(bytes.data(), 16);  // magic, version, field count
    const std::uint16_t name_length = 1;
    const std::uint8_t kind = 1;  // f64
    const std::uint64_t rows = 1ull << 30, cols = 1ull << 30;
    crafted.append(reinterpret_cast<const char*>(&name_length), sizeof name_length);
    crafted.append("x");
    crafted.append(reinterpret_cast<const char*>(&kind), sizeof kind);
    crafted.append(reinterpret_cast<const char*>(&rows), sizeof rows);
    crafted.append(reinterpret_cast<const char*>(&cols), sizeof cols);
    crafted.append(64, '\0');
    const std::string huge = (dir / "huge_shape.jam").string();
    {
      std::ofstream out(huge, std::ios::binary);
      out.write(crafted.data(), static_cast<std::streamsize>(crafted.size()));
    }
    try {
      (void)read_state_file(huge);
      ADD_FAILURE() << "read_state_file accepted a 2^63-byte field";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(huge), std::string::npos) << e.what();
    } catch (const std::exception& e) {
      ADD_FAILURE() << "a corrupt shape escaped as a non-runtime_error: " << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace jam::core
