#include "run/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

namespace jam::campaign {

void write_file_atomically(const std::filesystem::path& path, const std::string& text,
                           const std::string& what) {
  const std::filesystem::path temporary = path.string() + ".tmp";
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const bool written = fd >= 0 &&
                       ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
                       ::fsync(fd) == 0;
  if ((fd >= 0 && ::close(fd) != 0) || !written) {
    throw std::runtime_error(temporary.string() + ": cannot write the " + what);
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace jam::campaign
