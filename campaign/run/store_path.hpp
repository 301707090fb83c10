#pragma once
/// @file
/// The one spelling of a store's path: every spelling that reaches the same file (a symbolic
/// link, "..", "./") resolves to it, so that the lock, the job folder and the store itself are
/// the same files whichever spelling a run was given.

#include <cstddef>
#include <string>

namespace jam::campaign {

/// The longest suffix a store's companion files add to its name (NAME.damaged-SECONDS-N, the
/// set-aside copy, is the longest; NAME.creating, .writing, .lock and .jobs are shorter).
inline constexpr std::size_t store_suffix_bytes = 32;

/// The absolute path of the store with every symbolic link, "." and ".." resolved (the last
/// component too, when it is a link to an existing file). Refused with std::invalid_argument
/// (bad input, before anything is written): an empty path, one ending in '/' (a folder), one
/// starting with a literal "~/" (the shell did not expand it), and a file name so long that
/// its companion files would exceed the file system's name limit (NAME_MAX less
/// store_suffix_bytes). Throws std::runtime_error with the system's reason when the path
/// cannot be resolved.
std::string resolved_store_path(const std::string& store_path);

}  // namespace jam::campaign
