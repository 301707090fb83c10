#pragma once
/// @file
/// Writing a small file so that a reader, or a kill at any moment, sees either the old file or
/// the new one: a temporary file beside it, fsync, rename.

#include <filesystem>
#include <string>

namespace jam::campaign {

/// Replaces path by text atomically. Throws std::runtime_error naming the file and what it is
/// when it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& text,
                           const std::string& what);

}  // namespace jam::campaign
