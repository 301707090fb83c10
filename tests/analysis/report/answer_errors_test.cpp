// report.json's and report.md's answers: both errors, the basis and the source, or that the
// campaign states no systematic error.

#include "report/answer_errors.hpp"

#include <gtest/gtest.h>

#include "synthetic_analysis.hpp"

namespace jam::analysis {
namespace {

CampaignAnalysis with_phi_jm() {
  CampaignAnalysis a;
  a.phi_jm.phi_jm = 0.5746;
  a.phi_jm.standard_error = 0.0019;
  return a;
}

TEST(AnswerErrors, BothErrorsBasisAndSourceInJsonAndMarkdown) {
  CampaignAnalysis a = with_phi_jm();
  a.systematic_errors.source = "docs/studies/accuracy-cost.md";
  a.systematic_errors.answers["phi_jm"] = {-0.003, 0.002, "compression at 10/s instead of 1/s"};
  const nlohmann::json j = answers_json(a);
  EXPECT_EQ(j["systematic_errors_source"], "docs/studies/accuracy-cost.md");
  ASSERT_EQ(j["list"].size(), 10u);
  const nlohmann::json& first = j["list"][0];
  EXPECT_EQ(first["answer"], "phi_jm");
  EXPECT_EQ(first["value"], 0.5746);
  EXPECT_EQ(first["statistical_error"], 0.0019);
  EXPECT_EQ(first["systematic_error"], -0.003);
  EXPECT_EQ(first["systematic_uncertainty"], 0.002);
  EXPECT_EQ(first["systematic_basis"], "compression at 10/s instead of 1/s");
  EXPECT_TRUE(j["list"][4]["systematic_error"].is_null());  // the friction angle: none stated
  const std::string md = answers_markdown(a);
  EXPECT_NE(
      md.find(
          "| phi_jm | 0.5746 | ± 0.0019 | -0.003 ± 0.002 | compression at 10/s instead of 1/s |"),
      std::string::npos)
      << md;
  EXPECT_NE(md.find("from docs/studies/accuracy-cost.md"), std::string::npos);
}

TEST(AnswerErrors, ACampaignWithoutThemSaysSo) {
  const CampaignAnalysis a = with_phi_jm();
  EXPECT_TRUE(answers_json(a)["systematic_errors_source"].is_null());
  const std::string md = answers_markdown(a);
  EXPECT_NE(md.find("states no systematic errors"), std::string::npos);
  EXPECT_NE(md.find("| phi_jm | 0.5746 | ± 0.0019 | — | not stated |"), std::string::npos) << md;
}

}  // namespace
}  // namespace jam::analysis
