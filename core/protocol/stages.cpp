#include "protocol/stages.hpp"

namespace jam::core {

ShearRates shear_rates(double b, double axial_rate) {
  const double intermediate = axial_rate * (2.0 * b - 1.0) / (2.0 - b);
  // ε̇_3 from the other two, so that the three rates sum to zero exactly.
  return {axial_rate, intermediate, -(axial_rate + intermediate)};
}

}  // namespace jam::core
