#include "store/store_layout.hpp"

#include <cstddef>
#include <cstdio>

#include "protocol/name_table.hpp"

namespace jam::campaign {

std::string write_marker(const std::string& store_path) {
  return store_path + ".writing";
}

const char* status_name(JobStatus status) {
  static constexpr core::NameTable<JobStatus, 3> names = {
      {{JobStatus::pending, "pending"}, {JobStatus::done, "done"}, {JobStatus::failed, "failed"}}};
  return core::name_in(names, status, "pending");
}

Handle job_table_type() {
  Handle type(H5Tcreate(H5T_COMPOUND, sizeof(JobTableEntry)), H5Tclose, "job table type");
  const Handle hash = string_type(sizeof(JobTableEntry::hash));
  const Handle set = string_type(sizeof(JobTableEntry::set));
  const Handle failure = string_type(sizeof(JobTableEntry::failure));
  const Handle status(H5Tenum_create(H5T_NATIVE_INT8), H5Tclose, "status type");
  for (const JobStatus s : {JobStatus::pending, JobStatus::done, JobStatus::failed}) {
    const auto value = static_cast<std::int8_t>(s);
    H5Tenum_insert(status.get(), status_name(s), &value);
  }
  H5Tinsert(type.get(), "index", offsetof(JobTableEntry, index), H5T_NATIVE_INT64);
  H5Tinsert(type.get(), "hash", offsetof(JobTableEntry, hash), hash.get());
  H5Tinsert(type.get(), "set", offsetof(JobTableEntry, set), set.get());
  H5Tinsert(type.get(), "set_index", offsetof(JobTableEntry, set_index), H5T_NATIVE_INT64);
  H5Tinsert(type.get(), "grains", offsetof(JobTableEntry, grains), H5T_NATIVE_INT64);
  H5Tinsert(type.get(), "source_index", offsetof(JobTableEntry, source_index), H5T_NATIVE_INT64);
  H5Tinsert(type.get(), "status", offsetof(JobTableEntry, status), status.get());
  H5Tinsert(type.get(), "rank", offsetof(JobTableEntry, rank), H5T_NATIVE_INT32);
  H5Tinsert(type.get(), "wall_seconds", offsetof(JobTableEntry, wall_seconds), H5T_NATIVE_DOUBLE);
  H5Tinsert(type.get(), "steps", offsetof(JobTableEntry, steps), H5T_NATIVE_INT64);
  H5Tinsert(type.get(), "estimated_steps", offsetof(JobTableEntry, estimated_steps),
            H5T_NATIVE_DOUBLE);
  H5Tinsert(type.get(), "failure", offsetof(JobTableEntry, failure), failure.get());
  return type;
}

std::string job_group_path(const std::string& set, std::int64_t set_index) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%05lld", static_cast<long long>(set_index));
  return "/sets/" + set + "/" + digits;
}

std::string particles_group_path(const std::string& set, std::int64_t set_index,
                                 const std::string& specimen) {
  char digits[32];
  std::snprintf(digits, sizeof digits, "%05lld", static_cast<long long>(set_index));
  return "/particles/" + set + "." + digits + "." + specimen;
}

}  // namespace jam::campaign
