// The output folder's manifest: jamanalyze removes only what it wrote and is still as written,
// never follows a link out of --out, and refuses a folder that is not its own to write into.

#include "report/output_manifest.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <thread>

namespace jam::analysis {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

std::string read(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool contains(const std::vector<std::string>& list, const std::string& prefix) {
  return std::any_of(list.begin(), list.end(),
                     [&](const std::string& x) { return x.starts_with(prefix); });
}

// A fresh folder under the temporary directory.
fs::path fresh(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("output_manifest_test_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(OutputManifest, OnlyItsOwnPlacesAreOutputLocations) {
  EXPECT_TRUE(is_output_location("report.json"));
  EXPECT_TRUE(is_output_location("figures/data/fig6.dat"));
  EXPECT_TRUE(is_output_location("specimens/dense.0.dense.vtu"));
  EXPECT_FALSE(is_output_location("quick.h5"));
  EXPECT_FALSE(is_output_location("quick.h5.jobs/status.json"));
  EXPECT_FALSE(is_output_location("figures/../quick.h5"));
  EXPECT_FALSE(is_output_location("/etc/passwd"));
  EXPECT_FALSE(is_output_location(""));
}

// The next analysis into out, as jamanalyze runs it: reads the manifest, writes (rewrite), then
// removes the earlier files it did not write again and lists its own.
std::vector<std::string> analyse_again(const fs::path& out, EarlierOutput& earlier,
                                       const std::function<void()>& rewrite = {}) {
  // A later analysis starts on a later tick of the filesystem's clock (coarse: a few ms) than
  // the files of the one before; in a test they follow each other at once.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const auto listed = read_output_manifest(out);
  const auto since = open_output_manifest(out, listed);
  if (rewrite) {
    rewrite();
  }
  earlier = earlier_output(out, listed);
  const auto removed = remove_earlier_output(out, earlier);
  write_output_manifest(out, since);
  return removed;
}

TEST(OutputManifest, RemovesWhatItWroteAndLeavesWhatChangedOrIsNotItsOwn) {
  const fs::path out = fresh("remove");
  const auto since = open_output_manifest(out, {});
  write(out / "report.md", "report\n");
  write(out / "figures" / "fig1.png", "png\n");
  write(out / "tables" / "jamming.csv", "csv\n");
  write(out / "store.h5", "a campaign's store written meanwhile\n");  // not an output place
  write_output_manifest(out, since);
  const std::string manifest = read(out / manifest_name);
  EXPECT_NE(manifest.find(" report.md\n"), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find("store.h5"), std::string::npos) << manifest;
  // Afterwards a user edits a table and adds a file of their own beside the figures.
  write(out / "tables" / "jamming.csv", "edited by hand\n");
  write(out / "figures" / "mine.png", "mine\n");
  EarlierOutput earlier;
  const auto removed = analyse_again(out, earlier);
  EXPECT_EQ(removed.size(), 2u);
  EXPECT_FALSE(fs::exists(out / "report.md"));
  EXPECT_FALSE(fs::exists(out / "figures" / "fig1.png"));
  EXPECT_EQ(read(out / "tables" / "jamming.csv"), "edited by hand\n");
  EXPECT_TRUE(contains(earlier.left, "tables/jamming.csv (changed since"));
  EXPECT_EQ(read(out / "figures" / "mine.png"), "mine\n");
  EXPECT_TRUE(fs::exists(out / "store.h5"));
  fs::remove_all(out);
}

TEST(OutputManifest, WhatTheNextAnalysisWritesAgainIsItsOwnAndTheRestIsRemovedOnlyAfter) {
  const fs::path out = fresh("again");
  const auto since = open_output_manifest(out, {});
  write(out / "report.md", "first\n");
  write(out / "figures" / "fig5.png", "a figure of a set no longer there\n");
  write_output_manifest(out, since);
  // The next analysis rewrites the report; while it writes, the earlier figure is still there.
  EarlierOutput earlier;
  const auto removed = analyse_again(out, earlier, [&] {
    EXPECT_TRUE(fs::exists(out / "figures" / "fig5.png"));
    write(out / "report.md", "second\n");
  });
  EXPECT_EQ(removed, std::vector<std::string>{"figures/fig5.png"});
  EXPECT_TRUE(earlier.left.empty()) << earlier.left.front();  // not "changed since"
  EXPECT_EQ(read(out / "report.md"), "second\n");
  const std::string manifest = read(out / manifest_name);
  EXPECT_NE(manifest.find(" report.md\n"), std::string::npos) << manifest;
  EXPECT_EQ(manifest.find("fig5.png"), std::string::npos) << manifest;
  fs::remove_all(out);
}

TEST(OutputManifest, AnAnalysisThatFailsHalfWayRemovesNothingAndKeepsTheEarlierFilesListed) {
  // As on a full disk: the report is replaced, then writing stops. The earlier tables stay, and
  // the manifest lists them beside the new report, so that a later analysis still removes them.
  const fs::path out = fresh("failed");
  const auto first = open_output_manifest(out, {});
  write(out / "report.md", "first\n");
  write(out / "tables" / "jamming.csv", "csv\n");
  write_output_manifest(out, first);
  const auto listed = read_output_manifest(out);
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_TRUE(listed[0].verified);
  const auto since = open_output_manifest(out, listed);
  EXPECT_EQ(read_output_manifest(out).size(), 2u);  // still listed while the analysis writes
  write(out / "report.md", "second, then the disk filled\n");
  write_output_manifest(out, since, earlier_output(out, listed).unchanged);
  EXPECT_EQ(read(out / "tables" / "jamming.csv"), "csv\n");
  const std::string manifest = read(out / manifest_name);
  EXPECT_NE(manifest.find(" report.md\n"), std::string::npos) << manifest;
  EXPECT_NE(manifest.find(" tables/jamming.csv\n"), std::string::npos) << manifest;
  // The next analysis, complete, removes the table it does not write.
  EarlierOutput earlier;
  EXPECT_EQ(analyse_again(out, earlier, [&] { write(out / "report.md", "third\n"); }),
            std::vector<std::string>{"tables/jamming.csv"});
  EXPECT_TRUE(earlier.left.empty());
  fs::remove_all(out);
}

TEST(OutputManifest, ACampaignFileWithAFutureTimeIsNeverListed) {
  const fs::path out = fresh("future");
  write(out / "s.h5", "store\n");
  fs::last_write_time(out / "s.h5", fs::file_time_type::clock::now() + std::chrono::hours(1));
  const auto since = open_output_manifest(out, {});
  write_output_manifest(out, since);
  EXPECT_EQ(read(out / manifest_name).find("s.h5"), std::string::npos);
  EarlierOutput earlier;
  analyse_again(out, earlier);
  EXPECT_TRUE(fs::exists(out / "s.h5"));
  fs::remove_all(out);
}

TEST(OutputManifest, NeverFollowsALinkOutOfTheFolder) {
  const fs::path out = fresh("link");
  const fs::path outside = fresh("link_outside");
  write(outside / "fig1.png", "outside\n");
  fs::create_directory_symlink(outside, out / "figures");
  const auto since = open_output_manifest(out, {});
  write(outside / "fig2.png", "outside, written meanwhile\n");
  write_output_manifest(out, since);
  EXPECT_EQ(read(out / manifest_name).find("fig2.png"), std::string::npos);
  // A manifest (of an older jamanalyze, without checksums) that names a file through the link.
  write(out / manifest_name, "figures/fig1.png\n");
  EarlierOutput earlier;
  EXPECT_TRUE(analyse_again(out, earlier).empty());
  EXPECT_TRUE(contains(earlier.left, "figures/fig1.png (not a place jamanalyze writes to)"));
  EXPECT_EQ(read(outside / "fig1.png"), "outside\n");
  fs::remove_all(out);
  fs::remove_all(outside);
}

TEST(OutputManifest, RefusesAFileTheRootAndAFolderHoldingACampaign) {
  const fs::path base = fresh("refuse");
  const auto refused = [](const fs::path& folder, const std::string& why) {
    try {
      prepare_output_folder(folder);
      ADD_FAILURE() << folder << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  write(base / "a-file", "text\n");
  refused(base / "a-file", "names a file, not a folder");
  refused("/", "names the root folder");
  write(base / "store" / "quick.h5", std::string("\x89HDF\r\n\x1a\n", 8) + "rest");
  refused(base / "store", "holds a campaign's files (quick.h5)");
  write(base / "lock" / "quick.h5.lock", "");
  refused(base / "lock", "quick.h5.lock");
  fs::create_directories(base / "jobs" / "quick.h5.jobs");
  refused(base / "jobs", "quick.h5.jobs");
  // Inside a store's job folder, which the campaign removes when it completes.
  write(base / "running" / "quick.h5", std::string("\x89HDF\r\n\x1a\n", 8) + "rest");
  fs::create_directories(base / "running" / "quick.h5.jobs");
  refused(base / "running" / "quick.h5.jobs" / "analysis", "the job folder of the store");
  fs::create_directories(base / "plain.jobs");  // a folder so named, with no store beside it
  EXPECT_NO_THROW(prepare_output_folder(base / "plain.jobs" / "analysis"));
  // A folder of its own, missing or holding other files, is made ready.
  prepare_output_folder(base / "new" / "analysis");
  EXPECT_TRUE(fs::is_directory(base / "new" / "analysis"));
  write(base / "mixed" / "notes.txt", "a user's notes\n");
  EXPECT_NO_THROW(prepare_output_folder(base / "mixed"));
  fs::remove_all(base);
}

}  // namespace
}  // namespace jam::analysis
