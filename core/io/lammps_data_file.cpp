#include "io/lammps_data_file.hpp"
#include "io/regular_file.hpp"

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

constexpr const char* kAxes[3] = {"x", "y", "z"};

// One reading of a data file: where it is, for messages, and what it has read so far.
class DataFileReader {
 public:
  explicit DataFileReader(std::string path) : path_(std::move(path)) {}
  LammpsData read();

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line_number_) + ": " + what);
  }
  void section_line(const std::string& keyword, const std::string& comment);
  void header_line(const std::vector<std::string>& w);
  void atom_line(const std::vector<std::string>& w);
  void velocity_line(const std::vector<std::string>& w);
  LammpsData grains() const;

  std::string path_;
  long line_number_ = 0;
  std::int64_t count_ = -1;
  std::int64_t types_ = -1;  // "N atom types" (-1: not given)
  Eigen::Vector3d low_ = Eigen::Vector3d::Constant(NAN), high_ = low_;
  std::string section_;  // empty: still in the header
  std::map<std::int64_t, AtomLine> atoms_;
  std::int64_t velocities_ = 0;
};

LammpsData DataFileReader::read() {
  if (const std::string wrong = not_a_regular_file(path_); !wrong.empty()) {
    throw std::runtime_error(wrong + ": refused as a LAMMPS data file");
  }
  std::ifstream in(path_);
  if (!in) {
    throw std::runtime_error(path_ + ": cannot open LAMMPS data file");
  }
  std::string text;
  std::getline(in, text);  // the title line
  ++line_number_;
  while (std::getline(in, text)) {
    ++line_number_;
    const auto [content, comment] = split_comment(text);
    const std::vector<std::string> w = words(content);
    if (w.empty()) {
      continue;
    }
    if (std::isalpha(static_cast<unsigned char>(w[0][0]))) {
      section_line(w[0], comment);
    } else if (section_.empty()) {
      header_line(w);
    } else if (section_ == "Atoms") {
      atom_line(w);
    } else if (section_ == "Velocities") {
      velocity_line(w);
    }
  }
  return grains();
}

// A section keyword; the Atoms section must follow a complete header.
void DataFileReader::section_line(const std::string& keyword, const std::string& comment) {
  section_ = keyword;
  if (section_ != "Atoms") {
    return;
  }
  const std::vector<std::string> style = words(comment);
  if (!style.empty() && style[0] != "sphere") {
    fail("Atoms section of atom_style " + style[0] + "; expected atom_style sphere");
  }
  if (count_ < 0 || !low_.allFinite() || !high_.allFinite()) {
    fail("Atoms section before the header gave \"N atoms\" and the three box bounds");
  }
}

// A header line: numbers, then keywords ("N atoms", "xlo xhi", ...).
void DataFileReader::header_line(const std::vector<std::string>& w) {
  if (w.size() >= 2 && w[1] == "atoms") {
    if (!whole_number(w[0], count_) || count_ < 0 || count_ > kLargestData) {
      fail("expected \"N atoms\" with 0 ≤ N ≤ " + std::to_string(kLargestData));
    }
    return;
  }
  if (w.size() >= 3 && w[1] == "atom" && w[2] == "types") {
    if (!whole_number(w[0], types_) || types_ < 1) {
      fail("expected \"N atom types\" with N ≥ 1");
    }
    return;
  }
  if (w.size() >= 6 && w[3] == "xy") {
    fail("a triclinic box (tilt factors xy xz yz); expected an orthogonal box");
  }
  for (int a = 0; a < 3; ++a) {
    const std::string axis = kAxes[a];
    if (w.size() >= 4 && w[2] == axis + "lo" && w[3] == axis + "hi") {
      if (!finite_number(w[0], low_[a]) || !finite_number(w[1], high_[a]) ||
          !(high_[a] > low_[a])) {
        fail("expected \"" + axis + "lo " + axis + "hi\" with " + axis + "lo < " + axis + "hi [m]");
      }
    }
  }
}

// "id type diameter density x y z [ix iy iz]": the centre relative to the box's low corner, its
// image flags unfolded.
void DataFileReader::atom_line(const std::vector<std::string>& w) {
  if (w.size() != 7 && w.size() != 10) {
    fail("expected \"id type diameter density x y z [ix iy iz]\" (atom_style sphere)");
  }
  std::int64_t id = 0;
  if (!whole_number(w[0], id) || id < 1) {
    fail("expected an atom id ≥ 1, got " + w[0]);
  }
  std::int64_t type = 0;
  if (!whole_number(w[1], type) || type < 1 || (types_ > 0 && type > types_)) {
    fail("expected an atom type from 1 to " +
         (types_ > 0 ? std::to_string(types_) + " (the header's \"atom types\")"
                     : std::string("the header's \"atom types\"")) +
         ", got " + w[1]);
  }
  double x[5];
  for (std::size_t k = 0; k < 5; ++k) {
    if (!finite_number(w[2 + k], x[k])) {
      fail("expected a finite number for column " + std::to_string(k + 3) + ", got " + w[2 + k]);
    }
  }
  AtomLine atom;
  atom.diameter = x[0];
  atom.density = x[1];
  if (!(atom.diameter > 0.0) || !(atom.density > 0.0)) {
    fail("expected a positive diameter [m] and density [kg/m³] (a point particle has none)");
  }
  atom.position = Eigen::Vector3d(x[2], x[3], x[4]) - low_;
  if (w.size() == 10) {
    for (int a = 0; a < 3; ++a) {
      std::int64_t image = 0;
      if (!whole_number(w[7 + static_cast<std::size_t>(a)], image)) {
        fail("expected whole image flags ix iy iz");
      }
      atom.position[a] += static_cast<double>(image) * (high_[a] - low_[a]);
    }
  }
  if (!atoms_.emplace(id, atom).second) {
    fail("atom id " + std::to_string(id) + " twice");
  }
}

// "id vx vy vz wx wy wz" of an atom already read.
void DataFileReader::velocity_line(const std::vector<std::string>& w) {
  std::int64_t id = 0;
  if (w.size() != 7 || !whole_number(w[0], id)) {
    fail("expected \"id vx vy vz wx wy wz\" (atom_style sphere)");
  }
  double v[6];
  for (std::size_t k = 0; k < 6; ++k) {
    if (!finite_number(w[1 + k], v[k])) {
      fail("expected a finite velocity or spin, got " + w[1 + k]);
    }
  }
  const auto atom = atoms_.find(id);
  if (atom == atoms_.end()) {
    fail("velocity of atom " + std::to_string(id) + ", which the Atoms section lacks");
  }
  atom->second.velocity = Eigen::Vector3d(v[0], v[1], v[2]);
  atom->second.spin = Eigen::Vector3d(v[3], v[4], v[5]);
  ++velocities_;
}

// The grains in ascending id once the counts agree with the header.
LammpsData DataFileReader::grains() const {
  if (count_ < 0) {
    fail("no header line \"N atoms\"");
  }
  if (static_cast<std::int64_t>(atoms_.size()) != count_) {
    fail("the header announces " + std::to_string(count_) + " atoms but the Atoms section has " +
         std::to_string(atoms_.size()));
  }
  if (velocities_ != 0 && velocities_ != count_) {
    fail("the Velocities section has " + std::to_string(velocities_) + " of the " +
         std::to_string(count_) + " atoms");
  }
  LammpsData data;
  data.lengths = high_ - low_;
  const auto n = static_cast<Eigen::Index>(count_);
  data.position.resize(3, n);
  data.velocity.resize(3, n);
  data.spin.resize(3, n);
  data.diameter.resize(n);
  data.density.resize(n);
  Eigen::Index i = 0;
  for (const auto& [id, atom] : atoms_) {  // std::map: ascending ids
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

}  // namespace

LammpsData read_lammps_data_file(const std::string& path) {
  return DataFileReader(path).read();
}

}  // namespace jam::core
