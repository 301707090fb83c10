// The campaign file's systematic errors: read back as written, every malformed field named with
// the file and its JSON path, and a campaign carrying them expands as before.

#include "plan/systematic_errors.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "plan/campaign_plan.hpp"

namespace jam::campaign {
namespace {

using nlohmann::json;

json stated() {
  return json::parse(R"({
    "source": "docs/studies/accuracy-cost.md",
    "answers": {
      "phi_jm": {"value": -0.003, "uncertainty": 0.002, "basis": "compression at 10/s"},
      "friction_angle_deg": {"value": 1.5, "basis": "N = 1000"}
    }})");
}

std::string refusal(const json& object) {
  try {
    read_systematic_errors(object, "c.json");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(SystematicErrors, ReadBackAsWritten) {
  const SystematicErrors s = read_systematic_errors(stated(), "c.json");
  EXPECT_EQ(s.source, "docs/studies/accuracy-cost.md");
  ASSERT_EQ(s.answers.size(), 2u);
  EXPECT_EQ(s.answers.at("phi_jm").value, -0.003);
  EXPECT_EQ(s.answers.at("phi_jm").basis, "compression at 10/s");
  EXPECT_EQ(s.answers.at("phi_jm").uncertainty, 0.002);
  EXPECT_EQ(s.answers.at("friction_angle_deg").value, 1.5);
  EXPECT_TRUE(std::isnan(s.answers.at("friction_angle_deg").uncertainty));
}

TEST(SystematicErrors, EveryMalformedFieldIsNamedWithFileAndPath) {
  json unknown = stated();
  unknown["answers"]["phi_jmm"] = {{"value", 0.0}, {"basis", "x"}};
  EXPECT_NE(refusal(unknown).find("c.json: systematic_errors.answers.phi_jmm: expected one of"),
            std::string::npos);
  json no_value = stated();
  no_value["answers"]["phi_jm"].erase("value");
  EXPECT_NE(refusal(no_value).find("systematic_errors.answers.phi_jm.value: expected a finite"),
            std::string::npos);
  json text_value = stated();
  text_value["answers"]["phi_jm"]["value"] = "small";
  EXPECT_NE(refusal(text_value).find("answers.phi_jm.value"), std::string::npos);
  json negative = stated();
  negative["answers"]["phi_jm"]["uncertainty"] = -0.001;
  EXPECT_NE(refusal(negative).find("answers.phi_jm.uncertainty: expected a finite number >= 0"),
            std::string::npos);
  json no_basis = stated();
  no_basis["answers"]["phi_jm"]["basis"] = "";
  EXPECT_NE(refusal(no_basis).find("answers.phi_jm.basis: expected a non-empty text"),
            std::string::npos);
  json no_source = stated();
  no_source.erase("source");
  EXPECT_NE(refusal(no_source).find("systematic_errors.source"), std::string::npos);
  json extra = stated();
  extra["date"] = "today";
  EXPECT_NE(refusal(extra).find("systematic_errors.date"), std::string::npos);
  EXPECT_NE(refusal(json::array()).find("expected an object"), std::string::npos);
}

TEST(SystematicErrors, EveryAnswerNameIsKnown) {
  json all = {{"source", "a study"}, {"answers", json::object()}};
  for (const auto& name : answer_names()) {
    all["answers"][name] = {{"value", 0.0}, {"basis", "none measured"}};
  }
  EXPECT_EQ(read_systematic_errors(all, "c.json").answers.size(), answer_names().size());
}

TEST(SystematicErrors, ACampaignFileStatesThemOrIsRefusedAtTheirPath) {
  json campaign = json::parse(R"({"name": "c", "sets": [{"name": "s", "count": 2, "stages": [
      {"insert": {"solid_fraction": 0.5, "side": 0.0008, "seed": "$seed"}}]}]})");
  const std::size_t jobs = plan_campaign(campaign, "c.json", false).jobs.size();
  campaign["systematic_errors"] = stated();
  EXPECT_EQ(plan_campaign(campaign, "c.json", false).jobs.size(), jobs);
  campaign["systematic_errors"]["answers"]["phi_jm"]["value"] = nullptr;
  try {
    plan_campaign(campaign, "c.json", false);
    FAIL() << "a null systematic error was accepted";
  } catch (const CampaignSpecError& e) {
    EXPECT_NE(std::string(e.what()).find("c.json: systematic_errors.answers.phi_jm.value"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace jam::campaign
