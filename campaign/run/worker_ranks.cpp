#include "run/worker_ranks.hpp"

#include <algorithm>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "run/interrupts.hpp"
#include "run/job_files.hpp"

namespace jam::campaign {

namespace {

enum Tag : int { job_tag = 1, stop_tag = 2, report_tag = 3 };

constexpr std::int64_t release_job = -1;

nlohmann::json to_json(const JobReport& report) {
  const Execution& e = report.execution;
  return {{"job", report.job},    {"end", static_cast<int>(e.end)},
          {"failure", e.failure}, {"wall_seconds", e.wall_seconds},
          {"steps", e.steps},     {"outcome", e.outcome},
          {"resumed", e.resumed}};
}

JobReport from_json(const nlohmann::json& j) {
  JobReport report;
  report.job = j.at("job").get<std::size_t>();
  Execution& e = report.execution;
  e.end = static_cast<ExecutionEnd>(j.at("end").get<int>());
  e.failure = j.at("failure").get<std::string>();
  e.wall_seconds = j.at("wall_seconds").get<double>();
  e.steps = j.at("steps").get<std::int64_t>();
  e.outcome = j.at("outcome").get<std::string>();
  e.resumed = j.at("resumed").get<bool>();
  return report;
}

void exit_if_launcher_lost() {
  if (launcher_lost()) {
    std::cerr << "jamcampaign: the MPI launcher is gone; stopping this rank" << std::endl;
    std::_Exit(ExitStatus::error);
  }
}

// A message from rank 0 with any tag, waited for without spinning.
MPI_Status wait_for_master(MPI_Comm comm) {
  for (;;) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, comm, &arrived, &status);
    if (arrived) {
      return status;
    }
    exit_if_launcher_lost();
    std::this_thread::sleep_for(poll_pause);
  }
}

}  // namespace

Workers::Workers(LocalWorker& local, MPI_Comm comm) : local_(local), comm_(comm) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  busy_.assign(static_cast<std::size_t>(ranks), false);
}

bool Workers::any_busy() const {
  return std::any_of(busy_.begin(), busy_.end(), [](bool b) { return b; });
}

void Workers::start(int rank, std::size_t job) {
  busy_.at(static_cast<std::size_t>(rank)) = true;
  if (rank == 0) {
    local_.start(job);
    return;
  }
  const auto index = static_cast<std::int64_t>(job);
  MPI_Send(&index, 1, MPI_INT64_T, rank, job_tag, comm_);
}

void Workers::stop_all() {
  for (int rank = 0; rank < count(); ++rank) {
    if (idle(rank)) {
      continue;
    }
    if (rank == 0) {
      local_.request_stop();
    } else {
      MPI_Send(nullptr, 0, MPI_BYTE, rank, stop_tag, comm_);
    }
  }
}

void Workers::release_all() {
  for (int rank = 1; rank < count(); ++rank) {
    MPI_Send(&release_job, 1, MPI_INT64_T, rank, job_tag, comm_);
  }
}

std::pair<int, JobReport> Workers::wait(const std::function<void()>& on_idle) {
  for (;;) {
    // The local worker's report wakes this wait at once; remote ones are looked for each pause.
    if (auto report = local_.wait_for_report(poll_pause)) {
      busy_[0] = false;
      return {0, std::move(*report)};
    }
    if (count() > 1) {
      int arrived = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, report_tag, comm_, &arrived, &status);
      if (arrived) {
        int length = 0;
        MPI_Get_count(&status, MPI_CHAR, &length);
        std::string text(static_cast<std::size_t>(length), '\0');
        MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, report_tag, comm_,
                 MPI_STATUS_IGNORE);
        busy_.at(static_cast<std::size_t>(status.MPI_SOURCE)) = false;
        return {status.MPI_SOURCE, from_json(nlohmann::json::parse(text))};
      }
      exit_if_launcher_lost();
    }
    if (on_idle) {
      on_idle();
    }
  }
}

void serve_jobs(const CampaignPlan& plan, const RunOptions& options, MPI_Comm comm) {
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
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  const ExecutionControl control{options.checkpoint_seconds, stop_requested, rank,
                                 live_seconds(options.status_seconds)};
  for (;;) {
    const MPI_Status status = wait_for_master(comm);
    if (status.MPI_TAG == stop_tag) {  // a stop that crossed the end of a job
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, stop_tag, comm, MPI_STATUS_IGNORE);
      continue;
    }
    std::int64_t job = release_job;
    MPI_Recv(&job, 1, MPI_INT64_T, 0, job_tag, comm, MPI_STATUS_IGNORE);
    if (job == release_job) {
      return;
    }
    if (!files) {
      files.emplace(options.store_path);
    }
    const auto index = static_cast<std::size_t>(job);
    const std::string text = to_json({index, execute_job(plan, index, *files, control)}).dump();
    MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, 0, report_tag, comm);
  }
}

}  // namespace jam::campaign
