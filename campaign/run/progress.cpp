#include "run/progress.hpp"

#include <chrono>

namespace jam::campaign {

nlohmann::json to_json(const Progress& p) {
  nlohmann::json running = nlohmann::json::array();
  for (const RunningJob& r : p.running_list) {
    running.push_back({{"job", r.job}, {"name", r.name}, {"rank", r.rank}, {"since", r.since}});
  }
  return {{"campaign", p.campaign},
          {"hash", p.hash},
          {"host", p.host},
          {"pid", p.pid},
          {"workers", p.workers},
          {"running", p.running},
          {"started", p.started},
          {"updated", p.updated},
          {"status_seconds", p.status_seconds},
          {"jobs", {{"total", p.jobs},
                    {"done", p.done},
                    {"running", p.running_jobs},
                    {"failed", p.failed},
                    {"remaining", p.remaining}}},
          {"running_jobs", running},
          {"failures", p.failures},
          {"particle_steps_this_run", p.particle_steps_this_run},
          {"worker_seconds_this_run", p.worker_seconds_this_run},
          {"particle_steps_per_second", p.particle_steps_per_second},
          {"throughput_measured", p.throughput_measured},
          {"remaining_particle_steps", p.remaining_particle_steps},
          {"seconds_left", p.seconds_left}};
}

Progress progress_from_json(const nlohmann::json& j) {
  Progress p;
  j.at("campaign").get_to(p.campaign);
  j.at("hash").get_to(p.hash);
  j.at("host").get_to(p.host);
  j.at("pid").get_to(p.pid);
  j.at("workers").get_to(p.workers);
  j.at("running").get_to(p.running);
  j.at("started").get_to(p.started);
  j.at("updated").get_to(p.updated);
  j.at("status_seconds").get_to(p.status_seconds);
  const nlohmann::json& jobs = j.at("jobs");
  jobs.at("total").get_to(p.jobs);
  jobs.at("done").get_to(p.done);
  jobs.at("running").get_to(p.running_jobs);
  jobs.at("failed").get_to(p.failed);
  jobs.at("remaining").get_to(p.remaining);
  for (const auto& r : j.at("running_jobs")) {
    p.running_list.push_back({r.at("job").get<std::size_t>(), r.at("name").get<std::string>(),
                              r.at("rank").get<int>(), r.at("since").get<double>()});
  }
  j.at("failures").get_to(p.failures);
  j.at("particle_steps_this_run").get_to(p.particle_steps_this_run);
  j.at("worker_seconds_this_run").get_to(p.worker_seconds_this_run);
  j.at("particle_steps_per_second").get_to(p.particle_steps_per_second);
  j.at("throughput_measured").get_to(p.throughput_measured);
  j.at("remaining_particle_steps").get_to(p.remaining_particle_steps);
  j.at("seconds_left").get_to(p.seconds_left);
  return p;
}

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string local_time(double seconds) {
  const auto t = static_cast<std::time_t>(seconds);
  std::tm parts{};
  localtime_r(&t, &parts);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &parts);
  return text;
}

}  // namespace jam::campaign
