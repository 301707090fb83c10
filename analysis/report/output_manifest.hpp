#pragma once
/// @file
/// What jamanalyze wrote into an output folder, so that the next analysis into the same folder
/// removes its own earlier files (figures of sets no longer there, specimens of another store)
/// and never a file it did not write.

#include <filesystem>
#include <string>
#include <vector>

namespace jam::analysis {

/// The manifest's name inside the output folder.
inline constexpr const char* manifest_name = "jamanalyze-manifest.txt";

/// Removes from folder the files named by its manifest (paths relative to folder; an entry that
/// is absolute or holds ".." is ignored, and so is one that is not a regular file), then the
/// folders those removals left empty, then the manifest. Returns the removed files. Nothing
/// happens without a manifest.
std::vector<std::string> remove_earlier_output(const std::filesystem::path& folder);

/// Writes folder's manifest with no entry yet (an analysis that stops half way leaves nothing
/// listed) and returns its modification time, which the files written after it reach: the
/// filesystem's own clock, coarser than the system's. Throws std::runtime_error naming the
/// manifest when it cannot be written.
std::filesystem::file_time_type open_output_manifest(const std::filesystem::path& folder);

/// Writes folder's manifest: every regular file under folder last written at or after since
/// (open_output_manifest's time), the manifest itself excepted, relative to folder, sorted.
/// Throws std::runtime_error naming the manifest when it cannot be written.
void write_output_manifest(const std::filesystem::path& folder,
                           std::filesystem::file_time_type since);

}  // namespace jam::analysis
