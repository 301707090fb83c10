#pragma once
/// @file
/// jamcampaign --status STORE: a campaign's progress, read without disturbing a run that is
/// writing the store (from any machine that sees the store's folder).

#include <ostream>
#include <string>

namespace jam::campaign {

/// How --status prints.
struct StatusRequest {
  bool json = false;  ///< one JSON object instead of text
  /// Redraw every interval_seconds until the campaign is no longer running (text: the screen is
  /// cleared first; JSON: one object a line).
  bool watch = false;
  double interval_seconds = 60.0;
};

/// Prints done, running, failed and remaining jobs, each running job's stage, ε₁, p', q, Z,
/// steps, rate and time left (from its worker's live file, run/live_job.hpp), the throughput
/// and the campaign's time left. While a jobs folder exists (a campaign running, or stopped
/// before its end) it reads only the master's progress snapshot (STORE.jobs/status.json,
/// replaced atomically) and the live files, never the HDF5 file being written; otherwise the
/// store, which no one writes then. A master on this host whose process is gone is reported
/// as killed at once; one elsewhere, after three status intervals without a snapshot. JSON
/// keys: store, campaign, hash, state (running, silent, killed, stopped, complete, not
/// running), master {pid, host, updated}, jobs, done, running_jobs, failed, remaining,
/// failures, particle_steps_per_second, seconds_left, running [{job, set, index, rank, stage,
/// strain_1, p, q, z, steps, steps_per_second, eta_seconds, seconds_running, updated}]. Returns
/// 0, or 2 with a message naming the path when there is no store of a campaign there.
int print_store_status(std::ostream& out, std::ostream& errors, const std::string& store_path,
                       const StatusRequest& request = {});

}  // namespace jam::campaign
