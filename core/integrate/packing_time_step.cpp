#include "integrate/packing_time_step.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "contact/contact_law.hpp"

namespace jam::core {

namespace {

/// Largest eigenvalue of a symmetric 3×3 matrix, or (not exact) an upper bound of it in a few
/// flops: with μ = tr/3 the eigenvalues' deviations from μ sum to zero, so the largest is at most
/// √(2/3)·‖m − μI‖_F (at most a third above the eigenvalue).
double largest(const Eigen::Matrix3d& m, bool exact) {
  if (exact) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver;
    solver.computeDirect(m, Eigen::EigenvaluesOnly);
    return std::max(solver.eigenvalues()(2), 0.0);
  }
  const double mean = m.trace() / 3.0;
  const double spread = (m - mean * Eigen::Matrix3d::Identity()).squaredNorm();
  return std::max(mean + std::sqrt(2.0 / 3.0 * spread), 0.0);
}

Eigen::Vector3d minimum_image(Eigen::Vector3d d, const Eigen::Vector3d& lengths) {
  for (int k = 0; k < 3; ++k) {
    d[k] -= lengths[k] * std::nearbyint(d[k] / lengths[k]);
  }
  return d;
}

// The limit from the grains' blocks, each block's eigenvalue exact or bounded cheaply.
PackingTimeStep limit_of(const std::vector<GrainBlocks>& stiffness,
                         const std::vector<GrainBlocks>& damping, const Particles& particles,
                         bool exact_blocks) {
  PackingTimeStep result;
  double largest_stiffness = 0.0, largest_damping = 0.0;
  for (std::size_t i = 0; i < stiffness.size(); ++i) {
    if (stiffness[i].contacts == 0) {
      continue;
    }
    const double mass = particles.mass[static_cast<Eigen::Index>(i)];
    const double inertia = 1.0 / particles.inverse_inertia[static_cast<Eigen::Index>(i)];
    const double k = stiffness[i].largest_eigenvalue_bound(mass, inertia, exact_blocks);
    if (k > largest_stiffness) {
      largest_stiffness = k;
      result.grain = static_cast<std::int64_t>(i);
      result.contacts = stiffness[i].contacts;
    }
    if (!damping.empty()) {
      largest_damping = std::max(largest_damping,
                                 damping[i].largest_eigenvalue_bound(mass, inertia, exact_blocks));
    }
  }
  const double k_bar = 2.0 * largest_stiffness, c_bar = 2.0 * largest_damping;
  result.limit = (std::sqrt(c_bar * c_bar + 4.0 * k_bar) - c_bar) / k_bar;
  return result;
}

}  // namespace

void GrainBlocks::add(const Eigen::Vector3d& n, double normal, double tangential, double arm) {
  const Eigen::Matrix3d nn = n * n.transpose();
  const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - nn;
  translation += normal * nn + tangential * across;
  rotation += tangential * arm * arm * across;
  coupling += tangential * arm * n;
  ++contacts;
}

// The largest eigenvalue of [[‖A‖/m, |w|/√(mI)], [|w|/√(mI), ‖B‖/I]].
double GrainBlocks::largest_eigenvalue_bound(double mass, double inertia, bool exact_blocks) const {
  const double a = largest(translation, exact_blocks) / mass;
  const double b = largest(rotation, exact_blocks) / inertia;
  const double c = coupling.norm() / std::sqrt(mass * inertia);
  const double mean = 0.5 * (a + b), half_gap = 0.5 * (a - b);
  return mean + std::sqrt(half_gap * half_gap + c * c);
}

PackingTimeStep packing_time_step(
    const Material& material, const Particles& particles, const Eigen::Matrix3Xd& positions,
    const Eigen::Vector3d& lengths,
    const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts, bool with_friction,
    double exact_below) {
  PackingTimeStepWork work;
  return packing_time_step(material, particles, positions, lengths, contacts, with_friction,
                           exact_below, work);
}

PackingTimeStep packing_time_step(
    const Material& material, const Particles& particles, const Eigen::Matrix3Xd& positions,
    const Eigen::Vector3d& lengths,
    const std::vector<std::pair<std::int32_t, std::int32_t>>& contacts, bool with_friction,
    double exact_below, PackingTimeStepWork& work) {
  if (contacts.empty()) {
    return PackingTimeStep{};
  }
  const auto n = static_cast<std::size_t>(particles.size());
  const bool damped = material.normal_damping > 0.0 || material.tangential_damping > 0.0;
  std::vector<GrainBlocks>& stiffness = work.stiffness;
  std::vector<GrainBlocks>& damping = work.damping;
  stiffness.assign(n, GrainBlocks{});
  damping.assign(damped ? n : 0, GrainBlocks{});
  for (const auto& [g, b] : contacts) {
    const double rg = particles.radius[g], rb = particles.radius[b];
    const PairConstants pc = pair_constants(material, rg, rb, particles.mass[g], particles.mass[b]);
    const double kt = with_friction ? pc.tangential_stiffness : 0.0;
    const Eigen::Vector3d normal =
        minimum_image(positions.col(b) - positions.col(g), lengths).normalized();
    stiffness[g].add(normal, pc.normal_stiffness, kt, rg);
    stiffness[b].add(-normal, pc.normal_stiffness, kt, rb);
    if (damped) {
      const double ct = with_friction ? pc.tangential_dashpot : 0.0;
      damping[g].add(normal, pc.normal_dashpot, ct, rg);
      damping[b].add(-normal, pc.normal_dashpot, ct, rb);
    }
  }
  const PackingTimeStep cheap = limit_of(stiffness, damping, particles, false);
  return cheap.limit < exact_below ? limit_of(stiffness, damping, particles, true) : cheap;
}

std::vector<std::pair<std::int32_t, std::int32_t>> touching_pairs(const Eigen::Matrix3Xd& positions,
                                                                  const Eigen::VectorXd& radius,
                                                                  const Eigen::Vector3d& lengths,
                                                                  const NeighborList& list) {
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs;
  touching_pairs(positions, radius, lengths, list, pairs);
  return pairs;
}

void touching_pairs(const Eigen::Matrix3Xd& positions, const Eigen::VectorXd& radius,
                    const Eigen::Vector3d& lengths, const NeighborList& list,
                    std::vector<std::pair<std::int32_t, std::int32_t>>& pairs) {
  pairs.clear();
  const auto& row_start = list.row_start();
  const auto& partner = list.partner();
  for (std::int32_t g = 0; g + 1 < static_cast<std::int32_t>(row_start.size()); ++g) {
    for (std::int32_t k = row_start[g]; k < row_start[g + 1]; ++k) {
      const std::int32_t b = partner[k];
      const double reach = radius[g] + radius[b];
      const Eigen::Vector3d d = minimum_image(positions.col(b) - positions.col(g), lengths);
      if (d.squaredNorm() < reach * reach) {
        pairs.emplace_back(g, b);
      }
    }
  }
}

}  // namespace jam::core
