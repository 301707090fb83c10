#include "protocol/stage_outcome.hpp"

#include "protocol/name_table.hpp"

namespace jam::core {

namespace {

constexpr NameTable<StageKind, 7> stage_names = {{
    {StageKind::insert, "insert"},
    {StageKind::relax, "relax"},
    {StageKind::set_friction, "set_friction"},
    {StageKind::isotropic, "isotropic"},
    {StageKind::isotropic_relax, "isotropic_relax"},
    {StageKind::shear, "shear"},
    {StageKind::save, "save"},
}};

constexpr NameTable<Outcome, 14> outcome_names = {{
    {Outcome::inserted, "inserted"},
    {Outcome::jammed, "jammed"},
    {Outcome::unjammed, "unjammed"},
    {Outcome::step_limit, "step_limit"},
    {Outcome::done, "done"},
    {Outcome::target_solid_fraction, "target_solid_fraction"},
    {Outcome::target_pressure_passed, "target_pressure_passed"},
    {Outcome::target_pressure, "target_pressure"},
    {Outcome::target_strain, "target_strain"},
    {Outcome::solid_fraction_limit, "solid_fraction_limit"},
    {Outcome::stationary, "stationary"},
    {Outcome::liquefied, "liquefied"},
    {Outcome::maximum_strain, "maximum_strain"},
    {Outcome::saved, "saved"},
}};

}  // namespace

const char* stage_name(StageKind stage) {
  return name_in(stage_names, stage, "unknown");
}

const char* outcome_name(Outcome outcome) {
  return name_in(outcome_names, outcome, "unknown");
}

std::optional<StageKind> stage_named(const std::string& name) {
  return named_in(stage_names, name);
}

std::optional<Outcome> outcome_named(const std::string& name) {
  if (name.starts_with("inserted ")) {
    return Outcome::inserted;
  }
  return named_in(outcome_names, name);
}

}  // namespace jam::core
