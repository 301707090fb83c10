#include "store/store_identity.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <string_view>

#include "store/store_layout.hpp"

namespace jam::campaign {

namespace {

/// The first bytes of an HDF5 file whose superblock is at offset 0, as the store's is.
constexpr std::string_view hdf5_signature = "\x89HDF\r\n\x1a\n";

/// The store's identity attributes are written first, into the root group's header near the
/// start of the file: a damaged store is recognised from this many leading bytes.
constexpr std::size_t identity_bytes = 64 * 1024;

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) {
    return "a folder";
  }
  if (S_ISFIFO(mode)) {
    return "a FIFO";
  }
  if (S_ISCHR(mode) || S_ISBLK(mode)) {
    return "a device";
  }
  if (S_ISSOCK(mode)) {
    return "a socket";
  }
  return "not a regular file";
}

std::string leading_bytes(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    throw StoreError(path + ": cannot read it: " + std::strerror(errno));
  }
  std::string bytes(identity_bytes, '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + got, bytes.size() - got);
    if (n <= 0) {
      break;
    }
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  bytes.resize(got);
  return bytes;
}

bool marker_names(const std::string& path, const std::string& campaign_hash) {
  std::ifstream marker(write_marker(path));
  std::string hash;
  return marker && (marker >> hash) && hash == campaign_hash;
}

// The identity attributes of a file HDF5 can open (format "(none)" when it has none); nothing
// for a file it cannot open or read.
struct Identity {
  std::string format, hash, name, file;
  std::int64_t results_version = 1;  ///< stores made before the attribute are version 1
};

std::optional<Identity> stored_identity(const std::string& path) {
  const Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access property list");
  const hid_t opened = H5Fopen(path.c_str(), H5F_ACC_RDONLY, access.get());
  if (opened < 0) {
    return std::nullopt;
  }
  const Handle file(opened, H5Fclose, path);
  const hid_t root = file.get();
  try {
    if (!has_attribute(root, "format")) {
      return Identity{"(none)", "", "", ""};
    }
    Identity id{read_string_attribute(root, "format"), "", "", ""};
    if (id.format == store_format) {
      id.hash = read_string_attribute(root, "campaign_hash");
      id.name = read_string_attribute(root, "campaign_name");
      id.file = read_string_attribute(root, "campaign_file");
      if (has_attribute(root, "results_version")) {
        id.results_version = read_integer_attribute(root, "results_version");
      }
    }
    return id;
  } catch (const StoreError&) {
    return std::nullopt;
  }
}

std::string refusal(const std::string& path, const std::string& what) {
  return path + ": " + what + ", not a store of this campaign; it is left as it is: give another " +
         "--store, or move it away yourself";
}

}  // namespace

StoreInspection inspect_store(const std::string& path, const CampaignPlan& plan) {
  silence_hdf5_errors();
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) {
    if (errno == ENOENT) {
      return {StoreFinding::absent, ""};
    }
    throw StoreError(path + ": cannot examine it: " + std::strerror(errno));
  }
  struct stat target {};
  if (::stat(path.c_str(), &target) != 0) {
    throw StoreMismatch(
        refusal(path, std::string("a symbolic link to nothing (") + std::strerror(errno) + ")"));
  }
  if (!S_ISREG(target.st_mode)) {
    throw StoreMismatch(refusal(path, kind_of(target.st_mode)));
  }
  for (int version = 1; version <= core::results_version; ++version) {
    if (version != plan.results_version &&
        marker_names(path, campaign_hash(plan.canonical, version))) {
      // Not opened either: an interrupted write of this campaign by another engine.
      throw StoreMismatch(path + ": a store of this campaign whose last write, by a jamcampaign " +
                          "of results version " + std::to_string(version) +
                          ", was interrupted (its write marker " + write_marker(path) +
                          " says so); this one gives version " +
                          std::to_string(plan.results_version) +
                          ": finish it with the jamcampaign that began it, or give another "
                          "--store; it is left as it is");
    }
  }
  if (marker_names(path, plan.hash)) {
    // Never open a file whose metadata a kill may have left half-written: HDF5 can crash on it.
    return {StoreFinding::damaged_this_campaign,
            path +
                ": a store of this campaign whose last write was interrupted (its write marker " +
                write_marker(path) + " names this campaign)"};
  }
  const std::string bytes = leading_bytes(path);
  if (!bytes.starts_with(hdf5_signature)) {
    throw StoreMismatch(refusal(path, "not an HDF5 file"));
  }
  if (const auto id = stored_identity(path)) {
    if (id->format != store_format) {
      throw StoreMismatch(refusal(path, "an HDF5 file but not a jamcampaign store"));
    }
    if (id->results_version != plan.results_version &&
        id->hash == campaign_hash(plan.canonical, static_cast<int>(id->results_version))) {
      throw StoreMismatch(path + ": this store of campaign '" + id->name + "' (from " + id->file +
                          ") was made by a jamcampaign whose results are version " +
                          std::to_string(id->results_version) + "; this one gives version " +
                          std::to_string(plan.results_version) +
                          " (core/system/results_version.hpp says what changed), so its jobs "
                          "would not match: finish it with the jamcampaign that began it, or "
                          "give another --store; it is left as it is");
    }
    if (id->hash != plan.hash) {
      throw StoreMismatch(path + ": this store holds campaign '" + id->name + "' (hash " +
                          id->hash + ", from " + id->file + "), not campaign '" + plan.name +
                          "' (hash " + plan.hash + ") of " + plan.source_file +
                          "; it is left as it is: give another --store or remove this one");
    }
    return {StoreFinding::this_campaign, ""};
  }
  const bool carries_identity =
      bytes.find(store_format) != std::string::npos && bytes.find(plan.hash) != std::string::npos;
  if (!carries_identity) {
    throw StoreMismatch(
        refusal(path,
                "an HDF5 file that HDF5 cannot open and whose leading bytes do not carry this "
                "campaign's identity (format " +
                    std::string(store_format) + ", campaign_hash " + plan.hash + ")"));
  }
  return {StoreFinding::damaged_this_campaign,
          path +
              ": a damaged store of this campaign (HDF5 cannot open it; its bytes still carry "
              "format " +
              std::string(store_format) + " and campaign_hash " + plan.hash + ")"};
}

}  // namespace jam::campaign
