// The field file itself: what it reads back, and what it refuses.

#include "io/field_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

using namespace jam::core;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "field_file_test";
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
