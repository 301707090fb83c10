#pragma once
/// @file
/// One campaign run per store: an exclusive lock on STORE.lock, held by the master for the whole
/// run, so that a second jamcampaign on the same store stops instead of rebuilding it under the
/// first. STORE is the resolved path (resolved_store_path): whatever spelling reaches the store
/// (a symbolic link, "..", a bind mount of its folder) reaches the same lock file.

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
  /// Takes the lock without waiting; throws StoreBusy when another process has it.
  explicit StoreLock(const std::string& store_path);
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;
  ~StoreLock();

 private:
  int fd_ = -1;
};

}  // namespace jam::campaign
