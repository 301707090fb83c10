#include "store/store.hpp"

#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "store/h5md_particles.hpp"
#include "store/hdf5_fields.hpp"
#include "store/row_datasets.hpp"

namespace jam::campaign {

namespace {

// The MPI-IO driver on this rank alone when MPI runs (one writer rank), the default driver
// otherwise.
Handle file_access() {
  Handle access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "file access property list");
  int running = 0;
  MPI_Initialized(&running);
  if (running) {
    H5Pset_fapl_mpio(access.get(), MPI_COMM_SELF, MPI_INFO_NULL);
  }
  // Closing the file closes whatever is still open in it, so a close cannot fail on a handle
  // that an error path left behind.
  H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG);
  return access;
}

void copy_text(char* to, std::size_t capacity, const std::string& text) {
  std::memset(to, 0, capacity);
  text.copy(to, capacity - 1);
}

void write_table(hid_t file, const std::vector<JobTableEntry>& entries) {
  const Handle type = job_table_type();
  Handle table = write_dataset(file, "/jobs/table", type.get(), entries.size(), 0, entries.data());
  write_attribute(table.get(), "meaning",
                  std::string("one row per job in campaign order; status pending, done or failed; "
                              "wall_seconds and steps of the run that finished it"));
}

void create_layout(const std::string& path, const CampaignPlan& plan,
                   const std::vector<JobTableEntry>& entries) {
  const Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, file_access().get()),
                    H5Fclose, path + ": cannot create the store");
  const hid_t root = file.get();
  // The identity first: it then lies in the file's first kilobyte, where inspect_store still
  // finds it in a store cut short.
  write_attribute(root, "format", std::string(store_format));
  write_attribute(root, "campaign_hash", plan.hash);
  write_attribute(root, "format_version", store_format_version);
  write_attribute(root, "results_version", static_cast<std::int64_t>(plan.results_version));
  write_attribute(root, "campaign_name", plan.name);
  write_attribute(root, "campaign_file", plan.source_file);
  write_attribute(root, "conventions",
                  std::string("SI units unless a dataset's unit attribute says otherwise; "
                              "stresses are divided by Young's modulus E and compression is "
                              "positive; strains are true strains, compression positive"));
  write_string_dataset(root, "/campaign", plan.canonical);

  // H5MD 1.1 root metadata, so that each /particles/<name> group is an H5MD particles group.
  write_h5md_metadata(root);
  open_group(root, "/particles", true);

  write_table(root, entries);
  std::size_t width = 1;
  for (const auto& job : plan.jobs) {
    width = std::max(width, job.parameters.dump().size() + 1);
  }
  std::vector<char> parameters(width * plan.jobs.size(), '\0');
  for (const auto& job : plan.jobs) {
    const std::string text = job.parameters.dump();
    text.copy(parameters.data() + job.index * width, text.size());
  }
  const Handle text = string_type(width);
  write_dataset(root, "/jobs/parameters", text.get(), plan.jobs.size(), 0, parameters.data());
  for (const auto& set : plan.sets) {
    const Handle group = open_group(root, "/sets/" + set.name, true);
    write_text(group.get(), "description", set.description);
    write_attribute(group.get(), "role", std::string(role_name(set.role)));
    write_attribute(group.get(), "jobs", static_cast<std::int64_t>(set.jobs.size()));
  }
  if (H5Fflush(root, H5F_SCOPE_GLOBAL) < 0) {
    throw StoreError(path + ": cannot flush the new store");
  }
}

void add_unit(hid_t group, const std::string& dataset, const std::string& unit) {
  const Handle d(H5Dopen2(group, dataset.c_str(), H5P_DEFAULT), H5Dclose,
                 "missing dataset " + dataset);
  write_attribute(d.get(), "unit", unit);
}

}  // namespace

Store::Store(const std::string& path, const CampaignPlan& plan) : path_(path), hash_(plan.hash) {
  silence_hdf5_errors();
  entries_.resize(plan.jobs.size());
  for (const auto& job : plan.jobs) {
    JobTableEntry& e = entries_[job.index];
    e.index = static_cast<std::int64_t>(job.index);
    copy_text(e.hash, sizeof e.hash, job.hash);
    copy_text(e.set, sizeof e.set, job.set);
    e.set_index = static_cast<std::int64_t>(job.set_index);
    e.grains = job.grains;
    e.source_index = job.source ? static_cast<std::int64_t>(job.source->job) : -1;
    e.estimated_steps = job.estimated_steps;
  }
  const StoreInspection found = inspect_store(path, plan);
  if (found.finding == StoreFinding::damaged_this_campaign) {
    throw StoreDamaged(found.why);
  }
  if (found.finding == StoreFinding::absent) {
    const std::string creating = path + ".creating";
    create_layout(creating, plan, entries_);
    std::filesystem::rename(creating, path);
  }
  open();
  const hid_t root = file_.get();
  try {
    const Handle type = job_table_type();
    if (dataset_shape(root, "/jobs/table").first != entries_.size()) {
      throw StoreDamaged(
          path +
          ": a damaged store of this campaign (its job table does not have one row per job)");
    }
    std::vector<JobTableEntry> stored(entries_.size());
    read_dataset(root, "/jobs/table", type.get(), stored.data());
    for (std::size_t k = 0; k < stored.size(); ++k) {
      entries_[k].status = stored[k].status;
      entries_[k].rank = stored[k].rank;
      entries_[k].wall_seconds = stored[k].wall_seconds;
      entries_[k].steps = stored[k].steps;
      std::memcpy(entries_[k].failure, stored[k].failure, sizeof stored[k].failure);
    }
  } catch (const StoreError& e) {
    throw StoreDamaged(path + ": a damaged store of this campaign (" + e.what() + ")");
  }
  try {
    for (const auto& job : plan.jobs) {
      if (entries_[job.index].status == JobStatus::pending) {
        remove_job_data(job);
      }
    }
    close();
  } catch (const StoreError& e) {
    throw StoreDamaged(path + ": a damaged store of this campaign (" + e.what() + ")");
  }
}

void Store::open() {
  // The marker says a write is under way until close() has flushed and closed the file.
  const std::string marker = write_marker(path_);
  const int fd = ::open(marker.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string text = hash_ + "\n";
  const bool written = fd >= 0 &&
                       ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
                       ::fsync(fd) == 0;
  const int error = errno;
  if ((fd >= 0 && ::close(fd) != 0) || !written) {
    throw StoreUnwritable(marker +
                          ": cannot write the store's write marker: " + std::strerror(error));
  }
  const hid_t opened = H5Fopen(path_.c_str(), H5F_ACC_RDWR, file_access().get());
  if (opened < 0) {
    throw StoreDamaged(path_ + ": HDF5 cannot open it (damaged, or locked by another process)");
  }
  file_ = Handle(opened, H5Fclose, path_);
}

void Store::close() {
  flush();
  if (H5Fclose(file_.release()) < 0) {
    throw StoreError(path_ + ": cannot close the store");
  }
  std::filesystem::remove(write_marker(path_));
}

void Store::remove_job_data(const PlannedJob& job) {
  // The particles groups first, by the names the job's save stages give: an interrupted write
  // may have left them without the job group.
  const hid_t root = file_.get();
  const auto set_index = static_cast<std::int64_t>(job.set_index);
  for (const auto& stage : job.job.stages) {
    if (const auto* save = std::get_if<core::SaveStage>(&stage)) {
      const std::string particles = particles_group_path(job.set, set_index, save->name);
      if (link_exists(root, particles)) {
        H5Ldelete(root, particles.c_str(), H5P_DEFAULT);
      }
    }
  }
  const std::string group = job_group_path(job.set, set_index);
  if (link_exists(root, group)) {
    H5Ldelete(root, group.c_str(), H5P_DEFAULT);
  }
}

void Store::flush() {
  if (H5Fflush(file_.get(), H5F_SCOPE_GLOBAL) < 0) {
    throw StoreError(path_ + ": cannot flush the store");
  }
}

Handle Store::new_job_group(const PlannedJob& job) {
  remove_job_data(job);
  Handle group = open_group(
      file_.get(), job_group_path(job.set, static_cast<std::int64_t>(job.set_index)), true);
  write_attribute(group.get(), "hash", job.hash);
  write_attribute(group.get(), "index", static_cast<std::int64_t>(job.index));
  write_text(group.get(), "parameters", job.parameters.dump());
  write_text(group.get(), "job", job.description.dump());
  return group;
}

void Store::write_entry(std::size_t job, const JobRecord& record) {
  JobTableEntry& e = entries_[job];
  e.status = record.status;
  e.rank = record.rank;
  e.wall_seconds = record.wall_seconds;
  e.steps = record.steps;
  copy_text(e.failure, sizeof e.failure, record.failure);
  const Handle dataset(H5Dopen2(file_.get(), "/jobs/table", H5P_DEFAULT), H5Dclose,
                       path_ + ": missing /jobs/table");
  const Handle space(H5Dget_space(dataset.get()), H5Sclose, "job table dataspace");
  const std::array<hsize_t, 1> start = {job}, count = {1};
  H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  const Handle memory(H5Screate_simple(1, count.data(), nullptr), H5Sclose, "dataspace");
  const Handle type = job_table_type();
  if (H5Dwrite(dataset.get(), type.get(), memory.get(), space.get(), H5P_DEFAULT, &entries_[job]) <
      0) {
    throw StoreError(path_ + ": cannot write the job table");
  }
}

void Store::write_done(const PlannedJob& job, const core::JobResult& result,
                       const JobRecord& record) {
  open();
  const hid_t root = file_.get();
  const auto set_index = static_cast<std::int64_t>(job.set_index);
  const std::string path = job_group_path(job.set, set_index);
  Handle group = new_job_group(job);
  write_attribute(group.get(), "grains", job.grains);
  if (job.source) {
    write_attribute(group.get(), "source_index", static_cast<std::int64_t>(job.source->job));
    write_attribute(group.get(), "source_specimen", job.source->specimen);
  }
  nlohmann::json outcomes = nlohmann::json::array();
  for (const auto& o : result.outcomes) {
    outcomes.push_back({{"stage", core::stage_name(o.stage)},
                        {"outcome", core::outcome_name(o.outcome)},
                        {"steps", o.steps}});
  }
  write_text(group.get(), "outcomes", outcomes.dump());
  write_attribute(group.get(), "steps", result.steps);
  write_rows(group.get(), result.rows);

  for (const auto& specimen : result.specimens) {
    const std::string at = path + "/specimens/" + specimen.name;
    const Handle state_group = open_group(root, at, true);
    core::State state = specimen.state;
    state.visit(Hdf5FieldWriter(state_group.get()));
    add_unit(state_group.get(), "particles/position", "m");
    add_unit(state_group.get(), "particles/velocity", "m s-1");
    add_unit(state_group.get(), "particles/spin", "rad s-1");
    add_unit(state_group.get(), "particles/radius", "m");
    add_unit(state_group.get(), "particles/mass", "kg");
    add_unit(state_group.get(), "neighbors/tangential_spring", "N");

    // The H5MD view, for H5MD readers (MDAnalysis, h5py): one frame, lengths in nm.
    const std::string particles = particles_group_path(job.set, set_index, specimen.name);
    write_h5md_particles(root, particles, state);
    const Handle h5md = open_group(root, particles, false);
    write_attribute(h5md.get(), "job", path);
  }
  flush();

  write_attribute(group.get(), "status", std::string("done"));
  write_attribute(group.get(), "wall_seconds", record.wall_seconds);
  write_entry(job.index, {JobStatus::done, record.rank, record.wall_seconds, record.steps, ""});
  group = Handle();  // no object of the file left open when it closes
  close();
}

void Store::write_failed(const PlannedJob& job, const JobRecord& record) {
  open();
  Handle group = new_job_group(job);
  write_attribute(group.get(), "status", std::string("failed"));
  write_text(group.get(), "failure", record.failure);
  flush();
  write_entry(job.index,
              {JobStatus::failed, record.rank, record.wall_seconds, record.steps, record.failure});
  group = Handle();
  close();
}

void Store::forget(const PlannedJob& job) {
  open();
  remove_job_data(job);
  write_entry(job.index, {JobStatus::pending, -1, 0.0, 0, ""});
  close();
}

}  // namespace jam::campaign
