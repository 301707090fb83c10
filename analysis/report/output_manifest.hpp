#pragma once
/// @file
/// What jamanalyze wrote into an output folder, so that the next analysis into the same folder
/// removes its own earlier files (figures of sets no longer there, specimens of another store)
/// and never a file it did not write: each file is listed with its size and checksum, and only
/// a file that is still what jamanalyze wrote, at one of the places jamanalyze writes to, reached
/// without a symbolic link, is removed.

#include <filesystem>
#include <string>
#include <vector>

namespace jam::analysis {

/// The manifest's name inside the output folder.
inline constexpr const char* manifest_name = "jamanalyze-manifest.txt";

/// Whether a path relative to the output folder is one jamanalyze writes to: report.json,
/// report.md, compare.csv, compare.json, compare.md, or anything under tables/, figures/ or
/// specimens/ (never a path with "..", never an absolute one).
bool is_output_location(const std::filesystem::path& relative);

/// Refuses an output folder that is not jamanalyze's to write into, before anything is written
/// or removed: a file (not a folder), the root folder, or a folder that holds a campaign's files
/// at its top (an HDF5 store, a `.jobs` folder or a `.lock` file). Creates the folder when it
/// does not exist. Throws std::runtime_error naming the folder and what is in it.
void prepare_output_folder(const std::filesystem::path& folder);

/// What remove_earlier_output did.
struct EarlierOutput {
  std::vector<std::string> removed;  ///< files removed, relative to the folder
  std::vector<std::string> left;     ///< listed files left in place, each with the reason
};

/// Removes from folder the files its manifest lists that are still as written: size and
/// checksum equal to the listed ones (an entry of an older manifest, without them: a regular
/// file), at an output location, reached from folder without a symbolic link. A listed file
/// that changed since, or lies elsewhere, is left and named. Then removes the folders those
/// removals left empty, and the manifest. Nothing happens without a manifest.
EarlierOutput remove_earlier_output(const std::filesystem::path& folder);

/// Writes folder's manifest with no entry yet (an analysis that stops half way leaves nothing
/// listed) and returns its modification time, which the files written after it reach: the
/// filesystem's own clock, coarser than the system's. Throws std::runtime_error naming the
/// manifest when it cannot be written.
std::filesystem::file_time_type open_output_manifest(const std::filesystem::path& folder);

/// Writes folder's manifest: every regular file at an output location (symbolic links not
/// followed) last written at or after since (open_output_manifest's time), relative to folder,
/// sorted, each as "SIZE CHECKSUM PATH" (bytes; FNV-1a 64 of the content, hexadecimal).
/// Throws std::runtime_error naming the manifest when it cannot be written.
void write_output_manifest(const std::filesystem::path& folder,
                           std::filesystem::file_time_type since);

}  // namespace jam::analysis
