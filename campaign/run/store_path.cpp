#include "run/store_path.hpp"

#include <unistd.h>

#include <climits>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace jam::campaign {

std::string resolved_store_path(const std::string& store_path) {
  if (store_path.empty()) {
    throw std::invalid_argument(
        "--store: an empty path (give the store's file name, or leave "
        "--store out for <campaign name>.h5 here)");
  }
  if (store_path.back() == '/') {
    throw std::invalid_argument(store_path +
                                ": --store names a folder (a trailing '/'); give the store's "
                                "file name, e.g. " +
                                store_path + "campaign.h5");
  }
  if (store_path.starts_with("~/")) {
    throw std::invalid_argument(store_path +
                                ": a literal '~/' (the shell expands ~ only unquoted and at "
                                "the start of a word): write $HOME/ or the full path");
  }
  std::error_code error;
  const std::filesystem::path resolved = std::filesystem::weakly_canonical(store_path, error);
  if (error) {
    throw std::runtime_error(store_path + ": cannot resolve the store's path: " + error.message());
  }
  const long limit = ::pathconf(resolved.parent_path().c_str(), _PC_NAME_MAX);
  const std::size_t name_max = limit > 0 ? static_cast<std::size_t>(limit) : NAME_MAX;
  const std::size_t name = resolved.filename().string().size();
  if (name + store_suffix_bytes > name_max) {
    throw std::invalid_argument(
        store_path + ": a file name of " + std::to_string(name) +
        " bytes; the store's "
        "companion files (NAME.lock, NAME.jobs, NAME.damaged-SECONDS, ...) need it to be at "
        "most " +
        std::to_string(name_max - store_suffix_bytes) +
        " bytes on this file system "
        "(names of at most " +
        std::to_string(name_max) + ")");
  }
  return resolved.string();
}

}  // namespace jam::campaign
