#pragma once
/// @file
/// jamcampaign --status STORE: a campaign's progress, read without disturbing a run that is
/// writing the store (from any machine that sees the store's folder).

#include <ostream>
#include <string>

namespace jam::campaign {

/// Prints done, running, failed and remaining jobs, the throughput and the time left. While a
/// jobs folder exists (a campaign running, or stopped before its end) it reads only the
/// master's progress snapshot (STORE.jobs/status.json, replaced atomically), never the HDF5
/// file being written; otherwise the store, which no one writes then. Returns 0, or 2 with a
/// message naming the path when there is no store of a campaign there.
int print_store_status(std::ostream& out, std::ostream& errors, const std::string& store_path);

}  // namespace jam::campaign
