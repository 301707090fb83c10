#include "protocol/row.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace jam::core {
namespace {

std::vector<std::string> column_names() {
  std::vector<std::string> names;
  visit_row_columns([&](const RowColumn& c, auto) { names.push_back(c.name); });
  return names;
}

TEST(Row, EveryColumnHasOneNameAUnitAndAMeaning) {
  const std::vector<std::string> names = column_names();
  EXPECT_EQ(names.size(), 22u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_EQ(names.front(), "step");
  EXPECT_EQ(names.back(), "stage");
  visit_row_columns([](const RowColumn& c, auto) {
    EXPECT_FALSE(std::string(c.unit).empty()) << c.name;
    EXPECT_FALSE(std::string(c.meaning).empty()) << c.name;
  });
}

TEST(Row, TheColumnsReachEveryMemberOnce) {
  // Each column's field is a distinct member: writing k into column k reads back k everywhere.
  Row row;
  int k = 0;
  visit_row_columns([&](const RowColumn&, auto field) { field(row) = static_cast<int>(++k); });
  EXPECT_EQ(row.step, 1);
  EXPECT_EQ(row.strain[2], 5.0);
  EXPECT_EQ(row.stress[5], 12.0);
  EXPECT_EQ(row.pressure, 13.0);
  EXPECT_EQ(row.fabric_anisotropy, 18.0);
  EXPECT_EQ(row.friction, 21.0);
  EXPECT_EQ(row.stage, 22);
  const Row& constant = row;
  k = 0;
  visit_row_columns([&](const RowColumn& c, auto field) {
    EXPECT_EQ(static_cast<double>(field(constant)), static_cast<double>(++k)) << c.name;
  });
}

TEST(Row, EachColumnNamesTheRowFormatThatAddedIt) {
  // Format 1's 21 columns, then fabric_anisotropy in format 2; none from a format to come.
  int in_first = 0;
  visit_row_columns([&](const RowColumn& c, auto) {
    EXPECT_GE(c.since, 1) << c.name;
    EXPECT_LE(c.since, row_format_version) << c.name;
    EXPECT_TRUE(column_in_format(c, row_format_version)) << c.name;
    in_first += column_in_format(c, 1) ? 1 : 0;
    if (std::string(c.name) == "fabric_anisotropy") {
      EXPECT_EQ(c.since, 2);
    }
  });
  EXPECT_EQ(in_first, 21);
  EXPECT_EQ(row_format_version, 2);
}

TEST(Row, TheFirstNonFiniteColumnIsNamed) {
  Row row;
  EXPECT_EQ(first_non_finite(row), nullptr);
  row.deviatoric = std::numeric_limits<double>::infinity();
  EXPECT_STREQ(first_non_finite(row), "q");
  row.unbalanced_force_ratio = std::nan("");
  EXPECT_STREQ(first_non_finite(row), "q");
  row.deviatoric = 0.0;
  EXPECT_STREQ(first_non_finite(row), "unbalanced_force_ratio");
  row.stress[4] = -std::numeric_limits<double>::infinity();
  EXPECT_STREQ(first_non_finite(row), "stress_xz");
}

}  // namespace
}  // namespace jam::core
