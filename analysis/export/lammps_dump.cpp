#include "export/lammps_dump.hpp"

#include <Eigen/Core>
#include <ostream>

#include "cell/periodic_cell.hpp"
#include "export/atomic_text_file.hpp"
#include "export/exported_contacts.hpp"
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

void write_lammps_contacts_dump(const std::string& path, const core::State& state) {
  const std::vector<core::ContactRecord> contacts = exported_contacts(state);
  const Eigen::Vector3d lengths =
      core::PeriodicCell(state.reference_lengths, state.strain).lengths();
  write_text_file_atomically(path, [&](std::ostream& out) {
    out << "ITEM: TIMESTEP\n"
        << state.step << '\n'
        << "ITEM: NUMBER OF ENTRIES\n"
        << contacts.size() << '\n'
        << "ITEM: BOX BOUNDS pp pp pp\n";
    for (int a = 0; a < 3; ++a) {
      out << 0.0 << ' ' << lengths[a] << '\n';
    }
    out << "ITEM: ENTRIES index id1 id2 fx fy fz fnx fny fnz ftx fty ftz rx ry rz overlap "
           "sliding\n";
    for (std::size_t c = 0; c < contacts.size(); ++c) {
      const core::ContactRecord& k = contacts[c];
      out << c + 1 << ' ' << state.id[static_cast<std::size_t>(k.first)] + 1 << ' '
          << state.id[static_cast<std::size_t>(k.second)] + 1;
      const Eigen::Vector3d f = k.normal_force + k.tangential_force;
      for (const Eigen::Vector3d* v : {&f, &k.normal_force, &k.tangential_force, &k.branch}) {
        out << ' ' << (*v)[0] << ' ' << (*v)[1] << ' ' << (*v)[2];
      }
      out << ' ' << k.overlap << ' ' << (k.sliding ? 1 : 0) << '\n';
    }
  });
}

}  // namespace jam::analysis
