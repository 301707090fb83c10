#include "run/local_worker.hpp"

#include "run/interrupts.hpp"
#include "run/job_files.hpp"

namespace jam::campaign {

LocalWorker::LocalWorker(const CampaignPlan& plan, const std::string& store_path,
                         double checkpoint_seconds, double live_seconds)
    : plan_(plan),
      store_path_(store_path),
      checkpoint_seconds_(checkpoint_seconds),
      live_seconds_(live_seconds),
      thread_([this] { serve(); }) {}

LocalWorker::~LocalWorker() {
  {
    const std::lock_guard lock(mutex_);
    quit_ = true;
  }
  stop_.store(true);
  changed_.notify_all();
  thread_.join();
}

void LocalWorker::start(std::size_t job) {
  {
    const std::lock_guard lock(mutex_);
    stop_.store(false);
    job_ = job;
  }
  changed_.notify_all();
}

void LocalWorker::request_stop() {
  stop_.store(true);
}

std::optional<JobReport> LocalWorker::wait_for_report(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  changed_.wait_for(lock, timeout, [this] { return report_ || error_; });
  if (error_) {
    std::rethrow_exception(std::exchange(error_, nullptr));
  }
  return std::exchange(report_, std::nullopt);
}

void LocalWorker::serve() {
  // The job folder is the master's to create, once it has accepted the store.
  std::optional<JobFiles> files;
  const ExecutionControl control{
      checkpoint_seconds_,
      [this] { return stop_.load() || interrupt_requested() || launcher_lost(); }, 0,
      live_seconds_};
  for (;;) {
    std::size_t job = 0;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [this] { return quit_ || job_; });
      if (quit_) {
        return;
      }
      job = *std::exchange(job_, std::nullopt);
    }
    JobReport report{job, {}};
    std::exception_ptr error;
    try {
      if (!files) {
        files.emplace(store_path_);
      }
      report.execution = execute_job(plan_, job, *files, control);
    } catch (...) {
      error = std::current_exception();
    }
    {
      const std::lock_guard lock(mutex_);
      if (error) {
        error_ = error;
      } else {
        report_ = std::move(report);
      }
    }
    changed_.notify_all();
  }
}

}  // namespace jam::campaign
