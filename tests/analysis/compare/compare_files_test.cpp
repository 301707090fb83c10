// End to end: the tiny campaign and its variant with twice the time step, each run into a
// store, compared; compare.csv's rows against the analyses, the reference's errors 0.

#include "compare/compare_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "compare/compare_figure.hpp"
#include "report/output_manifest.hpp"
#include "tiny_store.hpp"

namespace jam::analysis {
namespace {

namespace fs = std::filesystem;

std::vector<std::map<std::string, std::string>> read_csv(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string field; std::getline(names, field, ',');) {
    header.push_back(field);
  }
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream fields(line);
    std::string field;
    for (const auto& name : header) {
      std::getline(fields, field, ',');
      row[name] = fields ? field : "";
      field.clear();
    }
    rows.push_back(row);
  }
  return rows;
}

double number(const std::string& text) {
  return text.empty() ? NAN : std::stod(text);
}

TEST(CompareFiles, TwoTinyStoresEndToEnd) {
  const fs::path folder = fs::temp_directory_path() / "compare_files_test";
  // The compressions recorded densely and taken to p' = 5e-3, so that Eq. 4 has a branch to fit,
  // at 0.2 of the pair's limit: at the default 0.4, compression 0's 194 grains end with Z = 5.1
  // but an empty 4-core (every grain a rattler, Z4 = 0), so it has no branch. Inserted at the
  // paper's two φ_0, so that each test stands for one of the paper's.
  const auto measured = [](nlohmann::json& c) {
    c["defaults"]["time_step"]["safety_factor"] = 0.2;
    auto& compression = c["sets"][0];
    compression["parameters"]["phi_0"] = {{"linear", {0.5233, 0.5762}}};
    compression["recording"]["strain_interval"] = 2e-4;
    compression["stages"][4]["isotropic"]["target_pressure"] = 5e-3;
  };
  const std::string reference_path = make_tiny_store(folder / "reference", {}, measured);
  // The variant of make_variants.py: a smaller time step; compression 1 is left pending.
  const std::string candidate_path = make_tiny_store(folder / "candidate", {1}, [&](auto& c) {
    measured(c);
    c["name"] = "tiny-time_step-0.15";
    c["defaults"]["time_step"]["safety_factor"] = 0.15;
  });
  const campaign::StoreReader reference_store(reference_path), candidate_store(candidate_path);
  const double throughput = 1e7;
  const std::vector<AnalysedStore> stores = {analyse_store(reference_store, throughput),
                                             analyse_store(candidate_store, throughput)};
  const Comparison comparison = compare_stores(stores, throughput);
  std::vector<std::string> notes;
  const fs::path out = folder / "out";
  prepare_output_folder(out);
  const auto figure = write_comparison_figure(comparison, out, notes);
  write_comparison_files(comparison, out, figure);

  const auto rows = read_csv(out / "compare.csv");
  ASSERT_EQ(rows.size(), 26u);  // 2 stores × 13 answers
  double particle_steps = 0.0;
  for (const auto& job : candidate_store.jobs()) {
    if (job.status == campaign::JobStatus::done) {
      particle_steps += static_cast<double>(job.grains) * static_cast<double>(job.steps);
    }
  }
  std::map<std::string, std::map<std::string, std::string>> reference_rows, candidate_rows;
  for (const auto& row : rows) {
    (row.at("store") == reference_path ? reference_rows : candidate_rows)[row.at("answer")] = row;
  }
  ASSERT_EQ(reference_rows.size(), 13u);
  ASSERT_EQ(candidate_rows.size(), 13u);
  for (const auto& [name, row] : reference_rows) {
    EXPECT_EQ(row.at("campaign"), "tiny");
    if (!row.at("value").empty()) {
      EXPECT_EQ(number(row.at("error")), 0.0) << name;
      EXPECT_EQ(number(row.at("error_stat")), 0.0) << name;
      EXPECT_EQ(row.at("significant"), "false") << name;
      // Nothing errs less than 0; only a candidate of error exactly 0 that costs less (a partial
      // store) beats the reference.
      const auto& other = candidate_rows.at(name);
      const bool beaten = !other.at("error").empty() && number(other.at("error")) == 0.0 &&
                          number(other.at("core_seconds")) < number(row.at("core_seconds"));
      EXPECT_EQ(row.at("pareto"), beaten ? "false" : "true") << name;
    }
  }
  for (const auto& [name, row] : candidate_rows) {
    EXPECT_EQ(row.at("campaign"), "tiny-time_step-0.15");
    EXPECT_DOUBLE_EQ(number(row.at("particle_steps")), particle_steps);
    EXPECT_DOUBLE_EQ(number(row.at("core_seconds")), particle_steps / throughput);
    if (!name.starts_with("paired_") && !row.at("error").empty()) {
      EXPECT_NEAR(number(row.at("error")),
                  number(row.at("value")) - number(row.at("reference_value")), 1e-15)
          << name;
    }
  }
  // φ_j at 0.5233: the test at φ_0 = 0.5233 in both, its Eq. 4 fit.
  const CompressionTest* reference_test_0 = reference_test(stores[0].analysis, 0.5233);
  const CompressionTest* candidate_test_0 = reference_test(stores[1].analysis, 0.5233);
  ASSERT_TRUE(reference_test_0 && candidate_test_0);
  ASSERT_TRUE(reference_test_0->fit_z4.converged) << reference_test_0->fit_z4.reason;
  EXPECT_DOUBLE_EQ(number(reference_rows["phi_j_0.5233"].at("value")),
                   reference_test_0->fit_z4.law.phi_j);
  if (candidate_test_0->fit_z4.converged) {
    EXPECT_DOUBLE_EQ(number(candidate_rows["phi_j_0.5233"].at("error")),
                     candidate_test_0->fit_z4.law.phi_j - reference_test_0->fit_z4.law.phi_j);
    // Paired φ_j: only compression 0 is done in both.
    EXPECT_EQ(candidate_rows["paired_phi_j"].at("pairs"), "1");
    EXPECT_DOUBLE_EQ(number(candidate_rows["paired_phi_j"].at("value")),
                     candidate_test_0->fit_z4.law.phi_j - reference_test_0->fit_z4.law.phi_j);
  } else {  // a fit that did not converge has no value, so no error and no pair
    EXPECT_EQ(candidate_rows["phi_j_0.5233"].at("error"), "");
    EXPECT_TRUE(candidate_rows["paired_phi_j"].at("pairs") == "0" ||
                candidate_rows["paired_phi_j"].at("pairs").empty());
  }
  std::size_t converged = 0;
  for (const auto& t : stores[0].analysis.compressions) {
    converged += t.fit_z4.converged;
  }
  EXPECT_EQ(reference_rows["paired_phi_j"].at("pairs"), std::to_string(converged));
  // φ_j at 0.5762: the candidate, without compression 1, has no test within 0.01 of that φ_0:
  // no value, so no error.
  EXPECT_EQ(candidate_rows["phi_j_0.5762"].at("value"), "");
  EXPECT_EQ(candidate_rows["phi_j_0.5762"].at("error"), "");
  EXPECT_EQ(candidate_rows["phi_j_0.5762"].at("pareto"), "false");
  EXPECT_EQ(number(candidate_rows["liquefied_fraction"].at("reference_value")),
            number(reference_rows["liquefied_fraction"].at("value")));

  const nlohmann::json json = nlohmann::json::parse(std::ifstream(out / "compare.json"));
  EXPECT_EQ(json["throughput_particle_steps_per_second"], throughput);
  EXPECT_EQ(json["stores"][1]["label"], "time_step-0.15");
  EXPECT_DOUBLE_EQ(json["stores"][1]["cost"]["particle_steps"].get<double>(), particle_steps);
  std::ifstream md(out / "compare.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Reference: `tiny`"), std::string::npos);
  EXPECT_NE(text.find("| time_step-0.15 |"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "figures" / "compare.gp"));
  EXPECT_TRUE(fs::exists(out / "figures" / "compare.dat"));
  fs::remove_all(folder);
}

}  // namespace
}  // namespace jam::analysis
