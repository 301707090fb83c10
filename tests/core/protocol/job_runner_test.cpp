// Stages and the job runner on small specimens (a few hundred grains, seconds).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numbers>
#include <set>

#include "common/message_of.hpp"
#include "io/state_file.hpp"
#include "protocol/job_runner.hpp"
#include "protocol/job_state_file.hpp"

using namespace jam::core;

namespace {

constexpr double kSide = 1.0e-3;  // 1 mm cube: about 200 grains at φ_0 = 0.55

double grain_volume() {
  return std::numbers::pi * std::pow(Material{}.diameter, 3) / 6.0;
}

RelaxStage quick_relax(double friction, std::int64_t max_steps) {
  RelaxStage r;
  r.friction = friction;
  r.max_steps = max_steps;
  r.check_interval = 500;
  return r;
}

// Insert, relax frictionless, switch to μ = 0.5, relax, compress at 20/s to p' = 1e-3.
Job preparation_job() {
  Job job;
  job.recording.strain_interval = 2e-4;
  IsotropicStage compress;
  compress.strain_rate = 20.0;
  compress.target_pressure = 1e-3;
  job.stages = {InsertStage{0.55, kSide, 11},
                quick_relax(0.0, 60000),
                SetFrictionStage{0.5},
                quick_relax(0.5, 60000),
                compress,
                SaveStage{"dense"}};
  return job;
}

// Inserts at solid_fraction with seed into the test cube and runs one relaxation.
JobResult relaxed_insertion(double solid_fraction, decltype(InsertStage::seed) seed,
                            const RelaxStage& relax) {
  Job job;
  job.stages = {InsertStage{solid_fraction, kSide, seed}, relax};
  JobRunner runner(job);
  runner.run_to_end();
  return runner.result();
}

const JobResult& prepared() {
  static const JobResult result = [] {
    JobRunner runner(preparation_job());
    runner.run_to_end();
    return runner.result();
  }();
  return result;
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_rows(const std::vector<Row>& a, const std::vector<Row>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].step, b[k].step) << "row " << k;
    EXPECT_EQ(a[k].stage, b[k].stage) << "row " << k;
    EXPECT_TRUE(same_bits(a[k].pressure, b[k].pressure)) << "row " << k;
    EXPECT_TRUE(same_bits(a[k].deviatoric, b[k].deviatoric)) << "row " << k;
    EXPECT_TRUE(same_bits(a[k].kinetic_energy, b[k].kinetic_energy)) << "row " << k;
    for (int c = 0; c < 6; ++c) {
      EXPECT_TRUE(same_bits(a[k].stress[static_cast<std::size_t>(c)],
                            b[k].stress[static_cast<std::size_t>(c)]))
          << "row " << k;
    }
  }
}

}  // namespace

TEST(ShearRates, SumToZeroAndFollowB) {
  for (double b : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const ShearRates r = shear_rates(b, 1.0);
    EXPECT_EQ(r.axial + r.intermediate + r.lateral, 0.0) << b;
    EXPECT_NEAR((r.intermediate - r.lateral) / (r.axial - r.lateral), b, 1e-15);
    EXPECT_NEAR(r.lateral, -(1.0 + b) / (2.0 - b), 1e-15);
  }
}

TEST(Insert, HitsTheGrainCountAndSolidFractionAndIsSeeded) {
  Job job;
  job.stages = {InsertStage{0.6, kSide, 3}};
  JobRunner a(job), b(job);
  a.run_to_end();
  b.run_to_end();
  const auto n = a.simulation()->particles().size();
  EXPECT_EQ(n, std::llround(0.6 * std::pow(kSide, 3) / grain_volume()));
  EXPECT_NEAR(a.simulation()->particles().solid_volume() / std::pow(kSide, 3), 0.6,
              0.5 * grain_volume() / std::pow(kSide, 3));
  EXPECT_TRUE(a.simulation()->particles().position == b.simulation()->particles().position);
  job.stages = {InsertStage{0.6, kSide, 4}};
  JobRunner c(job);
  c.run_to_end();
  EXPECT_FALSE(a.simulation()->particles().position == c.simulation()->particles().position);
  const Eigen::Matrix3Xd& x = a.simulation()->particles().position;
  EXPECT_GE(x.minCoeff(), 0.0);
  EXPECT_LT(x.maxCoeff(), kSide);
}

TEST(JobRunner, AStageListWithoutInsertNeedsAStartingSpecimen) {
  Job job;
  job.stages = {SetFrictionStage{0.5}};
  EXPECT_THROW(JobRunner{job}, std::invalid_argument);
  job.stages = {SetFrictionStage{0.5}, InsertStage{}};
  EXPECT_THROW(JobRunner{job}, std::invalid_argument);
}

TEST(JobRunner, ANonFiniteRecordedValueFailsTheJobAndIsNeverRecorded) {
  // E = 1e300 makes the stresses overflow: q/E is inf, the unbalanced-force ratio NaN.
  Job job;
  job.material.young_modulus = 1e300;
  job.stages = {InsertStage{0.6, kSide, 3}, quick_relax(0.0, 2000)};
  JobRunner runner(job);
  const std::string message = jam::test::message_of<NumericalBlowUp>([&] { runner.run_to_end(); });
  EXPECT_NE(message.find("non-finite recorded value"), std::string::npos) << message;
  EXPECT_FALSE(runner.finished());
  for (const Row& row : runner.result().rows) {
    EXPECT_EQ(first_non_finite(row), nullptr);
  }
}

TEST(JobRunner, AJobRecordingMoreRowsThanItsLimitFailsWithTheNumbers) {
  Job job;
  job.recording.time_interval = 1e-12;  // a row at every check
  job.recording.max_rows = 20;
  job.stages = {InsertStage{0.5, kSide, 5}, quick_relax(0.0, 20000)};
  JobRunner runner(job);
  const std::string message =
      jam::test::message_of<std::runtime_error>([&] { runner.run_to_end(); });
  EXPECT_NE(message.find("more than recording.max_rows = 20 rows"), std::string::npos) << message;
  EXPECT_EQ(runner.result().rows.size(), 20u);
}

TEST(Relax, FrictionlessRelaxationOfAnOverlappedInsertionLeavesNoLargeOverlap) {
  const JobResult& r = prepared();
  ASSERT_GE(r.outcomes.size(), 2u);
  EXPECT_EQ(r.outcomes[1].stage, StageKind::relax);
  // The insertion starts with overlaps of a sizeable fraction of D; the relaxation removes them
  // without a blow-up. The last row of the stage is its end.
  const Row* first = nullptr;
  const Row* last = nullptr;
  for (const Row& row : r.rows) {
    if (row.stage == 1) {
      first = first ? first : &row;
      last = &row;
    }
  }
  ASSERT_NE(first, nullptr);
  EXPECT_GT(first->pressure, 1e-2);  // heavily overlapped insertion
  EXPECT_LT(last->pressure, 1e-6);   // a frictionless gas at φ = 0.55 carries no load
  EXPECT_LT(last->non_rattler_coordination, 1e-12);
}

TEST(Isotropic, PressureIsZeroBeforeJammingAndRisesAfter) {
  const JobResult& r = prepared();
  std::vector<const Row*> rows;
  for (const Row& row : r.rows) {
    if (row.stage == 4) {
      rows.push_back(&row);
    }
  }
  ASSERT_GT(rows.size(), 10u);
  // Solid fraction grows monotonically with the compression.
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_GT(rows[k]->solid_fraction, rows[k - 1]->solid_fraction);
  }
  EXPECT_LT(rows.front()->pressure, 1e-6);
  EXPECT_GE(rows.back()->pressure, 1e-3);
  EXPECT_EQ(r.outcomes[4].outcome, Outcome::target_pressure);
  // Once the specimen carries 1e-4, pressure keeps rising within 10 % noise.
  double highest = 0.0;
  for (const Row* row : rows) {
    if (highest > 1e-4) {
      EXPECT_GT(row->pressure, 0.9 * highest);
    }
    highest = std::max(highest, row->pressure);
  }
  ASSERT_EQ(r.specimens.size(), 1u);
  EXPECT_EQ(r.specimens[0].name, "dense");
}

// Runs one isotropic stage on the prepared dense specimen, recording every strain_interval.
JobResult run_on_prepared(const IsotropicStage& stage, double strain_interval = 1e-3) {
  Job job;
  job.recording.strain_interval = strain_interval;
  job.stages = {stage};
  JobRunner runner(job, prepared().specimens[0].state);
  runner.run_to_end();
  return runner.result();
}

TEST(Isotropic, ExpansionStopsAtTheTargetPressureFromAbove) {
  IsotropicStage expand;
  expand.strain_rate = -5.0;
  expand.target_pressure = 4e-4;
  expand.check_interval = 20;
  const JobResult result = run_on_prepared(expand, 1e-4);
  ASSERT_EQ(result.outcomes.size(), 1u);
  EXPECT_EQ(result.outcomes[0].outcome, Outcome::target_pressure);
  const Row& end = result.rows.back();
  EXPECT_LE(end.pressure, 4e-4);
  EXPECT_NEAR(end.pressure, 4e-4, 0.1 * 4e-4);  // one check interval of unloading
  EXPECT_GT(result.rows.front().pressure, 4e-4);
}

double runner_start_solid_fraction(const JobResult& r) {
  const State& s = r.specimens[0].state;
  return s.mass.sum() / s.material.density / PeriodicCell(s.reference_lengths, s.strain).volume();
}

TEST(Isotropic, ATargetPressureAlreadyPassedEndsTheStageAtOnce) {
  // An expansion towards a pressure above the specimen's would never arrive.
  IsotropicStage expand;
  expand.strain_rate = -5.0;
  expand.target_pressure = 0.5;
  expand.check_interval = 20;
  const JobResult result = run_on_prepared(expand);
  ASSERT_EQ(result.outcomes.size(), 1u);
  EXPECT_EQ(result.outcomes[0].outcome, Outcome::target_pressure_passed);
  EXPECT_EQ(result.outcomes[0].steps, 20);
}

TEST(Isotropic, AnExpandedGasStopsAtTheSolidFractionBound) {
  IsotropicStage expand;
  expand.strain_rate = -200.0;
  expand.target_solid_fraction = 0.2;  // beyond the bound: the bound ends the stage
  expand.check_interval = 50;
  expand.minimum_solid_fraction = runner_start_solid_fraction(prepared()) - 0.01;
  const JobResult result = run_on_prepared(expand);
  ASSERT_EQ(result.outcomes.size(), 1u);
  EXPECT_EQ(result.outcomes[0].outcome, Outcome::solid_fraction_limit);
  // Within one check interval below the bound: 50 steps at 200/s on three axes, at the largest
  // step the stage ran at (a gas at the end: the requested step, 1.7e-3 of the volume).
  double step = 0.0;
  for (std::size_t k = 1; k < result.rows.size(); ++k) {
    const Row& a = result.rows[k - 1];
    const Row& b = result.rows[k];
    if (b.step > a.step) {
      step = std::max(step, (b.time - a.time) / static_cast<double>(b.step - a.step));
    }
  }
  const double volume_per_check = 3.0 * 200.0 * 50.0 * step;
  const double end = result.rows.back().solid_fraction;
  EXPECT_LE(end, expand.minimum_solid_fraction);
  EXPECT_GT(end, expand.minimum_solid_fraction * (1.0 - volume_per_check));
}

TEST(Isotropic, AStrainRateTooSlowForAnyTargetEndsAtItsStepCap) {
  Job job;
  IsotropicStage crawl;
  crawl.strain_rate = 1e-12;
  crawl.target_pressure = 1e-3;
  crawl.max_steps = 3000;
  job.stages = {InsertStage{0.5, kSide, 4}, quick_relax(0.0, 20000), crawl};
  JobRunner runner(job);
  runner.run_to_end();
  ASSERT_EQ(runner.result().outcomes.size(), 3u);
  EXPECT_EQ(runner.result().outcomes.back().outcome, Outcome::step_limit);
  EXPECT_EQ(runner.result().outcomes.back().steps, 3000);
  EXPECT_GT(IsotropicStage{}.max_steps, 100'000'000);  // the default is generous
}

TEST(Shear, KeepsTheVolumeAndTheBPathExactly) {
  const JobResult& r = prepared();
  Job job;
  job.recording.strain_interval = 1e-3;
  ShearStage shear;
  shear.b = 0.3;
  shear.axial_rate = 50.0;
  shear.minimum_axial_strain = 0.01;
  shear.maximum_axial_strain = 0.01;
  shear.check_interval = 200;
  job.stages = {shear};
  const double volume_before =
      PeriodicCell(r.specimens[0].state.reference_lengths, r.specimens[0].state.strain).volume();
  JobRunner runner(job, r.specimens[0].state);
  runner.run_to_end();
  EXPECT_EQ(runner.result().outcomes[0].outcome, Outcome::maximum_strain);
  const PeriodicCell& cell = runner.simulation()->cell();
  EXPECT_NEAR(cell.volume() / volume_before - 1.0, 0.0, 1e-12);
  const Eigen::Vector3d d = cell.strain() - r.specimens[0].state.strain;
  EXPECT_GE(d[0], 0.01);
  EXPECT_NEAR((d[1] - d[2]) / (d[0] - d[2]), 0.3, 1e-10);
  // Rows are monotone in the axial strain and complete.
  const auto& rows = runner.result().rows;
  ASSERT_GT(rows.size(), 5u);
  for (std::size_t k = 1; k < rows.size(); ++k) {
    EXPECT_GT(rows[k].strain[0], rows[k - 1].strain[0]);
    EXPECT_GT(rows[k].step, rows[k - 1].step);
    EXPECT_TRUE(std::isfinite(rows[k].pressure) && std::isfinite(rows[k].deviatoric) &&
                std::isfinite(rows[k].coordination) && std::isfinite(rows[k].kinetic_energy));
    EXPECT_EQ(rows[k].friction, 0.5);
  }
}

TEST(JobRunner, StoppedAndResumedAtArbitraryStepsInEveryStageContinuesBitForBit) {
  Job job;
  job.recording.strain_interval = 2e-4;
  IsotropicStage compress;
  compress.strain_rate = 20.0;
  compress.target_strain = 0.01;
  compress.relax_after = true;
  compress.relax = quick_relax(0.5, 2000);
  ShearStage shear;
  shear.axial_rate = 50.0;
  shear.minimum_axial_strain = 0.002;
  shear.maximum_axial_strain = 0.004;
  shear.check_interval = 200;
  job.stages = {InsertStage{0.58, kSide, 5},
                quick_relax(0.0, 3000),
                SetFrictionStage{0.5},
                quick_relax(0.5, 3000),
                compress,
                shear,
                SaveStage{"end"}};

  JobRunner straight(job);
  straight.run_to_end();

  const std::string path = (std::filesystem::path(testing::TempDir()) /
                            ("job_resume_" + std::to_string(::getpid()) + ".jamstate"))
                               .string();
  JobState state = JobRunner(job).save();
  int stops = 0;
  std::set<std::int64_t> stages_stopped_in;
  for (;;) {
    JobRunner runner(job, state);
    const bool done = runner.run(777);
    state = runner.save();
    if (done) {
      break;
    }
    ++stops;
    stages_stopped_in.insert(state.progress.stage);
    write_job_state_file(path, state);  // through the file, as a checkpoint goes
    state = read_job_state_file(path);
  }
  EXPECT_GT(stops, 10);
  // Stopped inside both relaxations, the compression (and its relaxation) and the shear.
  EXPECT_EQ(stages_stopped_in, (std::set<std::int64_t>{1, 3, 4, 5}));
  expect_same_rows(straight.result().rows, state.result.rows);
  ASSERT_EQ(state.result.specimens.size(), 1u);
  EXPECT_TRUE(straight.result().specimens[0].state.position ==
              state.result.specimens[0].state.position);
  EXPECT_TRUE(straight.result().specimens[0].state.velocity ==
              state.result.specimens[0].state.velocity);
  EXPECT_TRUE(straight.result().specimens[0].state.neighbors.tangential_spring ==
              state.result.specimens[0].state.neighbors.tangential_spring);
  ASSERT_EQ(straight.result().outcomes.size(), state.result.outcomes.size());
  for (std::size_t k = 0; k < state.result.outcomes.size(); ++k) {
    EXPECT_EQ(straight.result().outcomes[k].stage, state.result.outcomes[k].stage);
    EXPECT_EQ(straight.result().outcomes[k].outcome, state.result.outcomes[k].outcome);
    EXPECT_EQ(straight.result().outcomes[k].steps, state.result.outcomes[k].steps);
  }
}

TEST(Relax, ViscousAndFireRelaxationsOfAnInsertionEndWithoutOverlapsAndFireAtRest) {
  for (RelaxMethod method : {RelaxMethod::viscous, RelaxMethod::fire}) {
    Job job;
    RelaxStage relax = quick_relax(0.0, 200000);
    relax.method = method;
    job.stages = {InsertStage{0.55, kSide, 11}, relax};
    JobRunner runner(job);
    runner.run_to_end();
    const StageOutcome& end = runner.result().outcomes.back();
    EXPECT_EQ(end.outcome, Outcome::unjammed) << static_cast<int>(method);
    EXPECT_LT(end.steps, 200000) << static_cast<int>(method);
    EXPECT_LT(runner.result().rows.back().pressure, 1e-6) << static_cast<int>(method);
    if (method == RelaxMethod::fire) {
      EXPECT_TRUE(runner.simulation()->particles().velocity.isZero(0.0));
      EXPECT_TRUE(runner.simulation()->particles().spin.isZero(0.0));
    }
  }
}

TEST(Relax, ADenseFrictionalInsertionEndsJammedWhileItsOverlapsStayLarge) {
  // φ_0 = 0.64 at μ = 0.5 jams at a high pressure. Its overlaps stay above a `large_overlap`
  // this small, so the displacement cap stays on; the stage must still end in force balance
  // (it once waited for the cap to lift and ran to its step limit).
  RelaxStage relax = quick_relax(0.5, 400000);
  relax.large_overlap = 1e-3;
  const JobResult result = relaxed_insertion(0.64, 5, relax);
  const StageOutcome& end = result.outcomes.back();
  EXPECT_EQ(end.outcome, Outcome::jammed);
  EXPECT_LT(end.steps, 400000);
  const Row& last = result.rows.back();
  EXPECT_LT(last.unbalanced_force_ratio, relax.force_ratio);
  EXPECT_GT(last.pressure, 1e-3);
  EXPECT_GT(last.non_rattler_coordination, 4.0);
}

TEST(Relax, AnExpandedPackingWhose4CoreHasCollapsedEndsJammed) {
  // Unloaded from φ_0l = 0.63 to p' = 2e-3, a frictional packing keeps Z ≈ 4.1 and carries its
  // pressure, but removing grains with fewer than 4 contacts, repeatedly, leaves none (Z⁴ = 0).
  // Its relaxation must still recognise force balance rather than run to the step limit.
  Job job;
  IsotropicStage expand;
  expand.strain_rate = -5.0;
  expand.target_pressure = 2e-3;
  expand.relax = quick_relax(0.5, 400000);
  expand.relax_after = true;
  job.stages = {InsertStage{0.63, kSide, 3}, quick_relax(0.3, 200000), SetFrictionStage{0.5},
                quick_relax(0.5, 200000), expand};
  JobRunner runner(job);
  runner.run_to_end();
  const StageOutcome& end = runner.result().outcomes.back();
  EXPECT_EQ(end.stage, StageKind::isotropic_relax);
  EXPECT_EQ(end.outcome, Outcome::jammed);
  EXPECT_LT(end.steps, 400000);
  const Row& last = runner.result().rows.back();
  EXPECT_EQ(last.non_rattler_coordination, 0.0);  // the case this test is about
  EXPECT_GT(last.coordination, 4.0);
  EXPECT_GT(last.pressure, 1e-3);
  EXPECT_LT(last.unbalanced_force_ratio, 1e-5);
}

TEST(Relax, LocalDampingRelaxesADenseFrictionalInsertionToTheSameForceBalance) {
  // PFC-style local damping only removes energy from grains that feel a net force: it must end
  // in force balance, with a network that carries a pressure of the dynamic one's order.
  const auto relaxed = [](RelaxMethod method) {
    RelaxStage relax = quick_relax(0.5, 400000);
    relax.method = method;
    return relaxed_insertion(0.64, 5, relax);
  };
  const JobResult local = relaxed(RelaxMethod::local);
  const JobResult dynamic = relaxed(RelaxMethod::dynamic);
  EXPECT_EQ(local.outcomes.back().outcome, Outcome::jammed);
  EXPECT_LT(local.rows.back().unbalanced_force_ratio, 1e-5);
  // Measured: p' = 0.0376 after 2000 steps against the dynamic 0.0320 after 5000. Grains stopped
  // sooner rearrange less; the same order of pressure is what is asserted.
  EXPECT_GT(local.rows.back().pressure, 0.5 * dynamic.rows.back().pressure);
  EXPECT_LT(local.rows.back().pressure, 2.0 * dynamic.rows.back().pressure);
}

TEST(JobRunner, FireViscousAndLocalRelaxationsResumeBitForBit) {
  Job job;
  RelaxStage fire = quick_relax(0.0, 4000);
  fire.method = RelaxMethod::fire;
  RelaxStage viscous = quick_relax(0.5, 4000);
  viscous.method = RelaxMethod::viscous;
  RelaxStage local = quick_relax(0.5, 4000);
  local.method = RelaxMethod::local;
  job.recording.time_interval = 1e-6;
  job.stages = {InsertStage{0.6, kSide, 9}, fire, viscous, local};
  JobRunner straight(job);
  straight.run_to_end();
  JobState state = JobRunner(job).save();
  std::set<std::int64_t> stages_stopped_in;
  while (true) {
    JobRunner runner(job, state);
    const bool done = runner.run(101);
    state = runner.save();
    if (done) {
      break;
    }
    stages_stopped_in.insert(state.progress.stage);
  }
  EXPECT_EQ(stages_stopped_in, (std::set<std::int64_t>{1, 2, 3}));
  expect_same_rows(straight.result().rows, state.result.rows);
  EXPECT_TRUE(straight.save().simulation->velocity == state.simulation->velocity);
}
