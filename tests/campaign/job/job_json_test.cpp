// Job descriptions from JSON: a valid one parses to the stages it names; every bad field is
// reported with the file and its JSON path.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/message_of.hpp"
#include "job/job_json.hpp"

using jam::campaign::JobSpecError;
using jam::campaign::parse_job;
using nlohmann::json;

namespace {

json valid_job() {
  return json::parse(R"({
    "material": {"friction": 0.5, "normal_damping": 0.2},
    "time_step": {"safety_factor": 0.15},
    "recording": {"strain_interval": 5e-4},
    "stages": [
      {"insert": {"solid_fraction": 0.5233, "side": 4e-3, "seed": 42}},
      {"relax": {"friction": 0.0, "force_ratio": 1e-5, "max_steps": 100000}},
      {"set_friction": {"friction": 0.5}},
      {"isotropic": {"strain_rate": 1.0, "target_pressure": 0.02,
                     "relax_after": {"force_ratio": 1e-5}}},
      {"shear": {"b": 0.5, "axial_rate": 1.0, "maximum_axial_strain": 0.5}},
      {"save": {"name": "critical"}}
    ]
  })");
}

// The message of the JobSpecError the description raises ("" when it parses).
std::string error_of(const json& description) {
  return jam::test::message_of<JobSpecError>([&] { parse_job(description, "job.json"); });
}

}  // namespace

TEST(JobJson, AValidJobParsesToItsStages) {
  const jam::core::Job job = parse_job(valid_job(), "job.json");
  ASSERT_EQ(job.stages.size(), 6u);
  const auto& insert = std::get<jam::core::InsertStage>(job.stages[0]);
  EXPECT_EQ(insert.solid_fraction, 0.5233);
  EXPECT_EQ(insert.seed, 42u);
  const auto& isotropic = std::get<jam::core::IsotropicStage>(job.stages[3]);
  EXPECT_EQ(isotropic.target_pressure, 0.02);
  EXPECT_TRUE(isotropic.relax_after);
  EXPECT_EQ(std::get<jam::core::ShearStage>(job.stages[4]).b, 0.5);
  EXPECT_EQ(std::get<jam::core::SaveStage>(job.stages[5]).name, "critical");
  EXPECT_EQ(job.material.friction, 0.5);
  EXPECT_EQ(job.material.young_modulus, 0.5e9);  // default from SPEC §1
  EXPECT_EQ(job.options.safety_factor, 0.15);
  EXPECT_EQ(job.recording.strain_interval, 5e-4);
}

TEST(JobJson, TheLocalRelaxationTakesItsDamping) {
  json j = valid_job();
  j["stages"][1]["relax"]["method"] = "local";
  j["stages"][1]["relax"]["local_damping"] = 0.5;
  const auto relax = std::get<jam::core::RelaxStage>(parse_job(j, "job.json").stages[1]);
  EXPECT_EQ(relax.method, jam::core::RelaxMethod::local);
  EXPECT_EQ(relax.local_damping, 0.5);
}

TEST(JobJson, AnIntegerWrittenAsAFloatIsTheInteger) {
  // 2e5 is an integer to the JSON Schema (and to anyone reading it); 2.5 and 1e300 are not.
  json j = valid_job();
  j["stages"][1]["relax"]["max_steps"] = 2e5;
  j["stages"][0]["insert"]["seed"] = 1.0e6;
  const auto job = parse_job(j, "job.json");
  EXPECT_EQ(std::get<jam::core::RelaxStage>(job.stages[1]).max_steps, 200000);
  EXPECT_EQ(std::get<jam::core::InsertStage>(job.stages[0]).seed, 1000000u);
  j["stages"][1]["relax"]["max_steps"] = 1e300;
  EXPECT_THROW(parse_job(j, "job.json"), JobSpecError);
}

TEST(JobJson, EveryBadFieldIsNamedWithItsPath) {
  struct Case {
    std::function<void(json&)> spoil;
    std::string path;
  };
  const std::vector<Case> cases = {
      {[](json& j) { j["stages"][0]["insert"]["solid_fraction"] = 0.8; },
       "stages[0].insert.solid_fraction"},
      {[](json& j) { j["stages"][0]["insert"]["solid_fraction"] = "dense"; },
       "stages[0].insert.solid_fraction"},
      {[](json& j) { j["stages"][4]["shear"]["b"] = 1.5; }, "stages[4].shear.b"},
      {[](json& j) { j["stages"][3]["isotropic"]["strain_rate"] = 0.0; },
       "stages[3].isotropic.strain_rate"},
      {[](json& j) { j["stages"][1]["relax"]["force_ratio"] = -1.0; },
       "stages[1].relax.force_ratio"},
      {[](json& j) { j["stages"][1]["relax"]["max_steps"] = 2.5; }, "stages[1].relax.max_steps"},
      {[](json& j) { j["stages"][1]["relax"]["method"] = "pfc"; }, "stages[1].relax.method"},
      {[](json& j) { j["stages"][1]["relax"]["local_damping"] = 1.0; },
       "stages[1].relax.local_damping"},
      {[](json& j) { j["material"]["young_modulus"] = -5.0; }, "material.young_modulus"},
      {[](json& j) { j["material"]["frictoin"] = 0.5; }, "material.frictoin"},
      {[](json& j) { j["stages"][2]["set_friction"]["mu"] = 0.5; }, "stages[2].set_friction.mu"},
      {[](json& j) {
         j["stages"][5] = json{{"shake", json::object()}};
       },
       "stages[5].shake"},
      {[](json& j) { j["stages"] = json::array(); }, "stages"},
      {[](json& j) { j.erase("stages"); }, "stages"},
      {[](json& j) { j["colour"] = "blue"; }, "colour"},
      {[](json& j) { j["stages"][3]["isotropic"].erase("target_pressure"); },
       "stages[3].isotropic"},
      {[](json& j) { j["stages"][3]["isotropic"]["minimum_solid_fraction"] = 0.73; },
       "stages[3].isotropic.minimum_solid_fraction"},
      {[](json& j) { j["stages"][3]["isotropic"]["max_steps"] = 0; },
       "stages[3].isotropic.max_steps"},
      {[](json& j) {
         j["stages"][4]["shear"].erase("maximum_axial_strain");
         j["stages"][4]["shear"]["minimum_axial_strain"] = 0.7;
       },
       "stages[4].shear.minimum_axial_strain"},
      {[](json& j) { j["recording"]["max_rows"] = 0; }, "recording.max_rows"},
      {[](json& j) { j["stages"][4]["shear"]["window"] = 0.6; }, "stages[4].shear.window"},
      {[](json& j) {  // below the default window of 0.05
         j["stages"][4]["shear"]["minimum_axial_strain"] = 0.01;
         j["stages"][4]["shear"]["maximum_axial_strain"] = 0.02;
       },
       "stages[4].shear.maximum_axial_strain: expected a strain window no longer"},
      {[](json& j) { j["stages"][1]["relax"]["max_steps"] = 1500; },  // checks every 1000
       "stages[1].relax.max_steps: expected a max_steps that is a multiple of check_interval"},
      {[](json& j) { j["stages"][3]["isotropic"]["max_steps"] = 150; },  // checks every 100
       "stages[3].isotropic.max_steps"},
      {[](json& j) { j["stages"][3]["isotropic"]["relax_after"]["check_interval"] = 300; },
       "stages[3].isotropic.relax_after.check_interval"},
      {[](json& j) { j["material"]["young_modulus"] = 1e-3; },  // the first loading is named
       "stages[3].isotropic.strain_rate"},
      {[](json& j) { j["stages"][4]["shear"]["axial_rate"] = 1e6; },  // 5.5e-2 per step
       "stages[4].shear.axial_rate"},
      {[](json& j) { j["stages"][5]["save"]["name"] = "../x"; }, "stages[5].save.name"},
      {[](json& j) { j["stages"][5]["save"]["name"] = "/tmp/x"; }, "stages[5].save.name"},
      {[](json& j) { j["stages"][5]["save"]["name"] = ".."; }, "stages[5].save.name"},
      {[](json& j) { j["stages"][5]["save"]["name"] = std::string("a\0summary", 9); },
       "stages[5].save.name"},
      {[](json& j) { j["stages"][5]["save"]["name"] = ""; }, "stages[5].save.name"},
      {[](json& j) {
         j["stages"].push_back(json{{"save", {{"name", "critical"}}}});
       },
       "stages[6].save.name"},
  };
  for (const Case& c : cases) {
    json j = valid_job();
    c.spoil(j);
    const std::string message = error_of(j);
    // A path alone, or a path with the start of what is expected.
    const bool with_expected = c.path.find(": expected") != std::string::npos;
    EXPECT_NE(message.find("job.json: " + c.path + (with_expected ? "" : ": expected")),
              std::string::npos)
        << c.path << " -> " << message;
  }
}

TEST(JobJson, ALoadingRateIsJudgedByItsStrainPerTimeStep) {
  // E = 1e-3 Pa makes the step 0.04 s: 1/s would strain the cell by 4 % a step. The same
  // grains loaded 1e5 times slower (1e-5/s) strain it by 4e-7, and run.
  json soft = valid_job();
  soft["material"]["young_modulus"] = 1e-3;
  const std::string message = error_of(soft);
  EXPECT_NE(message.find("young_modulus = 0.001"), std::string::npos) << message;
  EXPECT_NE(message.find("lower the rate or stiffen the grains"), std::string::npos) << message;
  soft["stages"][3]["isotropic"]["strain_rate"] = 1e-5;
  soft["stages"][4]["shear"]["axial_rate"] = 1e-5;
  EXPECT_EQ(error_of(soft), "");
  // The shear's largest rate is its lateral one: at b = 1, twice the axial rate.
  json fast = valid_job();
  fast["stages"][4]["shear"]["b"] = 1.0;
  fast["time_step"] = {{"fixed", 1e-6}};
  fast["stages"][4]["shear"]["axial_rate"] = 4000.0;  // 4e-3 axial, 8e-3 lateral per step
  EXPECT_EQ(error_of(fast), "");
  fast["stages"][4]["shear"]["axial_rate"] = 6000.0;  // 1.2e-2 lateral per step
  EXPECT_NE(error_of(fast).find("stages[4].shear.axial_rate"), std::string::npos);
}

TEST(JobJson, AStatedMaterialFrictionMustBeTheFrictionOfSomeLoading) {
  // valid_job() relaxes at 0, sets 0.5 and loads at 0.5 (its material's friction): a stated
  // 0.3 would act nowhere.
  json ignored = valid_job();
  ignored["material"]["friction"] = 0.3;
  const std::string message = error_of(ignored);
  EXPECT_NE(message.find("job.json: material.friction: expected a friction some compression or "
                         "shear runs at (stages[3] runs at 0.500000, set by "
                         "stages[2].set_friction)"),
            std::string::npos)
      << message;
  // Set where the friction is set, the job runs at 0.3.
  ignored["stages"][2]["set_friction"]["friction"] = 0.3;
  EXPECT_EQ(error_of(ignored), "");
  // A bare set_friction sets 0.5, as before: the stated 0.3 is refused again.
  ignored["stages"][2]["set_friction"].erase("friction");
  EXPECT_NE(error_of(ignored).find("material.friction"), std::string::npos);
  // A job that starts from a specimen starts at its friction: not judged.
  json from_specimen = ignored;
  from_specimen["stages"].erase(0);
  EXPECT_EQ(error_of(from_specimen), "");
  // Not stated, nothing is refused.
  json plain = valid_job();
  plain["material"].erase("friction");
  EXPECT_EQ(error_of(plain), "");
}

TEST(JobJson, AFileThatIsNotJsonIsAnErrorNamingIt) {
  const auto path = std::filesystem::path(testing::TempDir()) / "broken-job.json";
  std::ofstream(path) << "{ \"stages\": [ ";
  try {
    jam::campaign::read_job_file(path.string());
    FAIL() << "a truncated file was accepted";
  } catch (const JobSpecError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(jam::campaign::read_job_file("/nonexistent/job.json"), JobSpecError);
}

TEST(JobJson, ANumberTooLargeForADoubleIsNamedWithTheFileAndItsPlace) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("job_json_test_overflow_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << "{\n  \"material\": {\"young_modulus\": 1e999},\n  \"stages\": []\n}\n";
  try {
    jam::campaign::read_job_file(path.string());
    FAIL() << "1e999 was read";
  } catch (const JobSpecError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path.string() + ": line 2, column 33: the number 1e999"), std::string::npos)
        << what;
  }
  std::filesystem::remove(path);
}

TEST(JobJson, AFileNestedTooDeepIsRefusedWithItsLineNotACrash) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("job_json_test_deep_" + std::to_string(::getpid()) + ".json");
  // 100 000 levels: nlohmann's recursive parser would overflow the stack on them.
  std::ofstream(path) << "{\"stages\": [\n"
                      << std::string(100000, '[') << std::string(100000, ']') << "]}\n";
  try {
    jam::campaign::read_job_file(path.string());
    FAIL() << "a file nested 100 000 deep was read";
  } catch (const JobSpecError& e) {
    EXPECT_NE(std::string(e.what()).find(path.string() + ": line 2: arrays and objects nested "
                                                         "more than 256 deep"),
              std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}

TEST(JobJson, AFifoIsRefusedAtOnceNotOpened) {
  const auto path =
      std::filesystem::temp_directory_path() / ("job_json_test_fifo_" + std::to_string(::getpid()));
  std::filesystem::remove(path);
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  // Opening a FIFO with no writer would block for ever: refused before any open.
  try {
    jam::campaign::read_job_file(path.string());
    FAIL() << "a FIFO was read";
  } catch (const JobSpecError& e) {
    EXPECT_NE(std::string(e.what()).find("a FIFO, not a regular file"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove(path);
}
