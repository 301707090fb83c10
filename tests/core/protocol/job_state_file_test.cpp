#include "protocol/job_state_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include "io/field_file.hpp"

namespace jam::core {
namespace {

std::string scratch(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          (name + "." + std::to_string(getpid()) + ".jobstate"))
      .string();
}

// A job state as files were written before the row columns had one name everywhere and before
// outcomes were enumerations: stress_0..5, pressure, deviatoric, coordination and
// non_rattler_coordination, and an insertion's outcome "inserted 12 grains".
// row_format > 0 writes result/row_format (absent from the files of that time).
void write_file_of_the_former_names(const std::string& path,
                                    const std::string& outcome = "inserted 12 grains",
                                    std::int64_t row_format = 0) {
  FieldFileWriter w;
  bool no = false, yes = true;
  std::int64_t stage = 2, steps_in_stage = 40, phase = 0, uphill = 3, rows = 2, one = 1, none = 0;
  std::int64_t steps = 123;
  double side = 0.0, mixing = 0.1, limit = 0.3, last_time = 2e-6;
  Eigen::Vector3d strain(1e-3, 2e-3, 3e-3);
  std::vector<double> empty;
  w("job/has_simulation", no);
  w("progress/stage", stage);
  w("progress/steps_in_stage", steps_in_stage);
  w("progress/started", yes);
  w("progress/phase", phase);
  w("progress/pressure_side", side);
  w("progress/capped", no);
  w("progress/fire_mixing", mixing);
  w("progress/fire_uphill_free", uphill);
  w("progress/restore_overlap_limit", limit);
  w("progress/start_strain", strain);
  w("progress/last_row_strain", strain);
  w("progress/last_row_time", last_time);
  w("progress/sample_strain", empty);
  w("progress/sample_pressure", empty);
  w("progress/sample_deviatoric", empty);
  w("result/finished", no);
  w("result/steps", steps);
  w("result/row_count", rows);
  if (row_format > 0) {
    w("result/row_format", row_format);
  }
  std::vector<std::int64_t> step = {0, 10}, stages = {1, 1};
  w("rows/step", step);
  w("rows/stage", stages);
  const std::vector<std::string> columns = {"time",
                                            "strain_1",
                                            "strain_2",
                                            "strain_3",
                                            "solid_fraction",
                                            "stress_0",
                                            "stress_1",
                                            "stress_2",
                                            "stress_3",
                                            "stress_4",
                                            "stress_5",
                                            "pressure",
                                            "deviatoric",
                                            "coordination",
                                            "non_rattler_coordination",
                                            "rattler_fraction",
                                            "kinetic_energy",
                                            "unbalanced_force_ratio",
                                            "friction"};
  for (std::size_t c = 0; c < columns.size(); ++c) {
    std::vector<double> values = {static_cast<double>(c), 100.0 + static_cast<double>(c)};
    w("rows/" + columns[c], values);
  }
  w("result/outcome_count", one);
  std::string insert = "insert", inserted = outcome;
  w("outcomes/0/stage", insert);
  w("outcomes/0/outcome", inserted);
  w("outcomes/0/steps", none);
  w("result/specimen_count", none);
  w.write(path);
}

TEST(JobStateFile, AFileOfTheFormerColumnAndOutcomeNamesStillReads) {
  const std::string path = scratch("former-names");
  write_file_of_the_former_names(path);
  const JobState state = read_job_state_file(path);
  std::filesystem::remove(path);
  EXPECT_FALSE(state.simulation.has_value());
  EXPECT_EQ(state.progress.stage, 2);
  EXPECT_EQ(state.progress.steps_in_stage, 40);
  EXPECT_EQ(state.progress.relax.fire_uphill_free, 3);
  EXPECT_FALSE(state.progress.relax.capped);
  ASSERT_EQ(state.result.rows.size(), 2u);
  const Row& r = state.result.rows[1];
  EXPECT_EQ(r.step, 10);
  EXPECT_EQ(r.stage, 1);
  // The former file lists the real columns in the schema's order: column c holds 100 + c.
  double expected = 100.0;
  // It is of row format 1: the columns added since read as NaN (not recorded).
  visit_row_columns([&](const RowColumn& c, auto field) {
    if constexpr (std::is_same_v<std::remove_cvref_t<decltype(field(r))>, double>) {
      if (column_in_format(c, 1)) {
        EXPECT_EQ(field(r), expected) << c.name;
        expected += 1.0;
      } else {
        EXPECT_TRUE(std::isnan(field(r))) << c.name;
      }
    }
  });
  EXPECT_EQ(expected, 119.0);
  EXPECT_TRUE(std::isnan(state.result.rows[0].fabric_anisotropy));
  ASSERT_EQ(state.result.outcomes.size(), 1u);
  EXPECT_EQ(state.result.outcomes[0].stage, StageKind::insert);
  EXPECT_EQ(state.result.outcomes[0].outcome, Outcome::inserted);
}

TEST(JobStateFile, WritesTheRowsUnderTheirOneNameAndReadsThemBack) {
  JobState state;
  Row row;
  row.step = 7;
  row.pressure = 0.25;
  row.stress[3] = -0.5;
  row.stage = 3;
  state.result.rows = {row};
  state.result.outcomes = {{StageKind::shear, Outcome::stationary, 99}};
  state.progress.shear.sample_strain = {0.1, 0.2};
  const std::string path = scratch("one-name");
  write_job_state_file(path, state);
  FieldFileReader file(path);
  EXPECT_TRUE(file.has("rows/p"));
  EXPECT_TRUE(file.has("rows/stress_xy"));
  EXPECT_FALSE(file.has("rows/pressure"));
  EXPECT_TRUE(file.has("rows/fabric_anisotropy"));
  EXPECT_TRUE(file.has("result/row_format"));
  const JobState back = read_job_state_file(path);
  std::filesystem::remove(path);
  ASSERT_EQ(back.result.rows.size(), 1u);
  EXPECT_EQ(back.result.rows[0].fabric_anisotropy, 0.0);
  EXPECT_EQ(back.result.rows[0].step, 7);
  EXPECT_EQ(back.result.rows[0].pressure, 0.25);
  EXPECT_EQ(back.result.rows[0].stress[3], -0.5);
  EXPECT_EQ(back.result.rows[0].stage, 3);
  EXPECT_EQ(back.result.outcomes[0].stage, StageKind::shear);
  EXPECT_EQ(back.result.outcomes[0].outcome, Outcome::stationary);
  EXPECT_EQ(back.result.outcomes[0].steps, 99);
  EXPECT_EQ(back.progress.shear.sample_strain, state.progress.shear.sample_strain);
}

TEST(JobStateFile, AFileOfTheCurrentRowFormatMissingAColumnIsAnError) {
  // Only a file of an earlier row format may lack a column: this one says it is of format 2.
  const std::string path = scratch("missing-column");
  write_file_of_the_former_names(path, "inserted 12 grains", 2);
  try {
    read_job_state_file(path);
    ADD_FAILURE() << "read a file of row format 2 without fabric_anisotropy";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fabric_anisotropy"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(JobStateFile, AnOutcomeThisBuildDoesNotKnowIsAnErrorNamingTheFileAndTheField) {
  const std::string path = scratch("unknown-outcome");
  write_file_of_the_former_names(path, "glassy");
  try {
    read_job_state_file(path);
    ADD_FAILURE() << "read a file with an unknown outcome";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": outcomes/0/"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("glassy"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace jam::core
