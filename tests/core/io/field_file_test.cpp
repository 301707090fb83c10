// The field file itself: what it reads back, and what it refuses.

#include "io/field_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <vector>

using namespace jam::core;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("field_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST(FieldFile, AnEmptyStringAsTheLastFieldReadsBack) {
  const std::string path = scratch("empty_last.jam").string();
  FieldFileWriter writer;
  double x = 2.5;
  std::string empty;
  writer("x", x);
  writer("identity", empty);
  writer.write(path);
  FieldFileReader reader(path);
  double y = 0.0;
  std::string read = "not empty";
  reader("x", y);
  reader("identity", read);
  EXPECT_EQ(y, 2.5);
  EXPECT_EQ(read, "");
  EXPECT_TRUE(reader.has("identity"));
  EXPECT_FALSE(reader.has("other"));
  std::filesystem::remove_all(scratch("").parent_path());
}

namespace {

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// A field file of a few fields, written; returns its path.
std::string small_file(const std::string& name) {
  const std::string path = scratch(name).string();
  FieldFileWriter writer;
  double x = 1.25;
  std::vector<double> column = {1.0, 2.0, 3.0, 4.0};
  std::string text = "dense";
  writer("x", x);
  writer("rows/p", column);
  writer("name", text);
  writer.write(path);
  return path;
}

}  // namespace

TEST(FieldFile, AFieldNameWrittenTwiceIsRefused) {
  FieldFileWriter writer;
  double x = 1.0, y = 2.0;
  writer("progress/steps", x);
  EXPECT_THROW(writer("progress/steps", y), std::logic_error);
}

TEST(FieldFile, AFlippedBitAnywhereIsAnErrorNamingTheFile) {
  const std::string path = small_file("flipped.jam");
  const std::string good = bytes_of(path);
  for (std::size_t at = 0; at < good.size(); ++at) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    write_bytes(path, bad);
    try {
      FieldFileReader reader(path);
      ADD_FAILURE() << "a flipped bit at byte " << at << " went unseen";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  std::filesystem::remove_all(scratch("").parent_path());
}

TEST(FieldFile, AFileOfVersionOneWithoutChecksumStillReads) {
  const std::string path = small_file("version1.jam");
  std::string bytes = bytes_of(path);
  bytes.resize(bytes.size() - 8);  // no checksum
  bytes[8] = 1;                    // version 1
  write_bytes(path, bytes);
  FieldFileReader reader(path);
  double x = 0.0;
  reader("x", x);
  EXPECT_EQ(x, 1.25);
  std::filesystem::remove_all(scratch("").parent_path());
}
