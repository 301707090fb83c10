#include "contact/force_loop.hpp"

#include <algorithm>
#include <cmath>

namespace jam::core {

namespace {

using Vec = Eigen::Vector3d;
using ConstMap = Eigen::Map<const Vec>;
using Map = Eigen::Map<Vec>;

template <bool Friction, bool Damped, bool Uniform, bool Observe>
void pair_loop(const ForceLoopInput& in, Particles& p, NeighborList& list, ContactSums* sums) {
  const auto n = static_cast<std::int32_t>(p.size());
  const double* position = p.position.data();
  const double* velocity = p.velocity.data();
  const double* spin = p.spin.data();
  const double* radius = p.radius.data();
  const double* mass = p.mass.data();
  double* force = p.force.data();
  double* torque = p.torque.data();
  double* spring = list.tangential_spring().data();
  const std::int32_t* row_start = list.row_start().data();
  const std::int32_t* partner = list.partner().data();
  const ImageCode* image = list.image().data();

  const std::array<Vec, 27> offsets = image_offsets(in.cell.lengths());
  const Vec gradient = in.cell.velocity_gradient();
  const bool no_tension = in.material.no_tension;
  const double friction = in.material.friction;
  const double dt = in.time_step;
  const PairConstants uniform = in.uniform_constants;
  const double uniform_reach = Uniform && n > 0 ? 2.0 * radius[0] : 0.0;

  p.force.setZero();
  if constexpr (Friction) {
    p.torque.setZero();
  }

  for (std::int32_t i = 0; i < n; ++i) {
    const ConstMap xi(position + 3 * i);
    const ConstMap vi(velocity + 3 * i);
    const double ri = radius[i];
    Vec force_i = Vec::Zero();
    Vec torque_i = Vec::Zero();
    Vec wi = Vec::Zero();
    if constexpr (Friction) {
      wi = ConstMap(spin + 3 * i);
    }
    for (std::int32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
      const std::int32_t j = partner[k];
      const Vec branch = ConstMap(position + 3 * j) - xi + offsets[image[k]];
      const double distance_squared = branch.squaredNorm();
      const double reach = Uniform ? uniform_reach : ri + radius[j];
      Map stored_spring(spring + 3 * k);
      if (distance_squared >= reach * reach) {
        if constexpr (Friction) {
          stored_spring.setZero();  // an open contact forgets its history
        }
        continue;
      }
      const PairConstants c = Uniform ? uniform : pair_constants(in.material, ri, radius[j],
                                                                 mass[i], mass[j]);
      const double distance = std::sqrt(distance_squared);
      const Vec normal = branch * (1.0 / distance);
      const double overlap = reach - distance;

      Vec relative_velocity = ConstMap(velocity + 3 * j) - vi + gradient.cwiseProduct(branch);
      double lever_i = 0.0, lever_j = 0.0;
      if constexpr (Friction) {
        lever_i = ri - 0.5 * overlap;
        lever_j = radius[j] - 0.5 * overlap;
        const Vec lever_spin = lever_i * wi + lever_j * ConstMap(spin + 3 * j);
        relative_velocity -= lever_spin.cross(normal);
      }
      const double normal_velocity = relative_velocity.dot(normal);  // < 0 while approaching
      const double fn = normal_force<Damped>(overlap, -normal_velocity, c, no_tension);
      Vec contact_force = -fn * normal;  // on grain i
      Vec spring_now = Vec::Zero();
      if constexpr (Friction) {
        const Vec tangential_velocity = relative_velocity - normal_velocity * normal;
        Vec s = stored_spring;
        const Vec ft = tangential_force<Damped>(s, normal, tangential_velocity, fn, friction, dt, c);
        stored_spring = s;
        spring_now = s;
        contact_force += ft;
        const Vec arm_cross_ft = normal.cross(ft);
        torque_i += lever_i * arm_cross_ft;
        Map(torque + 3 * j) += lever_j * arm_cross_ft;
      }
      force_i += contact_force;
      Map(force + 3 * j) -= contact_force;

      if constexpr (Observe) {
        sums->force_branch -= contact_force * branch.transpose();
        sums->contact_force += contact_force.norm();
        sums->elastic_energy += 0.5 * c.normal_stiffness * overlap * overlap;
        if constexpr (Friction) {
          sums->elastic_energy += 0.5 * spring_now.squaredNorm() / c.tangential_stiffness;
        }
        sums->largest_overlap = std::max(sums->largest_overlap, overlap / reach);
        sums->contacts.emplace_back(i, j);
      }
    }
    Map(force + 3 * i) += force_i;
    if constexpr (Friction) {
      Map(torque + 3 * i) += torque_i;
    }
  }
}

template <bool Friction, bool Damped, bool Uniform>
void dispatch_observe(const ForceLoopInput& in, Particles& p, NeighborList& list,
                      ContactSums* sums) {
  if (sums != nullptr) {
    pair_loop<Friction, Damped, Uniform, true>(in, p, list, sums);
  } else {
    pair_loop<Friction, Damped, Uniform, false>(in, p, list, sums);
  }
}

template <bool Friction, bool Damped>
void dispatch_uniform(const Scene& scene, const ForceLoopInput& in, Particles& p,
                      NeighborList& list, ContactSums* sums) {
  if (scene.uniform) {
    dispatch_observe<Friction, Damped, true>(in, p, list, sums);
  } else {
    dispatch_observe<Friction, Damped, false>(in, p, list, sums);
  }
}

template <bool Friction>
void dispatch_damped(const Scene& scene, const ForceLoopInput& in, Particles& p,
                     NeighborList& list, ContactSums* sums) {
  if (scene.damped) {
    dispatch_uniform<Friction, true>(scene, in, p, list, sums);
  } else {
    dispatch_uniform<Friction, false>(scene, in, p, list, sums);
  }
}

}  // namespace

void compute_contact_forces(const Scene& scene, const ForceLoopInput& input, Particles& particles,
                            NeighborList& list, ContactSums* sums) {
  if (scene.friction) {
    dispatch_damped<true>(scene, input, particles, list, sums);
  } else {
    dispatch_damped<false>(scene, input, particles, list, sums);
  }
}

}  // namespace jam::core
