#include "run/store_lock.hpp"

#include <fcntl.h>
#include <signal.h>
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

// Whether this host's process pid runs a jamcampaign (its command line names one).
bool jamcampaign_runs(long pid) {
  if (pid <= 0 || pid == ::getpid() ||
      (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM)) {
    return false;
  }
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline");
  const std::string command((std::istreambuf_iterator<char>(in)), {});
  return command.find("jamcampaign") != std::string::npos;
}

// Why the store's progress snapshot says another master runs; empty when it does not.
std::string running_master(const std::string& store_path) {
  std::ifstream in(store_path + ".jobs/status.json");
  if (!in) {
    return "";
  }
  nlohmann::json snapshot;
  try {
    snapshot = nlohmann::json::parse(in);
    if (!snapshot.at("running").get<bool>()) {
      return "";
    }
    const std::string host = snapshot.at("host").get<std::string>();
    const long pid = snapshot.at("pid").get<long>();
    char here[256] = {};
    ::gethostname(here, sizeof here - 1);
    if (host == here) {
      return jamcampaign_runs(pid) ? "its master, pid " + std::to_string(pid) + ", still runs" : "";
    }
    const double age = unix_seconds() - snapshot.at("updated").get<double>();
    const double silent = 3.0 * snapshot.at("status_seconds").get<double>() + 30.0;
    if (age < silent) {
      return "its master on " + host + " (pid " + std::to_string(pid) + ") wrote its progress " +
             std::to_string(static_cast<long>(age)) + " s ago; if that run was killed, run " +
             "again after " + std::to_string(static_cast<long>(silent - age)) + " s";
    }
  } catch (const nlohmann::json::exception&) {
    return "";  // cut short or of an older jamcampaign: the lock file decides
  }
  return "";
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
                    ", though " + path_ + " was free: it was removed or replaced)");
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
