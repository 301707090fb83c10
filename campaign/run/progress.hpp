#pragma once
/// @file
/// A running campaign's progress as its master publishes it: a small JSON file in the store's
/// job folder (STORE.jobs/status.json), replaced atomically at every change, which
/// jamcampaign --status reads without touching the HDF5 store the master writes.

#include <cstddef>
#include <ctime>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace jam::campaign {

/// One job being run.
struct RunningJob {
  std::size_t job = 0;
  std::string name;    ///< "job 12 (dense 3)"
  int rank = 0;        ///< the rank whose worker runs it
  double since = 0.0;  ///< when it was handed out [s since 1970]
};

/// The master's snapshot.
struct Progress {
  std::string campaign, hash, host;
  long pid = 0;
  int workers = 1;
  bool running = true;           ///< false once the master has stopped (interrupted)
  double started = 0.0;          ///< this run's start [s since 1970]
  double updated = 0.0;          ///< this snapshot [s since 1970]
  double status_seconds = 60.0;  ///< the interval at which the master refreshes it [s]
  std::size_t jobs = 0, done = 0, running_jobs = 0, failed = 0, remaining = 0;
  std::vector<RunningJob> running_list;
  std::vector<std::string> failures;  ///< "job 12 (dense 3): reason"
  double particle_steps_this_run = 0.0;
  double worker_seconds_this_run = 0.0;    ///< wall time of the jobs that ended [s]
  double particle_steps_per_second = 0.0;  ///< per worker: measured this run, else assumed
  bool throughput_measured = false;
  double remaining_particle_steps = 0.0;  ///< estimated, pending and running jobs
  double seconds_left = 0.0;              ///< estimated wall time to the end [s]
};

/// The snapshot as JSON: one key per field, by its name.
nlohmann::json progress_json(const Progress& progress);
/// Throws nlohmann::json::exception when a field is missing or of the wrong type.
Progress progress_from_json(const nlohmann::json& j);

/// Estimated wall time to a campaign's end [s]. seconds_not_done is the sum of job_seconds (one
/// worker's seconds per job, already scaled to this machine) over the pending and running jobs;
/// each running job's time between its hand-out and now [s since 1970] is taken off (a job past
/// its estimate counts as ending now), and the rest is shared among the workers, but never ends
/// before the running job with the most left. Throws std::out_of_range for a running job that
/// job_seconds does not have.
double seconds_left(double seconds_not_done, const std::vector<double>& job_seconds,
                    const std::vector<RunningJob>& running, double now, int workers);

/// What a snapshot says of its master at now [s since 1970]: "stopped" (it ended before the
/// campaign's end), "killed" (on this host, no jamcampaign runs with its pid, or the pid is this
/// process's own), "silent" (no refresh for three status intervals and 30 s: another host's
/// master probably killed) or "running".
std::string master_state(const Progress& progress, double now);

/// Seconds since 1970, now.
double unix_seconds();
/// "2026-12-17 14:03:12" in local time.
std::string local_time(double unix_seconds);

}  // namespace jam::campaign
