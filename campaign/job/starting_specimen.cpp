#include "job/starting_specimen.hpp"
#include "io/regular_file.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <regex>
#include <stdexcept>

#include "cell/periodic_cell.hpp"
#include "io/lammps_data_file.hpp"
#include "io/packing_file.hpp"
#include "io/state_file.hpp"
#include "neighbor/coincident_grains.hpp"
#include "particles/particles.hpp"
#include "system/simulation.hpp"

namespace jam::campaign {

namespace {

enum class StartFormat { state, packing, lammps_data };

// Told by content: the state file's magic, or a LAMMPS header line "N atoms" in the first
// 100 lines (a packing's lines hold only numbers and its "# N L" comment).
StartFormat format_of(const std::string& path) {
  if (const std::string wrong = core::not_a_regular_file(path); !wrong.empty()) {
    throw std::runtime_error(wrong + ": refused as a starting specimen");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw std::runtime_error(path + ": cannot open the starting specimen");
  }
  char magic[8] = {};
  in.read(magic, sizeof magic);
  if (in.gcount() == sizeof magic && std::memcmp(magic, "JAMSTATE", sizeof magic) == 0) {
    return StartFormat::state;
  }
  in.clear();
  in.seekg(0);
  const std::regex atoms_line(R"(^\s*[0-9]+\s+atoms\s*(#.*)?$)");
  std::string line;
  for (int k = 0; k < 100 && std::getline(in, line); ++k) {
    if (std::regex_match(line, atoms_line)) {
      return StartFormat::lammps_data;
    }
  }
  return StartFormat::packing;
}

// Centres closer than this fraction of the smallest diameter are one place: no contact normal.
constexpr double kCoincidentFraction = 1e-6;

// A state of the job's material and options at step 0 from grains at the given centres; two
// grains at one place are refused (grain_name(i) names grain i in the message).
template <class GrainName>
core::State state_of(const core::Particles& particles, const Eigen::Vector3d& lengths,
                     const core::Job& job, const std::string& path, GrainName grain_name) {
  const double distance = kCoincidentFraction * 2.0 * particles.radius.minCoeff();
  if (const auto pair = core::coincident_grains(particles.position, lengths, distance)) {
    throw std::invalid_argument(path + ": " + grain_name(pair->first) + " and " +
                                grain_name(pair->second) +
                                " have their centres at one place (closer than 1e-6 of a "
                                "diameter): no contact can push them apart");
  }
  return core::Simulation(particles, core::PeriodicCell(lengths), job.material, job.options).save();
}

}  // namespace

core::State read_starting_specimen(const std::string& path, const core::Job& job) {
  switch (format_of(path)) {
    case StartFormat::state:
      return core::read_state_file(path);
    case StartFormat::packing: {
      const core::Packing packing = core::read_packing_file(path);
      return state_of(core::Particles::at_rest(packing.centres, job.material),
                      Eigen::Vector3d::Constant(packing.side), job, path, [](Eigen::Index i) {
                        return "grain " + std::to_string(i + 1) + " (of the centre lines)";
                      });
    }
    case StartFormat::lammps_data: {
      const core::LammpsData data = core::read_lammps_data_file(path);
      for (Eigen::Index i = 0; i < data.density.size(); ++i) {
        if (std::abs(data.density[i] - job.material.density) > 1e-9 * job.material.density) {
          throw std::invalid_argument(
              path + ": atom " + std::to_string(data.id[static_cast<std::size_t>(i)]) +
              " has density " + std::to_string(data.density[i]) +
              " kg/m³, not the job's material.density " + std::to_string(job.material.density) +
              ": set material.density in the job");
        }
      }
      core::Particles particles =
          core::Particles::at_rest(data.position, data.diameter / 2.0, job.material);
      particles.velocity = data.velocity;
      particles.spin = data.spin;
      for (std::size_t i = 0; i < data.id.size(); ++i) {
        particles.id[i] = data.id[i] - 1;
      }
      return state_of(particles, data.lengths, job, path, [&](Eigen::Index i) {
        return "atom " + std::to_string(data.id[static_cast<std::size_t>(i)]);
      });
    }
  }
  throw std::logic_error("unreachable");
}

}  // namespace jam::campaign
