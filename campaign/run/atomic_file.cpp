#include "run/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace jam::campaign {

namespace {

// Writes all of text to fd, on through short writes and interruptions; false with errno set
// when the file system refuses (a full disk, an I/O error).
bool write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) {
      continue;
    }
    if (n <= 0) {
      if (n == 0) {
        errno = EIO;
      }
      return false;
    }
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, const std::string& text,
                           const std::string& what) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) {
    throw std::runtime_error(temporary.string() + ": cannot write the " + what + ": " +
                             std::strerror(errno));
  }
  const bool written = write_all(fd, text) && ::fsync(fd) == 0;
  const int error = errno;
  const bool closed = ::close(fd) == 0;
  std::error_code renamed;
  if (written && closed) {
    std::filesystem::rename(temporary, path, renamed);
  }
  if (!written || !closed || renamed) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);  // never a half-written file left beside it
    const std::string why = renamed ? renamed.message() : std::strerror(written ? errno : error);
    throw std::runtime_error((renamed ? path : temporary).string() + ": cannot write the " + what +
                             ": " + why);
  }
}

}  // namespace jam::campaign
