#pragma once
/// @file
/// Shared by the export tests: a hand-built specimen whose contacts are known, a scratch folder,
/// and readers of whole files and of a .vtu's appended arrays.

#include <gtest/gtest.h>
#include <unistd.h>
#include <Eigen/Core>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/state.hpp"
#include "material/material.hpp"
#include "particles/particles.hpp"
#include "system/simulation.hpp"

namespace jam::test {

/// Eight grains in a cell of current sides (1.0, 1.2, 1.1) mm reached at a non-zero strain.
/// Contacts (centre distance below R_i + R_j): 0–1 inside the cell; 2–3 across the x face; 3–4
/// inside; 6–7 across the z face, with grain 6 stored outside the cell (z > L3) so that it must
/// be wrapped. Grain 5 misses grain 0 by a gap of 1e-8 m.
struct HandBuiltSpecimen {
  core::State state;
  std::vector<std::int32_t> coordination{1, 1, 1, 2, 1, 0, 1, 1};
  Eigen::Vector3d lengths;  ///< current sides [m], as core computes them
};

inline HandBuiltSpecimen hand_built_specimen() {
  const double mm = 1e-3;
  const Eigen::Vector3d strain(0.01, -0.02, 0.03);
  const Eigen::Vector3d reference =
      (Eigen::Vector3d(1.0, 1.2, 1.1) * mm).array() * strain.array().exp();
  const core::PeriodicCell cell(reference, strain);
  Eigen::Matrix3Xd centres(3, 8);
  centres.col(0) << 0.20, 0.50, 0.50;
  centres.col(1) << 0.39, 0.50, 0.50;
  centres.col(2) << 0.08, 0.90, 0.30;
  centres.col(3) << 0.89, 0.90, 0.30;
  centres.col(4) << 0.89, 0.90, 0.11;
  centres.col(5) << 0.20, 0.50, 0.70001;
  centres.col(6) << 0.60, 0.20, 1.13;
  centres.col(7) << 0.60, 0.20, 0.98;
  centres *= mm;
  Eigen::VectorXd radii = Eigen::VectorXd::Constant(8, 0.1 * mm);
  radii[6] = 0.08 * mm;
  radii[7] = 0.09 * mm;
  core::Particles particles = core::Particles::at_rest(centres, radii, core::Material{});
  for (Eigen::Index i = 0; i < 8; ++i) {
    const double k = static_cast<double>(i);
    particles.velocity.col(i) << 1e-3 * k, -2e-3 * k, 0.5e-3;
    particles.spin.col(i) << -k, 3.0, 0.25 * k;
    particles.id[static_cast<std::size_t>(i)] = 100 + 7 * i;
  }
  const core::Simulation built(particles, cell, core::Material{});
  HandBuiltSpecimen specimen;
  specimen.state = core::Simulation(built.save()).save();  // a restored run saves the same state
  specimen.state.step = 1234;
  specimen.state.time = 5.5e-3;
  specimen.lengths = cell.lengths();
  return specimen;
}

/// A fresh empty folder, removed with its contents at the end of the test.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("jam_export_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() { std::filesystem::remove_all(path_); }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;
  /// path/name inside the folder.
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// Names of the files in the folder.
  std::vector<std::string> entries() const {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(path_)) {
      out.push_back(e.path().filename().string());
    }
    return out;
  }

 private:
  std::filesystem::path path_;
};

/// Value of attribute in the first tag that holds marker.
inline std::string attribute(const std::string& text, const std::string& marker,
                             const std::string& name) {
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  const std::size_t tag = text.rfind('<', at);
  const std::size_t end = text.find('>', at);
  const std::string element = text.substr(tag, end - tag);
  const std::string key = " " + name + "=\"";
  const std::size_t value = element.find(key);
  EXPECT_NE(value, std::string::npos) << name << " in " << element;
  const std::size_t first = value + key.size();
  return element.substr(first, element.find('"', first) - first);
}

/// Values of the DataArray of the given name: its offset into the raw appended block, where a
/// UInt64 byte count precedes the values.
template <class Value>
inline std::vector<Value> data_array(const std::string& text, const std::string& name) {
  const std::string marker = "Name=\"" + name + "\"";
  const std::size_t at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << name;
  EXPECT_EQ(text.find(marker, at + 1), std::string::npos) << name << " twice";
  EXPECT_EQ(attribute(text, marker, "format"), "appended") << name;
  const std::size_t offset = std::stoul(attribute(text, marker, "offset"));
  const std::size_t block = text.find('_', text.find("<AppendedData encoding=\"raw\">")) + 1;
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, text.data() + block + offset, sizeof bytes);
  EXPECT_EQ(bytes % sizeof(Value), 0u) << name;
  std::vector<Value> out(bytes / sizeof(Value));
  std::memcpy(out.data(), text.data() + block + offset + sizeof bytes, bytes);
  return out;
}

/// Whole contents of a text file.
inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace jam::test
