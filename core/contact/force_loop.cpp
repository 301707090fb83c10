#include "contact/force_loop.hpp"

#include <algorithm>
#include <cmath>

#include "contact/lanes.hpp"
#include "contact/triple.hpp"

namespace jam::core {

namespace {

using V = Triple<Lanes>;

// Lane l of a vector of four, or the component of grain index[l]. Always inlined: left to its
// heuristics, GCC 12 calls gather3 out of line once the observed loop holds more code (10 % of a
// step, measured).
[[gnu::always_inline]] inline Lanes gather(const double* base, const std::int32_t* index,
                                           int component) {
  return Lanes{base[3 * index[0] + component], base[3 * index[1] + component],
               base[3 * index[2] + component], base[3 * index[3] + component]};
}
[[gnu::always_inline]] inline V gather3(const double* base, const std::int32_t* index) {
  return {gather(base, index, 0), gather(base, index, 1), gather(base, index, 2)};
}
inline V broadcast3(const double* p) {
  return {broadcast<Lanes>(p[0]), broadcast<Lanes>(p[1]), broadcast<Lanes>(p[2])};
}

constexpr std::int32_t kRowBlock = 256;

// Two passes over each block of rows. The first walks the list and keeps the pairs that touch (and
// clears the history of those that do not); the second evaluates the law on the touching pairs four
// at a time, so every lane does useful work. Per pair the arithmetic is exactly that of the scalar
// law; forces are accumulated pair by pair in list order, so the result does not depend on the lane
// width.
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

  const std::array<Eigen::Vector3d, 27> offsets = image_offsets(in.cell.lengths());
  const Eigen::Vector3d g = in.cell.velocity_gradient();
  const V gradient{broadcast<Lanes>(g[0]), broadcast<Lanes>(g[1]), broadcast<Lanes>(g[2])};
  const bool no_tension = in.material.no_tension;
  const double friction = in.material.friction;
  const double dt = in.time_step;
  const PairConstantsOf<Lanes> uniform = broadcast_constants(in.uniform_constants);
  const double uniform_reach = Uniform && n > 0 ? 2.0 * radius[0] : 0.0;
  const Lanes half = broadcast<Lanes>(0.5), one = broadcast<Lanes>(1.0);

  p.force.setZero();
  if constexpr (Friction) {
    p.torque.setZero();
  }
  if constexpr (Observe) {
    if (sums->normals.size() < list.partner().size()) {
      sums->normals.resize(list.partner().size());
    }
  }

  // Rows are taken in blocks so that the pairs a block touches are still in cache for pass 2.
  thread_local std::vector<std::int32_t> touching_pair, touching_first;
  for (std::int32_t first_row = 0; first_row < n; first_row += kRowBlock) {
    const std::int32_t end_row = std::min(n, first_row + kRowBlock);
    const auto block_pairs = static_cast<std::size_t>(row_start[end_row] - row_start[first_row]);
    touching_pair.resize(block_pairs + kLaneCount);
    touching_first.resize(block_pairs + kLaneCount);
    // Pass 1: which pairs touch.
    std::int32_t touching = 0;
    for (std::int32_t i = first_row; i < end_row; ++i) {
      const double xi = position[3 * i], yi = position[3 * i + 1], zi = position[3 * i + 2];
      for (std::int32_t k = row_start[i]; k < row_start[i + 1]; ++k) {
        const std::int32_t j = partner[k];
        const Eigen::Vector3d& o = offsets[image[k]];
        const double bx = position[3 * j] - xi + o[0];
        const double by = position[3 * j + 1] - yi + o[1];
        const double bz = position[3 * j + 2] - zi + o[2];
        const double reach = Uniform ? uniform_reach : radius[i] + radius[j];
        const bool touches = bx * bx + by * by + bz * bz < reach * reach;
        touching_pair[static_cast<std::size_t>(touching)] = k;
        touching_first[static_cast<std::size_t>(touching)] = i;
        touching += touches ? 1 : 0;
        if constexpr (Friction) {
          // An open contact forgets its history. Multiplying by 0 or 1 instead of branching: which
          // pairs touch is unpredictable, and a mispredicted branch here cost 7 % of the step.
          const double kept = touches ? 1.0 : 0.0;
          spring[3 * k] *= kept;
          spring[3 * k + 1] *= kept;
          spring[3 * k + 2] *= kept;
        }
      }
    }

    // Pass 2: the law on the touching pairs, four at a time.
    for (std::int32_t b = 0; b < touching; b += kLaneCount) {
      const int used = std::min(kLaneCount, touching - b);
      std::int32_t i[kLaneCount], j[kLaneCount], k[kLaneCount];
      V offset;
      for (int l = 0; l < kLaneCount; ++l) {
        const auto t = static_cast<std::size_t>(b + std::min(l, used - 1));  // spare lanes repeat
        k[l] = touching_pair[t];
        i[l] = touching_first[t];
        j[l] = partner[k[l]];
        const Eigen::Vector3d& o = offsets[image[k[l]]];
        offset.x[l] = o[0];
        offset.y[l] = o[1];
        offset.z[l] = o[2];
      }
      const V branch = gather3(position, j) - gather3(position, i) + offset;
      const Lanes distance_squared = branch.squaredNorm();
      Lanes ri{}, rj{};
      if constexpr (!Uniform || Friction) {
        ri = Lanes{radius[i[0]], radius[i[1]], radius[i[2]], radius[i[3]]};
        rj = Lanes{radius[j[0]], radius[j[1]], radius[j[2]], radius[j[3]]};
      }
      const Lanes reach = Uniform ? broadcast<Lanes>(uniform_reach) : ri + rj;
      PairConstantsOf<Lanes> c = uniform;
      if constexpr (!Uniform) {
        const Lanes mi{mass[i[0]], mass[i[1]], mass[i[2]], mass[i[3]]};
        const Lanes mj{mass[j[0]], mass[j[1]], mass[j[2]], mass[j[3]]};
        c = pair_constants(in.material, ri, rj, mi, mj);
      }
      // The reciprocal of d² runs in parallel with the square root, and everything that does not
      // need the normal (affine and translational velocity, spin cross branch) is formed from the
      // raw branch vector, so the dependency chain through the square root stays short.
      const Lanes distance = square_root(distance_squared);
      const Lanes inverse_distance = distance * (one / distance_squared);
      const V normal = branch * inverse_distance;
      const Lanes overlap = reach - distance;

      V relative_velocity =
          gather3(velocity, j) - gather3(velocity, i) + gradient.cwiseProduct(branch);
      // < 0 while approaching; spins add nothing along the normal.
      const Lanes normal_velocity = relative_velocity.dot(branch) * inverse_distance;
      const Lanes fn = normal_force<Damped>(overlap, -normal_velocity, c, no_tension);
      V contact_force = -fn * normal;  // on grain i
      V spring_now, torque_on_i, torque_on_j;
      V observed_tangential;  // f_t on i, kept for the observer only
      if constexpr (Friction) {
        const V wi = gather3(spin, i);
        const V wj = gather3(spin, j);
        const Lanes lever_i = ri - half * overlap;  // centre to contact point
        const Lanes lever_j = rj - half * overlap;
        if constexpr (Uniform) {
          relative_velocity -= (lever_i * inverse_distance) * (wi + wj).cross(branch);
        } else {
          relative_velocity -=
              inverse_distance * (lever_i * wi.cross(branch) + lever_j * wj.cross(branch));
        }
        const V tangential_velocity = relative_velocity - normal_velocity * normal;
        V s;
        for (int l = 0; l < kLaneCount; ++l) {
          const double* stored = spring + 3 * k[l];
          s.x[l] = stored[0];
          s.y[l] = stored[1];
          s.z[l] = stored[2];
        }
        const V ft = tangential_force<Damped>(s, normal, tangential_velocity, fn, friction, dt, c);
        if constexpr (Observe) {
          observed_tangential = ft;
        }
        spring_now = s;
        contact_force += ft;
        const V normal_cross_ft = normal.cross(ft);
        torque_on_i = lever_i * normal_cross_ft;
        torque_on_j = Uniform ? torque_on_i : lever_j * normal_cross_ft;
      }
      for (int l = 0; l < used; ++l) {
        double* fi = force + 3 * i[l];
        double* fj = force + 3 * j[l];
        fi[0] += contact_force.x[l];
        fi[1] += contact_force.y[l];
        fi[2] += contact_force.z[l];
        fj[0] -= contact_force.x[l];
        fj[1] -= contact_force.y[l];
        fj[2] -= contact_force.z[l];
        if constexpr (Friction) {
          double* ti = torque + 3 * i[l];
          double* tj = torque + 3 * j[l];
          ti[0] += torque_on_i.x[l];
          ti[1] += torque_on_i.y[l];
          ti[2] += torque_on_i.z[l];
          tj[0] += torque_on_j.x[l];
          tj[1] += torque_on_j.y[l];
          tj[2] += torque_on_j.z[l];
          double* stored = spring + 3 * k[l];
          stored[0] = spring_now.x[l];
          stored[1] = spring_now.y[l];
          stored[2] = spring_now.z[l];
        }
      }

      if constexpr (Observe) {
        for (int l = 0; l < used; ++l) {
          const Eigen::Vector3d f(contact_force.x[l], contact_force.y[l], contact_force.z[l]);
          const Eigen::Vector3d r(branch.x[l], branch.y[l], branch.z[l]);
          sums->force_branch -= f * r.transpose();
          sums->contact_force += f.norm();
          sums->elastic_energy += 0.5 * c.normal_stiffness[l] * overlap[l] * overlap[l];
          if constexpr (Friction) {
            const Eigen::Vector3d sl(spring_now.x[l], spring_now.y[l], spring_now.z[l]);
            sums->elastic_energy += 0.5 * sl.squaredNorm() / c.tangential_stiffness[l];
          }
          sums->largest_overlap = std::max(sums->largest_overlap, overlap[l] / reach[l]);
          const Eigen::Vector3d n_l(normal.x[l], normal.y[l], normal.z[l]);
          sums->normals[sums->contacts.size()] = n_l;
          sums->contacts.emplace_back(i[l], j[l]);
          if (sums->records != nullptr) {
            const Eigen::Vector3d ft_l(observed_tangential.x[l], observed_tangential.y[l],
                                       observed_tangential.z[l]);
            const double cap = friction * fn[l];
            // The slider scales f_t onto the cap, to within a few roundings.
            const bool sliding = Friction && cap > 0.0 && ft_l.norm() >= cap * (1.0 - 1e-12);
            sums->records->push_back({i[l], j[l], r, overlap[l], fn[l] * n_l, -ft_l, sliding});
          }
        }
      }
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
void dispatch_damped(const Scene& scene, const ForceLoopInput& in, Particles& p, NeighborList& list,
                     ContactSums* sums) {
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
