#include "plan/cost_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <variant>

#include "integrate/time_step.hpp"
#include "protocol/name_table.hpp"

namespace jam::campaign {

namespace {

// Volumetric strain to the first target of an isotropic stage at friction mu, and the solid
// fraction there. A target p' is reached on the jammed branch: compression goes on from the
// jamming point (or from where it starts, above it), expansion stops just above it.
std::pair<double, double> isotropic_path(const core::IsotropicStage& s, double phi, double mu,
                                         const CostModel& model) {
  const bool compressing = s.strain_rate > 0.0;
  double strain = std::numeric_limits<double>::infinity();
  if (s.target_strain > 0.0) {
    strain = s.target_strain;
  }
  if (s.target_solid_fraction > 0.0) {
    strain = std::min(strain, std::abs(std::log(s.target_solid_fraction / phi)));
  }
  if (s.target_pressure > 0.0) {
    const double jamming = jamming_solid_fraction(mu, model);
    const double above = model.compression_stiffness * std::sqrt(s.target_pressure);
    strain = std::min(strain, compressing ? std::log((std::max(phi, jamming) + above) / phi)
                                          : std::max(std::log(phi / (jamming + above)), 0.0));
  }
  const double bound = compressing ? s.maximum_solid_fraction : s.minimum_solid_fraction;
  strain = std::min(strain, std::abs(std::log(bound / phi)));
  const double end_phi = phi * std::exp(compressing ? strain : -strain);
  return {strain, end_phi};
}

/// What the grains are doing between stages, for the kind of the next relaxation.
struct PackingState {
  enum { overlapping, jammed, gas } network = overlapping;
  double loaded_pressure = std::numeric_limits<double>::infinity();  ///< target p' it was loaded to
  double friction = 0.0;
  double phi = 0.0;
};

// A relaxation's kind and steps; updates the state.
std::pair<StageKind, double> relaxation(const core::RelaxStage& relax, PackingState& state,
                                        const CostModel& model) {
  const bool balance = state.network != PackingState::gas &&
                       state.phi >= jamming_solid_fraction(state.friction, model) &&
                       state.loaded_pressure >= model.relax_holds_above_pressure;
  state.network = balance ? PackingState::jammed : PackingState::gas;
  state.loaded_pressure = std::numeric_limits<double>::infinity();
  const auto cap = static_cast<double>(relax.max_steps);
  return balance ? std::pair{StageKind::relax_balance, std::min(cap, model.relax_balance_steps)}
                 : std::pair{StageKind::relax_gas, model.relax_gas_fraction * cap};
}

// The tangential stable limit of two of the job's grains [s].
double pair_time_step(const core::Job& job) {
  const core::Particles grain =
      core::Particles::at_rest(Eigen::Matrix3Xd::Zero(3, 1), job.material);
  return core::critical_time_step(job.material, grain, true);
}

}  // namespace

const char* stage_kind_name(StageKind kind) {
  static constexpr core::NameTable<StageKind, 6> names = {
      {{StageKind::none, "none"},
       {StageKind::relax_balance, "relax_balance"},
       {StageKind::relax_gas, "relax_gas"},
       {StageKind::compression, "compression"},
       {StageKind::expansion, "expansion"},
       {StageKind::shear, "shear"}}};
  return core::name_in(names, kind, "none");
}

double jamming_solid_fraction(double mu, const CostModel& model) {
  const double position =
      std::clamp((std::log10(std::max(mu, 1e-2)) + 2.0) / (std::log10(0.5) + 2.0), 0.0, 1.0);
  return model.frictionless_jamming +
         position * (model.frictional_jamming - model.frictionless_jamming);
}

CostModel calibrated_cost_model() {
  return {.relax_balance_steps = 5333.0,
          .relax_gas_fraction = 1.0,
          .compression_factor = 1.01,
          .expansion_factor = 1.0,
          .shear_factor = 1.22,
          .relax_holds_above_pressure = 1.24e-3,
          .compression_stiffness = 0.355,
          .loaded_time_step_fraction = 0.27,
          .particle_steps_per_second = 2.6e7,
          .gas_particle_steps_per_second = 6.0e7};
}

void walk_stages(
    const core::Job& job, double phi, const CostModel& model,
    const std::function<void(std::size_t, const StageLength&, double, double)>& visit) {
  const double dt = planned_time_step(job);
  const double loaded_dt = loaded_time_step(job, model);
  PackingState state;
  state.friction = job.material.friction;
  state.phi = phi;
  // A job that starts from a saved specimen starts from a relaxed, jammed one.
  state.network = PackingState::jammed;
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    const core::Stage& stage = job.stages[i];
    StageLength length;
    if (const auto* insert = std::get_if<core::InsertStage>(&stage)) {
      state.phi = insert->solid_fraction;
      state.network = PackingState::overlapping;
    } else if (const auto* friction = std::get_if<core::SetFrictionStage>(&stage)) {
      state.friction = friction->friction;
    } else if (const auto* relax = std::get_if<core::RelaxStage>(&stage)) {
      state.friction = relax->friction;
      std::tie(length.kind, length.steps) = relaxation(*relax, state, model);
      length.check_interval = relax->check_interval;
    } else if (const auto* iso = std::get_if<core::IsotropicStage>(&stage)) {
      const auto [strain, end_phi] = isotropic_path(*iso, state.phi, state.friction, model);
      const bool compressing = iso->strain_rate > 0.0;
      length.kind = compressing ? StageKind::compression : StageKind::expansion;
      length.steps = std::min(static_cast<double>(iso->max_steps),
                              (compressing ? model.compression_factor : model.expansion_factor) *
                                  strain / (3.0 * std::abs(iso->strain_rate)) / loaded_dt);
      length.strain = strain / 3.0;
      length.check_interval = std::min(iso->check_interval, iso->relax.check_interval);
      state.phi = end_phi;
      const bool jammed = end_phi >= jamming_solid_fraction(state.friction, model);
      state.network = jammed ? PackingState::jammed : PackingState::gas;
      if (iso->target_pressure > 0.0) {
        state.loaded_pressure = iso->target_pressure;
      }
      if (iso->relax_after) {
        core::RelaxStage after = iso->relax;
        after.friction = state.friction;  // it relaxes at the current friction
        std::tie(length.relax_after, length.relax_after_steps) = relaxation(after, state, model);
        length.steps += length.relax_after_steps;
      }
    } else if (const auto* shear = std::get_if<core::ShearStage>(&stage)) {
      length.kind = StageKind::shear;
      length.strain = std::max(shear->minimum_axial_strain, shear->window);
      length.steps = std::min(model.shear_factor * length.strain,
                              std::max(shear->maximum_axial_strain, length.strain)) /
                     shear->axial_rate / loaded_dt;
      length.check_interval = shear->check_interval;
      state.loaded_pressure = std::numeric_limits<double>::infinity();
    }
    const bool loading = length.kind == StageKind::compression ||
                         length.kind == StageKind::expansion || length.kind == StageKind::shear;
    visit(i, length, state.phi, loading ? loaded_dt : dt);
  }
}

std::int64_t inserted_grains(const core::InsertStage& stage, const core::Material& material) {
  const double grain_volume = std::numbers::pi * std::pow(material.diameter, 3) / 6.0;
  return std::llround(stage.solid_fraction * std::pow(stage.side, 3) / grain_volume);
}

double planned_time_step(const core::Job& job) {
  if (job.options.time_step > 0.0) {
    return job.options.time_step;
  }
  return job.options.safety_factor * pair_time_step(job);
}

double loaded_time_step(const core::Job& job, const CostModel& model) {
  const double planned = planned_time_step(job);
  if (job.options.force_time_step) {
    return planned;
  }
  return std::min(planned, model.loaded_time_step_fraction * pair_time_step(job));
}

double estimated_steps(const core::Job& job, double start_solid_fraction, const CostModel& model) {
  return estimated_job_steps(job, start_solid_fraction, model).all;
}

JobSteps estimated_job_steps(const core::Job& job, double start_solid_fraction,
                             const CostModel& model) {
  JobSteps steps;
  walk_stages(job, start_solid_fraction, model,
              [&](std::size_t, const StageLength& length, double, double) {
                steps.all += length.steps;
                if (length.kind == StageKind::relax_gas) {
                  steps.gas += length.steps - length.relax_after_steps;
                }
                if (length.relax_after == StageKind::relax_gas) {
                  steps.gas += length.relax_after_steps;
                }
              });
  return steps;
}

double core_seconds(const JobSteps& steps, std::int64_t grains, const CostModel& model) {
  const auto n = static_cast<double>(grains);
  return n * (steps.all - steps.gas) / model.particle_steps_per_second +
         n * steps.gas / model.gas_particle_steps_per_second;
}

double estimated_final_solid_fraction(const core::Job& job, double start_solid_fraction,
                                      const CostModel& model) {
  double phi = start_solid_fraction;
  walk_stages(job, start_solid_fraction, model,
              [&](std::size_t, const StageLength&, double now, double) { phi = now; });
  return phi;
}

double estimated_rows(const core::Job& job, double start_solid_fraction, const CostModel& model) {
  const core::Recording& recording = job.recording;
  double total = 0.0;
  walk_stages(job, start_solid_fraction, model,
              [&](std::size_t, const StageLength& length, double, double dt) {
                total += 2.0;  // the stage's first and last observation
                if (length.check_interval == 0) {
                  return;
                }
                double due = 0.0;  // rows the intervals ask for
                if (recording.strain_interval > 0.0) {
                  due += length.strain / recording.strain_interval;
                }
                if (recording.time_interval > 0.0) {
                  due += length.steps * dt / recording.time_interval;
                }
                total += std::min(due, length.steps / static_cast<double>(length.check_interval));
              });
  return total;
}

}  // namespace jam::campaign
