#include "run/status_report.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include "plan/readable.hpp"
#include "run/campaign_run.hpp"
#include "run/progress.hpp"
#include "store/store_reader.hpp"

namespace jam::campaign {

namespace {

void print_progress(std::ostream& out, const std::string& store_path, const Progress& p) {
  const double now = unix_seconds();
  const double age = now - p.updated;
  // The master refreshes the snapshot at least every status interval while it runs.
  const bool silent = p.running && age > 3.0 * p.status_seconds + 30.0;
  out << "store " << store_path << ": campaign " << p.campaign << " (hash " << p.hash << "), ";
  if (!p.running) {
    out << "stopped before its end (run the same command to resume)\n";
  } else if (silent) {
    out << "no word from its master (pid " << p.pid << " on " << p.host << ") for "
        << readable_duration(age) << ": it was probably killed; run the same command to resume\n";
  } else {
    out << "running on " << p.workers << (p.workers > 1 ? " workers" : " worker") << " (master pid "
        << p.pid << " on " << p.host << ") since " << local_time(p.started) << "\n";
  }
  out << "  as of " << local_time(p.updated) << " (" << readable_duration(std::max(age, 0.0))
      << " ago): " << p.done << " done, " << p.running_jobs << " running, " << p.failed
      << " failed, " << p.remaining << " remaining of " << p.jobs << " jobs\n";
  for (const RunningJob& r : p.running_list) {
    out << "  running: " << r.name << " on rank " << r.rank << " for "
        << readable_duration(std::max(p.updated - r.since, 0.0)) << "\n";
  }
  for (const std::string& failure : p.failures) {
    out << "  failed: " << failure << "\n";
  }
  out << formatted("  throughput %.3g particle-steps/s per worker (%s)", p.particle_steps_per_second,
                p.throughput_measured ? "measured on the jobs this run has finished"
                                      : "assumed: no job has finished in this run yet");
  if (p.running && !silent) {
    out << "; about " << readable_duration(p.seconds_left) << " left";
  }
  out << "\n";
}

void print_store(std::ostream& out, const StoreReader& store) {
  std::size_t done = 0, failed = 0, pending = 0;
  double particle_steps = 0.0, seconds = 0.0;
  for (const StoredJob& job : store.jobs()) {
    if (job.status == JobStatus::done) {
      ++done;
      if (job.wall_seconds > 0.0) {  // 0: imported from its job file after an interruption
        particle_steps += static_cast<double>(job.grains) * static_cast<double>(job.steps);
        seconds += job.wall_seconds;
      }
    } else if (job.status == JobStatus::failed) {
      ++failed;
    } else {
      ++pending;
    }
  }
  out << "store " << store.path() << ": campaign " << store.campaign_name() << " (hash "
      << store.campaign_hash() << "), " << (pending == 0 ? "complete" : "not running") << "\n";
  out << "  " << done << " done, 0 running, " << failed << " failed, " << pending
      << " remaining of " << store.jobs().size() << " jobs\n";
  for (const StoredJob& job : store.jobs()) {
    if (job.status == JobStatus::failed) {
      out << "  failed: job " << job.index << " (" << job.set << " " << job.set_index
          << "): " << job.failure << "\n";
    }
  }
  if (seconds > 0.0) {
    out << formatted("  throughput %.3g particle-steps/s per worker over %s of worker time\n",
                  particle_steps / seconds, readable_duration(seconds).c_str());
  }
}

}  // namespace

int print_store_status(std::ostream& out, std::ostream& errors, const std::string& store_path) {
  const std::filesystem::path snapshot = store_path + ".jobs/status.json";
  if (std::filesystem::exists(snapshot)) {
    std::ifstream in(snapshot);
    try {
      print_progress(out, store_path, progress_from_json(nlohmann::json::parse(in)));
      return ExitStatus::complete;
    } catch (const nlohmann::json::exception& e) {
      errors << "jamcampaign: --status: " << snapshot.string()
             << " is not a progress snapshot: " << e.what() << std::endl;
      return ExitStatus::bad_input;
    }
  }
  // No run in progress: the store is written, if at all, only in the moment a run opens it.
  for (int attempt = 0; attempt < 50 && std::filesystem::exists(store_path + ".writing");
       ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  try {
    print_store(out, StoreReader(store_path));
    return ExitStatus::complete;
  } catch (const std::exception& e) {
    errors << "jamcampaign: --status: " << e.what() << std::endl;
    return ExitStatus::bad_input;
  }
}

}  // namespace jam::campaign
