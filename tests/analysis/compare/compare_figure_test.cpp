// The figure's data: three blocks per answer whatever is missing, the Pareto front by cost with
// the reference at the panel's foot.

#include "compare/compare_figure.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "synthetic_analysis.hpp"

namespace jam::analysis {
namespace {

namespace fs = std::filesystem;

AnalysedStore store(const std::string& name, double phi_j, double seconds) {
  AnalysedStore s;
  s.analysis.store_path = name + ".h5";
  s.analysis.campaign_name = name;
  s.analysis.compressions = {compression("compression", 0, phi_j, true, 0.52)};
  s.cost_by_set["compression"].core_seconds = s.cost_by_set["compression"].worker_seconds = seconds;
  return s;
}

// The data blocks of a gnuplot file: runs of rows separated by two blank lines, comments left out.
std::vector<std::vector<std::string>> blocks(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> out(1);
  int blank = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) {
      if (++blank == 2) {
        out.emplace_back();
      }
      continue;
    }
    blank = 0;
    if (line[0] != '#') {
      out.back().push_back(line);
    }
  }
  while (!out.empty() && out.back().empty()) {
    out.pop_back();
  }
  return out;
}

TEST(CompareFigure, ThreeBlocksPerAnswerAndTheFrontByCost) {
  const Comparison c = compare_stores(
      {store("laptop", 0.5800, 100.0), store("laptop-time_step-0.4", 0.5820, 50.0),
       store("laptop-time_step-0.8", 0.5900, 25.0), store("laptop-relax_cap-1e5", 0.5850, 60.0)},
      std::nullopt);
  const fs::path folder = fs::temp_directory_path() / "compare_figure_test";
  fs::remove_all(folder);
  std::vector<std::string> notes;
  write_comparison_figure(c, folder, notes);
  const auto data = blocks(folder / "figures" / "compare.dat");
  ASSERT_EQ(data.size(), 3 * c.stores.front().answers.size());
  for (const auto& block : data) {
    EXPECT_FALSE(block.empty());  // an empty block would shift every later index
  }
  // φ_j at 0.5233 is the third answer: its candidates, front and reference.
  const auto& points = data[6];
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0].substr(0, 3), "50 ");
  EXPECT_NE(points[0].find("\"time_step-0.4\""), std::string::npos);
  // The front: 0.8 (25 s, 0.010), 0.4 (50 s, 0.002), the reference (100 s, at the foot);
  // relax_cap (60 s, 0.005) is beaten by 0.4.
  const auto& front = data[7];
  ASSERT_EQ(front.size(), 3u);
  EXPECT_EQ(front[0].substr(0, 3), "25 ");
  EXPECT_EQ(front[1].substr(0, 3), "50 ");
  EXPECT_EQ(front[2].substr(0, 4), "100 ");
  EXPECT_NE(data[5][0].find("\"laptop (reference)\""), std::string::npos);
  // φ_jm has no value anywhere: one row of missing values per block.
  EXPECT_EQ(data[0], std::vector<std::string>{"? ? ? ? ? ?"});
  std::ifstream script(folder / "figures" / "compare.gp");
  std::stringstream text;
  text << script.rdbuf();
  EXPECT_NE(text.str().find("set multiplot layout 5,3"), std::string::npos);  // 13 answers
  EXPECT_NE(text.str().find("no value in the reference"), std::string::npos);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace jam::analysis
