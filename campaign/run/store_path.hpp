#pragma once
/// @file
/// The one spelling of a store's path: every spelling that reaches the same file (a symbolic
/// link, "..", "./") resolves to it, so that the lock, the job folder and the store itself are
/// the same files whichever spelling a run was given.

#include <string>

namespace jam::campaign {

/// The absolute path of the store with every symbolic link, "." and ".." resolved (the last
/// component too, when it is a link to an existing file). Throws std::runtime_error with the
/// system's reason when the path cannot be resolved.
std::string resolved_store_path(const std::string& store_path);

}  // namespace jam::campaign
