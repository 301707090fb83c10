#include "io/state.hpp"

#include <stdexcept>
#include <string>

namespace jam::core {

void State::validate() const {
  const Eigen::Index n = position.cols();
  auto require = [](bool ok, const std::string& field, const std::string& expected) {
    if (!ok) {
      throw std::invalid_argument("state field " + field + ": expected " + expected);
    }
  };
  const std::string grains = std::to_string(n) + " grains";
  require(velocity.cols() == n, "particles/velocity", "one column per grain (" + grains + ")");
  require(spin.cols() == n, "particles/spin", "one column per grain (" + grains + ")");
  require(radius.size() == n, "particles/radius", "one value per grain (" + grains + ")");
  require(mass.size() == n, "particles/mass", "one value per grain (" + grains + ")");
  require(static_cast<Eigen::Index>(id.size()) == n, "particles/id", "one id per grain");
  require(radius.size() == 0 || radius.minCoeff() > 0.0, "particles/radius", "positive radii");
  require(mass.size() == 0 || mass.minCoeff() > 0.0, "particles/mass", "positive masses");
  require(time_step > 0.0, "options/time_step", "a positive time step");
  const std::size_t pairs = neighbors.partner.size();
  if (!neighbors.row_start.empty()) {
    require(static_cast<Eigen::Index>(neighbors.row_start.size()) == n + 1, "neighbors/row_start",
            "N+1 row offsets");
    require(neighbors.row_start.back() == static_cast<std::int32_t>(pairs), "neighbors/row_start",
            "a last offset equal to the pair count");
    require(neighbors.build_position.cols() == n, "neighbors/build_position",
            "one column per grain");
  }
  require(neighbors.image.size() == pairs, "neighbors/image", "one image code per pair");
  require(static_cast<std::size_t>(neighbors.tangential_spring.cols()) == pairs,
          "neighbors/tangential_spring", "one column per pair");
  for (std::int32_t j : neighbors.partner) {
    require(j >= 0 && j < n, "neighbors/partner", "grain indices in [0, N)");
  }
  for (ImageCode c : neighbors.image) {
    require(c < 27, "neighbors/image", "image codes in [0, 27)");
  }
}

}  // namespace jam::core
