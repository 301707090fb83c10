#include "run/status_report.hpp"

#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

#include "plan/readable.hpp"
#include "run/campaign_run.hpp"
#include "run/interrupts.hpp"
#include "run/live_job.hpp"
#include "run/progress.hpp"
#include "store/store_reader.hpp"

namespace jam::campaign {

namespace {

using nlohmann::json;

json number(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

// The live state of each running job, in the snapshot's order (none for a job whose worker has
// not written one yet).
std::vector<std::optional<LiveJob>> live_of(const std::string& store_path, const Progress& p) {
  const std::vector<LiveJob> files = read_live_jobs(store_path + ".jobs");
  std::vector<std::optional<LiveJob>> live;
  for (const RunningJob& r : p.running_list) {
    const auto found =
        std::find_if(files.begin(), files.end(), [&](const LiveJob& l) { return l.job == r.job; });
    live.push_back(found == files.end() ? std::nullopt : std::optional<LiveJob>(*found));
  }
  return live;
}

json progress_status_json(const std::string& store_path, const Progress& p) {
  const double now = unix_seconds();
  const std::string state = master_state(p, now);
  json running = json::array();
  const auto live = live_of(store_path, p);
  for (std::size_t k = 0; k < p.running_list.size(); ++k) {
    const RunningJob& r = p.running_list[k];
    json entry = live[k] ? live_job_json(*live[k])
                         : json{{"job", r.job}, {"rank", r.rank}, {"stage", nullptr}};
    entry["name"] = r.name;
    entry["seconds_running"] = std::max(now - r.since, 0.0);
    running.push_back(entry);
  }
  return {{"store", store_path},
          {"campaign", p.campaign},
          {"hash", p.hash},
          {"state", state},
          {"master", {{"pid", p.pid}, {"host", p.host}, {"updated", p.updated}}},
          {"workers", p.workers},
          {"jobs", p.jobs},
          {"done", p.done},
          {"running_jobs", p.running_jobs},
          {"failed", p.failed},
          {"remaining", p.remaining},
          {"failures", p.failures},
          {"particle_steps_per_second", p.particle_steps_per_second},
          {"throughput_measured", p.throughput_measured},
          {"seconds_left", state == "running" ? number(p.seconds_left) : json(nullptr)},
          {"running", running}};
}

// "ε₁ 0.123, p' 1.2e-03, q 4.5e-04, Z 5.1" of a live job.
std::string live_text(const LiveJob& l, double updated) {
  std::string text =
      formatted("%s (stage %zu), eps_1 %.4f, p' %.3g, q %.3g, Z %.2f, %lld steps", l.stage.c_str(),
                l.stage_index, l.strain_1, l.p, l.q, l.z, static_cast<long long>(l.steps));
  if (l.steps_per_second > 0.0) {
    text += formatted(" at %.3g/s", l.steps_per_second);
  }
  text += std::isfinite(l.eta_seconds) ? ", about " + readable_duration(l.eta_seconds) + " left"
                                       : ", past its estimate";
  text += " (" + readable_duration(std::max(updated - l.updated, 0.0)) + " ago)";
  return text;
}

void print_progress(std::ostream& out, const std::string& store_path, const Progress& p) {
  const double now = unix_seconds();
  const double age = now - p.updated;
  const std::string state = master_state(p, now);
  out << "store " << store_path << ": campaign " << p.campaign << " (hash " << p.hash << "), ";
  if (state == "stopped") {
    out << "stopped before its end (run the same command to resume)\n";
  } else if (state == "killed") {
    out << "its master (pid " << p.pid << " on " << p.host
        << ") is gone: it was killed; run the same command to resume\n";
  } else if (state == "silent") {
    out << "no word from its master (pid " << p.pid << " on " << p.host << ") for "
        << readable_duration(age) << ": it was probably killed; run the same command to resume\n";
  } else {
    out << "running on " << p.workers << (p.workers > 1 ? " workers" : " worker") << " (master pid "
        << p.pid << " on " << p.host << ") since " << local_time(p.started) << "\n";
  }
  out << "  as of " << local_time(p.updated) << " (" << readable_duration(std::max(age, 0.0))
      << " ago): " << p.done << " done, " << p.running_jobs << " running, " << p.failed
      << " failed, " << p.remaining << " remaining of " << p.jobs << " jobs\n";
  const auto live = live_of(store_path, p);
  for (std::size_t k = 0; k < p.running_list.size(); ++k) {
    const RunningJob& r = p.running_list[k];
    out << "  running: " << r.name << " on rank " << r.rank << " for "
        << readable_duration(std::max(now - r.since, 0.0));
    if (live[k]) {
      out << ": " << live_text(*live[k], now);
    }
    out << "\n";
  }
  for (const std::string& failure : p.failures) {
    out << "  failed: " << failure << "\n";
  }
  out << formatted("  throughput %.3g particle-steps/s per worker (%s)",
                   p.particle_steps_per_second,
                   p.throughput_measured ? "measured on the jobs this run has finished"
                                         : "assumed: no job has finished in this run yet");
  if (state == "running") {
    out << "; about " << readable_duration(p.seconds_left) << " left";
  }
  out << "\n";
}

// Counts of a store no one is running.
struct StoreCounts {
  std::size_t done = 0, failed = 0, pending = 0;
  double particle_steps = 0.0, seconds = 0.0;
};

StoreCounts count_store(const StoreReader& store) {
  StoreCounts c;
  for (const StoredJob& job : store.jobs()) {
    if (job.status == JobStatus::done) {
      ++c.done;
      if (job.wall_seconds > 0.0) {  // 0: imported from its job file after an interruption
        c.particle_steps += static_cast<double>(job.grains) * static_cast<double>(job.steps);
        c.seconds += job.wall_seconds;
      }
    } else if (job.status == JobStatus::failed) {
      ++c.failed;
    } else {
      ++c.pending;
    }
  }
  return c;
}

json store_status_json(const StoreReader& store) {
  const StoreCounts c = count_store(store);
  json failures = json::array();
  for (const StoredJob& job : store.jobs()) {
    if (job.status == JobStatus::failed) {
      failures.push_back("job " + std::to_string(job.index) + " (" + job.set + " " +
                         std::to_string(job.set_index) + "): " + job.failure);
    }
  }
  return {{"store", store.path()},
          {"campaign", store.campaign_name()},
          {"hash", store.campaign_hash()},
          {"state", c.pending == 0 ? "complete" : "not running"},
          {"master", nullptr},
          {"jobs", store.jobs().size()},
          {"done", c.done},
          {"running_jobs", 0},
          {"failed", c.failed},
          {"remaining", c.pending},
          {"failures", failures},
          {"particle_steps_per_second",
           c.seconds > 0.0 ? json(c.particle_steps / c.seconds) : json(nullptr)},
          {"seconds_left", nullptr},
          {"running", json::array()}};
}

void print_store(std::ostream& out, const StoreReader& store) {
  const StoreCounts c = count_store(store);
  out << "store " << store.path() << ": campaign " << store.campaign_name() << " (hash "
      << store.campaign_hash() << "), " << (c.pending == 0 ? "complete" : "not running") << "\n";
  out << "  " << c.done << " done, 0 running, " << c.failed << " failed, " << c.pending
      << " remaining of " << store.jobs().size() << " jobs\n";
  for (const StoredJob& job : store.jobs()) {
    if (job.status == JobStatus::failed) {
      out << "  failed: job " << job.index << " (" << job.set << " " << job.set_index
          << "): " << job.failure << "\n";
    }
  }
  if (c.seconds > 0.0) {
    out << formatted("  throughput %.3g particle-steps/s per worker over %s of worker time\n",
                     c.particle_steps / c.seconds, readable_duration(c.seconds).c_str());
  }
}

// One look at the store; returns the exit status and whether its campaign is still running.
std::pair<int, bool> print_once(std::ostream& out, std::ostream& errors,
                                const std::string& store_path, const StatusRequest& request) {
  const std::filesystem::path snapshot = store_path + ".jobs/status.json";
  if (std::filesystem::exists(snapshot)) {
    std::ifstream in(snapshot);
    try {
      const Progress progress = progress_from_json(json::parse(in));
      if (request.json) {
        out << progress_status_json(store_path, progress).dump(request.watch ? -1 : 1) << std::endl;
      } else {
        print_progress(out, store_path, progress);
      }
      return {ExitStatus::complete, master_state(progress, unix_seconds()) == "running"};
    } catch (const json::exception& e) {
      errors << "jamcampaign: --status: " << snapshot.string()
             << " is not a progress snapshot: " << e.what() << std::endl;
      return {ExitStatus::bad_input, false};
    }
  }
  // No run in progress: the store is written, if at all, only in the moment a run opens it.
  for (int attempt = 0; attempt < 50 && std::filesystem::exists(store_path + ".writing");
       ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  try {
    const StoreReader store(store_path);
    store.verify();  // a store whose data fail their checksums is not complete
    if (request.json) {
      out << store_status_json(store).dump(request.watch ? -1 : 1) << std::endl;
    } else {
      print_store(out, store);
    }
    return {ExitStatus::complete, false};
  } catch (const std::exception& e) {
    errors << "jamcampaign: --status: " << e.what() << std::endl;
    return {ExitStatus::bad_input, false};
  }
}

}  // namespace

int print_store_status(std::ostream& out, std::ostream& errors, const std::string& store_path,
                       const StatusRequest& request) {
  for (;;) {
    if (request.watch && !request.json) {
      out << "\033[H\033[2J";  // clear the terminal, as watch(1) does
    }
    const auto [status, running] = print_once(out, errors, store_path, request);
    if (!request.watch || !running || status != ExitStatus::complete || interrupt_requested()) {
      return status;
    }
    const auto until =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(request.interval_seconds);
    while (std::chrono::steady_clock::now() < until && !interrupt_requested()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
}

}  // namespace jam::campaign
