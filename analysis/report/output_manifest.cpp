#include "report/output_manifest.hpp"

#include <algorithm>
#include <fstream>
#include <ostream>

#include "export/atomic_text_file.hpp"

namespace jam::analysis {

namespace fs = std::filesystem;

std::vector<std::string> remove_earlier_output(const fs::path& folder) {
  std::vector<std::string> removed;
  std::ifstream in(folder / manifest_name);
  if (!in) {
    return removed;
  }
  for (std::string line; std::getline(in, line);) {
    const fs::path entry(line);
    if (line.empty() || line[0] == '#' || entry.is_absolute() ||
        std::find(entry.begin(), entry.end(), "..") != entry.end()) {
      continue;
    }
    const fs::path file = folder / entry;
    std::error_code error;
    if (!fs::is_regular_file(fs::symlink_status(file, error)) || !fs::remove(file, error)) {
      continue;
    }
    removed.push_back(line);
    for (fs::path parent = file.parent_path(); parent != folder && fs::is_empty(parent, error);
         parent = parent.parent_path()) {
      fs::remove(parent, error);
    }
  }
  fs::remove(folder / manifest_name);
  return removed;
}

namespace {

void write_manifest(const fs::path& folder, const std::vector<std::string>& written) {
  write_text_file_atomically((folder / manifest_name).string(), [&](std::ostream& out) {
    out << "# the files jamanalyze wrote into this folder; the next jamanalyze --out here "
           "removes them first\n";
    for (const auto& file : written) {
      out << file << '\n';
    }
  });
}

}  // namespace

fs::file_time_type open_output_manifest(const fs::path& folder) {
  write_manifest(folder, {});
  return fs::last_write_time(folder / manifest_name);
}

void write_output_manifest(const fs::path& folder, fs::file_time_type since) {
  std::vector<std::string> written;
  for (const auto& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file() && entry.last_write_time() >= since &&
        entry.path().filename() != manifest_name) {
      written.push_back(entry.path().lexically_relative(folder).string());
    }
  }
  std::sort(written.begin(), written.end());
  write_manifest(folder, written);
}

}  // namespace jam::analysis
