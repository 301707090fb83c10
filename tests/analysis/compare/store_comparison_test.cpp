// Errors, combined statistical errors, significance and Pareto flags of a comparison of
// hand-made analyses, and the cost of a job table.

#include "compare/store_comparison.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "synthetic_analysis.hpp"

namespace jam::analysis {
namespace {

AnalysedStore store(const std::string& name, double phi_j_0, double phi_j_1, double seconds) {
  AnalysedStore s;
  s.analysis.store_path = name + ".h5";
  s.analysis.campaign_name = name;
  s.analysis.jobs = s.analysis.done = 2;
  s.analysis.compressions = {compression("compression", 0, phi_j_0, true, 0.52),
                             compression("compression", 1, phi_j_1, true, 0.58)};
  s.analysis.phi_jm.phi_jm = phi_j_0;
  s.analysis.phi_jm.standard_error = 0.001;
  s.cost_by_set["compression"].core_seconds = s.cost_by_set["compression"].worker_seconds = seconds;
  s.seed = 2021;
  return s;
}

const ComparedAnswer& answer(const ComparedStore& s, const std::string& name) {
  for (const auto& a : s.answers) {
    if (a.answer.name == name) {
      return a;
    }
  }
  throw std::invalid_argument("no answer " + name);
}

TEST(StoreComparison, ErrorsAgainstTheReference) {
  const Comparison c = compare_stores(
      {store("laptop", 0.5770, 0.5900, 100.0), store("laptop-time_step-0.4", 0.5790, 0.5905, 50.0),
       store("laptop-side-0.002", 0.5771, 0.5950, 400.0)},
      std::nullopt);
  ASSERT_EQ(c.stores.size(), 3u);
  EXPECT_EQ(c.stores[0].label, "laptop");
  EXPECT_EQ(c.stores[1].label, "time_step-0.4");
  EXPECT_TRUE(c.stores[0].reference);
  for (const auto& a : c.stores[0].answers) {
    if (std::isfinite(a.answer.value)) {
      EXPECT_EQ(a.error, 0.0) << a.answer.name;
      EXPECT_EQ(a.error_stat, 0.0) << a.answer.name;
      EXPECT_EQ(a.significant, false) << a.answer.name;
      EXPECT_TRUE(a.pareto) << a.answer.name;
    }
  }
  const ComparedAnswer& phi_jm = answer(c.stores[1], "phi_jm");
  EXPECT_NEAR(phi_jm.error, 0.0020, 1e-12);
  EXPECT_NEAR(phi_jm.error_stat, std::sqrt(2.0) * 0.001, 1e-15);
  EXPECT_EQ(phi_jm.significant, false);  // 0.0020 < 2 × 0.0014
  EXPECT_TRUE(phi_jm.pareto);            // cheapest
  const ComparedAnswer& phi_j = answer(c.stores[2], "phi_j_0.5762");
  EXPECT_NEAR(phi_j.error, 0.0050, 1e-12);
  EXPECT_NEAR(phi_j.error_stat, std::sqrt(2.0) * 1e-4, 1e-15);
  EXPECT_EQ(phi_j.significant, true);
  EXPECT_FALSE(phi_j.pareto);  // dearer than the reference
  // No critical state anywhere: no friction angle, significance unknown, on no front.
  const ComparedAnswer& angle = answer(c.stores[1], "friction_angle_deg");
  EXPECT_TRUE(std::isnan(angle.error));
  EXPECT_FALSE(angle.significant.has_value());
  EXPECT_FALSE(angle.pareto);
  EXPECT_FALSE(answer(c.stores[0], "friction_angle_deg").pareto);
  // Paired: Δφ_j of 0.0020 and 0.0005 over the two tests.
  const ComparedAnswer& paired = answer(c.stores[1], "paired_phi_j");
  EXPECT_EQ(paired.pairs, 2u);
  EXPECT_NEAR(paired.error, 0.00125, 1e-12);
  EXPECT_NEAR(paired.error_stat, 0.00075, 1e-12);
  EXPECT_EQ(paired.reference_value, 0.0);
  EXPECT_EQ(answer(c.stores[0], "paired_phi_j").pairs, 2u);
  EXPECT_NE(c.notes.front().find("no --throughput"), std::string::npos);
}

TEST(StoreComparison, NotesASeedThatDiffers) {
  AnalysedStore other = store("laptop-x-1", 0.5, 0.5, 1.0);
  other.seed = 7;
  const Comparison c = compare_stores({store("laptop", 0.5, 0.5, 1.0), other}, 1e7);
  ASSERT_EQ(c.notes.size(), 2u);
  EXPECT_NE(c.notes[0].find("particle-steps / "), std::string::npos);
  EXPECT_NE(c.notes[1].find("seed 7 differs"), std::string::npos);
  EXPECT_THROW(compare_stores({store("laptop", 0.5, 0.5, 1.0)}, std::nullopt),
               std::invalid_argument);
}

TEST(StoreComparison, ATestReadFromAnotherJobHasNoError) {
  AnalysedStore moved = store("laptop-x-1", 0.5790, 0.5905, 50.0);
  // φ_j at 0.5762 then comes from compression 2 (φ_0 = 0.575), not compression 1.
  moved.analysis.compressions.back() = compression("compression", 2, 0.5905, true, 0.575);
  AnalysedStore none = store("laptop-x-2", 0.5790, 0.5905, 50.0);
  none.analysis.compressions.clear();
  const Comparison c =
      compare_stores({store("laptop", 0.5770, 0.5900, 100.0), moved, none}, std::nullopt);
  EXPECT_TRUE(std::isnan(answer(c.stores[1], "phi_j_0.5762").error));
  EXPECT_FALSE(answer(c.stores[1], "phi_j_0.5762").pareto);
  EXPECT_NEAR(answer(c.stores[1], "phi_j_0.5233").error, 0.0020, 1e-12);
  EXPECT_TRUE(std::isnan(answer(c.stores[2], "phi_j_0.5233").error));
  // One note for the test read from another job; none for the store without tests.
  ASSERT_EQ(c.notes.size(), 2u);
  EXPECT_NE(c.notes[1].find("laptop-x-1.h5: phi_j_0.5762 is read from compression 2, the "
                            "reference's from compression 1"),
            std::string::npos);
}

TEST(StoreComparison, CostOfTheDoneJobs) {
  // A done job of 1000 grains, one of 500, and a failed one, which costs nothing here.
  const auto job = [](std::int64_t grains, campaign::JobStatus status, double seconds,
                      std::int64_t steps) {
    campaign::StoredJob j;
    j.grains = grains;
    j.status = status;
    j.wall_seconds = seconds;
    j.steps = steps;
    return j;
  };
  const std::vector<campaign::StoredJob> jobs = {job(1000, campaign::JobStatus::done, 2.0, 5000),
                                                 job(500, campaign::JobStatus::done, 1.5, 2000),
                                                 job(800, campaign::JobStatus::failed, 9.0, 100)};
  const StoreCost measured = store_cost(jobs, std::nullopt);
  EXPECT_EQ(measured.particle_steps, 6e6);
  EXPECT_EQ(measured.worker_seconds, 3.5);
  EXPECT_EQ(measured.core_seconds, 3.5);
  EXPECT_EQ(store_cost(jobs, 2e6).core_seconds, 3.0);
  EXPECT_THROW(store_cost(jobs, 0.0), std::invalid_argument);
  EXPECT_THROW(store_cost(jobs, INFINITY), std::invalid_argument);
}

TEST(StoreComparison, AVariantOfSomeSetsIsPricedAgainstTheSameSetsOfTheReference) {
  // The reference also ran shear tests (30 s); the candidate kept the compression set only.
  AnalysedStore reference = store("laptop", 0.5746, 0.5901, 100.0);
  reference.cost_by_set["shear"].core_seconds = reference.cost_by_set["shear"].worker_seconds =
      30.0;
  const AnalysedStore subset = store("laptop-compression-relax_cap-1e5", 0.5740, 0.5890, 40.0);
  const Comparison c = compare_stores({reference, subset}, std::nullopt);
  EXPECT_EQ(c.cost_sets, std::vector<std::string>{"compression"});
  EXPECT_EQ(c.stores[0].cost.core_seconds, 100.0);
  EXPECT_EQ(c.stores[1].cost.core_seconds, 40.0);
  bool noted = false;
  for (const auto& note : c.notes) {
    noted = noted || (note.find("sets every store has (compression)") != std::string::npos &&
                      note.find("also has shear") != std::string::npos);
  }
  EXPECT_TRUE(noted);
}

TEST(StoreComparison, CostBySetSumsToTheStoreCost) {
  const auto job = [](const std::string& set, std::int64_t grains, campaign::JobStatus status) {
    campaign::StoredJob j;
    j.set = set;
    j.grains = grains;
    j.status = status;
    j.wall_seconds = 1.0;
    j.steps = 1000;
    return j;
  };
  const std::vector<campaign::StoredJob> jobs = {
      job("compression", 1000, campaign::JobStatus::done),
      job("compression", 500, campaign::JobStatus::done),
      job("shear", 800, campaign::JobStatus::pending)};
  const auto by_set = store_cost_by_set(jobs, 1e6);
  ASSERT_EQ(by_set.size(), 2u);  // the shear set has an entry though none of it is done
  EXPECT_EQ(by_set.at("compression").particle_steps, 1.5e6);
  EXPECT_EQ(by_set.at("compression").core_seconds, 1.5);
  EXPECT_EQ(by_set.at("shear").particle_steps, 0.0);
  EXPECT_EQ(store_cost(jobs, 1e6).core_seconds, 1.5);
}

}  // namespace
}  // namespace jam::analysis
