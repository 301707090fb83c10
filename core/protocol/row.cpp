#include "protocol/row.hpp"

#include <cmath>
#include <type_traits>

namespace jam::core {

Row Row::of(const Observation& o, double young_modulus, std::int32_t stage) {
  Row r;
  r.step = o.step;
  r.time = o.time;
  r.strain = o.strain;
  r.solid_fraction = o.solid_fraction;
  const Eigen::Matrix3d s = 0.5 * (o.stress + o.stress.transpose()) / young_modulus;
  r.stress = {s(0, 0), s(1, 1), s(2, 2), s(0, 1), s(0, 2), s(1, 2)};
  r.pressure = o.invariants.mean / young_modulus;
  r.deviatoric = o.invariants.deviatoric / young_modulus;
  r.coordination = o.coordination.mean;
  r.non_rattler_coordination = o.coordination.non_rattler;
  r.rattler_fraction = o.coordination.rattler_fraction;
  r.fabric_anisotropy = o.fabric_anisotropy;
  r.kinetic_energy = o.kinetic_energy();
  r.unbalanced_force_ratio = o.unbalanced_force_ratio;
  r.friction = o.friction;
  r.stage = stage;
  return r;
}

const char* first_non_finite(const Row& r) {
  const char* found = nullptr;
  visit_row_columns([&](const RowColumn& column, auto field) {
    const auto& value = field(r);
    if constexpr (std::is_floating_point_v<std::remove_cvref_t<decltype(value)>>) {
      if (!found && !std::isfinite(value)) {
        found = column.name;
      }
    }
  });
  return found;
}

}  // namespace jam::core
