#include "plan/cost_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

#include "integrate/time_step.hpp"

namespace jam::campaign {

namespace {

// Volumetric strain to the first target of an isotropic stage, and the solid fraction there.
std::pair<double, double> isotropic_path(const core::IsotropicStage& s, double phi,
                                         const CostModel& model) {
  double strain = std::numeric_limits<double>::infinity();
  if (s.target_strain > 0.0) {
    strain = s.target_strain;
  }
  if (s.target_solid_fraction > 0.0) {
    strain = std::min(strain, std::abs(std::log(s.target_solid_fraction / phi)));
  }
  if (s.target_pressure > 0.0) {
    strain = std::min(strain, s.strain_rate > 0.0
                                  ? std::max(std::log(model.jammed_solid_fraction / phi), 0.01)
                                  : model.expansion_strain);
  }
  const double end_phi = phi * std::exp(s.strain_rate > 0.0 ? strain : -strain);
  return {strain, end_phi};
}

// One stage's expected length: its steps, the strain along its most loaded axis, and its
// check interval [steps] (0 for a stage without steps).
struct StageLength {
  double steps = 0.0, strain = 0.0;
  std::int64_t check_interval = 0;
};

template <class Visit>
void walk(const core::Job& job, double phi, const CostModel& model, Visit&& visit) {
  const double dt = planned_time_step(job);
  for (const auto& stage : job.stages) {
    StageLength length;
    if (const auto* insert = std::get_if<core::InsertStage>(&stage)) {
      phi = insert->solid_fraction;
    } else if (const auto* relax = std::get_if<core::RelaxStage>(&stage)) {
      length.steps = std::min(static_cast<double>(relax->max_steps), model.relax_steps);
      length.check_interval = relax->check_interval;
    } else if (const auto* iso = std::get_if<core::IsotropicStage>(&stage)) {
      const auto [strain, end_phi] = isotropic_path(*iso, phi, model);
      length.steps = strain / (3.0 * std::abs(iso->strain_rate)) / dt;
      length.strain = strain / 3.0;
      length.check_interval = std::min(iso->check_interval, iso->relax.check_interval);
      phi = end_phi;
      if (iso->relax_after) {
        length.steps += std::min(static_cast<double>(iso->relax.max_steps), model.relax_steps);
      }
    } else if (const auto* shear = std::get_if<core::ShearStage>(&stage)) {
      length.strain = std::max(shear->minimum_axial_strain, shear->window);
      length.steps = length.strain / shear->axial_rate / dt;
      length.check_interval = shear->check_interval;
    }
    visit(length, phi, dt);
  }
}

}  // namespace

std::int64_t inserted_grains(const core::InsertStage& stage, const core::Material& material) {
  const double grain_volume = std::numbers::pi * std::pow(material.diameter, 3) / 6.0;
  return std::llround(stage.solid_fraction * std::pow(stage.side, 3) / grain_volume);
}

double planned_time_step(const core::Job& job) {
  if (job.options.time_step > 0.0) {
    return job.options.time_step;
  }
  const core::Particles grain =
      core::Particles::at_rest(Eigen::Matrix3Xd::Zero(3, 1), job.material);
  return job.options.safety_factor * core::critical_time_step(job.material, grain, true);
}

double estimated_steps(const core::Job& job, double start_solid_fraction, const CostModel& model) {
  double total = 0.0;
  walk(job, start_solid_fraction, model,
       [&](const StageLength& length, double, double) { total += length.steps; });
  return total;
}

double estimated_final_solid_fraction(const core::Job& job, double start_solid_fraction,
                                      const CostModel& model) {
  double phi = start_solid_fraction;
  walk(job, start_solid_fraction, model,
       [&](const StageLength&, double now, double) { phi = now; });
  return phi;
}

double estimated_rows(const core::Job& job, double start_solid_fraction, const CostModel& model) {
  const core::Recording& recording = job.recording;
  double total = 0.0;
  walk(job, start_solid_fraction, model, [&](const StageLength& length, double, double dt) {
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
