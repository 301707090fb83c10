#include "run/set_aside.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <stdexcept>

namespace jam::campaign {

namespace {

// rename(2) that fails with EEXIST instead of replacing an existing target.
int rename_without_replacing(const std::string& from, const std::string& to) {
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) {
    return 0;
  }
  if (errno != EINVAL && errno != ENOSYS) {
    return -1;
  }
  // A file system without RENAME_NOREPLACE: a hard link cannot replace anything either.
  if (::link(from.c_str(), to.c_str()) != 0) {
    return -1;
  }
  return ::unlink(from.c_str());
}

}  // namespace

std::filesystem::path set_aside(const std::filesystem::path& file, const std::string& tag) {
  const std::string stem = file.string() + "." + tag + "-" + std::to_string(std::time(nullptr));
  for (int n = 1;; ++n) {
    const std::string aside = n == 1 ? stem : stem + "-" + std::to_string(n);
    if (rename_without_replacing(file.string(), aside) == 0) {
      return aside;
    }
    if (errno != EEXIST) {
      throw std::runtime_error(file.string() + ": cannot move it aside to " + aside + ": " +
                               std::strerror(errno));
    }
  }
}

}  // namespace jam::campaign
