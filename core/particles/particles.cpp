#include "particles/particles.hpp"

#include <numbers>
#include <stdexcept>

namespace jam::core {

Particles Particles::at_rest(const Eigen::Matrix3Xd& centres, const Material& material) {
  return at_rest(centres, Eigen::VectorXd::Constant(centres.cols(), 0.5 * material.diameter),
                 material);
}

Particles Particles::at_rest(const Eigen::Matrix3Xd& centres, const Eigen::VectorXd& radii,
                             const Material& material) {
  if (radii.size() != centres.cols()) {
    throw std::invalid_argument("Particles::at_rest: one radius per centre expected");
  }
  const Eigen::Index n = centres.cols();
  Particles p;
  p.position = centres;
  p.velocity = Eigen::Matrix3Xd::Zero(3, n);
  p.spin = Eigen::Matrix3Xd::Zero(3, n);
  p.force = Eigen::Matrix3Xd::Zero(3, n);
  p.torque = Eigen::Matrix3Xd::Zero(3, n);
  p.radius = radii;
  p.mass.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    p.mass[i] = material.grain_mass(2.0 * radii[i]);
  }
  p.id.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    p.id[static_cast<std::size_t>(i)] = i;
  }
  p.update_inverses();
  return p;
}

void Particles::update_inverses() {
  inverse_mass = mass.cwiseInverse();
  inverse_inertia = (0.4 * mass.array() * radius.array().square()).inverse().matrix();
}

bool Particles::uniform() const {
  for (Eigen::Index i = 1; i < radius.size(); ++i) {
    if (radius[i] != radius[0] || mass[i] != mass[0]) {
      return false;
    }
  }
  return true;
}

double Particles::solid_volume() const {
  return 4.0 / 3.0 * std::numbers::pi * radius.array().cube().sum();
}

namespace {
template <class Matrix>
void permute_columns(Matrix& m, const std::vector<std::int32_t>& order) {
  Matrix out(m.rows(), m.cols());
  for (std::size_t k = 0; k < order.size(); ++k) {
    out.col(static_cast<Eigen::Index>(k)) = m.col(order[k]);
  }
  m.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::int32_t>& order) {
  permute_columns(position, order);
  permute_columns(velocity, order);
  permute_columns(spin, order);
  permute_columns(force, order);
  permute_columns(torque, order);
  Eigen::VectorXd r(radius.size()), m(mass.size());
  std::vector<std::int64_t> ids(id.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const auto e = static_cast<Eigen::Index>(k);
    r[e] = radius[order[k]];
    m[e] = mass[order[k]];
    ids[k] = id[static_cast<std::size_t>(order[k])];
  }
  radius.swap(r);
  mass.swap(m);
  id.swap(ids);
  update_inverses();
}

}  // namespace jam::core
