#include "report/campaign_analysis.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "report/figures.hpp"
#include "report/report_files.hpp"
#include "tiny_store.hpp"

namespace jam::analysis {
namespace {

namespace fs = std::filesystem;

TEST(CampaignAnalysis, ReportHasEveryContractKey) {
  const fs::path folder = fs::temp_directory_path() / "campaign_analysis_test_full";
  const campaign::StoreReader store(make_tiny_store(folder));
  const CampaignAnalysis a = analyse_campaign(store);
  EXPECT_EQ(a.done, 5u);
  EXPECT_EQ(a.compressions.size(), 2u);  // the dense preparations are specimens, not tests
  EXPECT_EQ(a.critical_states.size(), 1u);
  EXPECT_EQ(a.specimens.size(), 2u);
  const nlohmann::json r = report_json(a);
  for (const char* key :
       {"phi_jm", "jamming", "critical_state_line", "critical_states", "csl_vs_loosest_jammed",
        "friction_angle_deg", "lade_duncan", "matsuoka_nakai", "mohr_coulomb"}) {
    EXPECT_TRUE(r.contains(key)) << key;
  }
  ASSERT_EQ(r["jamming"].size(), 2u);
  for (const auto& entry : r["jamming"]) {
    for (const char* key : {"phi_0", "phi_j", "p_0", "gamma_p", "z_j"}) {
      EXPECT_TRUE(entry.contains(key)) << key;
      EXPECT_TRUE(entry["z"].contains(key == std::string("phi_0") ? "phi_j" : key)) << key;
      EXPECT_TRUE(entry["z4"].contains(key == std::string("phi_0") ? "phi_j" : key)) << key;
    }
    // The first-threshold jamming density lies inside the compression.
    ASSERT_TRUE(entry["phi_j_threshold"].is_number());
    EXPECT_GT(entry["phi_j_threshold"].get<double>(), entry["phi_0"].get<double>() - 1e-12);
    EXPECT_LT(entry["phi_j_threshold"].get<double>(), 0.74);
  }
  ASSERT_EQ(r["critical_states"].size(), 1u);
  for (const char* key : {"phi", "p", "q", "principal_stresses", "b", "liquefied"}) {
    EXPECT_TRUE(r["critical_states"][0].contains(key)) << key;
  }
  EXPECT_EQ(r["critical_states"][0]["principal_stresses"].size(), 3u);
  for (const char* key : {"signed_mean_dphi", "signed_mean_dphi_error", "p_value", "compared",
                          "outside_line", "verdict", "line", "mean_abs_dphi", "max_abs_dphi"}) {
    EXPECT_TRUE(r["csl_vs_loosest_jammed"].contains(key)) << key;
  }
  // Every steady state is either compared or counted beyond the line.
  EXPECT_EQ(r["csl_vs_loosest_jammed"]["compared"].get<std::size_t>() +
                r["csl_vs_loosest_jammed"]["outside_line"].get<std::size_t>(),
            r["csl_vs_loosest_jammed"]["steady_states"].get<std::size_t>());
  EXPECT_TRUE(r["phi_jm_detail"].contains("minimal"));
  EXPECT_TRUE(r["lade_duncan"].contains("rms_radial_residual"));
  EXPECT_TRUE(r["matsuoka_nakai"].contains("rms_radial_residual"));
  EXPECT_TRUE(r["critical_state_line"].contains("form"));
  EXPECT_EQ(r["campaign"]["loading_frictions"], nlohmann::json::array({0.5}));
  // Both dense specimens reached their target pressure.
  EXPECT_TRUE(r["specimens_short_of_target"].empty()) << r["specimens_short_of_target"];

  std::vector<std::string> notes;
  const auto figures = write_figures(a, folder / "out", notes);
  write_report_files(a, folder / "out", figures);
  EXPECT_TRUE(fs::exists(folder / "out" / "report.json"));
  EXPECT_TRUE(fs::exists(folder / "out" / "report.md"));
  EXPECT_TRUE(fs::exists(folder / "out" / "tables" / "jamming.csv"));
  EXPECT_TRUE(fs::exists(folder / "out" / "figures" / "fig1.gp"));
  fs::remove_all(folder);
}

TEST(CampaignAnalysis, StoresOfOneStudyAreAnalysedTogether) {
  // The shear test in one store, the compression tests in another (sets renamed, so that the
  // second store's jobs are its own): together, the jobs of both.
  const fs::path folder = fs::temp_directory_path() / "campaign_analysis_test_merged";
  const campaign::StoreReader whole(make_tiny_store(folder / "whole"));
  const campaign::StoreReader renamed(
      make_tiny_store(folder / "renamed", {}, [](nlohmann::json& c) {
        c["name"] = "tiny-renamed";
        for (auto& set : c["sets"]) {
          set["name"] = set["name"].get<std::string>() + "_b";
          if (set.contains("from")) {
            set["from"]["set"] = set["from"]["set"].get<std::string>() + "_b";
          }
        }
      }));
  const CampaignAnalysis alone = analyse_campaign(whole);
  const CampaignAnalysis both = analyse_campaign(whole, {&renamed});
  EXPECT_EQ(both.done, 2 * alone.done);
  EXPECT_EQ(both.compressions.size(), 2 * alone.compressions.size());
  EXPECT_EQ(both.critical_states.size(), 2 * alone.critical_states.size());
  ASSERT_EQ(both.merged_store_paths.size(), 1u);
  EXPECT_EQ(both.merged_store_paths[0], renamed.path());
  EXPECT_EQ(both.campaign_name, alone.campaign_name);
  // The same jobs twice cannot be told apart in the tables: refused, naming the job.
  try {
    analyse_campaign(whole, {&whole});
    ADD_FAILURE() << "a store analysed with itself was accepted";
  } catch (const campaign::StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("is also a job of another store"), std::string::npos)
        << e.what();
  }
  fs::remove_all(folder);
}

TEST(CampaignAnalysis, ASpecimenThatNeverReachedItsTargetPressureIsNamedNotTakenForDense) {
  // A target of p' = 0.5 to 1 is out of reach: the loading ends at the phi = 0.72 limit, the
  // specimen is saved there, and the analysis says so for each (the shear jobs not run).
  const fs::path folder = fs::temp_directory_path() / "campaign_analysis_test_short";
  const campaign::StoreReader store(make_tiny_store(folder, {4}, [](nlohmann::json& c) {
    c["sets"][1]["parameters"]["target"]["log_uniform"] = {0.5, 1.0};
  }));
  const CampaignAnalysis a = analyse_campaign(store);
  ASSERT_EQ(a.specimens.size(), 2u);
  for (const auto& s : a.specimens) {
    EXPECT_NE(s.short_of_target.find("isotropic stages[4] ended at solid_fraction_limit before "
                                     "p' = "),
              std::string::npos)
        << s.short_of_target;
    EXPECT_GT(s.phi, 0.71);
  }
  const nlohmann::json r = report_json(a);
  ASSERT_EQ(r["specimens_short_of_target"].size(), 2u);
  EXPECT_NE(
      r["specimens_short_of_target"][0].get<std::string>().find("not the state its set asked for"),
      std::string::npos);
  fs::remove_all(folder);
}

TEST(CampaignAnalysis, AFrictionOtherThanThePapersIsNamedBesideIt) {
  // The compression and dense sets loaded at mu = 0.3 instead of 0.5 (the shear job not run).
  const fs::path folder = fs::temp_directory_path() / "campaign_analysis_test_friction";
  const campaign::StoreReader store(make_tiny_store(folder, {4}, [](nlohmann::json& c) {
    for (const int set : {0, 1}) {
      c["sets"][set]["stages"][2]["set_friction"]["friction"] = 0.3;
      c["sets"][set]["stages"][3]["relax"]["friction"] = 0.3;
    }
  }));
  const CampaignAnalysis a = analyse_campaign(store);
  EXPECT_EQ(a.loading_frictions, std::vector<double>{0.3});
  write_report_files(a, folder / "out", {});
  std::ifstream in(folder / "out" / "report.md");
  const std::string md(std::istreambuf_iterator<char>(in), {});
  EXPECT_NE(md.find("friction while loading μ = 0.3. The paper: about 14 000 grains at 1/s, μ = "
                    "0.5. **This campaign loads at another friction than the paper"),
            std::string::npos)
      << md.substr(0, 600);
  fs::remove_all(folder);
}

TEST(CampaignAnalysis, PartialStoreSaysWhatIsMissing) {
  const fs::path folder = fs::temp_directory_path() / "campaign_analysis_test_partial";
  const campaign::StoreReader store(make_tiny_store(folder, {1, 3, 4}));
  const CampaignAnalysis a = analyse_campaign(store);
  EXPECT_EQ(a.done, 2u);
  EXPECT_EQ(a.pending, 3u);
  EXPECT_TRUE(a.critical_states.empty());
  ASSERT_FALSE(a.missing.empty());
  EXPECT_NE(a.missing.front().find("3 of 5 jobs not run yet"), std::string::npos);
  const nlohmann::json r = report_json(a);
  EXPECT_TRUE(r["friction_angle_deg"].is_null());
  fs::remove_all(folder);
}

TEST(CampaignAnalysis, AStoreOfAnEarlierResultsVersionIsReadAsItRan) {
  const fs::path folder = fs::temp_directory_path() / "campaign_analysis_test_version_1";
  const campaign::StoreReader store(make_tiny_store(folder, {2, 3, 4}, {}, 1));
  EXPECT_EQ(store.results_version(), 1);
  const CampaignAnalysis a = analyse_campaign(store);  // its jobs and hashes are version 1's
  EXPECT_EQ(a.done, 2u);
  ASSERT_EQ(a.compressions.size(), 2u);
  // Version 1 ran at 0.2 of the pair's limit: a compression's gas at 2.8e-8 s, not 5.6e-8 s.
  const auto rows = store.rows(store.jobs()[0]);
  double largest_step = 0.0;
  for (std::size_t k = 1; k < rows.size(); ++k) {
    if (rows[k].step > rows[k - 1].step) {
      largest_step =
          std::max(largest_step, (rows[k].time - rows[k - 1].time) /
                                     static_cast<double>(rows[k].step - rows[k - 1].step));
    }
  }
  EXPECT_GT(largest_step, 2.5e-8);
  EXPECT_LT(largest_step, 3.0e-8);
  fs::remove_all(folder);
}

TEST(CampaignAnalysis, BadStoresGiveClearErrors) {
  const fs::path folder = fs::temp_directory_path() / "campaign_analysis_test_bad";
  fs::create_directories(folder);
  std::ofstream(folder / "notes.h5") << "not a store\n";
  const auto message = [](const std::string& path) {
    try {
      const campaign::StoreReader store(path);
      analyse_campaign(store);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message((folder / "missing.h5").string()).find("no such store"), std::string::npos);
  EXPECT_NE(message((folder / "notes.h5").string()).find("not an HDF5 file"), std::string::npos);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace jam::analysis
