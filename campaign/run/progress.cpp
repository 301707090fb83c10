#include "run/progress.hpp"

#include <signal.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <fstream>
#include <iterator>

namespace jam::campaign {

NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(RunningJob, job, name, rank, since)
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Progress, campaign, hash, host, pid, workers, running, started,
                                   updated, status_seconds, jobs, done, running_jobs, failed,
                                   remaining, running_list, failures, particle_steps_this_run,
                                   worker_seconds_this_run, particle_steps_per_second,
                                   throughput_measured, remaining_particle_steps, seconds_left)

nlohmann::json progress_json(const Progress& progress) {
  return progress;
}

Progress progress_from_json(const nlohmann::json& j) {
  return j.get<Progress>();
}

double seconds_left(double seconds_not_done, const std::vector<double>& job_seconds,
                    const std::vector<RunningJob>& running, double now, int workers) {
  double left = seconds_not_done, longest_running = 0.0;
  for (const RunningJob& r : running) {
    const double run = std::clamp(now - r.since, 0.0, job_seconds.at(r.job));
    left -= run;
    longest_running = std::max(longest_running, job_seconds.at(r.job) - run);
  }
  return std::max(std::max(left, 0.0) / std::max(workers, 1), longest_running);
}

namespace {

// Whether this host's process pid is gone or runs no jamcampaign (its command line names none:
// the pid was reused); false for another host's master.
bool gone_from_this_host(const Progress& p) {
  char name[256] = {};
  if (::gethostname(name, sizeof name - 1) != 0 || p.host != name || p.pid <= 0) {
    return false;
  }
  if (p.pid == ::getpid() || (::kill(static_cast<pid_t>(p.pid), 0) != 0 && errno == ESRCH)) {
    return true;
  }
  std::ifstream in("/proc/" + std::to_string(p.pid) + "/cmdline");
  const std::string command((std::istreambuf_iterator<char>(in)), {});
  return in && command.find("jamcampaign") == std::string::npos;
}

}  // namespace

std::string master_state(const Progress& p, double now) {
  if (!p.running) {
    return "stopped";
  }
  if (gone_from_this_host(p)) {
    return "killed";
  }
  // The master refreshes the snapshot at least every status interval while it runs.
  return now - p.updated > 3.0 * p.status_seconds + 30.0 ? "silent" : "running";
}

double unix_seconds() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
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
