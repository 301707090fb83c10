#include "plan/job_role.hpp"

#include <variant>

#include "protocol/name_table.hpp"

namespace jam::campaign {

namespace {

constexpr core::NameTable<JobRole, 6> names = {{
    {JobRole::compression_test, "compression_test"},
    {JobRole::dense_specimen, "dense_specimen"},
    {JobRole::varying_friction, "varying_friction"},
    {JobRole::loose_specimen, "loose_specimen"},
    {JobRole::shear_test, "shear_test"},
    {JobRole::other, "other"},
}};

// What a job's stages contain, as far as its role goes.
struct StageCensus {
  bool inserts = false, saves = false, shears = false, compresses = false, expands = false;
  std::size_t relaxations = 0;
  double first_relax_friction = 0.0;
};

StageCensus census_of(const core::Job& job) {
  StageCensus c;
  for (const auto& stage : job.stages) {
    c.inserts = c.inserts || std::holds_alternative<core::InsertStage>(stage);
    c.saves = c.saves || std::holds_alternative<core::SaveStage>(stage);
    c.shears = c.shears || std::holds_alternative<core::ShearStage>(stage);
    if (const auto* iso = std::get_if<core::IsotropicStage>(&stage)) {
      c.compresses = c.compresses || iso->strain_rate > 0.0;
      c.expands = c.expands || iso->strain_rate < 0.0;
    }
    if (const auto* relax = std::get_if<core::RelaxStage>(&stage)) {
      if (c.relaxations++ == 0) {
        c.first_relax_friction = relax->friction;
      }
    }
  }
  return c;
}

}  // namespace

const char* role_name(JobRole role) {
  return core::name_in(names, role, "other");
}

std::optional<JobRole> role_named(const std::string& name) {
  return core::named_in(names, name);
}

std::string role_names() {
  std::string all;
  for (const auto& [entry, name] : names) {
    all += (all.empty() ? "\"" : ", \"") + std::string(name) + "\"";
  }
  return all;
}

JobRole derived_role(const core::Job& job) {
  const StageCensus c = census_of(job);
  if (c.shears) {
    return JobRole::shear_test;
  }
  if (c.inserts && c.compresses) {
    return c.saves ? JobRole::dense_specimen : JobRole::compression_test;
  }
  if (c.inserts && c.expands && c.saves) {
    return JobRole::loose_specimen;
  }
  if (c.inserts && !c.compresses && !c.expands && c.relaxations >= 2 &&
      c.first_relax_friction > 0.0) {
    return JobRole::varying_friction;
  }
  return JobRole::other;
}

std::string role_mismatch(JobRole role, const core::Job& job) {
  const StageCensus c = census_of(job);
  switch (role) {
    case JobRole::compression_test:
    case JobRole::dense_specimen:
      return c.inserts && c.compresses ? "" : "an insert stage and an isotropic compression";
    case JobRole::loose_specimen:
      return c.inserts && c.expands ? "" : "an insert stage and an isotropic expansion";
    case JobRole::varying_friction:
      return c.inserts && c.relaxations >= 2 ? "" : "an insert stage and two relax stages";
    case JobRole::shear_test:
      return c.shears ? "" : "a shear stage";
    case JobRole::other:
      break;
  }
  return "";
}

}  // namespace jam::campaign
