#include "protocol/job_state_file.hpp"

#include <stdexcept>

#include "io/field_file.hpp"

namespace jam::core {

namespace {

// Passes every field of a State to v under a name prefix.
template <class Visitor>
void visit_prefixed(State& state, const std::string& prefix, Visitor& v) {
  state.visit([&](const char* name, auto& field) { v(prefix + name, field); });
}

// Copies a per-row member into a column, lets v see the column, and copies it back: writing
// sees the rows' values, reading fills them.
template <class Value, class Visitor, class Member>
void visit_column(std::vector<Row>& rows, const std::string& name, Visitor& v, Member member) {
  std::vector<Value> column(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    column[k] = static_cast<Value>(member(rows[k]));
  }
  v("rows/" + name, column);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    member(rows[k]) = static_cast<std::remove_reference_t<decltype(member(rows[k]))>>(column[k]);
  }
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
  v("progress/stage", p.stage);
  v("progress/steps_in_stage", p.steps_in_stage);
  v("progress/started", p.started);
  v("progress/phase", p.phase);
  v("progress/pressure_side", p.pressure_side);
  v("progress/capped", p.capped);
  v("progress/fire_mixing", p.fire_mixing);
  v("progress/fire_uphill_free", p.fire_uphill_free);
  v("progress/restore_overlap_limit", p.restore_overlap_limit);
  v("progress/start_strain", p.start_strain);
  v("progress/last_row_strain", p.last_row_strain);
  v("progress/last_row_time", p.last_row_time);
  v("progress/sample_strain", p.sample_strain);
  v("progress/sample_pressure", p.sample_pressure);
  v("progress/sample_deviatoric", p.sample_deviatoric);

  JobResult& r = s.result;
  v("result/finished", r.finished);
  v("result/steps", r.steps);
  auto row_count = static_cast<std::int64_t>(r.rows.size());
  v("result/row_count", row_count);
  r.rows.resize(static_cast<std::size_t>(row_count));
  auto& rows = r.rows;
  visit_column<std::int64_t>(
      rows, "step", v, [](Row & w) -> auto& { return w.step; });
  visit_column<double>(
      rows, "time", v, [](Row & w) -> auto& { return w.time; });
  for (int a = 0; a < 3; ++a) {
    visit_column<double>(
        rows, "strain_" + std::to_string(a + 1), v, [a](Row & w) -> auto& { return w.strain[a]; });
  }
  visit_column<double>(
      rows, "solid_fraction", v, [](Row & w) -> auto& { return w.solid_fraction; });
  for (std::size_t c = 0; c < 6; ++c) {
    visit_column<double>(
        rows, "stress_" + std::to_string(c), v, [c](Row & w) -> auto& { return w.stress[c]; });
  }
  visit_column<double>(
      rows, "pressure", v, [](Row & w) -> auto& { return w.pressure; });
  visit_column<double>(
      rows, "deviatoric", v, [](Row & w) -> auto& { return w.deviatoric; });
  visit_column<double>(
      rows, "coordination", v, [](Row & w) -> auto& { return w.coordination; });
  visit_column<double>(
      rows, "non_rattler_coordination", v,
      [](Row & w) -> auto& { return w.non_rattler_coordination; });
  visit_column<double>(
      rows, "rattler_fraction", v, [](Row & w) -> auto& { return w.rattler_fraction; });
  visit_column<double>(
      rows, "kinetic_energy", v, [](Row & w) -> auto& { return w.kinetic_energy; });
  visit_column<double>(
      rows, "unbalanced_force_ratio", v, [](Row & w) -> auto& { return w.unbalanced_force_ratio; });
  visit_column<double>(
      rows, "friction", v, [](Row & w) -> auto& { return w.friction; });
  visit_column<std::int64_t>(
      rows, "stage", v, [](Row & w) -> auto& { return w.stage; });

  auto outcome_count = static_cast<std::int64_t>(r.outcomes.size());
  v("result/outcome_count", outcome_count);
  r.outcomes.resize(static_cast<std::size_t>(outcome_count));
  for (std::size_t k = 0; k < r.outcomes.size(); ++k) {
    const std::string at = "outcomes/" + std::to_string(k) + "/";
    v(at + "stage", r.outcomes[k].stage);
    v(at + "outcome", r.outcomes[k].outcome);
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
  visit_job_state(state, reader);
  if (reader.has("job/identity")) {  // absent from files written before it existed
    reader("job/identity", state.job_identity);
  }
  try {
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
