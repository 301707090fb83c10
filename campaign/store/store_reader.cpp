#include "store/store_reader.hpp"
#include "io/regular_file.hpp"

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>
#include <utility>

#include "store/hdf5_fields.hpp"
#include "store/row_datasets.hpp"

namespace jam::campaign {

namespace {

// The role attribute of a set's group; none when the store predates it.
std::optional<JobRole> stored_role(hid_t root, const std::string& set) {
  const std::string group = "/sets/" + set;
  if (!link_exists(root, "/sets") || !link_exists(root, group)) {
    return std::nullopt;
  }
  const Handle g = open_group(root, group, false);
  if (!has_attribute(g.get(), "role")) {
    return std::nullopt;
  }
  const std::string name = read_string_attribute(g.get(), "role");
  const std::optional<JobRole> role = role_named(name);
  if (!role) {
    throw StoreError(group + ": role \"" + name + "\" is not one of " + role_names());
  }
  return role;
}

}  // namespace

StoreReader::StoreReader(const std::string& path) : path_(path) {
  silence_hdf5_errors();
  if (!std::filesystem::exists(path)) {
    throw StoreError(path + ": no such store");
  }
  // A running campaign writes for milliseconds per job: wait for a write to end; a marker that
  // stays was left by a kill, and the file may be half-written.
  for (int wait = 0; std::filesystem::exists(write_marker(path)); ++wait) {
    if (wait == 50) {
      throw StoreError(path + ": a write to it was interrupted (" + write_marker(path) +
                       " is left); run jamcampaign with its campaign again to repair it");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (const std::string wrong = core::not_a_regular_file(path); !wrong.empty()) {
    throw StoreError(wrong + ": refused as a store");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw StoreError(path + ": not an HDF5 file");
  }
  file_ = Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose,
                 path + ": cannot open the HDF5 file");
  const hid_t root = file_.get();
  if (!has_attribute(root, "format") || read_string_attribute(root, "format") != store_format) {
    throw StoreError(path + ": an HDF5 file but not a jamcampaign store (no format attribute \"" +
                     std::string(store_format) + "\")");
  }
  const std::int64_t version = read_integer_attribute(root, "format_version");
  if (version != store_format_version) {
    throw StoreError(path + ": store format version " + std::to_string(version) +
                     ", this build reads version " + std::to_string(store_format_version));
  }
  campaign_name_ = read_string_attribute(root, "campaign_name");
  campaign_hash_ = read_string_attribute(root, "campaign_hash");
  if (has_attribute(root, "results_version")) {
    results_version_ = static_cast<int>(read_integer_attribute(root, "results_version"));
  }
  try {
    const Handle type = job_table_type();
    const std::size_t n = dataset_shape(root, "/jobs/table").first;
    std::vector<JobTableEntry> table(n);
    read_dataset(root, "/jobs/table", type.get(), table.data());
    const std::size_t count = dataset_shape(root, "/jobs/parameters").first;
    const Handle parameters_dataset(H5Dopen2(root, "/jobs/parameters", H5P_DEFAULT), H5Dclose,
                                    "missing /jobs/parameters");
    const Handle stored(H5Dget_type(parameters_dataset.get()), H5Tclose, "parameters type");
    const std::size_t width = H5Tget_size(stored.get());
    std::vector<char> parameters(width * count);
    const Handle text = string_type(width);
    read_dataset(root, "/jobs/parameters", text.get(), parameters.data());
    if (count != n) {
      throw StoreError("/jobs/parameters does not have one entry per job");
    }
    std::map<std::string, std::optional<JobRole>> roles;  // by set
    for (std::size_t k = 0; k < n; ++k) {
      const JobTableEntry& e = table[k];
      StoredJob job;
      job.index = static_cast<std::size_t>(e.index);
      job.hash = e.hash;
      job.set = e.set;
      job.set_index = static_cast<std::size_t>(e.set_index);
      if (!roles.contains(job.set)) {
        roles[job.set] = stored_role(root, job.set);
      }
      job.role = roles[job.set];
      job.grains = e.grains;
      job.source_index = e.source_index;
      job.status = e.status;
      job.rank = e.rank;
      job.wall_seconds = e.wall_seconds;
      job.steps = e.steps;
      job.estimated_steps = e.estimated_steps;
      job.failure = e.failure;
      job.parameters = nlohmann::json::parse(std::string(parameters.data() + k * width));
      jobs_.push_back(std::move(job));
    }
  } catch (const std::exception& e) {
    throw StoreError(path + ": damaged job table (" + e.what() + ")");
  }
}

nlohmann::json StoreReader::campaign() const {
  return nlohmann::json::parse(read_string_dataset(file_.get(), "/campaign"));
}

std::string StoreReader::group_of(const StoredJob& job) const {
  const std::string group = job_group_path(job.set, static_cast<std::int64_t>(job.set_index));
  if (job.status != JobStatus::done || !link_exists(file_.get(), group)) {
    throw StoreError(path_ + ": job " + std::to_string(job.index) + " (" + job.set + " " +
                     std::to_string(job.set_index) + ") is " + status_name(job.status) +
                     ", it has no data");
  }
  return group;
}

std::vector<core::Row> StoreReader::rows(const StoredJob& job) const {
  const std::string group = group_of(job);
  const Handle g = open_group(file_.get(), group, false);
  return read_rows(g.get(), path_ + ":" + group);
}

nlohmann::json StoreReader::description(const StoredJob& job) const {
  const Handle g = open_group(file_.get(), group_of(job), false);
  return nlohmann::json::parse(read_text(g.get(), "job"));
}

std::vector<core::StageOutcome> StoreReader::outcomes(const StoredJob& job) const {
  const Handle g = open_group(file_.get(), group_of(job), false);
  std::vector<core::StageOutcome> out;
  for (const auto& o : nlohmann::json::parse(read_text(g.get(), "outcomes"))) {
    const std::string stage = o.at("stage").get<std::string>();
    const std::string outcome = o.at("outcome").get<std::string>();
    const std::optional<core::StageKind> kind = core::stage_named(stage);
    const std::optional<core::Outcome> ending = core::outcome_named(outcome);
    if (!kind || !ending) {
      throw StoreError(path_ + ": job " + std::to_string(job.index) +
                       ": a stage outcome this build does not know (\"" + stage + "\", \"" +
                       outcome + "\")");
    }
    out.push_back({*kind, *ending, o.at("steps").get<std::int64_t>()});
  }
  return out;
}

std::vector<std::string> StoreReader::specimen_names(const StoredJob& job) const {
  const std::string group = group_of(job) + "/specimens";
  std::vector<std::string> names;
  if (!link_exists(file_.get(), group)) {
    return names;
  }
  const Handle specimens = open_group(file_.get(), group, false);
  H5G_info_t info{};
  H5Gget_info(specimens.get(), &info);
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    // The name's length first, so that a name of any length reads whole.
    const ssize_t length = H5Lget_name_by_idx(specimens.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k,
                                              nullptr, 0, H5P_DEFAULT);
    if (length < 0) {
      throw StoreError(path_ + ":" + group + ": cannot read the name of specimen " +
                       std::to_string(k));
    }
    std::string name(static_cast<std::size_t>(length) + 1, '\0');
    H5Lget_name_by_idx(specimens.get(), ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(),
                       name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(length));
    names.push_back(std::move(name));
  }
  return names;
}

core::State StoreReader::specimen(const StoredJob& job, const std::string& name) const {
  const std::string group = group_of(job) + "/specimens/" + name;
  if (!link_exists(file_.get(), group)) {
    throw StoreError(path_ + ": job " + std::to_string(job.index) + " saved no specimen " + name);
  }
  const Handle g = open_group(file_.get(), group, false);
  core::State state;
  state.visit(Hdf5FieldReader(g.get(), path_ + ":" + group));
  state.validate();
  return state;
}

void StoreReader::verify() const {
  for (const StoredJob& job : jobs_) {
    if (job.status != JobStatus::done) {
      continue;
    }
    try {
      rows(job);
      outcomes(job);
      description(job);
      for (const std::string& name : specimen_names(job)) {
        specimen(job, name);
      }
    } catch (const std::exception& e) {
      throw StoreError(path_ + ": job " + std::to_string(job.index) + " (" + job.set + " " +
                       std::to_string(job.set_index) + ") does not read back: " + e.what());
    }
  }
}

}  // namespace jam::campaign
