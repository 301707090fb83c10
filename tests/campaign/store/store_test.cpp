#include "store/store.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cell/periodic_cell.hpp"
#include "protocol/job_runner.hpp"
#include "store/store_reader.hpp"
#include "system/results_version.hpp"

namespace jam::campaign {
namespace {

namespace fs = std::filesystem;

class StoreTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plan_ = new CampaignPlan(read_campaign_file(JAM_TINY_CAMPAIGN));
    // Job 2 of the tiny campaign: a dense specimen, compressed and saved.
    core::JobRunner runner(plan_->jobs[2].job);
    runner.run_to_end();
    result_ = new core::JobResult(runner.result());
  }
  static void TearDownTestSuite() {
    delete plan_;
    delete result_;
  }
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("store_test_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    path_ = (folder_ / "tiny.h5").string();
  }
  void TearDown() override { fs::remove_all(folder_); }

  static CampaignPlan* plan_;
  static core::JobResult* result_;
  fs::path folder_;
  std::string path_;
};

CampaignPlan* StoreTest::plan_ = nullptr;
core::JobResult* StoreTest::result_ = nullptr;

TEST_F(StoreTest, DoneJobRoundTripsRowsAndSpecimenExactly) {
  {
    Store store(path_, *plan_);
    EXPECT_EQ(store.status(2), JobStatus::pending);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 1, 0.5, result_->steps, ""});
  }
  const StoreReader reader(path_);
  EXPECT_EQ(reader.campaign_name(), "tiny");
  EXPECT_EQ(reader.campaign_hash(), plan_->hash);
  EXPECT_EQ(reader.campaign()["name"], "tiny");
  ASSERT_EQ(reader.jobs().size(), plan_->jobs.size());
  const StoredJob& job = reader.jobs()[2];
  EXPECT_EQ(job.status, JobStatus::done);
  EXPECT_EQ(job.hash, plan_->jobs[2].hash);
  EXPECT_EQ(job.set, "dense");
  EXPECT_EQ(job.rank, 1);
  EXPECT_EQ(job.steps, result_->steps);
  EXPECT_EQ(job.parameters, plan_->jobs[2].parameters);
  EXPECT_EQ(reader.jobs()[0].status, JobStatus::pending);

  const auto rows = reader.rows(job);
  ASSERT_EQ(rows.size(), result_->rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k].step, result_->rows[k].step);
    EXPECT_EQ(rows[k].pressure, result_->rows[k].pressure);
    EXPECT_EQ(rows[k].stress, result_->rows[k].stress);
    EXPECT_EQ(rows[k].strain, result_->rows[k].strain);
    EXPECT_EQ(rows[k].non_rattler_coordination, result_->rows[k].non_rattler_coordination);
    EXPECT_EQ(rows[k].stage, result_->rows[k].stage);
  }
  ASSERT_EQ(reader.outcomes(job).size(), result_->outcomes.size());
  EXPECT_EQ(reader.outcomes(job).back().stage, core::StageKind::save);
  EXPECT_EQ(reader.specimen_names(job), std::vector<std::string>{"dense"});
  const core::State stored = reader.specimen(job, "dense");
  const core::State& saved = result_->specimens.front().state;
  EXPECT_EQ(stored.position, saved.position);
  EXPECT_EQ(stored.velocity, saved.velocity);
  EXPECT_EQ(stored.spin, saved.spin);
  EXPECT_EQ(stored.neighbors.tangential_spring, saved.neighbors.tangential_spring);
  EXPECT_EQ(stored.neighbors.partner, saved.neighbors.partner);
  EXPECT_EQ(stored.neighbors.image, saved.neighbors.image);
  EXPECT_EQ(stored.strain, saved.strain);
  EXPECT_EQ(stored.step, saved.step);
  EXPECT_EQ(stored.material.friction, saved.material.friction);
  EXPECT_EQ(reader.description(job), plan_->jobs[2].description);
}

TEST_F(StoreTest, ASpecimenNameOfAnyLengthReadsBackWholeAndTheStoreVerifies) {
  core::JobResult result = *result_;
  const std::string long_name(300, 'd');  // longer than any fixed buffer a reader might use
  result.specimens.front().name = long_name;
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], result, {JobStatus::done, 1, 0.5, result.steps, ""});
  }
  const StoreReader reader(path_);
  EXPECT_EQ(reader.specimen_names(reader.jobs()[2]), std::vector<std::string>{long_name});
  EXPECT_NO_THROW(reader.verify());
}

TEST_F(StoreTest, SpecimenIsAnH5mdParticlesGroup) {
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 0, 0.5, result_->steps, ""});
  }
  silence_hdf5_errors();
  const Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  EXPECT_TRUE(link_exists(file.get(), "/h5md/author"));
  EXPECT_TRUE(link_exists(file.get(), "/h5md/creator"));
  EXPECT_TRUE(link_exists(file.get(), "/h5md/modules/units"));
  const std::string particles = "/particles/dense.00000.dense";
  for (const char* element : {"position/value", "position/step", "position/time", "velocity/value",
                              "velocity/step", "box/edges/value", "spin", "radius", "mass", "id"}) {
    EXPECT_TRUE(link_exists(file.get(), particles + "/" + element)) << element;
  }
  const core::State& saved = result_->specimens.front().state;
  const auto n = static_cast<hsize_t>(saved.position.cols());
  // position/value: one frame [1][N][3] in nm, the centres wrapped into the cell.
  const Handle position(H5Dopen2(file.get(), (particles + "/position/value").c_str(), H5P_DEFAULT),
                        H5Dclose, "position");
  const Handle space(H5Dget_space(position.get()), H5Sclose, "space");
  hsize_t dims[3] = {};
  ASSERT_EQ(H5Sget_simple_extent_ndims(space.get()), 3);
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  EXPECT_EQ(dims[0], 1u);
  EXPECT_EQ(dims[1], n);
  EXPECT_EQ(dims[2], 3u);
  Eigen::Matrix3Xd value(3, saved.position.cols());
  read_dataset(file.get(), particles + "/position/value", H5T_NATIVE_DOUBLE, value.data());
  const core::PeriodicCell cell(saved.reference_lengths, saved.strain);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(value(a, 0), cell.wrap(saved.position(a, 0), a) * 1e9);
  }
  double edges[9] = {};
  read_dataset(file.get(), particles + "/box/edges/value", H5T_NATIVE_DOUBLE, edges);
  EXPECT_EQ(edges[0], cell.lengths()[0] * 1e9);
  EXPECT_EQ(edges[4], cell.lengths()[1] * 1e9);
  EXPECT_EQ(edges[8], cell.lengths()[2] * 1e9);
  EXPECT_EQ(edges[1], 0.0);
  const Handle box = open_group(file.get(), particles + "/box", false);
  EXPECT_EQ(read_integer_attribute(box.get(), "dimension"), 3);
  // The unit is a variable-length string (h5py reads it as str, which MDAnalysis needs).
  const Handle unit(H5Aopen(position.get(), "unit", H5P_DEFAULT), H5Aclose, "unit");
  const Handle type(H5Aget_type(unit.get()), H5Tclose, "unit type");
  EXPECT_GT(H5Tis_variable_str(type.get()), 0);
  char* text = nullptr;
  const Handle memory(H5Tcopy(H5T_C_S1), H5Tclose, "string");
  H5Tset_size(memory.get(), H5T_VARIABLE);
  H5Tset_cset(memory.get(), H5T_CSET_UTF8);
  ASSERT_GE(H5Aread(unit.get(), memory.get(), &text), 0);
  EXPECT_STREQ(text, "nm");
  H5free_memory(text);
}

TEST_F(StoreTest, ReopenedStoreKnowsFinishedAndFailedJobs) {
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 0, 0.5, result_->steps, ""});
    store.write_failed(plan_->jobs[0], {JobStatus::failed, 1, 0.1, 42, "blow-up at step 42"});
  }
  const Store again(path_, *plan_);
  EXPECT_EQ(again.status(2), JobStatus::done);
  EXPECT_EQ(again.status(0), JobStatus::failed);
  EXPECT_EQ(again.failure(0), "blow-up at step 42");
  EXPECT_EQ(again.status(1), JobStatus::pending);
  const StoreReader reader(path_);
  EXPECT_EQ(reader.jobs()[0].failure, "blow-up at step 42");
  EXPECT_THROW(reader.rows(reader.jobs()[0]), StoreError);  // no numbers of a failed job
}

TEST_F(StoreTest, AnotherCampaignsStoreIsRefusedAndLeftAlone) {
  { Store store(path_, *plan_); }
  const auto size = fs::file_size(path_);
  nlohmann::json other = nlohmann::json::parse(plan_->canonical);
  other["seed"] = 99;
  const CampaignPlan other_plan = plan_campaign(other, "other.json");
  try {
    Store store(path_, other_plan);
    FAIL() << "a store of another campaign was opened";
  } catch (const StoreMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("holds campaign 'tiny'"), std::string::npos);
  }
  EXPECT_EQ(fs::file_size(path_), size);
}

TEST_F(StoreTest, AStoreOfAnotherResultsVersionIsRefusedWithTheReason) {
  { Store store(path_, *plan_); }
  {
    // What a store made before core::results_version 2 looks like to this one: the same
    // campaign file, hashed without the engine's version, and no results_version attribute.
    silence_hdf5_errors();
    const Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open");
    write_attribute(file.get(), "campaign_hash", campaign_hash(plan_->canonical, 1));
    ASSERT_GE(H5Adelete(file.get(), "results_version"), 0);
  }
  const auto size = fs::file_size(path_);
  try {
    Store store(path_, *plan_);
    FAIL() << "a store of another results version was opened";
  } catch (const StoreMismatch& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("results are version 1; this one gives version " +
                        std::to_string(core::results_version)),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("left as it is"), std::string::npos) << what;
  }
  // Interrupted by the engine of version 1: refused without being opened, with the reason.
  std::ofstream(write_marker(path_)) << campaign_hash(plan_->canonical, 1) << "\n";
  try {
    Store store(path_, *plan_);
    FAIL() << "an interrupted store of another results version was opened";
  } catch (const StoreMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("by a jamcampaign of results version 1, was interrupted"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(fs::file_size(path_), size);
  // Another campaign's store of version 1 is another campaign's, whatever its version.
  fs::remove(write_marker(path_));
  nlohmann::json other = nlohmann::json::parse(plan_->canonical);
  other["seed"] = 99;
  try {
    Store store(path_, plan_campaign(other, "other.json"));
    FAIL() << "another campaign's store was opened";
  } catch (const StoreMismatch& e) {
    EXPECT_NE(std::string(e.what()).find("holds campaign 'tiny'"), std::string::npos) << e.what();
  }
}

TEST_F(StoreTest, TheStoreRecordsItsResultsVersion) {
  { Store store(path_, *plan_); }
  silence_hdf5_errors();
  const Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  EXPECT_EQ(read_integer_attribute(file.get(), "results_version"), core::results_version);
}

TEST_F(StoreTest, BadFilesGiveClearErrors) {
  try {
    StoreReader reader((folder_ / "missing.h5").string());
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("no such store"), std::string::npos);
  }
  std::ofstream(folder_ / "text.h5") << "not hdf5\n";
  try {
    StoreReader reader((folder_ / "text.h5").string());
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("not an HDF5 file"), std::string::npos);
  }
  {
    const Handle file(
        H5Fcreate((folder_ / "plain.h5").c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
        H5Fclose, "create");
  }
  try {
    StoreReader reader((folder_ / "plain.h5").string());
    FAIL();
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("not a jamcampaign store"), std::string::npos);
  }
}

TEST_F(StoreTest, TruncatedStoreIsReportedDamaged) {
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 0, 0.5, result_->steps, ""});
  }
  fs::resize_file(path_, fs::file_size(path_) / 3);
  EXPECT_THROW(Store(path_, *plan_), StoreDamaged);
}

TEST_F(StoreTest, InterruptedWriteIsReportedDamagedWithoutOpeningTheFile) {
  { Store store(path_, *plan_); }
  EXPECT_FALSE(fs::exists(write_marker(path_)));  // no write under way
  std::ofstream(write_marker(path_)) << plan_->hash << "\n";
  EXPECT_THROW(Store(path_, *plan_), StoreDamaged);
  // A marker of another campaign's write does not make this one's store damaged.
  std::ofstream(write_marker(path_)) << "0123456789abcdef\n";
  EXPECT_NO_THROW(Store(path_, *plan_));
}

TEST_F(StoreTest, TextsTooLargeForAnAttributeAreStoredAndReadBack) {
  // A 100 kB set description and a job of 4000 stages: its JSON and its outcomes are each far
  // beyond the 64 KiB an object header holds.
  nlohmann::json stages = nlohmann::json::array();
  stages.push_back({{"insert", {{"solid_fraction", 0.3}, {"side", 4e-4}}}});
  for (int k = 0; k < 4000; ++k) {
    stages.push_back({{"set_friction", {{"friction", 0.5}}}});
  }
  const nlohmann::json campaign = {{"name", "large"},
                                   {"sets",
                                    {{{"name", "long"},
                                      {"description", std::string(100'000, 'd')},
                                      {"count", 1},
                                      {"stages", stages}}}}};
  const CampaignPlan plan = plan_campaign(campaign, "large.json");
  core::JobRunner runner(plan.jobs[0].job);
  runner.run_to_end();
  ASSERT_EQ(runner.result().outcomes.size(), 4001u);
  {
    Store store(path_, plan);
    store.write_done(plan.jobs[0], runner.result(), {JobStatus::done, 0, 0.1, 0, ""});
  }
  const Store again(path_, plan);
  EXPECT_EQ(again.status(0), JobStatus::done);
  const StoreReader reader(path_);
  EXPECT_EQ(reader.description(reader.jobs()[0]), plan.jobs[0].description);
  EXPECT_EQ(reader.outcomes(reader.jobs()[0]).size(), 4001u);
  const Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  const Handle set = open_group(file.get(), "/sets/long", false);
  EXPECT_EQ(read_text(set.get(), "description"), std::string(100'000, 'd'));
}

TEST_F(StoreTest, AFlippedBitInARowDatasetIsAnErrorOnRead) {
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 0, 0.5, result_->steps, ""});
  }
  haddr_t address = HADDR_UNDEF;
  {
    const Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
    const Handle p(H5Dopen2(file.get(), "/sets/dense/00000/rows/p", H5P_DEFAULT), H5Dclose, "p");
    const Handle space(H5Dget_space(p.get()), H5Sclose, "space");
    hsize_t offset[1] = {0}, size = 0;
    unsigned filters = 0;
    ASSERT_GE(H5Dget_chunk_info(p.get(), space.get(), 0, offset, &filters, &address, &size), 0);
    ASSERT_GT(size, 16u);
  }
  {
    std::fstream file(path_, std::ios::in | std::ios::out | std::ios::binary);
    file.seekg(static_cast<std::streamoff>(address + 10));
    char byte = 0;
    file.get(byte);
    file.seekp(static_cast<std::streamoff>(address + 10));
    file.put(static_cast<char>(byte ^ 0x01));
  }
  const StoreReader reader(path_);
  EXPECT_THROW(reader.rows(reader.jobs()[2]), StoreError);
}

// Removes the fabric column of job 2's rows, and the group's format attribute when
// as_format_1, as a store written before the column existed has them.
void strip_fabric_column(const std::string& path, bool as_format_1) {
  const Handle file(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open");
  const Handle rows = open_group(file.get(), "/sets/dense/00000/rows", false);
  ASSERT_GE(H5Ldelete(rows.get(), "fabric_anisotropy", H5P_DEFAULT), 0);
  if (as_format_1) {
    ASSERT_GE(H5Adelete(rows.get(), "format"), 0);
  }
}

TEST_F(StoreTest, RowsOfAStoreMadeBeforeAColumnExistedReadItAsNaN) {
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 0, 0.5, result_->steps, ""});
  }
  {
    const StoreReader reader(path_);
    const auto rows = reader.rows(reader.jobs()[2]);
    ASSERT_FALSE(rows.empty());
    bool load_bearing = false;
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_EQ(rows[k].fabric_anisotropy, result_->rows[k].fabric_anisotropy);
      // A load-bearing network has a fabric; none has 0.
      EXPECT_EQ(rows[k].fabric_anisotropy > 0.0, rows[k].non_rattler_coordination > 0.0) << k;
      load_bearing = load_bearing || rows[k].non_rattler_coordination > 0.0;
    }
    EXPECT_TRUE(load_bearing);
  }
  strip_fabric_column(path_, true);
  const StoreReader reader(path_);
  const auto rows = reader.rows(reader.jobs()[2]);
  ASSERT_EQ(rows.size(), result_->rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_TRUE(std::isnan(rows[k].fabric_anisotropy));
    EXPECT_EQ(rows[k].pressure, result_->rows[k].pressure);
  }
}

TEST_F(StoreTest, RowsOfTheCurrentFormatMissingAColumnAreAnErrorNamingIt) {
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 0, 0.5, result_->steps, ""});
  }
  strip_fabric_column(path_, false);
  const StoreReader reader(path_);
  try {
    reader.rows(reader.jobs()[2]);
    ADD_FAILURE() << "read rows of format 2 without fabric_anisotropy";
  } catch (const StoreError& e) {
    EXPECT_NE(std::string(e.what()).find("rows/fabric_anisotropy"), std::string::npos) << e.what();
  }
}

std::string contents(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST_F(StoreTest, WhatIsNotAStoreIsRefusedAndLeftAlone) {
  // A text file (the campaign file itself among them), a plain HDF5 file, a folder, a device
  // and a FIFO: each refused without being opened for writing, renamed or replaced.
  const std::string text = (folder_ / "notes.txt").string();
  std::ofstream(text) << "my notes\n";
  const std::string plain = (folder_ / "plain.h5").string();
  {
    const Handle file(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose,
                      "create");
  }
  const std::string plain_bytes = contents(plain);
  const std::string fifo = (folder_ / "fifo").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  fs::create_directories(folder_ / "folder");
  for (const std::string& path : {text, std::string(JAM_TINY_CAMPAIGN), plain,
                                  (folder_ / "folder").string(), std::string("/dev/null"), fifo}) {
    const std::string before = fs::is_regular_file(path) ? contents(path) : "";
    try {
      Store store(path, *plan_);
      FAIL() << path << " was taken for a store";
    } catch (const StoreMismatch& e) {
      EXPECT_NE(std::string(e.what()).find("left as it is"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::exists(path)) << path;
    if (fs::is_regular_file(path)) {
      EXPECT_EQ(contents(path), before) << path;
    }
    EXPECT_FALSE(fs::exists(write_marker(path))) << path;
  }
  EXPECT_EQ(contents(plain), plain_bytes);
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_directory(folder_ / "folder"));
}

TEST_F(StoreTest, AStoreTooShortToShowItsIdentityIsRefusedNotSetAside) {
  { Store store(path_, *plan_); }
  fs::resize_file(path_, 64);  // the signature survives, the identity attributes do not
  EXPECT_THROW(Store(path_, *plan_), StoreMismatch);
  EXPECT_EQ(fs::file_size(path_), 64u);
}

TEST_F(StoreTest, ADamagedStoreNamesItsProofOfIdentity) {
  {
    Store store(path_, *plan_);
    store.write_done(plan_->jobs[2], *result_, {JobStatus::done, 0, 0.5, result_->steps, ""});
  }
  fs::resize_file(path_, 1000);
  try {
    Store store(path_, *plan_);
    FAIL();
  } catch (const StoreDamaged& e) {
    EXPECT_NE(std::string(e.what()).find("a damaged store of this campaign"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find(plan_->hash), std::string::npos) << e.what();
  }
}

TEST_F(StoreTest, EachJobCarriesItsSetsRoleAndAStoreWithoutRolesHasNone) {
  { Store store(path_, *plan_); }
  {
    const StoreReader reader(path_);
    for (const StoredJob& job : reader.jobs()) {
      ASSERT_TRUE(job.role.has_value()) << job.set;
      EXPECT_EQ(*job.role, plan_->jobs[job.index].role) << job.set;
    }
    EXPECT_EQ(reader.jobs()[2].role, JobRole::dense_specimen);
  }
  // A store written before roles were stored: no role attribute on the sets' groups.
  {
    const Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, path_);
    for (const auto& set : plan_->sets) {
      ASSERT_GE(H5Adelete_by_name(file.get(), ("/sets/" + set.name).c_str(), "role", H5P_DEFAULT),
                0);
    }
  }
  const StoreReader older(path_);
  for (const StoredJob& job : older.jobs()) {
    EXPECT_FALSE(job.role.has_value()) << job.set;
  }
}

}  // namespace
}  // namespace jam::campaign
