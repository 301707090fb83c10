// The answers extracted from a hand-made CampaignAnalysis.

#include "report/answers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "synthetic_analysis.hpp"

namespace jam::analysis {
namespace {

std::map<std::string, Answer> by_name(const std::vector<Answer>& answers) {
  std::map<std::string, Answer> out;
  for (const auto& a : answers) {
    out[a.name] = a;
  }
  return out;
}

CampaignAnalysis synthetic() {
  CampaignAnalysis a;
  a.compressions = {compression("compression", 0, 0.5770, true, 0.52, 0.02, 4e-4),
                    compression("compression", 1, 0.5800, true, 0.5233, 0.005, 1e-4),  // short
                    compression("compression", 2, 0.5900, true, 0.58, 0.02, 5e-4)};
  a.phi_jm.phi_jm = 0.575;
  a.phi_jm.standard_error = 0.001;
  a.phi_jm.plateau_tests = 4;
  a.mohr_coulomb.constant = std::sin(21.0 * std::numbers::pi / 180.0);
  a.mohr_coulomb.standard_error = 0.01;
  a.mohr_coulomb.converged = true;
  a.mohr_coulomb.points = 3;
  a.friction_angle = friction_angle(a.mohr_coulomb);
  a.phi_jm.phi_jm_minimal = 0.571;
  a.phi_jm.minimal_standard_error = 0.002;
  a.csl_vs_loosest_jammed.signed_mean_dphi = -0.003;
  a.csl_vs_loosest_jammed.signed_mean_dphi_error = 0.001;
  a.csl_vs_loosest_jammed.compared = 3;
  a.csl_vs_loosest_jammed.outside_line = 1;
  a.critical_states = {shear_end("shear", 0, 1e-3, 6e-4), shear_end("shear", 1, 2e-3, 1e-3),
                       shear_end("shear", 2, 1e-3, 6e-4, SteadyStateStatus::drifting),
                       shear_end("shear", 3, 1e-8, 0.0, SteadyStateStatus::liquefied)};
  return a;
}

TEST(Answers, FromASyntheticCampaign) {
  const std::vector<Answer> list = campaign_answers(synthetic());
  ASSERT_EQ(list.size(), 10u);
  EXPECT_EQ(list.front().name, "phi_jm");
  EXPECT_EQ(list.back().name, "liquefied_fraction");
  auto answers = by_name(list);
  EXPECT_EQ(answers["phi_jm"].value, 0.575);
  EXPECT_EQ(answers["phi_jm"].stat_error, 0.001);
  EXPECT_EQ(answers["phi_jm_minimal"].value, 0.571);
  EXPECT_EQ(answers["phi_jm_minimal"].stat_error, 0.002);
  // The nearest long-branch test: φ_0 = 0.52, not the short one at exactly 0.5233.
  EXPECT_EQ(answers["phi_j_0.5233"].value, 0.5770);
  EXPECT_EQ(answers["phi_j_0.5233"].stat_error, 4e-4);
  EXPECT_EQ(answers["phi_j_0.5762"].value, 0.5900);
  EXPECT_EQ(answers["phi_j_0.5762"].stat_error, 5e-4);
  EXPECT_NEAR(answers["friction_angle_deg"].value, 21.0, 1e-12);
  EXPECT_NEAR(answers["friction_angle_deg"].stat_error,
              0.01 / std::cos(21.0 * std::numbers::pi / 180.0) * 180.0 / std::numbers::pi, 1e-12);
  // M(b) and its error |dM/ds|·δs from the closed forms.
  const double s = std::sin(21.0 * std::numbers::pi / 180.0);
  EXPECT_NEAR(answers["M_b0"].value, 6 * s / (3 - s), 1e-12);
  EXPECT_NEAR(answers["M_b0"].stat_error, 18 / ((3 - s) * (3 - s)) * 0.01, 1e-8);
  EXPECT_NEAR(answers["M_b0.5"].value, std::sqrt(3.0) * s, 1e-12);
  EXPECT_NEAR(answers["M_b0.5"].stat_error, std::sqrt(3.0) * 0.01, 1e-8);
  EXPECT_NEAR(answers["M_b1"].value, 6 * s / (3 + s), 1e-12);
  EXPECT_NEAR(answers["M_b1"].stat_error, 18 / ((3 + s) * (3 + s)) * 0.01, 1e-8);
  EXPECT_EQ(answers["csl_signed_mean_dphi"].value, -0.003);
  EXPECT_EQ(answers["csl_signed_mean_dphi"].stat_error, 0.001);
  EXPECT_EQ(answers["csl_signed_mean_dphi"].detail, "3 critical states, 1 beyond the line");
  EXPECT_EQ(answers["liquefied_fraction"].value, 0.25);
  EXPECT_EQ(answers["liquefied_fraction"].detail, "1 of 4 shear tests");
}

TEST(Answers, NoTestNearThePapersInsertionDensityGivesNoValueAndSaysSo) {
  CampaignAnalysis a;
  a.compressions = {compression("compression", 0, 0.5770, true, 0.50),
                    compression("compression", 1, 0.5900, true, 0.60)};
  auto answers = by_name(campaign_answers(a));
  EXPECT_TRUE(std::isnan(answers["phi_j_0.5233"].value));
  EXPECT_EQ(answers["phi_j_0.5233"].detail,
            "no test within 0.01 of this phi_0 (the nearest: 0.5000)");
  EXPECT_TRUE(std::isnan(answers["phi_j_0.5762"].value));
}

TEST(Answers, OneTestsJammingDensityIsUncertainByTheScatterOfSingleTests) {
  // Five long-branch tests about φ_j = 0.575 + 0.5·max(0, φ_0 − 0.55), residuals ±0.004, 0, and
  // a short one (p' = 0.005) that is left out: √((4 · 0.004²)/(5 − 3)) = 0.004·√2.
  CampaignAnalysis a;
  a.compressions = {compression("compression", 0, 0.579, true, 0.50, 0.02, 1e-4),
                    compression("compression", 1, 0.571, true, 0.52, 0.02, 1e-4),
                    compression("compression", 2, 0.575, true, 0.54, 0.02, 1e-4),
                    compression("compression", 3, 0.589, true, 0.57, 0.02, 1e-4),
                    compression("compression", 4, 0.591, true, 0.59, 0.02, 1e-4),
                    compression("compression", 5, 0.700, true, 0.5233, 0.005, 1e-4)};
  a.phi_jm.phi_jm = 0.575;
  a.phi_jm.knee = 0.55;
  a.phi_jm.slope = 0.5;
  auto answers = by_name(campaign_answers(a));
  const double scatter = 0.004 * std::sqrt(2.0);
  EXPECT_EQ(answers["phi_j_0.5233"].value, 0.571);
  EXPECT_NEAR(answers["phi_j_0.5233"].stat_error, std::hypot(1e-4, scatter), 1e-15);
  EXPECT_EQ(answers["phi_j_0.5762"].value, 0.589);
  EXPECT_NEAR(answers["phi_j_0.5762"].stat_error, std::hypot(1e-4, scatter), 1e-15);
}

TEST(Answers, EachCarriesTheSystematicErrorTheCampaignStates) {
  CampaignAnalysis a = synthetic();
  a.systematic_errors.source = "a study";
  a.systematic_errors.answers["phi_jm"] = {-0.003, 0.002, "compression at 10/s"};
  auto answers = by_name(campaign_answers(a));
  EXPECT_EQ(answers["phi_jm"].systematic_error, -0.003);
  EXPECT_EQ(answers["phi_jm"].systematic_uncertainty, 0.002);
  EXPECT_EQ(answers["phi_jm"].systematic_basis, "compression at 10/s");
  EXPECT_TRUE(std::isnan(answers["friction_angle_deg"].systematic_error));
  EXPECT_TRUE(answers["friction_angle_deg"].systematic_basis.empty());
}

TEST(Answers, AnEmptyCampaignHasNoValues) {
  for (const auto& a : campaign_answers(CampaignAnalysis{})) {
    EXPECT_TRUE(std::isnan(a.value)) << a.name;
    EXPECT_FALSE(answer_definition(a.name).empty());
  }
  EXPECT_FALSE(answer_definition("paired_ln_p").empty());
  EXPECT_THROW(answer_definition("phi_c"), std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
