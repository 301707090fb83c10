#include "run/set_aside.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <set>

namespace jam::campaign {
namespace {

namespace fs = std::filesystem;

TEST(SetAside, TwoInOneSecondKeepBothAndReplaceNothing) {
  const fs::path folder =
      fs::temp_directory_path() / ("set_aside_test_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  const fs::path file = folder / "store.h5";
  std::set<fs::path> asides;
  for (const char* text : {"first", "second", "third"}) {
    std::ofstream(file) << text;
    asides.insert(set_aside(file, "damaged"));
    EXPECT_FALSE(fs::exists(file));
  }
  EXPECT_EQ(asides.size(), 3u);
  std::set<std::string> kept;
  for (const auto& aside : asides) {
    std::ifstream in(aside);
    std::string text;
    in >> text;
    kept.insert(text);
    EXPECT_EQ(aside.parent_path(), folder);
    EXPECT_EQ(aside.filename().string().rfind("store.h5.damaged-", 0), 0u) << aside;
  }
  EXPECT_EQ(kept, (std::set<std::string>{"first", "second", "third"}));
  EXPECT_THROW(set_aside(folder / "missing", "damaged"), std::runtime_error);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace jam::campaign
