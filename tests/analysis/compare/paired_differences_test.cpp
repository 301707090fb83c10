// Paired differences against hand-computed means and standard errors.

#include "compare/paired_differences.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "synthetic_analysis.hpp"

namespace jam::analysis {
namespace {

TEST(PairedDifferences, MeanAndStandardErrorOfDifferences) {
  // 1, 2, 6: mean 3, sample sd √7, standard error √(7/3).
  const PairedDifference d = mean_paired_difference({1.0, 2.0, 6.0});
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  EXPECT_NEAR(d.standard_error, std::sqrt(7.0 / 3.0), 1e-15);
  EXPECT_EQ(d.pairs, 3u);
  const PairedDifference one = mean_paired_difference({0.25});
  EXPECT_DOUBLE_EQ(one.mean, 0.25);
  EXPECT_TRUE(std::isnan(one.standard_error));
  EXPECT_TRUE(std::isnan(mean_paired_difference({}).mean));
  EXPECT_EQ(mean_paired_difference({}).pairs, 0u);
  EXPECT_THROW(mean_paired_difference({1.0, NAN}), std::invalid_argument);
}

TEST(PairedDifferences, PairsJobsDoneInBothAndSteadyInBoth) {
  CampaignAnalysis reference, candidate;
  reference.compressions = {compression("compression", 0, 0.570),
                            compression("compression", 1, 0.580),
                            compression("compression", 2, 0.590),  // not in the candidate
                            compression("compression", 3, 0.600)};
  candidate.compressions = {compression("compression", 1, 0.581),
                            compression("compression", 0, 0.572),
                            compression("compression", 3, 0.610, false),  // fit failed
                            compression("compression", 4, 0.620)};        // not in the reference
  reference.critical_states = {shear_end("shear", 0, 1e-3, 0.6e-3),
                               shear_end("shear", 1, 2e-3, 1.4e-3),
                               shear_end("shear", 2, 1e-3, 0.5e-3),  // liquefied in the candidate
                               shear_end("shear", 3, 1e-3, 0.5e-3, SteadyStateStatus::drifting),
                               shear_end("shear", 4, 1e-3, 0.5e-3)};  // not in the candidate
  candidate.critical_states = {
      shear_end("shear", 1, 1.8e-3, 1.35e-3), shear_end("shear", 0, 1.1e-3, 0.7e-3),
      shear_end("shear", 2, 1e-8, 1e-9, SteadyStateStatus::liquefied),
      shear_end("shear", 3, 1e-3, 0.5e-3),
      shear_end("shear_loose", 0, 1e-3, 0.5e-3)};  // another set, same index

  const PairedDifferences d = paired_differences(reference, candidate);
  // Δφ_j: 0.002 and 0.001.
  EXPECT_EQ(d.phi_j.pairs, 2u);
  EXPECT_NEAR(d.phi_j.mean, 0.0015, 1e-12);
  EXPECT_NEAR(d.phi_j.standard_error, 0.0005, 1e-12);
  // Δ(q/p'): 0.7/1.1 − 0.6 and 1.35/1.8 − 0.7; with two pairs the standard error is |d1 − d2|/2.
  const double q1 = 0.7 / 1.1 - 0.6, q2 = 0.75 - 0.7;
  EXPECT_EQ(d.q_over_p.pairs, 2u);
  EXPECT_NEAR(d.q_over_p.mean, (q1 + q2) / 2, 1e-12);
  EXPECT_NEAR(d.q_over_p.standard_error, std::abs(q1 - q2) / 2, 1e-12);
  // Δ ln p': ln 1.1 and ln 0.9.
  EXPECT_EQ(d.ln_p.pairs, 2u);
  EXPECT_NEAR(d.ln_p.mean, (std::log(1.1) + std::log(0.9)) / 2, 1e-12);
  EXPECT_NEAR(d.ln_p.standard_error, std::abs(std::log(1.1) - std::log(0.9)) / 2, 1e-12);
}

TEST(PairedDifferences, AStoreAgainstItselfDiffersByZero) {
  CampaignAnalysis a;
  a.compressions = {compression("compression", 0, 0.57), compression("compression", 1, 0.58)};
  a.critical_states = {shear_end("shear", 0, 1e-3, 0.6e-3), shear_end("shear", 1, 2e-3, 1e-3)};
  const PairedDifferences d = paired_differences(a, a);
  EXPECT_EQ(d.phi_j.mean, 0.0);
  EXPECT_EQ(d.phi_j.standard_error, 0.0);
  EXPECT_EQ(d.ln_p.pairs, 2u);
  EXPECT_EQ(d.q_over_p.mean, 0.0);
}

}  // namespace
}  // namespace jam::analysis
