#include "run/master.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "plan/cost_estimate.hpp"
#include "plan/plan_summary.hpp"
#include "protocol/job_state_file.hpp"
#include "run/atomic_file.hpp"
#include "run/set_aside.hpp"
#include "store/store_reader.hpp"

namespace jam::campaign {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double process_cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::string describe(const PlannedJob& job) {
  return "job " + std::to_string(job.index) + " (" + job.set + " " + std::to_string(job.set_index) +
         ")";
}

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "?";
}

// Moves a damaged store aside, so that a new one can be built from the job files.
void set_aside_store(const std::string& path, const std::string& why) {
  const std::filesystem::path aside = set_aside(path, "damaged");
  std::filesystem::remove(write_marker(path));
  std::cout << "jamcampaign: " << why << "; moved to " << aside.string()
            << ", rebuilding the store from " << path << ".jobs/" << std::endl;
}

// Why the data of the done jobs of this campaign's store do not read back (a checksum that
// fails, a dataset cut short), if they do not. Anything else is left to Store: a file that does
// not open as a store, another campaign's store (refused and left as it is), a store a killed run
// was writing (its write marker says so).
std::optional<std::string> unreadable_data(const CampaignPlan& plan, const std::string& path) {
  if (!std::filesystem::exists(path) || std::filesystem::exists(write_marker(path))) {
    return std::nullopt;
  }
  std::optional<StoreReader> reader;
  try {
    reader.emplace(path);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (reader->campaign_hash() != plan.hash) {
    return std::nullopt;
  }
  try {
    reader->verify();
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

// Opens the store, rebuilding a damaged one: one cut short, or one whose data do not read back.
Store open_store(const CampaignPlan& plan, const std::string& path) {
  if (const std::optional<std::string> why = unreadable_data(plan, path)) {
    set_aside_store(path, *why);
  }
  try {
    return Store(path, plan);
  } catch (const StoreDamaged& e) {
    set_aside_store(path, e.what());
    return Store(path, plan);
  }
}

}  // namespace

Master::Master(const CampaignPlan& plan, const RunOptions& options, int workers)
    : plan_(plan),
      options_(options),
      lock_(options.store_path),
      files_(options.store_path),
      store_(open_store(plan, options.store_path)),
      schedule_(plan, import_job_files()),
      workers_(workers),
      model_seconds_(estimated_job_seconds(plan, calibrated_cost_model())) {
  for (const auto& job : plan.jobs) {
    if (store_.status(job.index) == JobStatus::failed) {
      note_failure(job.index, store_.failure(job.index));
    }
  }
  record_blocked();
}

void Master::announce() {
  std::cout << "jamcampaign: store " << options_.store_path << ": " << schedule_.done() << " done, "
            << schedule_.failed() << " failed, " << schedule_.pending() << " to run on " << workers_
            << (workers_ > 1 ? " workers" : " worker") << std::endl;
  publish(true);
}

std::optional<std::size_t> Master::hand_out(int rank) {
  const auto k = schedule_.next();
  if (k) {
    running_.push_back({*k, describe(plan_.jobs[*k]), rank, unix_seconds()});
    changed_ = true;
  }
  return k;
}

void Master::record(int rank, const JobReport& report) {
  const std::size_t k = report.job;
  const Execution& e = report.execution;
  const PlannedJob& job = plan_.jobs[k];
  std::erase_if(running_, [k](const RunningJob& r) { return r.job == k; });
  changed_ = true;
  char line[512];
  if (e.end == ExecutionEnd::interrupted) {
    schedule_.requeue(k);
    std::snprintf(line, sizeof line,
                  "[interrupted] %s on rank %d after %.1f s, %lld steps: checkpointed",
                  describe(job).c_str(), rank, e.wall_seconds, static_cast<long long>(e.steps));
    std::cout << line << std::endl;
    return;
  }
  if (e.end == ExecutionEnd::failed) {
    note_failure(k, e.failure);
  }
  const JobRecord record{e.end == ExecutionEnd::done ? JobStatus::done : JobStatus::failed, rank,
                         e.wall_seconds, e.steps, e.failure};
  std::optional<core::JobState> finished;
  if (e.end == ExecutionEnd::done) {
    finished =
        files_.read_job_state(files_.result(job.hash), job.hash, describe(job) + " runs again");
    if (!finished) {
      schedule_.requeue(k);
      return;
    }
  }
  write_to_store([&] {
    if (finished) {
      store_.write_done(job, finished->result, record);
    } else {
      store_.write_failed(job, record);
    }
  });
  if (e.end == ExecutionEnd::done) {
    particle_steps_ += static_cast<double>(job.grains) * static_cast<double>(e.steps);
    busy_seconds_ += e.wall_seconds;
    model_seconds_done_ += model_seconds_[k];
  }
  schedule_.finish(k, record.status);
  std::snprintf(line, sizeof line, "[%s] %s on rank %d: %.1f s, %lld steps%s, %s",
                status_name(record.status), describe(job).c_str(), rank, e.wall_seconds,
                static_cast<long long>(e.steps), e.resumed ? " (resumed)" : "",
                e.end == ExecutionEnd::done ? e.outcome.c_str() : e.failure.c_str());
  std::cout << line << std::endl;
  record_blocked();
}

void Master::inform_watchers() {
  lock_.keep();
  const bool due = seconds_since(last_status_) >= options_.status_seconds;
  if (due) {
    last_status_ = Clock::now();
    const Progress p = progress(true);
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s status: %zu done, %zu running, %zu failed, %zu remaining; about %.0f s left "
                  "at %.3g particle-steps/s per worker",
                  local_time(p.updated).c_str(), p.done, p.running_jobs, p.failed, p.remaining,
                  p.seconds_left, p.particle_steps_per_second);
    std::cout << line << std::endl;
  }
  if (due || changed_) {
    publish(true);
  }
}

int Master::finish() {
  const double wall = seconds_since(begin_);
  const double cpu = process_cpu_seconds();
  const bool complete = schedule_.pending() == 0 && schedule_.running() == 0;
  std::cout << "jamcampaign: " << plan_.name << (complete ? " complete" : " stopped") << ": "
            << schedule_.done() << " done, " << schedule_.failed() << " failed, "
            << schedule_.pending() + schedule_.running() << " left; wall " << wall
            << " s; rank 0's CPU " << cpu << " s (its worker's jobs included)" << std::endl;
  for (const auto& [k, reason] : failures_) {
    std::cout << "  failed: " << describe(plan_.jobs[k]) << ": " << reason << "\n";
  }
  if (!complete) {
    publish(false);
    std::cout << "jamcampaign: interrupted; run the same command to resume" << std::endl;
    return ExitStatus::interrupted;
  }
  files_.remove_all();
  std::filesystem::remove(options_.store_path + ".lock");
  return schedule_.failed() > 0 ? ExitStatus::complete_with_failures : ExitStatus::complete;
}

void Master::note_failure(std::size_t k, const std::string& reason) {
  failures_.emplace_back(k, reason);
}

Progress Master::progress(bool running) const {
  Progress p;
  p.campaign = plan_.name;
  p.hash = plan_.hash;
  p.host = host_name();
  p.pid = static_cast<long>(getpid());
  p.workers = workers_;
  p.running = running;
  p.started = started_;
  p.updated = unix_seconds();
  p.status_seconds = options_.status_seconds;
  p.jobs = plan_.jobs.size();
  p.done = schedule_.done();
  p.running_jobs = schedule_.running();
  p.failed = schedule_.failed();
  p.remaining = schedule_.pending();
  p.running_list = running_;
  for (const auto& [k, reason] : failures_) {
    p.failures.push_back(describe(plan_.jobs[k]) + ": " + reason);
  }
  p.particle_steps_this_run = particle_steps_;
  p.worker_seconds_this_run = busy_seconds_;
  p.throughput_measured = busy_seconds_ > 0.0;
  p.particle_steps_per_second =
      p.throughput_measured ? particle_steps_ / busy_seconds_ : measured_particle_steps_per_second;
  p.remaining_particle_steps = schedule_.remaining_particle_steps();
  const double measured_over_model = p.throughput_measured && model_seconds_done_ > 0.0
                                         ? busy_seconds_ / model_seconds_done_
                                         : 1.0;
  std::vector<double> job_seconds(model_seconds_.size());
  for (std::size_t k = 0; k < job_seconds.size(); ++k) {
    job_seconds[k] = model_seconds_[k] * measured_over_model;
  }
  p.seconds_left =
      seconds_left(schedule_.remaining(job_seconds), job_seconds, running_, p.updated, workers_);
  return p;
}

// A snapshot that cannot be written costs the watchers, not the campaign: no exception.
void Master::publish(bool running) {
  changed_ = false;
  try {
    write_file_atomically(files_.status(), progress_json(progress(running)).dump(1) + "\n",
                          "progress snapshot");
  } catch (const std::exception& e) {
    std::cerr << "jamcampaign: " << e.what() << std::endl;
  }
}

// Writes finished work the store does not hold yet (the master stopped between a worker's
// result file and the store write, or the store was rebuilt); returns every job's status. A
// store that cannot be written is rebuilt once.
std::vector<JobStatus> Master::import_job_files() {
  write_to_store([&] { import_once(); });
  std::vector<JobStatus> status(plan_.jobs.size());
  for (std::size_t k = 0; k < status.size(); ++k) {
    status[k] = store_.status(k);
  }
  return status;
}

void Master::import_once() {
  for (const auto& job : plan_.jobs) {
    if (store_.status(job.index) != JobStatus::pending) {
      continue;
    }
    if (std::filesystem::exists(files_.result(job.hash))) {
      // A damaged result is set aside, and the job runs again.
      if (const auto finished = files_.read_job_state(files_.result(job.hash), job.hash,
                                                      describe(job) + " runs again")) {
        store_.write_done(job, finished->result,
                          {JobStatus::done, -1, 0.0, finished->result.steps, ""});
      }
    } else if (std::filesystem::exists(files_.failure(job.hash))) {
      const JobFailure f = files_.read_failure(job.hash);
      store_.write_failed(job, {JobStatus::failed, -1, f.wall_seconds, f.steps, f.reason});
    }
  }
  // A job still to run starts from a finished job's result file: one lost or damaged makes
  // that job run again first.
  std::vector<bool> verified(plan_.jobs.size(), false);
  for (const auto& job : plan_.jobs) {
    if (store_.status(job.index) != JobStatus::pending || !job.source) {
      continue;
    }
    const PlannedJob& source = plan_.jobs[job.source->job];
    if (verified[source.index] || store_.status(source.index) != JobStatus::done) {
      continue;
    }
    const std::filesystem::path result = files_.result(source.hash);
    const std::string again = describe(source) + " runs again for the jobs that start from it";
    if (!std::filesystem::exists(result)) {
      std::cerr << "jamcampaign: " << result.string() << " is missing; " << again << std::endl;
      store_.forget(source);
    } else if (files_.read_job_state(result, source.hash, again)) {
      verified[source.index] = true;
    } else {
      store_.forget(source);
    }
  }
}

// A write that fails (a store damaged by an earlier kill) sets the store aside and makes it
// anew from the job files, which hold every finished job until the campaign is complete, this
// one included.
template <class Write>
void Master::write_to_store(Write&& write) {
  try {
    write();
  } catch (const StoreUnwritable&) {
    throw;
  } catch (const StoreError& e) {
    set_aside_store(options_.store_path, std::string("cannot write the store: ") + e.what());
    store_ = Store(options_.store_path, plan_);
    import_once();
  }
}

void Master::record_blocked() {
  for (const auto& blocked : schedule_.take_blocked()) {
    const PlannedJob& job = plan_.jobs[blocked.job];
    files_.write_failure(job.hash, {blocked.reason, 0.0, 0});
    write_to_store([&] {
      store_.write_failed(job, {JobStatus::failed, -1, 0.0, 0, blocked.reason});
    });
    note_failure(blocked.job, blocked.reason);
    changed_ = true;
    std::cout << "[failed] " << describe(job) << ": " << blocked.reason << std::endl;
  }
}

}  // namespace jam::campaign
