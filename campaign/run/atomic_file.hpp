#pragma once
/// @file
/// Writing a small file so that a reader, or a kill at any moment, sees either the old file or
/// the new one: a temporary file beside it, fsync, rename.

#include <filesystem>
#include <string>

namespace jam::campaign {

/// Replaces path by text atomically, writing on through short writes. Throws std::runtime_error
/// naming the file, what it is and why when it cannot be written (a full disk, a folder in the
/// way); the temporary file is removed then, so nothing half-written is left beside it.
void write_file_atomically(const std::filesystem::path& path, const std::string& text,
                           const std::string& what);

}  // namespace jam::campaign
