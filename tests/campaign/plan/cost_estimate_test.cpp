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
  // Its steps: the volumetric strain at the loaded step, three axes, times the factor.
  const auto k = kinds(job, model);
  EXPECT_NEAR(
      k[2].second,
      model.expansion_factor * std::log(0.63 / end) / (3.0 * 10.0) / loaded_time_step(job, model),
      1e-6 * k[2].second);
}

TEST(CostEstimate, LoadingRunsAtThePackingsLimitUnlessTheStepIsSmallerOrForced) {
  const CostModel model = calibrated_cost_model();
  core::ShearStage shear;
  core::Job job = inserted_at(0.63, {relax_at(0.5), shear});
  job.options.safety_factor = 0.4;
  const double pair = planned_time_step(job) / 0.4;
  EXPECT_NEAR(loaded_time_step(job, model), model.loaded_time_step_fraction * pair, 1e-22);
  const double shear_steps = kinds(job, model)[2].second;
  std::vector<double> step_of_stage;
  walk_stages(job, 0.0, model, [&](std::size_t, const StageLength&, double, double dt) {
    step_of_stage.push_back(dt);
  });
  EXPECT_EQ(step_of_stage[1], planned_time_step(job));  // a relaxation: capped in steps
  EXPECT_EQ(step_of_stage[2], loaded_time_step(job, model));

  job.options.safety_factor = 0.2;  // below the packing's limit: as requested
  EXPECT_EQ(loaded_time_step(job, model), planned_time_step(job));
  EXPECT_NEAR(kinds(job, model)[2].second, shear_steps * model.loaded_time_step_fraction / 0.2,
              1e-9 * shear_steps);

  job.options.safety_factor = 0.4;
  job.options.force_time_step = true;  // taken as given
  EXPECT_EQ(loaded_time_step(job, model), planned_time_step(job));
}

TEST(CostEstimate, AGasRelaxationIsPricedAtTheGasThroughput) {
  CostModel model = calibrated_cost_model();
  model.particle_steps_per_second = 1e7;
  model.gas_particle_steps_per_second = 4e7;
  // A gas relaxation (φ = 0.50 at μ = 0.5) runs to its cap; the compression after it and the
  // relaxation that holds the loaded packing are on a packing.
  core::IsotropicStage compress;
  compress.strain_rate = 10.0;
  compress.target_pressure = 2e-2;
  compress.relax_after = true;
  compress.relax = relax_at(0.5);
  const core::Job job = inserted_at(0.50, {relax_at(0.5), compress});
  const JobSteps steps = estimated_job_steps(job, 0.0, model);
  const auto k = kinds(job, model);
  ASSERT_EQ(k.size(), 4u);
  ASSERT_EQ(k[1].first, StageKind::relax_gas);
  ASSERT_EQ(k[3].first, StageKind::relax_balance);
  EXPECT_DOUBLE_EQ(steps.gas, k[1].second);
  EXPECT_DOUBLE_EQ(steps.all, k[1].second + k[2].second + k[3].second);
  EXPECT_DOUBLE_EQ(steps.all, estimated_steps(job, 0.0, model));
  EXPECT_DOUBLE_EQ(core_seconds(steps, 1000, model),
                   1000.0 * steps.gas / 4e7 + 1000.0 * (steps.all - steps.gas) / 1e7);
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
