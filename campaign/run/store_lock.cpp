#include "run/store_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "run/progress.hpp"

namespace jam::campaign {

namespace {

// Why the store's progress snapshot says another master runs; empty when it does not.
std::string running_master(const std::string& store_path) {
  std::ifstream in(store_path + ".jobs/status.json");
  if (!in) {
    return "";
  }
  Progress p;
  try {
    p = progress_from_json(nlohmann::json::parse(in));
  } catch (const nlohmann::json::exception&) {
    return "";  // cut short or of an older jamcampaign: the lock file decides
  }
  const double now = unix_seconds();
  if (master_state(p, now) != "running") {
    return "";
  }
  return "its master, pid " + std::to_string(p.pid) + " on " + p.host + ", still runs";
}

}  // namespace

StoreLock::StoreLock(const std::string& store_path)
    : store_path_(store_path), path_(store_path + ".lock") {
  fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd_ < 0) {
    throw StoreUnwritable(path_ + ": cannot create the store's lock file: " + std::strerror(errno));
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw StoreBusy(store_path + ": another jamcampaign is running on this store (it holds " +
                    path_ + "); wait for it or stop it first");
  }
  if (const std::string why = running_master(store_path); !why.empty()) {
    ::close(fd_);
    fd_ = -1;
    throw StoreBusy(store_path + ": another jamcampaign is running on this store (" + why +
                    ", though " + path_ +
                    " was free: it was removed or replaced; a master on "
                    "another host counts as running until its progress snapshot is three status "
                    "intervals and 30 s old)");
  }
}

void StoreLock::keep() {
  struct stat on_disk {};
  struct stat held {};
  if (::stat(path_.c_str(), &on_disk) == 0 && ::fstat(fd_, &held) == 0 &&
      on_disk.st_dev == held.st_dev && on_disk.st_ino == held.st_ino) {
    return;
  }
  const int fd = ::open(path_.c_str(), O_RDWR | O_CREAT, 0644);
  if (fd < 0) {
    std::cerr << "jamcampaign: " << path_ << " was removed and cannot be made again ("
              << std::strerror(errno) << "); going on with the lock held" << std::endl;
    return;
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw StoreBusy(store_path_ + ": " + path_ +
                    " was replaced and another jamcampaign holds it now: this run stops writing");
  }
  ::close(fd_);
  fd_ = fd;
  std::cerr << "jamcampaign: " << path_ << " was removed or replaced while this run held it; "
            << "locked again" << std::endl;
}

StoreLock::~StoreLock() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

}  // namespace jam::campaign
