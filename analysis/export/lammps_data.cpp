#include "export/lammps_data.hpp"

#include <Eigen/Core>
#include <numbers>
#include <ostream>

#include "export/atomic_text_file.hpp"
#include "export/exported_grains.hpp"

namespace jam::analysis {

void write_lammps_data(const std::string& path, const core::State& state) {
  const ExportedGrains grains = exported_grains(state);
  const char* axes[3] = {"x", "y", "z"};
  write_text_file_atomically(path, [&](std::ostream& out) {
    out << "LAMMPS data file from jamcampaign (atom_style sphere, units si), step " << state.step
        << ", time " << state.time << " s\n\n"
        << grains.position.cols() << " atoms\n1 atom types\n\n";
    for (int a = 0; a < 3; ++a) {
      out << 0.0 << ' ' << grains.lengths[a] << ' ' << axes[a] << "lo " << axes[a] << "hi\n";
    }
    out << "\nAtoms # sphere\n\n";
    for (Eigen::Index i = 0; i < grains.position.cols(); ++i) {
      const double diameter = 2.0 * state.radius[i];
      const double volume = std::numbers::pi * diameter * diameter * diameter / 6.0;
      out << state.id[static_cast<std::size_t>(i)] + 1 << " 1 " << diameter << ' '
          << state.mass[i] / volume;
      for (int a = 0; a < 3; ++a) {
        out << ' ' << grains.position(a, i);
      }
      out << '\n';
    }
    out << "\nVelocities\n\n";
    for (Eigen::Index i = 0; i < grains.position.cols(); ++i) {
      out << state.id[static_cast<std::size_t>(i)] + 1;
      for (int a = 0; a < 3; ++a) {
        out << ' ' << state.velocity(a, i);
      }
      for (int a = 0; a < 3; ++a) {
        out << ' ' << state.spin(a, i);
      }
      out << '\n';
    }
  });
}

}  // namespace jam::analysis
