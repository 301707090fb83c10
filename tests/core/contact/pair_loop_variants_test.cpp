// Every compiled variant of the pair loop (friction, damping, uniform grains, observed) against a
// second implementation: a plain scalar loop over the neighbour list that applies the contact
// law's scalar functions pair by pair. The loop promises per pair exactly the scalar law's
// arithmetic, accumulated in list order; so forces, torques, springs and sums agree to the bit.

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "cell/periodic_cell.hpp"
#include "contact/contact_law.hpp"
#include "contact/force_loop.hpp"
#include "contact/scene.hpp"
#include "contact/triple.hpp"
#include "neighbor/neighbor_list.hpp"
#include "support/configurations.hpp"

namespace jam::core {
namespace {

using T = Triple<double>;

T column(const Eigen::Matrix3Xd& m, Eigen::Index i) {
  return {m(0, i), m(1, i), m(2, i)};
}
void add_to(Eigen::Matrix3Xd& m, Eigen::Index i, const T& v) {
  m(0, i) += v.x;
  m(1, i) += v.y;
  m(2, i) += v.z;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The scalar reference: forces, torques and springs written into p and list, sums returned.
ContactSums scalar_loop(const Scene& scene, const ForceLoopInput& in, Particles& p,
                        NeighborList& list) {
  ContactSums sums;
  p.force.setZero();
  p.torque.setZero();
  const auto offsets = image_offsets(in.cell.lengths());
  const Eigen::Vector3d g = in.cell.velocity_gradient();
  const T gradient{g[0], g[1], g[2]};
  Eigen::Matrix3Xd& springs = list.tangential_spring();
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(p.size()); ++i) {
    for (std::int32_t k = list.row_start()[i]; k < list.row_start()[i + 1]; ++k) {
      const std::int32_t j = list.partner()[k];
      const Eigen::Vector3d& o = offsets[list.image()[k]];
      const T branch = column(p.position, j) - column(p.position, i) + T{o[0], o[1], o[2]};
      const double reach = scene.uniform ? 2.0 * p.radius[0] : p.radius[i] + p.radius[j];
      const double distance_squared = branch.squaredNorm();
      if (!(distance_squared < reach * reach)) {
        springs.col(k) *= 0.0;  // an open contact forgets its history (−0 where it was < 0)
        continue;
      }
      const PairConstants c = scene.uniform ? in.uniform_constants
                                            : pair_constants(in.material, p.radius[i], p.radius[j],
                                                             p.mass[i], p.mass[j]);
      const double distance = std::sqrt(distance_squared);
      const double inverse_distance = distance * (1.0 / distance_squared);
      const T normal = branch * inverse_distance;
      const double overlap = reach - distance;
      T relative_velocity =
          column(p.velocity, j) - column(p.velocity, i) + gradient.cwiseProduct(branch);
      const double normal_velocity = relative_velocity.dot(branch) * inverse_distance;
      const double fn =
          scene.damped ? normal_force<true>(overlap, -normal_velocity, c, in.material.no_tension)
                       : normal_force<false>(overlap, -normal_velocity, c, in.material.no_tension);
      T force = -fn * normal;
      T spring{springs(0, k), springs(1, k), springs(2, k)};
      if (scene.friction) {
        const T wi = column(p.spin, i), wj = column(p.spin, j);
        const double lever_i = p.radius[i] - 0.5 * overlap, lever_j = p.radius[j] - 0.5 * overlap;
        if (scene.uniform) {  // equal levers: one cross product
          relative_velocity -= (lever_i * inverse_distance) * (wi + wj).cross(branch);
        } else {
          relative_velocity -=
              inverse_distance * (lever_i * wi.cross(branch) + lever_j * wj.cross(branch));
        }
        const T tangential_velocity = relative_velocity - normal_velocity * normal;
        const T ft = scene.damped ? tangential_force<true>(spring, normal, tangential_velocity, fn,
                                                           in.material.friction, in.time_step, c)
                                  : tangential_force<false>(spring, normal, tangential_velocity, fn,
                                                            in.material.friction, in.time_step, c);
        force += ft;
        const T n_cross_ft = normal.cross(ft);
        add_to(p.torque, i, lever_i * n_cross_ft);
        add_to(p.torque, j, scene.uniform ? lever_i * n_cross_ft : lever_j * n_cross_ft);
        springs.col(k) = Eigen::Vector3d(spring.x, spring.y, spring.z);
      }
      add_to(p.force, i, force);
      add_to(p.force, j, -force);
      const Eigen::Vector3d f(force.x, force.y, force.z), r(branch.x, branch.y, branch.z);
      sums.force_branch -= f * r.transpose();
      sums.contact_force += f.norm();
      sums.elastic_energy += 0.5 * c.normal_stiffness * overlap * overlap;
      if (scene.friction) {
        const Eigen::Vector3d s(spring.x, spring.y, spring.z);
        sums.elastic_energy += 0.5 * s.squaredNorm() / c.tangential_stiffness;
      }
      sums.largest_overlap = std::max(sums.largest_overlap, overlap / reach);
      sums.contacts.emplace_back(i, j);
    }
  }
  return sums;
}

// A random dense packing of frictional grains (overlaps up to 30 % of the contact distance),
// moving and spinning, in a cell deformed at a diagonal rate, with random stored springs of
// which some exceed the slider's cap. Polydisperse (radii in [0.8, 1.2]·D/2) unless uniform.
struct Packing {
  Particles particles;
  PeriodicCell cell;
  NeighborList list{0.1 * test::kDiameter};
};

Packing random_packing(bool uniform, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Index n = 400;
  Eigen::VectorXd radii(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    radii[i] = 0.5 * test::kDiameter * (uniform ? 1.0 : 1.0 + 0.2 * unit(rng));
  }
  const double side = 7.0 * test::kDiameter;  // φ ≈ 0.62 counting the overlaps
  Packing k;
  k.cell = PeriodicCell(Eigen::Vector3d(side, 1.1 * side, 0.9 * side));
  k.cell.set_strain_rate(Eigen::Vector3d(3.0, -1.0, -2.0));
  const Eigen::Matrix3Xd centres = test::random_centres(rng, radii, k.cell.lengths(), 0.7);
  Material material;
  k.particles = Particles::at_rest(centres, radii, material);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (int a = 0; a < 3; ++a) {
      k.particles.velocity(a, i) = 1e-3 * unit(rng);
      k.particles.spin(a, i) = 20.0 * unit(rng);
    }
  }
  k.list.build(k.particles, k.cell, false);
  Eigen::Matrix3Xd& springs = k.list.tangential_spring();
  for (Eigen::Index c = 0; c < springs.cols(); ++c) {
    for (int a = 0; a < 3; ++a) {
      springs(a, c) = 0.3 * unit(rng);  // [N]: of the order of the normal forces here
    }
  }
  return k;
}

void expect_same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  std::int64_t differing = 0;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    differing += same_bits(a.data()[k], b.data()[k]) ? 0 : 1;
  }
  EXPECT_EQ(differing, 0) << what << ": entries that differ in any bit";
}

TEST(PairLoopVariants, EveryCompiledKernelMatchesTheScalarLawBitForBit) {
  std::int64_t variants = 0;
  for (const bool uniform : {false, true}) {
    for (const bool friction : {true, false}) {
      for (const bool damped : {true, false}) {
        for (const bool observe : {true, false}) {
          SCOPED_TRACE(testing::Message() << "friction " << friction << ", damped " << damped
                                          << ", uniform " << uniform << ", observe " << observe);
          Packing kernel = random_packing(uniform, 7);
          Packing scalar = random_packing(uniform, 7);
          Material material;
          material.friction = friction ? 0.5 : 0.0;
          material.normal_damping = damped ? 0.2 : 0.0;
          material.tangential_damping = damped ? 0.2 : 0.0;
          const Particles& p = kernel.particles;
          const PairConstants uniform_constants =
              pair_constants(material, p.radius[0], p.radius[0], p.mass[0], p.mass[0]);
          const Scene scene{friction, damped, uniform};
          ASSERT_EQ(Scene::of(material, p).uniform, uniform);
          const double dt = 2e-8;
          ContactSums sums;
          compute_contact_forces(scene,
                                 ForceLoopInput{kernel.cell, material, uniform_constants, dt},
                                 kernel.particles, kernel.list, observe ? &sums : nullptr);
          const ContactSums reference =
              scalar_loop(scene, ForceLoopInput{scalar.cell, material, uniform_constants, dt},
                          scalar.particles, scalar.list);
          ASSERT_GT(reference.contacts.size(), static_cast<std::size_t>(p.size()));  // Z > 2
          expect_same_bits(kernel.particles.force, scalar.particles.force, "force");
          if (friction) {
            expect_same_bits(kernel.particles.torque, scalar.particles.torque, "torque");
            expect_same_bits(kernel.list.tangential_spring(), scalar.list.tangential_spring(),
                             "tangential spring per contact");
          }
          if (observe) {
            EXPECT_EQ(sums.contacts, reference.contacts);
            expect_same_bits(sums.force_branch, reference.force_branch, "force-branch sum");
            EXPECT_TRUE(same_bits(sums.contact_force, reference.contact_force));
            EXPECT_TRUE(same_bits(sums.elastic_energy, reference.elastic_energy));
            EXPECT_TRUE(same_bits(sums.largest_overlap, reference.largest_overlap));
          }
          ++variants;
        }
      }
    }
  }
  EXPECT_EQ(variants, 16);
}

TEST(PairLoopVariants, TheRandomPackingSlidesAndSticksAndIsPolydisperse) {
  // The packing exercises the slider: some contacts' trial forces exceed μ f_n, some do not.
  Packing k = random_packing(false, 7);
  EXPECT_FALSE(k.particles.uniform());
  Material material;
  const Eigen::Matrix3Xd before = k.list.tangential_spring();
  ContactSums sums;
  compute_contact_forces(Scene::of(material, k.particles),
                         ForceLoopInput{k.cell, material, {}, 2e-8}, k.particles, k.list, &sums);
  std::int64_t reset = 0, kept = 0;
  for (Eigen::Index c = 0; c < before.cols(); ++c) {
    const double now = k.list.tangential_spring().col(c).norm();
    if (now > 0.0) {
      (now < 0.9 * before.col(c).norm() ? reset : kept) += 1;
    }
  }
  EXPECT_GT(reset, 10);
  EXPECT_GT(kept, 10);
}

}  // namespace
}  // namespace jam::core
