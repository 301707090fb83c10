#include "export/lammps_dump.hpp"

#include <Eigen/Core>
#include <ostream>

#include "export/atomic_text_file.hpp"
#include "export/exported_grains.hpp"

namespace jam::analysis {

void write_lammps_dump(const std::string& path, const core::State& state) {
  const ExportedGrains grains = exported_grains(state);
  write_text_file_atomically(path, [&](std::ostream& out) {
    out << "ITEM: TIMESTEP\n"
        << state.step << '\n'
        << "ITEM: NUMBER OF ATOMS\n"
        << grains.position.cols() << '\n'
        << "ITEM: BOX BOUNDS pp pp pp\n";
    for (int a = 0; a < 3; ++a) {
      out << 0.0 << ' ' << grains.lengths[a] << '\n';
    }
    out << "ITEM: ATOMS id type x y z radius vx vy vz omegax omegay omegaz c_coordination\n";
    for (Eigen::Index i = 0; i < grains.position.cols(); ++i) {
      out << state.id[static_cast<std::size_t>(i)] + 1 << " 1";  // LAMMPS ids start at 1
      for (int a = 0; a < 3; ++a) {
        out << ' ' << grains.position(a, i);
      }
      out << ' ' << state.radius[i];
      for (int a = 0; a < 3; ++a) {
        out << ' ' << state.velocity(a, i);
      }
      for (int a = 0; a < 3; ++a) {
        out << ' ' << state.spin(a, i);
      }
      out << ' ' << grains.coordination[static_cast<std::size_t>(i)] << '\n';
    }
  });
}

}  // namespace jam::analysis
