#include "store/row_datasets.hpp"

#include <functional>

namespace jam::campaign {

namespace {

struct Column {
  const char* name;
  const char* unit;
  const char* meaning;
  std::function<double&(core::Row&)> field;
};

const std::vector<Column>& real_columns() {
  using core::Row;
  static const std::vector<Column> columns = {
      {"time", "s", "simulated time", [](Row& r) -> double& { return r.time; }},
      {"strain_1", "1", "true strain along x, compression positive",
       [](Row& r) -> double& { return r.strain[0]; }},
      {"strain_2", "1", "true strain along y, compression positive",
       [](Row& r) -> double& { return r.strain[1]; }},
      {"strain_3", "1", "true strain along z, compression positive",
       [](Row& r) -> double& { return r.strain[2]; }},
      {"solid_fraction", "1", "phi = N pi D^3 / (6 V)",
       [](Row& r) -> double& { return r.solid_fraction; }},
      {"stress_xx", "1", "Love stress / E, compression positive",
       [](Row& r) -> double& { return r.stress[0]; }},
      {"stress_yy", "1", "Love stress / E, compression positive",
       [](Row& r) -> double& { return r.stress[1]; }},
      {"stress_zz", "1", "Love stress / E, compression positive",
       [](Row& r) -> double& { return r.stress[2]; }},
      {"stress_xy", "1", "Love stress / E (symmetric part)",
       [](Row& r) -> double& { return r.stress[3]; }},
      {"stress_xz", "1", "Love stress / E (symmetric part)",
       [](Row& r) -> double& { return r.stress[4]; }},
      {"stress_yz", "1", "Love stress / E (symmetric part)",
       [](Row& r) -> double& { return r.stress[5]; }},
      {"p", "1", "mean stress p' = tr(sigma)/3 / E", [](Row& r) -> double& { return r.pressure; }},
      {"q", "1", "deviatoric stress q = sqrt(3 J2) / E",
       [](Row& r) -> double& { return r.deviatoric; }},
      {"z", "1", "coordination number Z = 2 contacts / N",
       [](Row& r) -> double& { return r.coordination; }},
      {"z4", "1", "coordination without rattlers (fewer than 4 contacts, removed repeatedly)",
       [](Row& r) -> double& { return r.non_rattler_coordination; }},
      {"rattler_fraction", "1", "fraction of grains that are rattlers",
       [](Row& r) -> double& { return r.rattler_fraction; }},
      {"kinetic_energy", "J", "kinetic energy of the fluctuating motion (translation + rotation)",
       [](Row& r) -> double& { return r.kinetic_energy; }},
      {"unbalanced_force_ratio", "1", "mean |net force| / mean |contact force|",
       [](Row& r) -> double& { return r.unbalanced_force_ratio; }},
      {"friction", "1", "friction coefficient in force",
       [](Row& r) -> double& { return r.friction; }},
  };
  return columns;
}

}  // namespace

void write_rows(hid_t group, const std::vector<core::Row>& rows) {
  const Handle columns = open_group(group, "rows", true);
  write_attribute(columns.get(), "count", static_cast<std::int64_t>(rows.size()));
  std::vector<std::int64_t> integers(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    integers[k] = rows[k].step;
  }
  Handle step =
      write_checked_dataset(columns.get(), "step", H5T_NATIVE_INT64, rows.size(), integers.data());
  write_attribute(step.get(), "unit", std::string("1"));
  write_attribute(step.get(), "meaning", std::string("time step index"));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    integers[k] = rows[k].stage;
  }
  Handle stage =
      write_checked_dataset(columns.get(), "stage", H5T_NATIVE_INT64, rows.size(), integers.data());
  write_attribute(stage.get(), "unit", std::string("1"));
  write_attribute(stage.get(), "meaning", std::string("index of the stage that recorded the row"));
  std::vector<double> values(rows.size());
  for (const Column& c : real_columns()) {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      core::Row row = rows[k];
      values[k] = c.field(row);
    }
    Handle dataset =
        write_checked_dataset(columns.get(), c.name, H5T_NATIVE_DOUBLE, rows.size(), values.data());
    write_attribute(dataset.get(), "unit", std::string(c.unit));
    write_attribute(dataset.get(), "meaning", std::string(c.meaning));
  }
}

std::vector<core::Row> read_rows(hid_t group, const std::string& where) {
  const Handle columns = open_group(group, "rows", false);
  const auto n = static_cast<std::size_t>(read_integer_attribute(columns.get(), "count"));
  std::vector<core::Row> rows(n);
  const auto check = [&](const char* name) {
    if (!link_exists(columns.get(), name) || dataset_shape(columns.get(), name).first != n) {
      throw StoreError(where + ": rows/" + name + " is missing or not of " + std::to_string(n) +
                       " rows");
    }
  };
  std::vector<std::int64_t> integers(n);
  check("step");
  read_dataset(columns.get(), "step", H5T_NATIVE_INT64, integers.data());
  for (std::size_t k = 0; k < n; ++k) {
    rows[k].step = integers[k];
  }
  check("stage");
  read_dataset(columns.get(), "stage", H5T_NATIVE_INT64, integers.data());
  for (std::size_t k = 0; k < n; ++k) {
    rows[k].stage = static_cast<std::int32_t>(integers[k]);
  }
  std::vector<double> values(n);
  for (const Column& c : real_columns()) {
    check(c.name);
    read_dataset(columns.get(), c.name, H5T_NATIVE_DOUBLE, values.data());
    for (std::size_t k = 0; k < n; ++k) {
      c.field(rows[k]) = values[k];
    }
  }
  return rows;
}

}  // namespace jam::campaign
