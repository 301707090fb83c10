#include "job/job_json.hpp"

#include "job/json_fields.hpp"
#include "job/json_file.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "integrate/time_step.hpp"

namespace jam::campaign {

namespace {

using nlohmann::json;

using Fields = JsonFields;

const auto positive = [](double x) { return x > 0.0; };
const auto non_negative = [](double x) { return x >= 0.0; };
const auto unit_damping = [](double x) { return x >= 0.0 && x < 1.0; };

// A stage looks at its step limit only at its checks: a max_steps that is not a multiple of
// check_interval would run on to the next check (max_steps 10 ran 1000 steps), so it is refused.
void check_step_limit(const Fields& f, std::int64_t max_steps, std::int64_t check_interval) {
  if (max_steps % check_interval == 0) {
    return;
  }
  const std::int64_t runs = (max_steps / check_interval + 1) * check_interval;
  f.fail(f.at(f.has("max_steps") ? "max_steps" : "check_interval"),
         "a max_steps that is a multiple of check_interval (max_steps " +
             std::to_string(max_steps) + ", check_interval " + std::to_string(check_interval) +
             "): the limit is looked at in each check, so the stage would run " +
             std::to_string(runs) + " steps; set check_interval to a divisor of max_steps");
}

core::Material parse_material(Fields f) {
  core::Material m;
  core::Material::visit_ranges(
      m, [&](const char* name, double& field, const auto& valid, const char* expected) {
        field = f.number(name, field, valid, expected);
      });
  m.no_tension = f.boolean("no_tension", m.no_tension);
  f.finish();
  return m;
}

core::RelaxStage parse_relax(Fields f, bool with_friction) {
  core::RelaxStage r;
  if (with_friction) {
    r.friction = f.number("friction", r.friction, non_negative, "a friction coefficient >= 0");
  }
  const std::string method = f.text("method", "dynamic");
  if (method == "dynamic") {
    r.method = core::RelaxMethod::dynamic;
  } else if (method == "viscous") {
    r.method = core::RelaxMethod::viscous;
  } else if (method == "fire") {
    r.method = core::RelaxMethod::fire;
  } else if (method == "local") {
    r.method = core::RelaxMethod::local;
  } else {
    f.fail(f.at("method"), "one of \"dynamic\", \"viscous\", \"fire\", \"local\"");
  }
  r.viscous_rate = f.number("viscous_rate", r.viscous_rate, positive, "a positive drag rate [1/s]");
  r.local_damping = f.number("local_damping", r.local_damping, unit_damping,
                             "a fraction of the net force in [0, 1)");
  r.force_ratio = f.number("force_ratio", r.force_ratio, positive,
                           "a positive unbalanced-force ratio (e.g. 1e-5)");
  r.gas_speed_per_diameter = f.number("gas_speed_per_diameter", r.gas_speed_per_diameter, positive,
                                      "a positive rms speed per diameter [1/s]");
  r.check_interval = f.integer("check_interval", r.check_interval, 1, "an integer >= 1 [steps]");
  r.max_steps = f.integer("max_steps", r.max_steps, 1, "an integer >= 1 [steps]");
  check_step_limit(f, r.max_steps, r.check_interval);
  r.large_overlap = f.number("large_overlap", r.large_overlap, positive,
                             "a positive fraction of the contact distance");
  r.displacement_cap = f.number("displacement_cap", r.displacement_cap, positive,
                                "a positive fraction of the diameter per step");
  f.finish();
  return r;
}

core::InsertStage parse_insert(Fields f) {
  core::InsertStage s;
  s.solid_fraction = f.number(
      "solid_fraction", s.solid_fraction, [](double x) { return x > 0.0 && x < 0.74; },
      "a solid fraction phi_0 in (0, 0.74)");
  s.side = f.number("side", s.side, positive, "a positive cube side [m]");
  s.seed = static_cast<std::uint64_t>(f.integer("seed", 1, 0, "a non-negative integer"));
  f.finish();
  return s;
}

core::SetFrictionStage parse_set_friction(Fields f) {
  core::SetFrictionStage s;
  s.friction = f.number("friction", s.friction, non_negative, "a friction coefficient >= 0");
  f.finish();
  return s;
}

core::IsotropicStage parse_isotropic(Fields f) {
  core::IsotropicStage s;
  s.strain_rate = f.number(
      "strain_rate", s.strain_rate, [](double x) { return x != 0.0; },
      "a non-zero true strain rate per axis [1/s], > 0 compresses");
  s.target_solid_fraction = f.number(
      "target_solid_fraction", 0.0, [](double x) { return x > 0.0 && x < 0.74; },
      "a solid fraction in (0, 0.74)");
  s.target_pressure = f.number("target_pressure", 0.0, positive, "a positive p/E");
  s.target_strain = f.number("target_strain", 0.0, positive, "a positive volumetric strain");
  if (s.target_solid_fraction == 0.0 && s.target_pressure == 0.0 && s.target_strain == 0.0) {
    f.fail(f.path(), "at least one of target_solid_fraction, target_pressure, target_strain");
  }
  s.minimum_solid_fraction = f.number(
      "minimum_solid_fraction", s.minimum_solid_fraction,
      [](double x) { return x > 0.0 && x < 0.74; }, "a solid fraction in (0, 0.74)");
  s.maximum_solid_fraction = f.number(
      "maximum_solid_fraction", s.maximum_solid_fraction,
      [&](double x) { return x > s.minimum_solid_fraction && x < 0.74; },
      "a solid fraction in (minimum_solid_fraction, 0.74)");
  if (s.minimum_solid_fraction >= s.maximum_solid_fraction) {
    f.fail(f.at("minimum_solid_fraction"), "a solid fraction below maximum_solid_fraction (" +
                                               std::to_string(s.maximum_solid_fraction) + ")");
  }
  s.check_interval = f.integer("check_interval", s.check_interval, 1, "an integer >= 1 [steps]");
  s.max_steps = f.integer("max_steps", s.max_steps, 1, "an integer >= 1 [steps]");
  check_step_limit(f, s.max_steps, s.check_interval);
  if (f.has("relax_after")) {
    s.relax_after = true;
    s.relax = parse_relax(f.object("relax_after"), false);
  }
  f.finish();
  return s;
}

core::ShearStage parse_shear(Fields f) {
  core::ShearStage s;
  s.b = f.number(
      "b", s.b, [](double x) { return x >= 0.0 && x <= 1.0; },
      "an intermediate principal strain-rate ratio b in [0, 1]");
  s.axial_rate = f.number("axial_rate", s.axial_rate, positive, "a positive rate [1/s]");
  s.minimum_axial_strain =
      f.number("minimum_axial_strain", s.minimum_axial_strain, non_negative, "a strain >= 0");
  s.maximum_axial_strain = f.number(
      "maximum_axial_strain", s.maximum_axial_strain,
      [&](double x) { return x > 0.0 && x >= s.minimum_axial_strain; },
      "a strain > 0, not below minimum_axial_strain");
  if (s.minimum_axial_strain > s.maximum_axial_strain) {
    f.fail(f.at("minimum_axial_strain"), "a strain not above maximum_axial_strain (" +
                                             std::to_string(s.maximum_axial_strain) + ")");
  }
  s.window = f.number("window", s.window, positive, "a positive strain window");
  if (s.window > s.maximum_axial_strain) {
    // The stationarity window could never fit: every such shear would end unsteady.
    f.fail(f.at(f.has("window") ? "window" : "maximum_axial_strain"),
           "a strain window no longer than maximum_axial_strain (window " +
               std::to_string(s.window) + ", maximum_axial_strain " +
               std::to_string(s.maximum_axial_strain) + "): the critical state is judged over " +
               "the last window of the shear");
  }
  s.tolerance = f.number("tolerance", s.tolerance, positive, "a positive relative tolerance");
  s.liquefied_pressure = f.number("liquefied_pressure", s.liquefied_pressure, positive,
                                  "a positive p/E below which the specimen counts as liquefied");
  s.check_interval = f.integer("check_interval", s.check_interval, 1, "an integer >= 1 [steps]");
  f.finish();
  return s;
}

core::SaveStage parse_save(Fields f) {
  core::SaveStage s;
  s.name = f.text("name", s.name);
  // The name becomes a file name (jamjob's NAME.jamstate) and an HDF5 group name.
  if (s.name.find_first_of(std::string("/\0", 2)) != std::string::npos || s.name == "." ||
      s.name == "..") {
    f.fail(f.at("name"), "a plain name: no '/', no NUL byte, not '.' or '..'");
  }
  f.finish();
  return s;
}

core::Stage parse_stage(const json& entry, const std::string& path, const std::string& source) {
  Fields outer(entry, path, source);
  static const std::string kinds = "insert, relax, set_friction, isotropic, shear or save";
  if (entry.size() != 1) {
    outer.fail(path, "an object with exactly one key naming the stage (" + kinds + ")");
  }
  const std::string kind = entry.begin().key();
  Fields f = outer.object(kind);
  if (kind == "insert") {
    return parse_insert(std::move(f));
  }
  if (kind == "relax") {
    return parse_relax(std::move(f), true);
  }
  if (kind == "set_friction") {
    return parse_set_friction(std::move(f));
  }
  if (kind == "isotropic") {
    return parse_isotropic(std::move(f));
  }
  if (kind == "shear") {
    return parse_shear(std::move(f));
  }
  if (kind == "save") {
    return parse_save(std::move(f));
  }
  const std::optional<std::string> near =
      nearest_key(kind, {"insert", "relax", "set_friction", "isotropic", "shear", "save"});
  outer.fail(outer.at(kind), "a stage named " + kinds +
                                 (near ? " (did you mean \"" + *near + "\"?)" : std::string()));
}

// The job's settings beside its stages: material, time_step, neighbor, recording.
void parse_settings(Fields& top, core::Job& job) {
  job.material = parse_material(top.object("material"));

  Fields step = top.object("time_step");
  job.options.time_step = step.number("fixed", 0.0, positive, "a positive time step [s]");
  job.options.safety_factor = step.number(
      "safety_factor", job.options.safety_factor, [](double x) { return x > 0.0 && x <= 1.0; },
      "a fraction of the limit in (0, 1]");
  job.options.force_time_step = step.boolean("force", false);
  step.finish();

  Fields neighbours = top.object("neighbor");
  job.options.skin = neighbours.number("skin", job.options.skin, non_negative,
                                       "a skin >= 0 as a fraction of the diameter");
  job.options.spatial_sort = neighbours.boolean("spatial_sort", job.options.spatial_sort);
  neighbours.finish();

  Fields recording = top.object("recording");
  job.recording.strain_interval = recording.number("strain_interval", job.recording.strain_interval,
                                                   non_negative, "a strain interval >= 0");
  job.recording.time_interval = recording.number("time_interval", job.recording.time_interval,
                                                 non_negative, "a time interval >= 0 [s]");
  job.recording.max_rows =
      recording.integer("max_rows", job.recording.max_rows, 1, "an integer >= 1 [rows per job]");
  recording.finish();
}

// Quasi-static loading strains the cell by far less than this per time step (the paper's 1/s
// at the default material and step: 1.5e-7; the quick campaign's 100/s: 1.5e-5); the stability
// study's 1e4/s (1.5e-3 per step) still ends with named outcomes. A tiny young_modulus or a
// huge rate gives percents per step and fails later with an unrelated cause.
constexpr double kLargestStrainPerStep = 1e-2;

// The largest time step the job can take [s]: its fixed step, or the safety factor times the
// frictionless stable limit of two grains of material.diameter (contacts only lower it).
double largest_time_step(const core::Job& job) {
  if (job.options.time_step > 0.0) {
    return job.options.time_step;
  }
  const core::Material& m = job.material;
  return job.options.safety_factor *
         core::pair_critical_time_step(m, m.grain_mass(m.diameter), 0.5 * m.diameter, false);
}

// Refuses a loading stage whose largest strain rate component [1/s] would strain the cell by
// more than kLargestStrainPerStep in one step: with a soft material (a tiny young_modulus) or a
// huge rate the specimen would otherwise fail later with an unrelated cause.
void check_strain_per_step(const Fields& top, const std::string& rate_at, double largest_rate,
                           const core::Job& job) {
  const double step = largest_time_step(job);
  const double per_step = largest_rate * step;
  if (per_step <= kLargestStrainPerStep) {
    return;
  }
  top.fail(rate_at, "a rate whose strain per time step stays below " +
                        std::to_string(kLargestStrainPerStep) + " (it strains the cell by " +
                        std::to_string(per_step) + " per step of " + std::to_string(step) +
                        " s, the step that material.young_modulus = " +
                        std::to_string(job.material.young_modulus) +
                        " Pa, density and diameter allow): lower the rate or stiffen the grains");
}

// The loading stages' rates against the time step (isotropic: its rate per axis; shear: the
// largest of its three principal rates).
void check_loading_rates(const Fields& top, const core::Job& job) {
  for (std::size_t k = 0; k < job.stages.size(); ++k) {
    const std::string at = top.at("stages[" + std::to_string(k) + "]");
    if (const auto* iso = std::get_if<core::IsotropicStage>(&job.stages[k])) {
      check_strain_per_step(top, at + ".isotropic.strain_rate", std::abs(iso->strain_rate), job);
    } else if (const auto* shear = std::get_if<core::ShearStage>(&job.stages[k])) {
      const core::ShearRates r = core::shear_rates(shear->b, shear->axial_rate);
      const double largest =
          std::max({std::abs(r.axial), std::abs(r.intermediate), std::abs(r.lateral)});
      check_strain_per_step(top, at + ".shear.axial_rate", largest, job);
    }
  }
}

// A material.friction that the job states must be the friction of some compression or shear:
// the relax and set_friction stages set the friction, so a stated value they all replace before
// every loading would be silently ignored (and the campaign reported as if at that friction).
// Judged for a job that inserts its grains; one that starts from a specimen starts at its
// friction, which the description does not say.
void check_material_friction(const Fields& top, const json& description, const core::Job& job) {
  const bool stated = description.is_object() && description.contains("material") &&
                      description["material"].is_object() &&
                      description["material"].contains("friction");
  if (!stated || job.stages.empty() ||
      !std::holds_alternative<core::InsertStage>(job.stages.front())) {
    return;
  }
  double friction = job.material.friction;
  std::string set_by = "material.friction";
  std::string first_loading;
  for (std::size_t k = 0; k < job.stages.size(); ++k) {
    const std::string at = "stages[" + std::to_string(k) + "]";
    const auto* iso = std::get_if<core::IsotropicStage>(&job.stages[k]);
    if (const auto* relax = std::get_if<core::RelaxStage>(&job.stages[k])) {
      friction = relax->friction;
      set_by = at + ".relax";
    } else if (const auto* set = std::get_if<core::SetFrictionStage>(&job.stages[k])) {
      friction = set->friction;
      set_by = at + ".set_friction";
    } else if ((iso && iso->strain_rate > 0.0) ||
               std::holds_alternative<core::ShearStage>(job.stages[k])) {
      if (friction == job.material.friction) {
        return;
      }
      if (first_loading.empty()) {
        first_loading = at + " runs at " + std::to_string(friction) + ", set by " + set_by;
      }
    }
  }
  if (!first_loading.empty()) {
    top.fail(top.at("material.friction"),
             "a friction some compression or shear runs at (" + first_loading +
                 "): the relax and set_friction stages set the friction (a set_friction without "
                 "its own sets 0.5); set theirs instead");
  }
}

// The stages, with save names unique within the job; the error of each stage is kept in errors
// and the next stage read (a stage in error is left out of job.stages).
void parse_stages(Fields& top, core::Job& job, SpecErrors& errors) {
  const json& stages = top.required("stages", "a non-empty array of stages");
  if (!stages.is_array() || stages.empty()) {
    top.fail(top.at("stages"), "a non-empty array of stages");
  }
  std::map<std::string, std::size_t> saved;  // save name -> its stage
  for (std::size_t k = 0; k < stages.size(); ++k) {
    errors.attempt([&] {
      const std::string at = top.at("stages[" + std::to_string(k) + "]");
      const core::Stage stage = parse_stage(stages[k], at, top.source());
      if (const auto* save = std::get_if<core::SaveStage>(&stage)) {
        const auto [first, fresh] = saved.emplace(save->name, k);
        if (!fresh) {
          top.fail(at + ".save.name", "a name no other save stage of the job uses (\"" +
                                          save->name + "\" is saved by stages[" +
                                          std::to_string(first->second) + "] already)");
        }
      }
      job.stages.push_back(stage);
    });
  }
}

}  // namespace

core::Job parse_job(const json& description, const std::string& source) {
  Fields top(description, "", source);
  core::Job job;
  SpecErrors errors;  // every stage's and the settings' errors at once
  const bool settings = errors.attempt([&] { parse_settings(top, job); });
  errors.attempt([&] { parse_stages(top, job, errors); });
  if (settings) {  // settings in error leave some of their keys unread: not unknown keys
    errors.attempt([&] { top.finish(); });
  }
  if (errors.empty()) {  // what needs the whole job as it was written
    errors.attempt([&] { check_loading_rates(top, job); });
    errors.attempt([&] { check_material_friction(top, description, job); });
  }
  errors.throw_if_any();
  return job;
}

void check_job_settings(const json& settings, const std::string& path, const std::string& source) {
  Fields top(settings, path, source);
  core::Job job;
  parse_settings(top, job);
  top.finish();
}

json read_job_description(const std::string& path) {
  try {
    return read_json_file(path);
  } catch (const std::invalid_argument& e) {
    throw JobSpecError(e.what());
  }
}

core::Job read_job_file(const std::string& path) {
  return parse_job(read_job_description(path), path);
}

}  // namespace jam::campaign
