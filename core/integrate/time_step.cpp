#include "integrate/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jam::core {

namespace {
double damped_limit(double frequency, double damping_ratio) {
  return 2.0 / frequency * (std::sqrt(1.0 + damping_ratio * damping_ratio) - damping_ratio);
}
}  // namespace

double pair_critical_time_step(const Material& material, double mass, double radius,
                               bool with_friction) {
  const double inertia = 0.4 * mass * radius * radius;
  const double kn = material.normal_stiffness(2.0 * radius, 2.0 * radius);
  const double kt = kn / material.stiffness_ratio;
  double limit = damped_limit(std::sqrt(kn / (0.5 * mass)), material.normal_damping);
  if (with_friction) {
    const double inverse_effective_mass = 2.0 / mass + 2.0 * radius * radius / inertia;
    limit = std::min(
        limit, damped_limit(std::sqrt(kt * inverse_effective_mass), material.tangential_damping));
  }
  return limit;
}

double critical_time_step(const Material& material, const Particles& particles,
                          bool with_friction) {
  if (particles.size() == 0) {
    return std::numeric_limits<double>::infinity();
  }
  Eigen::Index smallest = 0;
  particles.mass.minCoeff(&smallest);
  return pair_critical_time_step(material, particles.mass[smallest], particles.radius[smallest],
                                 with_friction);
}

}  // namespace jam::core
