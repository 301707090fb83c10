#include "run/campaign_run.hpp"

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "plan/cost_estimate.hpp"
#include "protocol/job_state_file.hpp"
#include "run/interrupts.hpp"
#include "run/job_execution.hpp"
#include "run/job_files.hpp"
#include "run/scheduler.hpp"
#include "run/set_aside.hpp"
#include "run/store_lock.hpp"
#include "store/store.hpp"

namespace jam::campaign {

namespace {

using Clock = std::chrono::steady_clock;

enum Tag : int { job_tag = 1, stop_tag = 2, report_tag = 3 };

/// How long a waiting rank sleeps between looks at its messages: it must not burn a core that
/// a worker needs (Open MPI's blocking receive spins).
constexpr auto poll_pause = std::chrono::milliseconds(5);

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

// Moves a damaged store aside, so that a new one can be built from the job files.
void set_aside_store(const std::string& path, const std::string& why) {
  const std::filesystem::path aside = set_aside(path, "damaged");
  std::filesystem::remove(write_marker(path));
  std::cout << "jamcampaign: " << why << "; moved to " << aside.string()
            << ", rebuilding the store from " << path << ".jobs/" << std::endl;
}

// Opens the store, rebuilding a damaged one.
Store open_store(const CampaignPlan& plan, const std::string& path) {
  try {
    return Store(path, plan);
  } catch (const StoreDamaged& e) {
    set_aside_store(path, e.what());
    return Store(path, plan);
  }
}

// The master's side: the store, the schedule, the progress lines.
class Master {
 public:
  Master(const CampaignPlan& plan, const RunOptions& options, int ranks)
      : plan_(plan),
        options_(options),
        lock_(options.store_path),
        files_(options.store_path),
        store_(open_store(plan, options.store_path)),
        schedule_(plan, import_job_files()),
        ranks_(ranks) {
    for (const auto& job : plan.jobs) {
      if (store_.status(job.index) == JobStatus::failed) {
        note_failure(job.index, store_.failure(job.index));
      }
    }
    record_blocked();
  }

  Scheduler& schedule() { return schedule_; }
  const JobFiles& files() const { return files_; }

  void announce() const {
    std::cout << "jamcampaign: store " << options_.store_path << ": " << schedule_.done()
              << " done, " << schedule_.failed() << " failed, " << schedule_.pending()
              << " to run on " << std::max(ranks_ - 1, 1) << (ranks_ > 2 ? " workers" : " worker")
              << std::endl;
  }

  void record(std::size_t k, int rank, const Execution& e) {
    const PlannedJob& job = plan_.jobs[k];
    char line[512];
    if (e.end == ExecutionEnd::interrupted) {
      schedule_.requeue(k);
      ++interrupted_;
      std::snprintf(line, sizeof line,
                    "[interrupted] %s on rank %d after %.1f s, %lld steps: "
                    "checkpointed",
                    describe(job).c_str(), rank, e.wall_seconds, static_cast<long long>(e.steps));
      std::cout << line << std::endl;
      return;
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
    }
    schedule_.finish(k, record.status);
    std::snprintf(line, sizeof line, "[%s] %s on rank %d: %.1f s, %lld steps%s, %s",
                  status_name(record.status), describe(job).c_str(), rank, e.wall_seconds,
                  static_cast<long long>(e.steps), e.resumed ? " (resumed)" : "",
                  e.end == ExecutionEnd::done ? e.outcome.c_str() : e.failure.c_str());
    std::cout << line << std::endl;
    record_blocked();
  }

  void status_line_if_due() {
    if (seconds_since(last_status_) < options_.status_seconds) {
      return;
    }
    last_status_ = Clock::now();
    const double rate =
        busy_seconds_ > 0.0 ? particle_steps_ / busy_seconds_ : measured_particle_steps_per_second;
    const double left = schedule_.remaining_particle_steps() / rate / std::max(ranks_ - 1, 1);
    char line[256];
    std::snprintf(line, sizeof line,
                  "status: %zu done, %zu running, %zu failed, %zu remaining; about %.0f s left "
                  "at %.3g particle-steps/s per worker",
                  schedule_.done(), schedule_.running(), schedule_.failed(), schedule_.pending(),
                  left, rate);
    std::cout << line << std::endl;
  }

  int finish(Clock::time_point begin) {
    const double wall = seconds_since(begin);
    const double cpu = process_cpu_seconds();
    const bool complete = schedule_.pending() == 0 && schedule_.running() == 0;
    std::cout << "jamcampaign: " << plan_.name << (complete ? " complete" : " stopped") << ": "
              << schedule_.done() << " done, " << schedule_.failed() << " failed, "
              << schedule_.pending() + schedule_.running() << " left; wall " << wall
              << " s; this rank's CPU " << cpu << " s" << std::endl;
    for (const auto& [k, reason] : failures_) {
      std::cout << "  failed: " << describe(plan_.jobs[k]) << ": " << reason << "\n";
    }
    if (!complete) {
      std::cout << "jamcampaign: interrupted; run the same command to resume" << std::endl;
      return ExitStatus::interrupted;
    }
    files_.remove_all();
    std::filesystem::remove(options_.store_path + ".lock");
    return schedule_.failed() > 0 ? ExitStatus::complete_with_failures : ExitStatus::complete;
  }

  void note_failure(std::size_t k, const std::string& reason) { failures_.emplace_back(k, reason); }

 private:
  std::vector<JobStatus> statuses() const {
    std::vector<JobStatus> s(plan_.jobs.size());
    for (std::size_t k = 0; k < s.size(); ++k) {
      s[k] = store_.status(k);
    }
    return s;
  }

  // Writes finished work the store does not hold yet (the master stopped between a worker's
  // result file and the store write, or the store was rebuilt); returns every job's status. A
  // store that cannot be written is rebuilt once.
  std::vector<JobStatus> import_job_files() {
    try {
      import_once();
    } catch (const StoreUnwritable&) {
      throw;
    } catch (const StoreError& e) {
      set_aside_store(options_.store_path, std::string("cannot write the store: ") + e.what());
      store_ = Store(options_.store_path, plan_);
      import_once();
    }
    return statuses();
  }

  void import_once() {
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

  // A write that fails (a store damaged by an earlier kill) rebuilds the store from the job
  // files, which hold every finished job until the campaign is complete, this one included.
  template <class Write>
  void write_to_store(Write&& write) {
    try {
      write();
    } catch (const StoreUnwritable&) {
      throw;
    } catch (const StoreError& e) {
      set_aside_store(options_.store_path, std::string("cannot write the store: ") + e.what());
      store_ = Store(options_.store_path, plan_);
      import_job_files();
    }
  }

  void record_blocked() {
    for (const auto& blocked : schedule_.take_blocked()) {
      const PlannedJob& job = plan_.jobs[blocked.job];
      files_.write_failure(job.hash, {blocked.reason, 0.0, 0});
      write_to_store([&] {
        store_.write_failed(job, {JobStatus::failed, -1, 0.0, 0, blocked.reason});
      });
      note_failure(blocked.job, blocked.reason);
      std::cout << "[failed] " << describe(plan_.jobs[blocked.job]) << ": " << blocked.reason
                << std::endl;
    }
  }

  const CampaignPlan& plan_;
  const RunOptions& options_;
  StoreLock lock_;
  JobFiles files_;
  Store store_;
  Scheduler schedule_;
  int ranks_;
  std::size_t interrupted_ = 0;
  double particle_steps_ = 0.0, busy_seconds_ = 0.0;
  Clock::time_point last_status_ = Clock::now();
  std::vector<std::pair<std::size_t, std::string>> failures_;
};

nlohmann::json to_json(std::size_t job, const Execution& e) {
  return {{"job", job},           {"end", static_cast<int>(e.end)},
          {"failure", e.failure}, {"wall_seconds", e.wall_seconds},
          {"steps", e.steps},     {"outcome", e.outcome},
          {"resumed", e.resumed}};
}

Execution from_json(const nlohmann::json& j) {
  Execution e;
  e.end = static_cast<ExecutionEnd>(j.at("end").get<int>());
  e.failure = j.at("failure").get<std::string>();
  e.wall_seconds = j.at("wall_seconds").get<double>();
  e.steps = j.at("steps").get<std::int64_t>();
  e.outcome = j.at("outcome").get<std::string>();
  e.resumed = j.at("resumed").get<bool>();
  return e;
}

// Waits, without spinning, for a message from source (any rank when MPI_ANY_SOURCE) with any tag.
// A rank whose launcher died exits: the store is closed between writes and the job files hold
// every finished job and checkpoint, so the same command resumes.
MPI_Status wait_for_message(MPI_Comm comm, int source, const std::function<void()>& on_idle) {
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(source, MPI_ANY_TAG, comm, &arrived, &status);
    if (arrived) {
      return status;
    }
    if (launcher_lost()) {
      std::cerr << "jamcampaign: the MPI launcher is gone; stopping this rank" << std::endl;
      std::_Exit(ExitStatus::error);
    }
    if (on_idle) {
      on_idle();
    }
    std::this_thread::sleep_for(poll_pause);
  }
}

int run_alone(const CampaignPlan& plan, const RunOptions& options) {
  const auto begin = Clock::now();
  Master master(plan, options, 1);
  master.announce();
  const ExecutionControl control{options.checkpoint_seconds, interrupt_requested};
  while (!interrupt_requested()) {
    const auto k = master.schedule().next();
    if (!k) {
      break;
    }
    const Execution e = execute_job(plan, *k, master.files(), control);
    if (e.end == ExecutionEnd::failed) {
      master.note_failure(*k, e.failure);
    }
    master.record(*k, 0, e);
    master.status_line_if_due();
  }
  return master.finish(begin);
}

int run_master(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm, int ranks) {
  const auto begin = Clock::now();
  Master master(plan, options, ranks);
  master.announce();
  std::vector<std::optional<std::size_t>> running(static_cast<std::size_t>(ranks));
  bool stopping = false;
  for (;;) {
    if (!stopping && interrupt_requested()) {
      stopping = true;
      for (int r = 1; r < ranks; ++r) {
        if (running[static_cast<std::size_t>(r)]) {
          MPI_Send(nullptr, 0, MPI_BYTE, r, stop_tag, comm);
        }
      }
    }
    for (int r = 1; r < ranks && !stopping; ++r) {
      if (running[static_cast<std::size_t>(r)]) {
        continue;
      }
      const auto k = master.schedule().next();
      if (!k) {
        break;
      }
      const auto job = static_cast<std::int64_t>(*k);
      MPI_Send(&job, 1, MPI_INT64_T, r, job_tag, comm);
      running[static_cast<std::size_t>(r)] = *k;
    }
    const bool busy = std::any_of(running.begin(), running.end(), [](auto& j) { return j; });
    if (!busy) {
      break;
    }
    const MPI_Status status = wait_for_message(comm, MPI_ANY_SOURCE, [&] {
      master.status_line_if_due();
      if (!stopping && interrupt_requested()) {
        stopping = true;
        for (int r = 1; r < ranks; ++r) {
          if (running[static_cast<std::size_t>(r)]) {
            MPI_Send(nullptr, 0, MPI_BYTE, r, stop_tag, comm);
          }
        }
      }
    });
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, report_tag, comm, MPI_STATUS_IGNORE);
    const nlohmann::json report = nlohmann::json::parse(text);
    const auto k = report.at("job").get<std::size_t>();
    const Execution e = from_json(report);
    if (e.end == ExecutionEnd::failed) {
      master.note_failure(k, e.failure);
    }
    master.record(k, status.MPI_SOURCE, e);
    running[static_cast<std::size_t>(status.MPI_SOURCE)].reset();
    if (e.end == ExecutionEnd::interrupted && !stopping) {
      // A signal that reached a worker stops the whole campaign (else the job would come back).
      stopping = true;
      for (int r = 1; r < ranks; ++r) {
        if (running[static_cast<std::size_t>(r)]) {
          MPI_Send(nullptr, 0, MPI_BYTE, r, stop_tag, comm);
        }
      }
    }
  }
  const std::int64_t exit_job = -1;
  for (int r = 1; r < ranks; ++r) {
    MPI_Send(&exit_job, 1, MPI_INT64_T, r, job_tag, comm);
  }
  return master.finish(begin);
}

void run_worker(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm) {
  // The job folder is the master's to create, once it has accepted the store: a refused store
  // path gets nothing written beside it.
  std::optional<JobFiles> files;
  const auto stop_requested = [comm] {
    if (interrupt_requested() || launcher_lost()) {
      return true;
    }
    int arrived = 0;
    MPI_Iprobe(0, stop_tag, comm, &arrived, MPI_STATUS_IGNORE);
    if (arrived) {
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, stop_tag, comm, MPI_STATUS_IGNORE);
    }
    return arrived != 0;
  };
  const ExecutionControl control{options.checkpoint_seconds, stop_requested};
  for (;;) {
    const MPI_Status status = wait_for_message(comm, 0, {});
    if (status.MPI_TAG == stop_tag) {  // a stop that crossed the end of a job
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, stop_tag, comm, MPI_STATUS_IGNORE);
      continue;
    }
    std::int64_t job = -1;
    MPI_Recv(&job, 1, MPI_INT64_T, 0, job_tag, comm, MPI_STATUS_IGNORE);
    if (job < 0) {
      return;
    }
    if (!files) {
      files.emplace(options.store_path);
    }
    const Execution e = execute_job(plan, static_cast<std::size_t>(job), *files, control);
    const std::string text = to_json(static_cast<std::size_t>(job), e).dump();
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, report_tag, comm);
  }
}

}  // namespace

int run_campaign(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  if (ranks > 1) {
    remember_launcher();
  }
  // The master opens the store first; if it cannot, every rank stops with its status.
  int status = ExitStatus::complete;
  if (rank == 0) {
    try {
      // Whatever is at the store path and is not this campaign's store is refused before anything
      // is written beside it (no lock file, no job folder).
      inspect_store(options.store_path, plan);
      status = ranks == 1 ? run_alone(plan, options) : run_master(plan, options, comm, ranks);
    } catch (const StoreError& e) {
      // Refused before any job was handed out (not this campaign's store, one in use, or a
      // folder this process may not write): the workers are idle and exit cleanly.
      if (!dynamic_cast<const StoreMismatch*>(&e) && !dynamic_cast<const StoreBusy*>(&e) &&
          !dynamic_cast<const StoreUnwritable*>(&e)) {
        throw;
      }
      std::cerr << "jamcampaign: " << e.what() << std::endl;
      status = dynamic_cast<const StoreMismatch*>(&e) ? ExitStatus::bad_input : ExitStatus::error;
      const std::int64_t exit_job = -1;
      for (int r = 1; r < ranks; ++r) {
        MPI_Send(&exit_job, 1, MPI_INT64_T, r, job_tag, comm);
      }
    }
  } else {
    run_worker(plan, options, comm);
  }
  MPI_Bcast(&status, 1, MPI_INT, 0, comm);
  return status;
}

}  // namespace jam::campaign
