#pragma once
/// @file
/// Moving a damaged file of ours out of the way without ever replacing another file.

#include <filesystem>
#include <string>

namespace jam::campaign {

/// Renames file to FILE.TAG-<seconds since 1970>, or to that name followed by -2, -3, ... when
/// it is taken (two set-asides in one second keep both). Returns the new path; throws
/// std::runtime_error with the system's reason when the rename fails.
std::filesystem::path set_aside(const std::filesystem::path& file, const std::string& tag);

}  // namespace jam::campaign
