#include "run/startup_check.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace jam::campaign {

std::string temporary_folder_problem() {
  std::string variable = "/tmp";
  std::string folder = "/tmp";
  for (const char* name : {"TMPDIR", "TEMP", "TMP"}) {
    if (const char* value = std::getenv(name); value != nullptr && *value != '\0') {
      variable = name;
      folder = value;
      break;
    }
  }
  const std::string what = variable == "/tmp" ? "/tmp" : variable + "=" + folder;
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    return what + " is not a folder (MPI keeps its session files there)";
  }
  if (::access(folder.c_str(), W_OK | X_OK) != 0) {
    return what + " is not writable (MPI keeps its session files there)";
  }
  return {};
}

}  // namespace jam::campaign
