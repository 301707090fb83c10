#pragma once
/// @file
/// Refusing a path that is not a regular file before opening it: a FIFO would block the open
/// (and a signal with it), a device would be read for ever, a folder is no file.

#include <filesystem>
#include <string>

namespace jam::core {

/// Why path cannot be read as a file: empty when it is a regular file (or a link to one) or
/// does not exist (its reader then says it cannot open it); otherwise "PATH: a FIFO, not a
/// regular file" (or a device, a socket, a folder), for the caller's error.
inline std::string not_a_regular_file(const std::string& path) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status) || std::filesystem::is_regular_file(status)) {
    return "";
  }
  const char* kind =
      std::filesystem::is_fifo(status)        ? "a FIFO"
      : std::filesystem::is_directory(status) ? "a folder"
      : std::filesystem::is_socket(status)    ? "a socket"
      : std::filesystem::is_block_file(status) || std::filesystem::is_character_file(status)
          ? "a device"
          : "not a file";
  return path + ": " + kind + ", not a regular file";
}

}  // namespace jam::core
