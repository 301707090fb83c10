// The benchmark packing format: "# comment", "N L", then N lines "x y z"; errors name file:line.

#include "io/packing_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace jam::core {
namespace {

class PackingFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(testing::TempDir()) /
           ("jam_packing_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // The reader must throw std::runtime_error starting with "path:line:".
  void expect_error_at(const std::string& path, long line, const std::string& words) {
    try {
      (void)read_packing_file(path);
      ADD_FAILURE() << "accepted " << path;
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      const std::string where = path + ":" + std::to_string(line) + ":";
      EXPECT_EQ(what.rfind(where, 0), 0u) << "expected '" << where << "' in: " << what;
      EXPECT_NE(what.find(words), std::string::npos) << what;
    }
  }
  std::filesystem::path dir_;
};

TEST_F(PackingFile, ReadsCommentsHeaderAndCentres) {
  const std::string path =
      write("good.txt",
            "# N L\n# another comment\n3 1.5e-3\n0 0 0\n1e-4 2e-4 3e-4\n\n1.4e-3 7e-4 1e-5\n");
  const Packing p = read_packing_file(path);
  EXPECT_EQ(p.side, 1.5e-3);
  ASSERT_EQ(p.centres.cols(), 3);
  EXPECT_EQ(p.centres.col(1), Eigen::Vector3d(1e-4, 2e-4, 3e-4));
  EXPECT_EQ(p.centres.col(2), Eigen::Vector3d(1.4e-3, 7e-4, 1e-5));
}

TEST_F(PackingFile, ErrorsNameTheFileAndTheLine) {
  expect_error_at(write("header.txt", "# c\nthree 1e-3\n0 0 0\n"), 2, "header");
  expect_error_at(write("negative_side.txt", "1 -1e-3\n0 0 0\n"), 1, "header");
  expect_error_at(write("zero_count.txt", "0 1e-3\n"), 1, "header");
  expect_error_at(write("bad_coordinate.txt", "# c\n2 1e-3\n0 0 0\n1e-4 x 0\n"), 4, "coordinates");
  expect_error_at(write("two_coordinates.txt", "2 1e-3\n0 0 0\n1e-4 2e-4\n"), 3, "coordinates");
  expect_error_at(write("nan.txt", "1 1e-3\nnan 0 0\n"), 2, "finite");
  expect_error_at(write("too_many.txt", "1 1e-3\n0 0 0\n1 1 1\n"), 3, "more than");
  expect_error_at(write("too_few.txt", "3 1e-3\n0 0 0\n1e-4 1e-4 1e-4\n"), 3, "announces 3");
  expect_error_at(write("empty.txt", "# only a comment\n"), 1, "no header");
  try {
    (void)read_packing_file((dir_ / "missing.txt").string());
    ADD_FAILURE() << "accepted a missing file";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "missing.txt").string()), std::string::npos);
  }
}

TEST_F(PackingFile, AbsurdGrainCountIsAFileLineErrorToo) {
  // An absurd grain count in the header is bad input like any other: a file:line error, not an
  // allocation failure (3·1e15 doubles cannot be allocated; nothing is touched).
  try {
    (void)read_packing_file(write("absurd_count.txt", "1000000000000000 1e-3\n0 0 0\n"));
    ADD_FAILURE() << "accepted a header announcing 1e15 grains for one line";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("absurd_count.txt:"), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "an absurd header escaped as a non-runtime_error: " << e.what();
  }
}

}  // namespace
}  // namespace jam::core
