// A contact through the periodic boundary — across each of the 6 faces, 12 edges and 8 corners
// of the cell — gives the same forces, torques and stress as the same pair inside the cell,
// with friction, spins, damping and a non-zero strain rate (the affine velocity ∇v·r enters the
// contact through the branch vector, which is the same in both placements; SPEC §2).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "support/configurations.hpp"
#include "system/simulation.hpp"

namespace jam::core {
namespace {

constexpr double D = test::kDiameter;

struct Record {
  std::vector<test::ForcesById> forces;
  std::vector<Eigen::Matrix3d> stress;
  std::vector<std::int64_t> contacts;
};

// Grain 0 at a, grain 1 at a + r (wrapped), given velocities and spins; steps observed.
Record run_pair(const Eigen::Vector3d& a, const Eigen::Vector3d& r, const Eigen::Vector3d& lengths,
                const Eigen::Vector3d& strain_rate, bool first_is_a, int steps) {
  const Material material;  // paper's: μ = 0.5, β = 0.2, k_t = 2k_n
  const PeriodicCell cell(lengths);
  Eigen::Matrix3Xd centres(3, 2);
  const Eigen::Vector3d b = a + r;
  Eigen::Vector3d b_wrapped;
  for (int k = 0; k < 3; ++k) {
    b_wrapped[k] = cell.wrap(b[k], k);
  }
  const int ia = first_is_a ? 0 : 1, ib = 1 - ia;
  centres.col(ia) = a;
  centres.col(ib) = b_wrapped;
  Particles p = Particles::at_rest(centres, material);
  // ids follow the grains, not the slots: id 0 is always the grain at a.
  p.id[static_cast<std::size_t>(ia)] = 0;
  p.id[static_cast<std::size_t>(ib)] = 1;
  // Tangential velocities (translation, spin, affine) of order 1 m/s, comparable to the normal
  // velocity the overlap builds up, so that round-off is not amplified by a cancellation.
  p.velocity.col(ia) = Eigen::Vector3d(0.6, -0.3, 0.4);
  p.velocity.col(ib) = Eigen::Vector3d(-0.2, 0.5, -0.4);
  p.spin.col(ia) = Eigen::Vector3d(6000.0, -2500.0, 4000.0);
  p.spin.col(ib) = Eigen::Vector3d(-3000.0, 5000.0, 1500.0);
  SimulationOptions options;
  options.safety_factor = 0.2;  // the steps counted below are of 0.2 of the pair's limit
  Simulation sim(p, cell, material, options);
  sim.set_strain_rate(strain_rate);
  Record out;
  for (int s = 0; s < steps; ++s) {
    const Observation o = sim.step_observed();
    out.forces.push_back(test::forces_by_id(sim.particles()));
    out.stress.push_back(o.stress);
    out.contacts.push_back(o.contacts);
  }
  return out;
}

double vector_error(const Eigen::Vector3d& x, const Eigen::Vector3d& reference) {
  return (x - reference).norm() / reference.norm();
}

TEST(PeriodicContact, ContactsAcrossFacesEdgesAndCornersMatchTheSamePairInside) {
  const Eigen::Vector3d lengths(3.3 * D, 3.7 * D, 4.1 * D);
  const Eigen::Vector3d rate(3000.0, -1000.0, -2000.0);  // [1/s]: ∇v·r ≈ 0.5 m/s
  // The contact opens after ≈ a quarter oscillation (≈ 12 steps); near the end the force tends to
  // zero while the absolute round-off of the overlap (≈ ulp(L)) does not, so compare 6 steps.
  const int steps = 6;
  const Eigen::Vector3d generic(0.13, -0.07, 0.11);
  int faces = 0, edges = 0, corners = 0;
  double worst = 0.0;
  for (int sx = -1; sx <= 1; ++sx) {
    for (int sy = -1; sy <= 1; ++sy) {
      for (int sz = -1; sz <= 1; ++sz) {
        const Eigen::Vector3i s(sx, sy, sz);
        const int crossed = s.cwiseAbs().sum();
        if (crossed == 0) {
          continue;
        }
        (crossed == 1 ? faces : crossed == 2 ? edges : corners) += 1;
        // Branch vector pointing through the face/edge/corner, overlap 1% of D.
        Eigen::Vector3d direction = s.cast<double>() + generic;
        const Eigen::Vector3d r = 0.99 * D * direction.normalized();
        // Placement across the boundary: along each crossed axis the first grain sits close to
        // the face that the branch vector leaves through.
        Eigen::Vector3d across;
        for (int k = 0; k < 3; ++k) {
          if (s[k] > 0) {
            across[k] = lengths[k] - 0.4 * std::abs(r[k]);
          } else if (s[k] < 0) {
            across[k] = 0.4 * std::abs(r[k]);
          } else {
            across[k] = 0.45 * lengths[k];
          }
          ASSERT_TRUE(across[k] + r[k] < 0.0 || across[k] + r[k] >= lengths[k] || s[k] == 0);
        }
        const Eigen::Vector3d inside = 0.5 * lengths - 0.5 * r;
        for (bool first_is_a : {true, false}) {
          const Record reference = run_pair(inside, r, lengths, rate, first_is_a, steps);
          const Record periodic = run_pair(across, r, lengths, rate, first_is_a, steps);
          for (int t = 0; t < steps; ++t) {
            ASSERT_EQ(reference.contacts[static_cast<std::size_t>(t)], 1);
            ASSERT_EQ(periodic.contacts[static_cast<std::size_t>(t)], 1)
                << "s = " << s.transpose() << ", step " << t;
            for (std::int64_t id : {0, 1}) {
              const auto& fr = reference.forces[static_cast<std::size_t>(t)];
              const auto& fp = periodic.forces[static_cast<std::size_t>(t)];
              const double ef = vector_error(fp.force.at(id), fr.force.at(id));
              const double et = vector_error(fp.torque.at(id), fr.torque.at(id));
              EXPECT_LT(ef, 1e-12) << "force, s = " << s.transpose() << ", step " << t;
              EXPECT_LT(et, 1e-12) << "torque, s = " << s.transpose() << ", step " << t;
              worst = std::max({worst, ef, et});
            }
            const Eigen::Matrix3d& sr = reference.stress[static_cast<std::size_t>(t)];
            const Eigen::Matrix3d& sp = periodic.stress[static_cast<std::size_t>(t)];
            EXPECT_LT((sp - sr).norm() / sr.norm(), 1e-12) << "stress, s = " << s.transpose();
          }
          // Newton's third law holds through the boundary too.
          const auto& last = periodic.forces.back();
          EXPECT_LT((last.force.at(0) + last.force.at(1)).norm(), 1e-12 * last.force.at(0).norm());
        }
      }
    }
  }
  EXPECT_EQ(faces, 6);
  EXPECT_EQ(edges, 12);
  EXPECT_EQ(corners, 8);
  std::ostringstream worst_text;
  worst_text << worst;
  RecordProperty("worst_relative_difference", worst_text.str());
}

TEST(PeriodicContact, AffineVelocityChangesTheTangentialForce) {
  // Guard for the test above: the strain rate used there does change the contact forces, so
  // agreement between the two placements tests the affine term's branch vector.
  const Eigen::Vector3d lengths(3.3 * D, 3.7 * D, 4.1 * D);
  const Eigen::Vector3d r = 0.99 * D * Eigen::Vector3d(1.13, 0.93, 0.11).normalized();
  const Eigen::Vector3d inside = 0.5 * lengths - 0.5 * r;
  const Record sheared =
      run_pair(inside, r, lengths, Eigen::Vector3d(3000.0, -1000.0, -2000.0), true, 5);
  const Record still = run_pair(inside, r, lengths, Eigen::Vector3d::Zero(), true, 5);
  // Tangential parts of the force on grain 0 (the normal part is dominated by the overlap).
  const Eigen::Vector3d n = r.normalized();
  auto tangential = [&](const Eigen::Vector3d& f) -> Eigen::Vector3d { return f - f.dot(n) * n; };
  const Eigen::Vector3d fs = tangential(sheared.forces.back().force.at(0));
  const Eigen::Vector3d f0 = tangential(still.forces.back().force.at(0));
  EXPECT_GT(vector_error(fs, f0), 1e-2);
  const Eigen::Vector3d ts = sheared.forces.back().torque.at(0);
  const Eigen::Vector3d t0 = still.forces.back().torque.at(0);
  EXPECT_GT(vector_error(ts, t0), 1e-2);
}

}  // namespace
}  // namespace jam::core
