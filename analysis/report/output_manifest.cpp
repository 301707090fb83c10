#include "report/output_manifest.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cstdio>
#include <fstream>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "export/atomic_text_file.hpp"

namespace jam::analysis {

namespace fs = std::filesystem;

namespace {

constexpr std::array<const char*, 5> output_files = {"report.json", "report.md", "compare.csv",
                                                     "compare.json", "compare.md"};
constexpr std::array<const char*, 3> output_folders = {"tables", "figures", "specimens"};

// FNV-1a 64 of a file's bytes; nullopt when it cannot be read.
std::optional<std::uint64_t> checksum(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    return std::nullopt;
  }
  std::uint64_t hash = 14695981039346656037ull;
  std::array<char, 65536> buffer;
  while (in.read(buffer.data(), buffer.size()) || in.gcount() > 0) {
    for (std::streamsize k = 0; k < in.gcount(); ++k) {
      hash = (hash ^ static_cast<unsigned char>(buffer[static_cast<std::size_t>(k)])) *
             1099511628211ull;
    }
  }
  return hash;
}

std::string hex(std::uint64_t x) {
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, x);
  return text;
}

// Whether every component of folder/relative below folder is reached without a symbolic link.
bool reached_without_links(const fs::path& folder, const fs::path& relative) {
  fs::path at = folder;
  for (const auto& part : relative) {
    at /= part;
    std::error_code error;
    if (fs::is_symlink(fs::symlink_status(at, error))) {
      return false;
    }
  }
  return true;
}

// The regular file at path as (device, inode, size, modification time in ns), without following
// a link; none when it is not a regular file.
std::optional<std::array<std::int64_t, 4>> identity_of(const fs::path& path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) {
    return std::nullopt;
  }
  return std::array<std::int64_t, 4>{
      static_cast<std::int64_t>(st.st_dev), static_cast<std::int64_t>(st.st_ino),
      static_cast<std::int64_t>(st.st_size),
      static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec};
}

// Whether the file starts with the HDF5 signature.
bool is_hdf5(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char signature[8] = {};
  return in.read(signature, 8) && std::string(signature, 8) == "\x89HDF\r\n\x1a\n";
}

// The manifest's lines of these files: "SIZE CHECKSUM PATH", or the bare path of an entry an
// older manifest gave without them.
std::vector<std::string> manifest_lines(const std::vector<ListedFile>& files) {
  std::vector<std::string> lines;
  for (const ListedFile& f : files) {
    lines.push_back(f.verified ? std::to_string(f.size) + " " + f.checksum + " " + f.name : f.name);
  }
  return lines;
}

void write_manifest(const fs::path& folder, const std::vector<std::string>& lines) {
  write_text_file_atomically((folder / manifest_name).string(), [&](std::ostream& out) {
    out << "# the files jamanalyze wrote into this folder (size in bytes, FNV-1a 64 checksum, "
           "path); the next jamanalyze --out here removes those still as written\n";
    for (const auto& line : lines) {
      out << line << '\n';
    }
  });
}

}  // namespace

bool is_output_location(const fs::path& relative) {
  if (relative.empty() || relative.is_absolute() ||
      std::find(relative.begin(), relative.end(), "..") != relative.end()) {
    return false;
  }
  const std::string first = relative.begin()->string();
  if (std::next(relative.begin()) == relative.end()) {
    return std::find(output_files.begin(), output_files.end(), first) != output_files.end();
  }
  return std::find(output_folders.begin(), output_folders.end(), first) != output_folders.end();
}

void prepare_output_folder(const fs::path& folder) {
  std::error_code error;
  const fs::path absolute = fs::weakly_canonical(fs::absolute(folder), error);
  if (!error && absolute == absolute.root_path()) {
    throw std::runtime_error(folder.string() +
                             ": --out names the root folder; analyse into a folder of its own");
  }
  if (fs::exists(folder) && !fs::is_directory(folder)) {
    throw std::runtime_error(folder.string() + ": --out names a file, not a folder");
  }
  if (!error) {
    for (fs::path at = absolute; at != at.root_path() && !at.empty(); at = at.parent_path()) {
      const std::string name = at.filename().string();
      if (name.size() <= 5 || !name.ends_with(".jobs")) {
        continue;
      }
      const fs::path store = at.parent_path() / name.substr(0, name.size() - 5);
      if (is_hdf5(store)) {
        throw std::runtime_error(folder.string() + ": --out lies inside " + at.string() +
                                 ", the job folder of the store " + store.string() +
                                 ", which the campaign removes when it completes");
      }
    }
  }
  if (fs::is_directory(folder)) {
    for (const auto& entry : fs::directory_iterator(folder, error)) {
      const std::string name = entry.path().filename().string();
      const bool campaign_file = (name.ends_with(".jobs") && entry.is_directory()) ||
                                 name.ends_with(".lock") ||
                                 (entry.is_regular_file() && is_hdf5(entry.path()));
      if (campaign_file) {
        throw std::runtime_error(
            folder.string() + ": --out holds a campaign's files (" + name +
            "); jamanalyze writes only into a folder of its own, so that it can never remove "
            "them");
      }
    }
  }
  fs::create_directories(folder, error);
  if (error) {
    throw std::runtime_error(folder.string() + ": cannot create the folder: " + error.message());
  }
}

std::vector<ListedFile> read_output_manifest(const fs::path& folder) {
  std::vector<ListedFile> listed;
  std::ifstream in(folder / manifest_name);
  for (std::string line; in && std::getline(in, line);) {
    if (line.empty() || line[0] == '#') {
      continue;
    }
    // "SIZE CHECKSUM PATH", or an older manifest's bare path.
    std::istringstream fields(line);
    ListedFile file;
    file.name = line;
    file.verified = static_cast<bool>(fields >> file.size >> file.checksum) &&
                    file.checksum.size() == 16 && static_cast<bool>(fields.get() == ' ');
    if (file.verified) {
      std::getline(fields, file.name);
    } else {
      file.size = 0;
      file.checksum.clear();
    }
    file.found = identity_of(folder / file.name);
    listed.push_back(file);
  }
  return listed;
}

fs::file_time_type open_output_manifest(const fs::path& folder,
                                        const std::vector<ListedFile>& earlier) {
  write_manifest(folder, manifest_lines(earlier));
  return fs::last_write_time(folder / manifest_name);
}

EarlierOutput earlier_output(const fs::path& folder, const std::vector<ListedFile>& earlier) {
  EarlierOutput out;
  for (const ListedFile& listed : earlier) {
    const fs::path entry(listed.name);
    const fs::path file = folder / entry;
    std::error_code error;
    if (!is_output_location(entry) || !reached_without_links(folder, entry)) {
      out.left.push_back(listed.name + " (not a place jamanalyze writes to)");
      continue;
    }
    const auto now = identity_of(file);
    if (!now || now != listed.found) {
      continue;  // gone already, or written by this analysis since it read the manifest
    }
    if (listed.verified) {
      const auto sum = checksum(file);
      if (fs::file_size(file, error) != listed.size || !sum || hex(*sum) != listed.checksum) {
        out.left.push_back(listed.name + " (changed since jamanalyze wrote it)");
        continue;
      }
    }
    out.unchanged.push_back(listed);
  }
  return out;
}

std::vector<std::string> remove_earlier_output(const fs::path& folder,
                                               const EarlierOutput& earlier) {
  std::vector<std::string> removed;
  for (const ListedFile& listed : earlier.unchanged) {
    const fs::path file = folder / listed.name;
    std::error_code error;
    if (!fs::remove(file, error)) {
      continue;
    }
    removed.push_back(listed.name);
    for (fs::path parent = file.parent_path(); parent != folder && fs::is_empty(parent, error);
         parent = parent.parent_path()) {
      fs::remove(parent, error);
    }
  }
  return removed;
}

void write_output_manifest(const fs::path& folder, fs::file_time_type since,
                           const std::vector<ListedFile>& kept) {
  std::vector<fs::path> candidates;
  for (const char* name : output_files) {
    candidates.push_back(folder / name);
  }
  for (const char* name : output_folders) {
    const fs::path sub = folder / name;
    std::error_code error;
    if (!fs::is_directory(fs::symlink_status(sub, error))) {
      continue;  // absent, or a link: never walked
    }
    for (const auto& entry : fs::recursive_directory_iterator(sub, error)) {
      candidates.push_back(entry.path());
    }
  }
  std::vector<ListedFile> files = kept;
  for (const auto& path : candidates) {
    std::error_code error;
    if (!fs::is_regular_file(fs::symlink_status(path, error)) ||
        fs::last_write_time(path, error) < since) {
      continue;
    }
    const fs::path relative = path.lexically_relative(folder);
    const auto sum = checksum(path);
    if (!sum || !reached_without_links(folder, relative)) {
      continue;
    }
    files.push_back({relative.string(), true, fs::file_size(path, error), hex(*sum), std::nullopt});
  }
  std::sort(files.begin(), files.end(),
            [](const ListedFile& x, const ListedFile& y) { return x.name < y.name; });
  write_manifest(folder, manifest_lines(files));
}

}  // namespace jam::analysis
