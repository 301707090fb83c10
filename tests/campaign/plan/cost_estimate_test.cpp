#include "plan/cost_estimate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace jam::campaign {
namespace {

core::RelaxStage relax_at(double friction) {
  core::RelaxStage relax;
  relax.friction = friction;
  relax.max_steps = 200'000;
  return relax;
}

core::Job inserted_at(double phi, std::vector<core::Stage> then) {
  core::Job job;
  job.stages.push_back(core::InsertStage{phi, 1.3e-3, 1});
  job.stages.insert(job.stages.end(), then.begin(), then.end());
  return job;
}

// (kind, steps) of every stage, and of the relaxation after an isotropic stage.
std::vector<std::pair<StageKind, double>> kinds(const core::Job& job, const CostModel& model,
                                                double start_phi = 0.0) {
  std::vector<std::pair<StageKind, double>> k;
  walk_stages(job, start_phi, model, [&](std::size_t, const StageLength& l, double, double) {
    k.emplace_back(l.kind, l.steps - l.relax_after_steps);
    if (l.relax_after != StageKind::none) {
      k.emplace_back(l.relax_after, l.relax_after_steps);
    }
  });
  return k;
}

TEST(CostEstimate, AnInsertedPackingJamsAboveTheJammingPointOfItsFriction) {
  const CostModel model = calibrated_cost_model();
  // φ = 0.63 jams at μ_0 = 0.1 (and then at 0.5), not at 0.01 (measured on the quick campaign).
  const auto jams = kinds(inserted_at(0.63, {relax_at(0.1), relax_at(0.5)}), model);
  EXPECT_EQ(jams[1], std::pair(StageKind::relax_balance, model.relax_balance_steps));
  EXPECT_EQ(jams[2], std::pair(StageKind::relax_balance, model.relax_balance_steps));
  const auto gas = kinds(inserted_at(0.63, {relax_at(0.01), relax_at(0.5)}), model);
  EXPECT_EQ(gas[1], std::pair(StageKind::relax_gas, model.relax_gas_fraction * 200'000));
  // A gas stays a gas when the friction rises at the same solid fraction.
  EXPECT_EQ(gas[2].first, StageKind::relax_gas);
}

TEST(CostEstimate, ARelaxationAfterLoadingToALowPressureUnjams) {
  const CostModel model = calibrated_cost_model();
  for (const double target : {2e-4, 2e-2}) {
    core::IsotropicStage compress;
    compress.strain_rate = 100.0;
    compress.target_pressure = target;
    compress.relax_after = true;
    compress.relax = relax_at(0.5);
    const auto k = kinds(inserted_at(0.60, {relax_at(0.5), compress}), model);
    ASSERT_EQ(k.size(), 4u);
    EXPECT_EQ(k[2].first, StageKind::compression);
    EXPECT_EQ(k[3].first, target < model.relax_holds_above_pressure ? StageKind::relax_gas
                                                                     : StageKind::relax_balance)
        << target;
  }
}

TEST(CostEstimate, LoadingToATargetPressureEndsOnTheJammedBranch) {
  const CostModel model = calibrated_cost_model();
  core::IsotropicStage expand;
  expand.strain_rate = -10.0;
  expand.target_pressure = 0.01;
  const core::Job job = inserted_at(0.63, {relax_at(0.5), expand});
  const double end = estimated_final_solid_fraction(job, 0.0, model);
  EXPECT_NEAR(end, jamming_solid_fraction(0.5, model) + model.compression_stiffness * 0.1, 1e-12);
  // Its steps: the volumetric strain at the planned step, three axes, times the factor.
  const auto k = kinds(job, model);
  EXPECT_NEAR(k[2].second,
              model.expansion_factor * std::log(0.63 / end) / (3.0 * 10.0) / planned_time_step(job),
              1e-6 * k[2].second);
}

TEST(CostEstimate, TheJammingPointFallsFromFrictionlessToFrictional) {
  const CostModel model;
  EXPECT_DOUBLE_EQ(jamming_solid_fraction(0.0, model), model.frictionless_jamming);
  EXPECT_DOUBLE_EQ(jamming_solid_fraction(0.5, model), model.frictional_jamming);
  EXPECT_DOUBLE_EQ(jamming_solid_fraction(1000.0, model), model.frictional_jamming);
  EXPECT_LT(jamming_solid_fraction(0.1, model), jamming_solid_fraction(0.05, model));
}

}  // namespace
}  // namespace jam::campaign
