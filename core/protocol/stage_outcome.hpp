#pragma once
/// @file
/// How a stage ended, as enumerations; their names are used only where outcomes leave the
/// program (job-state files, the store, jamjob's summary, the report).

#include <cstdint>
#include <optional>
#include <string>

namespace jam::core {

/// Which stage (or phase of a stage) an outcome belongs to.
enum class StageKind : std::uint8_t {
  insert,
  relax,
  set_friction,
  isotropic,
  isotropic_relax,  ///< the relaxation after an isotropic loading (relax_after)
  shear,
  save,
};

/// How a stage or phase ended.
enum class Outcome : std::uint8_t {
  inserted,                ///< insert: the grains are placed
  jammed,                  ///< relax: a load-bearing network in force balance
  unjammed,                ///< relax: no network, the grains nearly at rest
  step_limit,              ///< relax or isotropic: the stage's max_steps reached
  done,                    ///< set_friction
  target_solid_fraction,   ///< isotropic: φ crossed its target
  target_pressure_passed,  ///< isotropic: the target p' lay behind the loading at its start
  target_pressure,         ///< isotropic: p' crossed its target
  target_strain,           ///< isotropic: the volumetric strain of the stage reached its target
  solid_fraction_limit,    ///< isotropic: φ left [minimum, maximum]_solid_fraction
  stationary,              ///< shear: p' and q constant over the window (critical state)
  liquefied,               ///< shear: p' ≈ 0 over the window
  maximum_strain,          ///< shear: maximum_axial_strain reached without either
  saved,                   ///< save
};

/// How one stage (or phase) ended, after how many steps of it.
struct StageOutcome {
  StageKind stage = StageKind::insert;
  Outcome outcome = Outcome::inserted;
  std::int64_t steps = 0;
};

/// The stage's name: "insert", "relax", "set_friction", "isotropic", "isotropic_relax", "shear",
/// "save".
const char* stage_name(StageKind stage);
/// The outcome's name, the enumerator's ("jammed", "target_pressure", ...).
const char* outcome_name(Outcome outcome);
/// The stage of a name, or none.
std::optional<StageKind> stage_named(const std::string& name);
/// The outcome of a name, or none; "inserted N grains", as files written before outcomes had
/// names of their own say, is inserted.
std::optional<Outcome> outcome_named(const std::string& name);

}  // namespace jam::core
