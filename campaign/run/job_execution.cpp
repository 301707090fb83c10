#include "run/job_execution.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "protocol/job_runner.hpp"
#include "protocol/job_state_file.hpp"
#include "run/atomic_file.hpp"
#include "run/live_job.hpp"
#include "run/step_slice.hpp"
#include "run/test_freeze.hpp"

namespace jam::campaign {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

core::State source_specimen(const CampaignPlan& plan, const PlannedJob& job,
                            const JobFiles& files) {
  const PlannedJob& source = plan.jobs[job.source->job];
  const core::JobState finished = core::read_job_state_file(files.result(source.hash).string());
  for (const auto& specimen : finished.result.specimens) {
    if (specimen.name == job.source->specimen) {
      return specimen.state;
    }
  }
  throw std::runtime_error("job " + std::to_string(source.index) + " (" + source.set + " " +
                           std::to_string(source.set_index) + ") saved no specimen '" +
                           job.source->specimen + "'");
}

// The runner's state, marked with its job's hash.
core::JobState saved(const core::JobRunner& runner, const PlannedJob& job) {
  core::JobState state = runner.save();
  state.job_identity = job.hash;
  return state;
}

// Job-file I/O: its errors are the run's, not the job's.
template <class Io>
auto job_file(const std::string& what, Io&& io) {
  try {
    return io();
  } catch (const std::exception& e) {
    throw JobFileError(what + ": " + e.what());
  }
}

// Starts the job's runner: from its checkpoint (then resumed, with the wall time of its earlier
// runs [s]), from the result of the job it starts from, or from its first stage.
void start_runner(const CampaignPlan& plan, const PlannedJob& job, const JobFiles& files,
                  std::optional<core::JobRunner>& runner, Execution& execution,
                  double& earlier_seconds) {
  const std::filesystem::path checkpoint = files.checkpoint(job.hash);
  std::optional<core::JobState> resumed;
  if (std::filesystem::exists(checkpoint)) {
    resumed = job_file("checkpoint", [&] {
      return files.read_job_state(checkpoint, job.hash,
                                  "job " + std::to_string(job.index) + " restarts from its start");
    });
  }
  if (resumed) {
    runner.emplace(job.job, *resumed);
    execution.resumed = true;
    earlier_seconds = files.earlier_wall_seconds(job.hash);
  } else if (job.source) {
    runner.emplace(
        job.job, job_file("starting specimen", [&] { return source_specimen(plan, job, files); }));
  } else {
    runner.emplace(job.job);
  }
}

// Writes what --status shows of a running job: its stage, strain, stresses and rate [steps/s].
void write_live_state(const PlannedJob& job, const JobFiles& files, int rank,
                      const core::JobResult& result, double rate) {
  job_file("live state", [&] {
    write_file_atomically(files.live(job.hash),
                          live_job_json(live_job(job, rank, result, rate)).dump(), "live state");
    return 0;
  });
}

}  // namespace

double live_seconds(double status_seconds) {
  return std::clamp(0.5 * status_seconds, 1.0, 5.0);
}

Execution execute_job(const CampaignPlan& plan, std::size_t index, const JobFiles& files,
                      const ExecutionControl& control) {
  const PlannedJob& job = plan.jobs.at(index);
  const auto begin = Clock::now();
  double earlier_seconds = 0.0;  // of earlier runs, up to the checkpoint this one resumes
  const auto wall_seconds = [&] { return earlier_seconds + seconds_since(begin); };
  Execution execution;
  const std::filesystem::path checkpoint = files.checkpoint(job.hash);
  std::int64_t steps = 0;
  try {
    std::optional<core::JobRunner> runner;
    start_runner(plan, job, files, runner, execution, earlier_seconds);
    std::int64_t slice = kFirstSlice;
    auto last_checkpoint = Clock::now();
    auto last_live = Clock::now();
    std::int64_t steps_at_live = runner->result().steps;
    steps = steps_at_live;
    const auto write_checkpoint = [&] {
      job_file("checkpoint", [&] {
        core::write_job_state_file(checkpoint.string(), saved(*runner, job));
        files.write_earlier_wall_seconds(job.hash, wall_seconds());
        return 0;
      });
      last_checkpoint = Clock::now();
    };
    const auto write_live = [&] {
      const double rate = static_cast<double>(steps - steps_at_live) / seconds_since(last_live);
      write_live_state(job, files, control.rank, runner->result(), rate);
      last_live = Clock::now();
      steps_at_live = steps;
    };
    auto slice_begin = Clock::now();
    while (!runner->run(slice)) {
      const std::int64_t slice_steps = runner->result().steps - steps;
      steps = runner->result().steps;
      slice = next_slice(slice, seconds_since(slice_begin));
      if (seconds_since(last_live) >= control.live_seconds) {
        write_live();
      }
      count_steps_for_test(slice_steps);
      const auto stop_wanted = [&] { return control.stop_requested && control.stop_requested(); };
      bool stop = stop_wanted();
      if (!stop && test_freeze_due()) {
        write_checkpoint();
        write_live();  // what --status shows of the job while it is stopped
        freeze_for_test();
        stop = stop_wanted();  // a signal sent while stopped is handled on continuing
      }
      if (stop || seconds_since(last_checkpoint) >= control.checkpoint_seconds) {
        write_checkpoint();
      }
      slice_begin = Clock::now();
      if (stop) {
        std::filesystem::remove(files.live(job.hash));
        execution.end = ExecutionEnd::interrupted;
        execution.steps = steps;
        execution.wall_seconds = wall_seconds();
        return execution;
      }
    }
    count_steps_for_test(runner->result().steps - steps);  // the job's last slice
    const core::JobResult& result = runner->result();
    execution.steps = result.steps;
    if (!result.outcomes.empty()) {
      execution.outcome = std::string(core::stage_name(result.outcomes.back().stage)) + ": " +
                          core::outcome_name(result.outcomes.back().outcome);
    }
    job_file("result", [&] {
      core::write_job_state_file(files.result(job.hash).string(), saved(*runner, job));
      return 0;
    });
    std::filesystem::remove(checkpoint);
    std::filesystem::remove(files.live(job.hash));
    files.forget_earlier_runs(job.hash);
    execution.end = ExecutionEnd::done;
  } catch (const JobFileError&) {
    throw;
  } catch (const std::exception& e) {
    execution.end = ExecutionEnd::failed;
    execution.failure = e.what();
    execution.steps = steps;
    execution.wall_seconds = wall_seconds();
    job_file("failure record", [&] {
      files.write_failure(job.hash, {execution.failure, execution.wall_seconds, steps});
      return 0;
    });
    std::filesystem::remove(checkpoint);
    std::filesystem::remove(files.live(job.hash));
    files.forget_earlier_runs(job.hash);
    return execution;
  }
  execution.wall_seconds = wall_seconds();
  return execution;
}

}  // namespace jam::campaign
