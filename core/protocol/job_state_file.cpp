#include "protocol/job_state_file.hpp"

#include <limits>
#include <stdexcept>
#include <type_traits>

#include "io/field_file.hpp"

namespace jam::core {

namespace {

// Passes every field of a State to v under a name prefix.
template <class Visitor>
void visit_prefixed(State& state, const std::string& prefix, Visitor& v) {
  state.visit([&](const char* name, auto& field) { v(prefix + name, field); });
}

// The rows as one column per RowColumn under rows/NAME, each passed to v as a vector (stage as
// int64): writing sees the rows' values, reading fills them. A file written before the names
// were unified holds some columns under their former names; those are read from there.
// Rows of a file of row format `format` lack the columns added since: those read as NaN.
template <class Visitor>
void visit_rows(std::vector<Row>& rows, int format, Visitor& v) {
  visit_row_columns([&](const RowColumn& c, auto field) {
    using Member = std::remove_reference_t<decltype(field(rows.front()))>;
    if (!column_in_format(c, format)) {
      for (auto& row : rows) {
        field(row) = std::numeric_limits<Member>::quiet_NaN();
      }
      return;
    }
    using Value = StoredColumnType<Member>;
    std::vector<Value> column(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      column[k] = static_cast<Value>(field(rows[k]));
    }
    std::string name = std::string("rows/") + c.name;
    if constexpr (std::is_same_v<Visitor, FieldFileReader>) {
      if (c.checkpoint_name_before && !v.has(name)) {
        name = std::string("rows/") + c.checkpoint_name_before;
      }
    }
    v(name, column);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      field(rows[k]) = static_cast<Member>(column[k]);
    }
  });
}

// An outcome's stage and outcome by their names: writing sees the names, reading parses them.
template <class Visitor>
void visit_outcome(StageOutcome& o, const std::string& at, Visitor& v) {
  std::string stage = stage_name(o.stage), outcome = outcome_name(o.outcome);
  v(at + "stage", stage);
  v(at + "outcome", outcome);
  const std::optional<StageKind> stage_kind = stage_named(stage);
  const std::optional<Outcome> ending = outcome_named(outcome);
  if (!stage_kind || !ending) {
    throw std::invalid_argument(at + ": not a stage and outcome this build knows (\"" + stage +
                                "\", \"" + outcome + "\")");
  }
  o.stage = *stage_kind;
  o.outcome = *ending;
}

// The single field list of a JobState, used by the writer and the reader alike.
template <class Visitor>
void visit_job_state(JobState& s, Visitor& v) {
  bool has_simulation = s.simulation.has_value();
  v("job/has_simulation", has_simulation);
  if (!has_simulation) {
    s.simulation.reset();
  } else {
    if (!s.simulation) {
      s.simulation.emplace();
    }
    visit_prefixed(*s.simulation, "simulation/", v);
  }
  StageProgress& p = s.progress;
  p.visit(v);
  p.relax.visit(v);
  p.isotropic.visit(v);
  p.shear.visit(v);

  JobResult& r = s.result;
  v("result/finished", r.finished);
  v("result/steps", r.steps);
  auto row_count = static_cast<std::int64_t>(r.rows.size());
  v("result/row_count", row_count);
  r.rows.resize(static_cast<std::size_t>(row_count));
  std::int64_t row_format = row_format_version;
  bool has_row_format = true;
  if constexpr (std::is_same_v<Visitor, FieldFileReader>) {
    has_row_format = v.has("result/row_format");  // absent from files of row format 1
  }
  if (has_row_format) {
    v("result/row_format", row_format);
  } else {
    row_format = 1;
  }
  visit_rows(r.rows, static_cast<int>(row_format), v);

  auto outcome_count = static_cast<std::int64_t>(r.outcomes.size());
  v("result/outcome_count", outcome_count);
  r.outcomes.resize(static_cast<std::size_t>(outcome_count));
  for (std::size_t k = 0; k < r.outcomes.size(); ++k) {
    const std::string at = "outcomes/" + std::to_string(k) + "/";
    visit_outcome(r.outcomes[k], at, v);
    v(at + "steps", r.outcomes[k].steps);
  }
  auto specimen_count = static_cast<std::int64_t>(r.specimens.size());
  v("result/specimen_count", specimen_count);
  r.specimens.resize(static_cast<std::size_t>(specimen_count));
  for (std::size_t k = 0; k < r.specimens.size(); ++k) {
    const std::string at = "specimens/" + std::to_string(k) + "/";
    v(at + "name", r.specimens[k].name);
    visit_prefixed(r.specimens[k].state, at, v);
  }
}

}  // namespace

void write_job_state_file(const std::string& path, JobState state) {
  FieldFileWriter writer;
  visit_job_state(state, writer);
  writer("job/identity", state.job_identity);
  writer.write(path);
}

JobState read_job_state_file(const std::string& path) {
  FieldFileReader reader(path);
  JobState state;
  if (reader.has("job/identity")) {  // absent from files written before it existed
    reader("job/identity", state.job_identity);
  }
  try {
    visit_job_state(state, reader);
    if (state.simulation) {
      state.simulation->validate();
    }
    for (const Specimen& s : state.result.specimens) {
      s.state.validate();
    }
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return state;
}

}  // namespace jam::core
