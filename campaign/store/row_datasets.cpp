#include "store/row_datasets.hpp"

#include <limits>
#include <type_traits>

namespace jam::campaign {

namespace {

// The HDF5 type of a stored column's values.
template <class Value>
hid_t hdf5_type() {
  return std::is_same_v<Value, std::int64_t> ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE;
}

}  // namespace

void write_rows(hid_t group, const std::vector<core::Row>& rows) {
  const Handle columns = open_group(group, "rows", true);
  write_attribute(columns.get(), "count", static_cast<std::int64_t>(rows.size()));
  write_attribute(columns.get(), "format", static_cast<std::int64_t>(core::row_format_version));
  core::visit_row_columns([&](const core::RowColumn& c, auto field) {
    using Member = std::remove_cvref_t<decltype(field(rows.front()))>;
    using Value = core::StoredColumnType<Member>;
    std::vector<Value> values(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      values[k] = static_cast<Value>(field(rows[k]));
    }
    Handle dataset = write_checked_dataset(columns.get(), c.name, hdf5_type<Value>(), rows.size(),
                                           values.data());
    write_attribute(dataset.get(), "unit", std::string(c.unit));
    write_attribute(dataset.get(), "meaning", std::string(c.meaning));
  });
}

std::vector<core::Row> read_rows(hid_t group, const std::string& where) {
  const Handle columns = open_group(group, "rows", false);
  const auto n = static_cast<std::size_t>(read_integer_attribute(columns.get(), "count"));
  // Rows written before the format attribute existed are of format 1.
  const int format = has_attribute(columns.get(), "format")
                         ? static_cast<int>(read_integer_attribute(columns.get(), "format"))
                         : 1;
  std::vector<core::Row> rows(n);
  core::visit_row_columns([&](const core::RowColumn& c, auto field) {
    using Member = std::remove_cvref_t<decltype(field(rows.front()))>;
    if (!core::column_in_format(c, format)) {
      for (auto& row : rows) {
        field(row) = std::numeric_limits<Member>::quiet_NaN();
      }
      return;
    }
    if (!link_exists(columns.get(), c.name) || dataset_shape(columns.get(), c.name).first != n) {
      throw StoreError(where + ": rows/" + c.name + " is missing or not of " + std::to_string(n) +
                       " rows");
    }
    using Value = core::StoredColumnType<Member>;
    std::vector<Value> values(n);
    read_dataset(columns.get(), c.name, hdf5_type<Value>(), values.data());
    for (std::size_t k = 0; k < n; ++k) {
      field(rows[k]) = static_cast<Member>(values[k]);
    }
  });
  return rows;
}

}  // namespace jam::campaign
