#pragma once
/// @file
/// One campaign run per store: an exclusive lock on STORE.lock, held by the master for the whole
/// run, so that a second jamcampaign on the same store stops instead of rebuilding it under the
/// first. STORE is the resolved path (resolved_store_path): whatever spelling reaches the store
/// (a symbolic link, "..", a bind mount of its folder) reaches the same lock file. The lock does
/// not rest on the lock file alone: a run whose STORE.lock was removed or replaced takes it again
/// (keep), and a second run that finds the lock free still stops while the store's progress
/// snapshot names a live master (this host's process still there, another host's snapshot
/// fresh).

#include <string>

#include "store/hdf5_handle.hpp"

namespace jam::campaign {

/// Another process holds the store's lock.
class StoreBusy : public StoreError {
 public:
  using StoreError::StoreError;
};

/// The lock, released when destroyed (or when the process dies).
class StoreLock {
 public:
  /// Takes the lock without waiting; throws StoreBusy when another process has it, or when
  /// STORE.jobs/status.json says a master is running: a process of this host with its pid and a
  /// jamcampaign command line, or another host's master whose snapshot is younger than three of
  /// its status intervals and 30 s.
  explicit StoreLock(const std::string& store_path);
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;
  ~StoreLock();

  /// Checks that STORE.lock is still the file locked; when it was removed or replaced, locks the
  /// file now there (or a new one) and says so on stderr. Throws StoreBusy when another process
  /// holds that file: a second master got in, and this one must stop writing.
  void keep();

 private:
  std::string store_path_, path_;
  int fd_ = -1;
};

}  // namespace jam::campaign
