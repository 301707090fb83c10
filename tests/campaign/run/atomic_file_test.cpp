// Atomic replacement of the campaign's small files: the whole text arrives, and a write that
// fails leaves neither a half-written file nor its temporary behind.

#include "run/atomic_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace jam::campaign {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path folder =
      fs::temp_directory_path() / ("atomic_file_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string read(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(AtomicFile, ReplacesTheFileWithTheWholeText) {
  const fs::path folder = fresh("whole");
  write_file_atomically(folder / "status.json", "old", "progress snapshot");
  std::string text(48 << 20, 'x');  // 48 MB: more than one write(2) may take
  text.back() = 'y';
  write_file_atomically(folder / "status.json", text, "progress snapshot");
  EXPECT_EQ(read(folder / "status.json"), text);
  EXPECT_FALSE(fs::exists(folder / "status.json.tmp"));
  fs::remove_all(folder);
}

TEST(AtomicFile, AFailedWriteLeavesNoTemporaryAndNamesWhy) {
  const fs::path folder = fresh("failed");
  fs::create_directories(folder / "in-the-way" / "child");  // a folder where the file should be
  try {
    write_file_atomically(folder / "in-the-way", "text", "live state");
    ADD_FAILURE() << "a folder in the way was replaced";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write the live state: "), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(folder / "in-the-way.tmp"));
  EXPECT_TRUE(fs::is_directory(folder / "in-the-way" / "child"));
  EXPECT_THROW(write_file_atomically(folder / "missing" / "x", "text", "result"),
               std::runtime_error);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace jam::campaign
