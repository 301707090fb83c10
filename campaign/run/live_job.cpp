#include "run/live_job.hpp"

#include <cmath>
#include <fstream>

#include "run/progress.hpp"

namespace jam::campaign {

namespace {

nlohmann::json number(double x) {
  return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr);
}

double number_of(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>()
                                          : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

LiveJob live_job(const PlannedJob& job, int rank, const core::JobResult& result,
                 double steps_per_second) {
  LiveJob live;
  live.job = job.index;
  live.set = job.set;
  live.index = job.set_index;
  live.rank = rank;
  live.steps = result.steps;
  live.steps_per_second = steps_per_second;
  live.estimated_steps = job.estimated_steps;
  if (steps_per_second > 0.0 && job.estimated_steps > static_cast<double>(result.steps)) {
    live.eta_seconds = (job.estimated_steps - static_cast<double>(result.steps)) / steps_per_second;
  }
  live.updated = unix_seconds();
  if (result.rows.empty()) {
    return live;
  }
  const core::Row& last = result.rows.back();
  live.stage_index = static_cast<std::size_t>(last.stage);
  const auto& stages = job.description.at("stages");
  if (live.stage_index < stages.size() && stages[live.stage_index].is_object() &&
      !stages[live.stage_index].empty()) {
    live.stage = stages[live.stage_index].begin().key();
  }
  double start = last.strain[0];
  for (auto row = result.rows.rbegin(); row != result.rows.rend() && row->stage == last.stage;
       ++row) {
    start = row->strain[0];
  }
  live.strain_1 = last.strain[0] - start;
  live.p = last.pressure;
  live.q = last.deviatoric;
  live.z = last.coordination;
  live.solid_fraction = last.solid_fraction;
  return live;
}

nlohmann::json live_job_json(const LiveJob& l) {
  return {{"job", l.job},
          {"set", l.set},
          {"index", l.index},
          {"rank", l.rank},
          {"stage", l.stage},
          {"stage_index", l.stage_index},
          {"strain_1", number(l.strain_1)},
          {"p", number(l.p)},
          {"q", number(l.q)},
          {"z", number(l.z)},
          {"solid_fraction", number(l.solid_fraction)},
          {"steps", l.steps},
          {"steps_per_second", number(l.steps_per_second)},
          {"estimated_steps", number(l.estimated_steps)},
          {"eta_seconds", number(l.eta_seconds)},
          {"updated", l.updated}};
}

std::optional<LiveJob> read_live_job(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) {
    return std::nullopt;
  }
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    LiveJob l;
    l.job = j.at("job").get<std::size_t>();
    l.set = j.at("set").get<std::string>();
    l.index = j.at("index").get<std::size_t>();
    l.rank = j.at("rank").get<int>();
    l.stage = j.at("stage").get<std::string>();
    l.stage_index = j.at("stage_index").get<std::size_t>();
    l.strain_1 = number_of(j, "strain_1");
    l.p = number_of(j, "p");
    l.q = number_of(j, "q");
    l.z = number_of(j, "z");
    l.solid_fraction = number_of(j, "solid_fraction");
    l.steps = j.at("steps").get<std::int64_t>();
    l.steps_per_second = number_of(j, "steps_per_second");
    l.estimated_steps = number_of(j, "estimated_steps");
    l.eta_seconds = number_of(j, "eta_seconds");
    l.updated = j.at("updated").get<double>();
    return l;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

std::vector<LiveJob> read_live_jobs(const std::filesystem::path& jobs_folder) {
  std::vector<LiveJob> live;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(jobs_folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.ends_with(".live.json")) {
      if (auto l = read_live_job(entry.path())) {
        live.push_back(std::move(*l));
      }
    }
  }
  return live;
}

}  // namespace jam::campaign
