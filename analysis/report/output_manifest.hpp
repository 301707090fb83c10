#pragma once
/// @file
/// What jamanalyze wrote into an output folder, so that the next analysis into the same folder
/// removes its own earlier files (figures of sets no longer there, specimens of another store)
/// and never a file it did not write: each file is listed with its size and checksum, and only
/// a file that is still what jamanalyze wrote, at one of the places jamanalyze writes to, reached
/// without a symbolic link, is removed, and only once the new analysis has written all of its
/// own (an analysis that fails, on a full disk say, removes nothing).

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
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
/// or removed: a file (not a folder), the root folder, a folder that holds a campaign's files
/// at its top (an HDF5 store, a `.jobs` folder or a `.lock` file), or one inside a store's
/// `.jobs` folder (which the campaign removes when it completes). Creates the folder when it
/// does not exist. Throws std::runtime_error naming the folder and what is in it.
void prepare_output_folder(const std::filesystem::path& folder);

/// One file an earlier jamanalyze listed in the manifest: its path relative to the folder and,
/// in manifests that give them (all but the oldest), its size [bytes] and FNV-1a 64 checksum.
struct ListedFile {
  std::string name;
  bool verified = false;  ///< size and checksum given
  std::uintmax_t size = 0;
  std::string checksum;  ///< 16 hexadecimal digits
  /// The file as read_output_manifest found it (device, inode, size, modification time in ns),
  /// empty when it was not a regular file then: a later write replaces the inode (every output
  /// is written to a temporary file and renamed) or at least the time, whatever the clock does.
  std::optional<std::array<std::int64_t, 4>> found;
};

/// The files folder's manifest lists, each as it is now; none without a manifest.
std::vector<ListedFile> read_output_manifest(const std::filesystem::path& folder);

/// Rewrites folder's manifest listing earlier (so that an analysis that stops half way still
/// lists what the analysis before it wrote) and returns its modification time, which the files
/// written after it reach: the filesystem's own clock, coarser than the system's. Throws
/// std::runtime_error naming the manifest when it cannot be written.
std::filesystem::file_time_type open_output_manifest(const std::filesystem::path& folder,
                                                     const std::vector<ListedFile>& earlier);

/// The earlier files that this analysis has not written again (still the file
/// read_output_manifest found) and that are still as written: size and checksum equal to the
/// listed ones (an entry without them: a regular file), at an output location, reached from
/// folder without a symbolic link. The others are named in left, each with the reason, unless
/// gone or written again.
struct EarlierOutput {
  std::vector<ListedFile> unchanged;
  std::vector<std::string> left;  ///< listed files not to remove, each with the reason
};
EarlierOutput earlier_output(const std::filesystem::path& folder,
                             const std::vector<ListedFile>& earlier);

/// Removes the unchanged earlier files (earlier_output's) once this analysis has written its
/// own, then the folders those removals left empty; returns their names. Nothing else is removed.
std::vector<std::string> remove_earlier_output(const std::filesystem::path& folder,
                                               const EarlierOutput& earlier);

/// Writes folder's manifest: every regular file at an output location (symbolic links not
/// followed) last written at or after since, and the kept earlier files (an analysis that
/// failed half way keeps listing the earlier files it did not replace), relative to folder,
/// sorted, each as "SIZE CHECKSUM PATH" (bytes; FNV-1a 64 of the content, hexadecimal).
/// Throws std::runtime_error naming the manifest when it cannot be written.
void write_output_manifest(const std::filesystem::path& folder,
                           std::filesystem::file_time_type since,
                           const std::vector<ListedFile>& kept = {});

}  // namespace jam::analysis
