#include "io/lammps_data_file.hpp"

#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace jam::core {

namespace {

// 10⁹ grains take 24 GB of centres alone: beyond any specimen this code is meant for.
constexpr std::int64_t kLargestData = 1'000'000'000;

// One grain's columns as read, before sorting by id.
struct AtomLine {
  double diameter = 0.0, density = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero(), spin = Eigen::Vector3d::Zero();
  bool has_velocity = false;
};

// The text before a '#' comment, and the comment (without '#').
std::pair<std::string, std::string> split_comment(const std::string& line) {
  const auto hash = line.find('#');
  if (hash == std::string::npos) {
    return {line, ""};
  }
  return {line.substr(0, hash), line.substr(hash + 1)};
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) {
    out.push_back(w);
  }
  return out;
}

bool finite_number(const std::string& word, double& x) {
  std::istringstream in(word);
  in.imbue(std::locale::classic());
  return static_cast<bool>(in >> x) && in.peek() == std::char_traits<char>::eof() &&
         std::isfinite(x);
}

bool whole_number(const std::string& word, std::int64_t& n) {
  std::istringstream in(word);
  return static_cast<bool>(in >> n) && in.peek() == std::char_traits<char>::eof();
}

}  // namespace

LammpsData read_lammps_data_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open LAMMPS data file");
  }
  long line_number = 0;
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line_number) + ": " + what);
  };
  std::string text;
  std::getline(in, text);  // the title line
  ++line_number;

  std::int64_t count = -1;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(NAN), high = low;
  std::string section;  // empty: still in the header
  std::map<std::int64_t, AtomLine> atoms;
  std::int64_t velocities = 0;
  const char* axes[3] = {"x", "y", "z"};
  while (std::getline(in, text)) {
    ++line_number;
    const auto [content, comment] = split_comment(text);
    const std::vector<std::string> w = words(content);
    if (w.empty()) {
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(w[0][0]))) {  // a section keyword
      section = w[0];
      if (section == "Atoms") {
        const std::vector<std::string> style = words(comment);
        if (!style.empty() && style[0] != "sphere") {
          fail("Atoms section of atom_style " + style[0] + "; expected atom_style sphere");
        }
        if (count < 0 || !low.allFinite() || !high.allFinite()) {
          fail("Atoms section before the header gave \"N atoms\" and the three box bounds");
        }
      }
      continue;
    }
    if (section.empty()) {  // a header line: numbers then keywords
      if (w.size() >= 2 && w[1] == "atoms") {
        if (!whole_number(w[0], count) || count < 0 || count > kLargestData) {
          fail("expected \"N atoms\" with 0 ≤ N ≤ " + std::to_string(kLargestData));
        }
      } else if (w.size() >= 6 && w[3] == "xy") {
        fail("a triclinic box (tilt factors xy xz yz); expected an orthogonal box");
      } else {
        for (int a = 0; a < 3; ++a) {
          if (w.size() >= 4 && w[2] == std::string(axes[a]) + "lo" &&
              w[3] == std::string(axes[a]) + "hi") {
            if (!finite_number(w[0], low[a]) || !finite_number(w[1], high[a]) ||
                !(high[a] > low[a])) {
              fail(std::string("expected \"") + axes[a] + "lo " + axes[a] + "hi\" with " + axes[a] +
                   "lo < " + axes[a] + "hi [m]");
            }
          }
        }
      }
      continue;
    }
    if (section == "Atoms") {
      if (w.size() != 7 && w.size() != 10) {
        fail("expected \"id type diameter density x y z [ix iy iz]\" (atom_style sphere)");
      }
      std::int64_t id = 0;
      std::vector<double> x(6);
      if (!whole_number(w[0], id) || id < 1) {
        fail("expected an atom id ≥ 1, got " + w[0]);
      }
      for (std::size_t k = 0; k < 5; ++k) {
        if (!finite_number(w[2 + k], x[k])) {
          fail("expected a finite number for column " + std::to_string(k + 3) + ", got " +
               w[2 + k]);
        }
      }
      AtomLine atom;
      atom.diameter = x[0];
      atom.density = x[1];
      if (!(atom.diameter > 0.0) || !(atom.density > 0.0)) {
        fail("expected a positive diameter [m] and density [kg/m³] (a point particle has none)");
      }
      atom.position = Eigen::Vector3d(x[2], x[3], x[4]) - low;
      if (w.size() == 10) {
        for (int a = 0; a < 3; ++a) {
          std::int64_t image = 0;
          if (!whole_number(w[7 + static_cast<std::size_t>(a)], image)) {
            fail("expected whole image flags ix iy iz");
          }
          atom.position[a] += static_cast<double>(image) * (high[a] - low[a]);
        }
      }
      if (!atoms.emplace(id, atom).second) {
        fail("atom id " + std::to_string(id) + " twice");
      }
    } else if (section == "Velocities") {
      std::int64_t id = 0;
      double v[6];
      if (w.size() != 7 || !whole_number(w[0], id)) {
        fail("expected \"id vx vy vz wx wy wz\" (atom_style sphere)");
      }
      for (std::size_t k = 0; k < 6; ++k) {
        if (!finite_number(w[1 + k], v[k])) {
          fail("expected a finite velocity or spin, got " + w[1 + k]);
        }
      }
      const auto atom = atoms.find(id);
      if (atom == atoms.end()) {
        fail("velocity of atom " + std::to_string(id) + ", which the Atoms section lacks");
      }
      atom->second.velocity = Eigen::Vector3d(v[0], v[1], v[2]);
      atom->second.spin = Eigen::Vector3d(v[3], v[4], v[5]);
      atom->second.has_velocity = true;
      ++velocities;
    }
  }
  if (count < 0) {
    fail("no header line \"N atoms\"");
  }
  if (static_cast<std::int64_t>(atoms.size()) != count) {
    fail("the header announces " + std::to_string(count) + " atoms but the Atoms section has " +
         std::to_string(atoms.size()));
  }
  if (velocities != 0 && velocities != count) {
    fail("the Velocities section has " + std::to_string(velocities) + " of the " +
         std::to_string(count) + " atoms");
  }
  LammpsData data;
  data.lengths = high - low;
  const auto n = static_cast<Eigen::Index>(count);
  data.position.resize(3, n);
  data.velocity.resize(3, n);
  data.spin.resize(3, n);
  data.diameter.resize(n);
  data.density.resize(n);
  Eigen::Index i = 0;
  for (const auto& [id, atom] : atoms) {  // std::map: ascending ids
    data.id.push_back(id);
    data.position.col(i) = atom.position;
    data.velocity.col(i) = atom.velocity;
    data.spin.col(i) = atom.spin;
    data.diameter[i] = atom.diameter;
    data.density[i] = atom.density;
    ++i;
  }
  return data;
}

}  // namespace jam::core
