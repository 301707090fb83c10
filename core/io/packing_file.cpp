#include "io/packing_file.hpp"
#include "io/regular_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace jam::core {

namespace {
// 10⁹ grains take 24 GB of centres alone: beyond any specimen this code is meant for.
constexpr long kLargestPacking = 1'000'000'000;
}  // namespace

Packing read_packing_file(const std::string& path) {
  if (const std::string wrong = not_a_regular_file(path); !wrong.empty()) {
    throw std::runtime_error(wrong + ": refused as a packing file");
  }
  std::ifstream in(path);
  if (!in) {
    throw std::runtime_error(path + ": cannot open packing file");
  }
  auto fail = [&](long line, const std::string& what) {
    throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
  };
  std::string text;
  long line = 0;
  long count = -1;
  Packing packing;
  Eigen::Index filled = 0;
  while (std::getline(in, text)) {
    ++line;
    if (text.empty() || text[0] == '#') {
      continue;
    }
    std::istringstream fields(text);
    if (count < 0) {
      if (!(fields >> count >> packing.side) || count <= 0 || !(packing.side > 0.0) ||
          !std::isfinite(packing.side)) {
        fail(line, "expected the header \"N L\" with N > 0 and a positive side L in m");
      }
      if (count > kLargestPacking) {
        fail(line, "the header announces " + std::to_string(count) +
                       " grains, more than this reader accepts (" +
                       std::to_string(kLargestPacking) + ")");
      }
      packing.centres.resize(3, count);
      continue;
    }
    if (filled == count) {
      fail(line, "more than the " + std::to_string(count) + " grains the header announces");
    }
    double x = 0, y = 0, z = 0;
    if (!(fields >> x >> y >> z) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      fail(line, "expected three finite coordinates \"x y z\" in m");
    }
    packing.centres.col(filled++) = Eigen::Vector3d(x, y, z);
  }
  if (count < 0) {
    fail(line, "no header \"N L\" found");
  }
  if (filled != count) {
    fail(line, "the header announces " + std::to_string(count) + " grains but the file has " +
                   std::to_string(filled));
  }
  return packing;
}

}  // namespace jam::core
