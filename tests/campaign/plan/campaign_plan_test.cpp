#include "plan/campaign_plan.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "common/message_of.hpp"
#include "plan/content_hash.hpp"
#include "system/results_version.hpp"

namespace jam::campaign {
namespace {

using nlohmann::json;

json compression_set() {
  return json::parse(R"({
    "name": "compression", "count": 3,
    "parameters": {"phi_0": {"linear": [0.5, 0.6]}},
    "stages": [
      {"insert": {"solid_fraction": "$phi_0", "side": 1e-3, "seed": "$seed"}},
      {"relax": {"friction": 0.0}},
      {"isotropic": {"strain_rate": 1.0, "target_pressure": 1e-3}},
      {"save": {"name": "dense"}}
    ]})");
}

json campaign_with(const json& sets) {
  return {{"name", "test"}, {"seed", 3}, {"sets", sets}};
}

std::string error_of(const json& campaign) {
  return jam::test::message_of<CampaignSpecError>([&] { plan_campaign(campaign, "c.json"); });
}

TEST(CampaignPlan, LinearSweepEndpointsAndSeedsDiffer) {
  const CampaignPlan plan = plan_campaign(campaign_with(json::array({compression_set()})), "c");
  ASSERT_EQ(plan.jobs.size(), 3u);
  EXPECT_DOUBLE_EQ(plan.jobs[0].parameters["phi_0"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(plan.jobs[1].parameters["phi_0"].get<double>(), 0.55);
  EXPECT_DOUBLE_EQ(plan.jobs[2].parameters["phi_0"].get<double>(), 0.6);
  const auto seed = [&](std::size_t k) {
    return std::get<core::InsertStage>(plan.jobs[k].job.stages[0]).seed;
  };
  EXPECT_NE(seed(0), seed(1));
  EXPECT_NE(plan.jobs[0].hash, plan.jobs[1].hash);
  // N = round(phi_0 L^3 / (pi D^3 / 6)) with the default D = 0.17 mm.
  EXPECT_EQ(plan.jobs[0].grains, std::llround(0.5 * 1e-9 / (M_PI * std::pow(1.7e-4, 3) / 6.0)));
  EXPECT_GT(plan.jobs[0].estimated_steps, 0.0);
}

TEST(CampaignPlan, APartOfASetIsTheSameJobsAsInTheWholeSet) {
  // A set of 5 jobs split into parts of 2 and 3: the same parameters, seeds and hashes.
  json whole_set = compression_set();
  whole_set["count"] = 5;
  whole_set["parameters"]["b"] = {{"uniform", {0.0, 1.0}}};
  whole_set["stages"][2]["isotropic"]["target_pressure"] = "$b";
  const CampaignPlan whole = plan_campaign(campaign_with(json::array({whole_set})), "c");
  json second = whole_set;
  second["count"] = 3;
  second["part"] = {{"first", 2}, {"of", 5}};
  const CampaignPlan part = plan_campaign(campaign_with(json::array({second})), "c");
  ASSERT_EQ(part.jobs.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(part.jobs[k].set_index, k + 2);
    EXPECT_EQ(part.jobs[k].hash, whole.jobs[k + 2].hash) << k;
    EXPECT_EQ(part.jobs[k].parameters, whole.jobs[k + 2].parameters) << k;
  }
  // A part past the whole set's end, a part without a count and a part of a from-set are
  // refused, naming the field.
  json past = second;
  past["count"] = 4;
  EXPECT_NE(error_of(campaign_with(json::array({past}))).find("sets[0].count: expected at most 3"),
            std::string::npos);
  json uncounted = second;
  uncounted.erase("count");
  EXPECT_NE(error_of(campaign_with(json::array({uncounted}))).find("sets[0].count"),
            std::string::npos);
  json listed = second;
  listed["parameters"]["phi_0"] = {{"list", {0.5, 0.52, 0.54}}};
  EXPECT_NE(error_of(campaign_with(json::array({listed}))).find("part.of"), std::string::npos);
}

TEST(CampaignPlan, TheIdentityIsTheFilesAndTheEnginesResultsVersion) {
  const json campaign = campaign_with(json::array({compression_set()}));
  const CampaignPlan plan = plan_campaign(campaign, "c");
  EXPECT_EQ(plan.results_version, core::results_version);
  EXPECT_EQ(
      plan.hash,
      content_hash(
          json{{"campaign", plan.canonical}, {"results_version", core::results_version}}.dump()));
  EXPECT_EQ(plan.jobs[0].job.options.safety_factor, 0.4);
  // A stored campaign of version 1 is re-planned as it ran: the file's hash alone, job hashes
  // without the version, and the step 0.2 of the pair's limit where the file names none.
  const CampaignPlan first = plan_campaign(campaign, "c", false, 1);
  EXPECT_EQ(first.hash, content_hash(first.canonical));
  EXPECT_EQ(first.jobs[0].hash,
            content_hash(json{{"job", first.jobs[0].description}, {"start", nullptr}}.dump()));
  EXPECT_NE(first.jobs[0].hash, plan.jobs[0].hash);
  EXPECT_EQ(first.jobs[0].job.options.safety_factor, 0.2);
  // A step the file names is the same in every version.
  json named = campaign;
  named["defaults"]["time_step"]["safety_factor"] = 0.3;
  EXPECT_EQ(plan_campaign(named, "c", false, 1).jobs[0].job.options.safety_factor, 0.3);
  EXPECT_EQ(plan_campaign(named, "c").jobs[0].job.options.safety_factor, 0.3);
  EXPECT_THROW(plan_campaign(campaign, "c", false, core::results_version + 1), CampaignSpecError);
  EXPECT_THROW(plan_campaign(campaign, "c", false, 0), CampaignSpecError);
}

TEST(CampaignPlan, SameFileSameJobsAndHashes) {
  json set = compression_set();
  set["parameters"]["phi_0"] = {{"uniform", {0.5, 0.6}}};
  const json campaign = campaign_with(json::array({set}));
  const CampaignPlan a = plan_campaign(campaign, "c"), b = plan_campaign(campaign, "c");
  ASSERT_EQ(a.jobs.size(), b.jobs.size());
  for (std::size_t k = 0; k < a.jobs.size(); ++k) {
    EXPECT_EQ(a.jobs[k].hash, b.jobs[k].hash);
    const double phi = a.jobs[k].parameters["phi_0"].get<double>();
    EXPECT_GE(phi, 0.5);
    EXPECT_LT(phi, 0.6);
  }
  EXPECT_EQ(a.hash, b.hash);
  json reseeded = campaign;
  reseeded["seed"] = 4;
  EXPECT_NE(plan_campaign(reseeded, "c").jobs[0].hash, a.jobs[0].hash);
}

TEST(CampaignPlan, LogSweepAndLogUniformStayInRange) {
  json set = compression_set();
  set["parameters"]["mu"] = {{"log", {1e-3, 1e3}}};
  set["count"] = 7;
  set["stages"][1]["relax"]["friction"] = "$mu";
  set["parameters"]["p"] = {{"log_uniform", {1e-4, 2e-2}}};
  set["stages"][2]["isotropic"]["target_pressure"] = "$p";
  const CampaignPlan plan = plan_campaign(campaign_with(json::array({set})), "c");
  ASSERT_EQ(plan.jobs.size(), 7u);
  EXPECT_NEAR(plan.jobs[3].parameters["mu"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(plan.jobs[6].parameters["mu"].get<double>(), 1e3, 1e-9);
  for (const auto& job : plan.jobs) {
    const double p = job.parameters["p"].get<double>();
    EXPECT_GE(p, 1e-4);
    EXPECT_LE(p, 2e-2);
  }
}

TEST(CampaignPlan, FromChoosesDistinctSourcesReproducibly) {
  json dense = compression_set();
  dense["name"] = "dense";
  dense["count"] = 10;
  const json shear = json::parse(R"({
    "name": "shear", "from": {"set": "dense", "specimen": "dense", "count": 4},
    "parameters": {"b": {"uniform": [0, 1]}},
    "stages": [{"shear": {"b": "$b"}}]})");
  // The dependent set may come first in the file.
  const CampaignPlan plan = plan_campaign(campaign_with(json::array({shear, dense})), "c");
  ASSERT_EQ(plan.jobs.size(), 14u);
  std::set<std::size_t> sources;
  for (std::size_t k = 0; k < 4; ++k) {
    const PlannedJob& job = plan.jobs[k];
    ASSERT_TRUE(job.source.has_value());
    EXPECT_EQ(plan.jobs[job.source->job].set, "dense");
    EXPECT_EQ(job.source->specimen, "dense");
    EXPECT_EQ(job.grains, plan.jobs[job.source->job].grains);
    sources.insert(job.source->job);
  }
  EXPECT_EQ(sources.size(), 4u);
  const CampaignPlan again = plan_campaign(campaign_with(json::array({shear, dense})), "c");
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_EQ(again.jobs[k].source->job, plan.jobs[k].source->job);
  }
}

TEST(CampaignPlan, DefaultsAndSetOverridesReachTheJob) {
  json set = compression_set();
  set["material"] = {{"friction", 0.3}};
  set["stages"][1]["relax"]["friction"] = 0.3;  // a stated friction some loading runs at
  json campaign = campaign_with(json::array({set}));
  campaign["defaults"] = {{"material", {{"density", 2000.0}}},
                          {"recording", {{"strain_interval", 5e-4}}}};
  const CampaignPlan plan = plan_campaign(campaign, "c");
  EXPECT_DOUBLE_EQ(plan.jobs[0].job.material.density, 2000.0);
  EXPECT_DOUBLE_EQ(plan.jobs[0].job.material.friction, 0.3);
  EXPECT_DOUBLE_EQ(plan.jobs[0].job.recording.strain_interval, 5e-4);
}

TEST(CampaignPlan, ADefaultMaterialFrictionThatNoLoadingRunsAtIsRefusedWithTheSet) {
  // defaults.material.friction: 0.3 while the set relaxes at 0 and compresses at 0.
  json campaign = campaign_with(json::array({compression_set()}));
  campaign["defaults"] = {{"material", {{"friction", 0.3}}}};
  const std::string message = error_of(campaign);
  EXPECT_NE(message.find("set compression, job 0): material.friction: expected a friction some "
                         "compression or shear runs at (stages[2] runs at 0.000000, set by "
                         "stages[1].relax)"),
            std::string::npos)
      << message;
}

TEST(CampaignPlan, EveryErrorOfAFileIsReportedInOneRun) {
  // Two sets in error (a bad count, a misspelt key in a stage and a bad rate in another) and a
  // misspelt top-level key: one message with a line for each.
  json bad_count = compression_set();
  bad_count["name"] = "first";
  bad_count["count"] = 0;
  json bad_stages = compression_set();
  bad_stages["name"] = "second";
  bad_stages["stages"][1]["relax"]["frction"] = 0.1;
  bad_stages["stages"][2]["isotropic"]["strain_rate"] = 0.0;
  json campaign = campaign_with(json::array({bad_count, bad_stages}));
  campaign["sed"] = 1;
  std::string message = error_of(campaign);
  EXPECT_NE(message.find("c.json: sed: expected no such field"), std::string::npos) << message;
  EXPECT_NE(message.find("sets[0].count"), std::string::npos) << message;
  // The set's stage errors come once the sets parse: fix the first two, see both stage errors.
  campaign.erase("sed");
  campaign["sets"][0]["count"] = 2;
  message = error_of(campaign);
  EXPECT_NE(message.find("stages[1].relax.frction"), std::string::npos) << message;
  EXPECT_NE(message.find("stages[2].isotropic.strain_rate"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  // More errors than the limit: the first ones, then how many more.
  json many = compression_set();
  for (int k = 0; k < 30; ++k) {
    many["stages"].push_back(json{{"shake", json::object()}});
  }
  message = error_of(campaign_with(json::array({many})));
  EXPECT_NE(message.find("(and 10 more errors)"), std::string::npos) << message;
}

TEST(CampaignPlan, ErrorsNameFileAndPath) {
  json set = compression_set();
  json campaign = campaign_with(json::array({set}));

  json unknown = campaign;
  unknown["sets"][0]["stages"][1]["relax"]["frction"] = 0.1;
  EXPECT_NE(error_of(unknown).find("stages[1].relax.frction"), std::string::npos);
  EXPECT_EQ(error_of(unknown).rfind("c.json", 0), 0u);

  json top = campaign;
  top["sed"] = 1;
  EXPECT_NE(error_of(top).find("c.json: sed: expected no such field"), std::string::npos);

  json phi = campaign;
  phi["sets"][0]["parameters"]["phi_0"] = {{"linear", {0.5, 0.8}}};
  EXPECT_NE(error_of(phi).find("insert.solid_fraction"), std::string::npos);

  json type = campaign;
  type["sets"][0]["count"] = "three";
  EXPECT_NE(error_of(type).find("sets[0].count: expected an integer from 1 to"), std::string::npos);

  json rate = campaign;
  rate["sets"][0]["stages"][2]["isotropic"]["strain_rate"] = 0.0;
  EXPECT_NE(error_of(rate).find("isotropic.strain_rate"), std::string::npos);

  json b = campaign;
  b["sets"].push_back(json::parse(R"({"name": "shear", "from": {"set": "compression",
    "specimen": "dense"}, "stages": [{"shear": {"b": 1.5}}]})"));
  EXPECT_NE(error_of(b).find("shear.b"), std::string::npos);

  json missing = campaign;
  missing["sets"].push_back(json::parse(R"({"name": "shear", "from": {"set": "dens",
    "specimen": "dense"}, "stages": [{"shear": {}}]})"));
  EXPECT_NE(error_of(missing).find("sets[1].from.set"), std::string::npos);

  json specimen = campaign;
  specimen["sets"].push_back(json::parse(R"({"name": "shear", "from": {"set": "compression",
    "specimen": "loose"}, "stages": [{"shear": {}}]})"));
  EXPECT_NE(error_of(specimen).find("sets[1].from.specimen"), std::string::npos);

  json cycle = campaign_with(json::parse(R"([
    {"name": "a", "from": {"set": "b", "specimen": "s"},
     "stages": [{"relax": {}}, {"save": {"name": "s"}}]},
    {"name": "b", "from": {"set": "a", "specimen": "s"},
     "stages": [{"relax": {}}, {"save": {"name": "s"}}]}])"));
  EXPECT_NE(error_of(cycle).find("no cycle"), std::string::npos);

  json placeholder = campaign;
  placeholder["sets"][0]["stages"][1]["relax"]["friction"] = "$mu";
  EXPECT_NE(error_of(placeholder).find("sets[0].stages[1].relax.friction"), std::string::npos);

  json unused = campaign;
  unused["sets"][0]["parameters"]["mu"] = 0.1;
  EXPECT_NE(error_of(unused).find("parameters.mu"), std::string::npos);

  json identical = campaign;
  identical["sets"][0]["stages"][0]["insert"]["seed"] = 1;
  identical["sets"][0]["parameters"]["phi_0"] = 0.5;
  EXPECT_NE(error_of(identical).find("identical"), std::string::npos);

  json huge = campaign;
  huge["sets"][0]["stages"][0]["insert"]["side"] = 1.0;
  EXPECT_NE(error_of(huge).find("fits in memory"), std::string::npos);

  json list = campaign;
  list["sets"][0]["parameters"]["phi_0"] = {{"list", {0.5, 0.55}}};
  EXPECT_NE(error_of(list).find("parameters"), std::string::npos);

  json twin_saves = campaign;
  twin_saves["sets"][0]["stages"].push_back({{"save", {{"name", "dense"}}}});
  EXPECT_NE(error_of(twin_saves).find("sets[0] (set compression, job 0): stages[4].save.name"),
            std::string::npos)
      << error_of(twin_saves);

  json escaping = campaign;
  escaping["sets"][0]["stages"][3]["save"]["name"] = "../dense";
  EXPECT_NE(error_of(escaping).find("stages[3].save.name: expected a plain name"),
            std::string::npos);

  EXPECT_EQ(error_of(campaign), "");
}

TEST(CampaignPlan, APlanThatCannotFitInMemoryIsRefusedWithTheNumbers) {
  // 1000 sets of a million jobs: a billion jobs, terabytes to plan.
  json sets = json::array();
  for (int k = 0; k < 1000; ++k) {
    json set = compression_set();
    char name[16];
    std::snprintf(name, sizeof name, "s%d", k);
    set["name"] = name;
    set["count"] = 1'000'000;
    sets.push_back(set);
  }
  const std::string message = error_of(campaign_with(sets));
  EXPECT_NE(message.find("c.json: sets: expected a plan that fits in memory (1000000000 jobs need "
                         "about"),
            std::string::npos)
      << message;
}

TEST(CampaignPlan, AJobThatWouldRecordTooManyRowsIsRefusedUpFront) {
  json set = compression_set();
  set["stages"][2]["isotropic"]["strain_rate"] = 1e-3;  // a slow compression, many checks
  set["recording"] = {{"time_interval", 1e-9}};
  const std::string message = error_of(campaign_with(json::array({set})));
  EXPECT_NE(message.find("sets[0].recording: expected a recording of at most recording.max_rows "
                         "= 1000000 rows per job (job 0 would record about"),
            std::string::npos)
      << message;
  set["recording"] = {{"time_interval", 1e-9}, {"max_rows", 100000000}};
  EXPECT_EQ(error_of(campaign_with(json::array({set}))), "");
}

TEST(CampaignPlan, UnreadableFileIsAnError) {
  EXPECT_THROW(read_campaign_file("/nonexistent/campaign.json"), CampaignSpecError);
}

TEST(CampaignPlan, TinyCampaignExpands) {
  const CampaignPlan plan = read_campaign_file(JAM_TINY_CAMPAIGN);
  EXPECT_EQ(plan.name, "tiny");
  EXPECT_EQ(plan.sets.size(), 3u);
  EXPECT_EQ(plan.jobs.size(), 5u);
}

TEST(CampaignPlan, ShippedCampaignsExpandToTheirStatedScale) {
  const std::string folder = JAM_SHIPPED_CAMPAIGNS;
  const CampaignPlan quick = read_campaign_file(folder + "/quick.json");
  EXPECT_EQ(quick.jobs.size(), 25u);
  const CampaignPlan laptop = read_campaign_file(folder + "/laptop.json");
  EXPECT_EQ(laptop.jobs.size(), 54u);
  const CampaignPlan paper = read_campaign_file(folder + "/paper.json");
  // 330 compression tests, 250 dense, 4 friction maps of 25, 100 loose, 50 + 30 shear tests.
  EXPECT_EQ(paper.jobs.size(), 330u + 250u + 100u + 100u + 80u);
  std::int64_t largest = 0;
  for (const auto& job : paper.jobs) {
    largest = std::max(largest, job.grains);
  }
  EXPECT_GT(largest, 13000);
  EXPECT_LT(largest, 16000);
}

TEST(CampaignPlan, AMisspeltKeyIsRefusedWithTheNearestKnownOne) {
  json campaign = campaign_with(json::array({compression_set()}));
  json top = campaign;
  top["sed"] = 1;
  EXPECT_NE(error_of(top).find("did you mean \"seed\"?"), std::string::npos) << error_of(top);
  json stage = campaign;
  stage["sets"][0]["stages"][1]["relax"]["frction"] = 0.1;
  EXPECT_NE(error_of(stage).find("relax.frction: expected no such field here (unknown key; "
                                 "did you mean \"friction\"?)"),
            std::string::npos)
      << error_of(stage);
  json set = campaign;
  set["sets"][0]["parameter"] = set["sets"][0]["parameters"];
  set["sets"][0].erase("parameters");
  EXPECT_NE(error_of(set).find("sets[0].parameter: expected no such field here (unknown key; "
                               "did you mean \"parameters\"?)"),
            std::string::npos)
      << error_of(set);
  json far = campaign;
  far["colour"] = "red";  // nothing near it: no suggestion
  EXPECT_NE(error_of(far).find("colour: expected no such field here (unknown key)"),
            std::string::npos)
      << error_of(far);
  json kind = campaign;
  kind["sets"][0]["stages"][1] = {{"relx", {{"friction", 0.0}}}};
  EXPECT_NE(error_of(kind).find("did you mean \"relax\"?"), std::string::npos) << error_of(kind);
}

TEST(CampaignPlan, ASchemaKeyIsAcceptedAndLeavesTheCampaignsIdentity) {
  const json campaign = campaign_with(json::array({compression_set()}));
  json with_schema = campaign;
  with_schema["$schema"] = "../docs/campaign.schema.json";
  const CampaignPlan a = plan_campaign(campaign, "c.json");
  const CampaignPlan b = plan_campaign(with_schema, "c.json");
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.jobs.at(0).hash, b.jobs.at(0).hash);
  with_schema["$schema"] = 3;
  EXPECT_NE(error_of(with_schema).find("c.json: $schema: expected a string"), std::string::npos);
}

TEST(CampaignPlan, AnErrorInTheDefaultsIsReportedAtItsOwnPath) {
  json campaign = campaign_with(json::array({compression_set()}));
  campaign["defaults"] = {{"material", {{"diameter", -1.0}}}};
  const std::string message = error_of(campaign);
  EXPECT_EQ(message.rfind("c.json: defaults.material.diameter: expected", 0), 0u) << message;
  campaign["defaults"] = {{"recording", {{"strain_intervl", 1e-3}}}};
  EXPECT_NE(error_of(campaign).find("c.json: defaults.recording.strain_intervl: expected no such "
                                    "field here (unknown key; did you mean \"strain_interval\"?)"),
            std::string::npos)
      << error_of(campaign);
  campaign["defaults"] = {{"stages", json::array()}};
  EXPECT_NE(error_of(campaign).find("c.json: defaults.stages: expected no such field"),
            std::string::npos)
      << error_of(campaign);
}

json varying_friction_set() {
  return json::parse(R"({
    "name": "map", "count": 2,
    "parameters": {"mu_0": {"log": [0.01, 1.0]}},
    "stages": [
      {"insert": {"solid_fraction": 0.6, "side": 1e-3, "seed": "$seed"}},
      {"relax": {"friction": "$mu_0"}},
      {"relax": {"friction": 0.5}}
    ]})");
}

TEST(CampaignPlan, EachSetsRoleIsDerivedOnceFromItsStages) {
  json compression = compression_set();
  compression["name"] = "tests";
  compression["stages"].erase(3);  // no save: a compression test
  json expansion = compression_set();
  expansion["name"] = "looser";
  expansion["stages"][2]["isotropic"]["strain_rate"] = -1.0;
  const json shear = json::parse(R"({"name": "shear", "from": {"set": "compression",
      "specimen": "dense"}, "stages": [{"shear": {"b": 0.5}}]})");
  const CampaignPlan plan = plan_campaign(
      campaign_with({compression_set(), compression, expansion, varying_friction_set(), shear}),
      "c.json");
  ASSERT_EQ(plan.sets.size(), 5u);
  EXPECT_EQ(plan.sets[0].role, JobRole::dense_specimen);
  EXPECT_EQ(plan.sets[1].role, JobRole::compression_test);
  EXPECT_EQ(plan.sets[2].role, JobRole::loose_specimen);
  EXPECT_EQ(plan.sets[3].role, JobRole::varying_friction);
  EXPECT_EQ(plan.sets[4].role, JobRole::shear_test);
  for (const auto& job : plan.jobs) {
    const auto set = std::find_if(plan.sets.begin(), plan.sets.end(),
                                  [&](const JobSet& s) { return s.name == job.set; });
    EXPECT_EQ(job.role, set->role) << job.set;
  }
}

TEST(CampaignPlan, AStatedRoleIsUsedWhenItsStagesAllowIt) {
  json set = compression_set();
  set["role"] = "compression_test";  // saved, but stated a test: the analysis fits it
  EXPECT_EQ(plan_campaign(campaign_with(json::array({set})), "c.json").sets[0].role,
            JobRole::compression_test);
  set["role"] = "loose";
  EXPECT_NE(error_of(campaign_with(json::array({set})))
                .find("sets[0].role: expected one of "
                      "\"compression_test\", \"dense_specimen\""),
            std::string::npos)
      << error_of(campaign_with(json::array({set})));
  set["role"] = "shear_test";
  EXPECT_NE(error_of(campaign_with(json::array({set})))
                .find("sets[0].role: expected stages a shear_test has: a shear stage"),
            std::string::npos)
      << error_of(campaign_with(json::array({set})));
}

TEST(CampaignPlan, TheShippedCampaignsSetsHaveThePapersRoles) {
  const CampaignPlan quick = read_campaign_file(std::string(JAM_SHIPPED_CAMPAIGNS) + "/quick.json");
  std::map<std::string, JobRole> roles;
  for (const auto& s : quick.sets) {
    roles[s.name] = s.role;
  }
  EXPECT_EQ(roles.at("compression"), JobRole::compression_test);
  EXPECT_EQ(roles.at("dense"), JobRole::dense_specimen);
  EXPECT_EQ(roles.at("varying_friction_063"), JobRole::varying_friction);
  EXPECT_EQ(roles.at("loose"), JobRole::loose_specimen);
  EXPECT_EQ(roles.at("shear_dense"), JobRole::shear_test);
  EXPECT_EQ(roles.at("shear_loose"), JobRole::shear_test);
}

}  // namespace
}  // namespace jam::campaign
