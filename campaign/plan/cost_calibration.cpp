#include "plan/cost_calibration.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <vector>

#include "plan/campaign_plan.hpp"
#include "plan/plan_summary.hpp"
#include "plan/readable.hpp"
#include "store/store_reader.hpp"

namespace jam::campaign {

namespace {

/// Measured against expected steps of the stages of one kind.
struct KindFit {
  double measured = 0.0, expected = 0.0;
  std::size_t stages = 0;
};

bool relaxes_after(const core::Stage& stage) {
  const auto* iso = std::get_if<core::IsotropicStage>(&stage);
  return iso && iso->relax_after;
}

/// What a done job measured: where it started, each stage's steps, and the solid fraction at
/// each stage's first and last row.
struct MeasuredJob {
  std::size_t job = 0;
  double start_phi = 0.0;
  std::vector<core::StageOutcome> outcomes;
  std::vector<std::pair<double, double>> stage_phi;
  double grains = 0.0, steps = 0.0, wall_seconds = 0.0;
  double gas_steps = 0.0;  ///< of the relaxations the model classes as a gas's (add_job)
};

// Each isotropic stage to a target p' that reached it: the target and its solid fractions.
template <class Visit>
void loaded_stages(const CampaignPlan& plan, const MeasuredJob& m, Visit&& visit) {
  const core::Job& job = plan.jobs[m.job].job;
  std::size_t next = 0;
  double friction = job.material.friction;
  for (std::size_t i = 0; i < job.stages.size() && next < m.outcomes.size(); ++i) {
    const core::Stage& stage = job.stages[i];
    if (const auto* f = std::get_if<core::SetFrictionStage>(&stage)) {
      friction = f->friction;
    } else if (const auto* r = std::get_if<core::RelaxStage>(&stage)) {
      friction = r->friction;
    }
    const auto* iso = std::get_if<core::IsotropicStage>(&stage);
    if (iso && iso->target_pressure > 0.0 &&
        m.outcomes[next].outcome == core::Outcome::target_pressure) {
      const std::string after = iso->relax_after && next + 1 < m.outcomes.size()
                                    ? core::outcome_name(m.outcomes[next + 1].outcome)
                                    : "";
      visit(*iso, friction, m.stage_phi[i], after);
    }
    next += relaxes_after(stage) ? 2 : 1;
  }
}

// The compression stiffness (least squares of φ above its base against √p') and the pressure
// below which a relaxation after loading unjams (between the highest that unjammed and the
// lowest that held, when they separate).
void fit_loading(const CampaignPlan& plan, const std::vector<MeasuredJob>& measured,
                 CostModel& model) {
  double products = 0.0, squares = 0.0;
  double highest_unjammed = 0.0, lowest_held = std::numeric_limits<double>::infinity();
  for (const MeasuredJob& m : measured) {
    loaded_stages(plan, m,
                  [&](const core::IsotropicStage& iso, double friction,
                      std::pair<double, double> phi, const std::string& after) {
                    const double jamming = jamming_solid_fraction(friction, model);
                    const double base =
                        iso.strain_rate > 0.0 ? std::max(phi.first, jamming) : jamming;
                    products += (phi.second - base) * std::sqrt(iso.target_pressure);
                    squares += iso.target_pressure;
                    if (after == "jammed") {
                      lowest_held = std::min(lowest_held, iso.target_pressure);
                    } else if (!after.empty()) {
                      highest_unjammed = std::max(highest_unjammed, iso.target_pressure);
                    }
                  });
  }
  if (squares > 0.0) {
    model.compression_stiffness = std::max(products / squares, 0.0);
  }
  if (highest_unjammed > 0.0 && highest_unjammed < lowest_held && std::isfinite(lowest_held)) {
    model.relax_holds_above_pressure = std::sqrt(highest_unjammed * lowest_held);
  }
}

// Adds each stage of a done job to its kind's fit. Every stage ends with one outcome (its
// steps), an isotropic stage with a relaxation after it with two.
void add_job(const core::Job& job, MeasuredJob& m, const CostModel& path_model,
             std::map<StageKind, KindFit>& fits) {
  const std::vector<core::StageOutcome>& outcomes = m.outcomes;
  std::size_t next = 0;
  walk_stages(job, m.start_phi, path_model,
              [&](std::size_t i, const StageLength& length, double, double) {
                const bool two = relaxes_after(job.stages[i]);
                if (next + (two ? 2 : 1) > outcomes.size()) {
                  return;
                }
                const auto add = [&](StageKind kind, double expected) {
                  const auto measured = static_cast<double>(outcomes[next++].steps);
                  if (kind == StageKind::none) {
                    return;
                  }
                  KindFit& fit = fits[kind];
                  fit.measured += measured;
                  fit.expected += expected;
                  ++fit.stages;
                  m.gas_steps += kind == StageKind::relax_gas ? measured : 0.0;
                };
                add(length.kind, length.steps - length.relax_after_steps);
                if (two) {
                  add(length.relax_after, length.relax_after_steps);
                }
              });
}

// The two throughputs that best give each timed job's wall time, t = G/r_gas + P/r_packing
// (G, P: its particle-steps relaxing a gas and the others), by least squares in 1/r. When the
// jobs cannot tell the two apart (no gas, no packing, or a fit that is not positive), one
// throughput for both: all particle-steps over all seconds.
void fit_throughputs(const std::vector<MeasuredJob>& measured, CostModel& model) {
  double gg = 0.0, gp = 0.0, pp = 0.0, tg = 0.0, tp = 0.0, steps = 0.0, seconds = 0.0;
  for (const MeasuredJob& m : measured) {
    if (m.wall_seconds <= 0.0) {
      continue;
    }
    const double gas = m.grains * m.gas_steps, packing = m.grains * (m.steps - m.gas_steps);
    gg += gas * gas;
    gp += gas * packing;
    pp += packing * packing;
    tg += m.wall_seconds * gas;
    tp += m.wall_seconds * packing;
    steps += gas + packing;
    seconds += m.wall_seconds;
  }
  if (seconds <= 0.0) {
    return;
  }
  const double determinant = gg * pp - gp * gp;
  if (determinant > 1e-9 * gg * pp) {
    const double per_gas = (tg * pp - tp * gp) / determinant;
    const double per_packing = (tp * gg - tg * gp) / determinant;
    if (per_gas > 0.0 && per_packing > 0.0) {
      model.gas_particle_steps_per_second = 1.0 / per_gas;
      model.particle_steps_per_second = 1.0 / per_packing;
      return;
    }
  }
  model.particle_steps_per_second = model.gas_particle_steps_per_second = steps / seconds;
}

CostModel fitted(const CostModel& prior, const std::map<StageKind, KindFit>& fits,
                 const std::vector<MeasuredJob>& measured) {
  CostModel model = prior;
  for (const auto& [kind, fit] : fits) {
    const double mean = fit.measured / static_cast<double>(fit.stages);
    const double ratio = fit.expected > 0.0 ? fit.measured / fit.expected : 1.0;
    switch (kind) {
      case StageKind::relax_balance:
        model.relax_balance_steps = mean;
        break;
      case StageKind::relax_gas:
        model.relax_gas_fraction = ratio;
        break;
      case StageKind::compression:
        model.compression_factor = ratio;
        break;
      case StageKind::expansion:
        model.expansion_factor = ratio;
        break;
      case StageKind::shear:
        model.shear_factor = ratio;
        break;
      case StageKind::none:
        break;
    }
  }
  fit_throughputs(measured, model);
  return model;
}

void print_fit(std::ostream& out, const std::string& path, const CampaignPlan& plan,
               const StoreReader& store, const std::map<StageKind, KindFit>& fits,
               const CostModel& prior, const CostModel& model) {
  out << "cost model refitted from " << path << " (campaign " << plan.name << "):\n"
      << formatted("  %-14s %7s %14s %14s\n", "stage kind", "stages", "measured steps",
                   "expected (path)");
  for (const auto& [kind, fit] : fits) {
    out << formatted("  %-14s %7zu %14.4g %14.4g\n", stage_kind_name(kind), fit.stages,
                     fit.measured / static_cast<double>(fit.stages),
                     fit.expected / static_cast<double>(fit.stages));
  }
  out << formatted(
      "  fitted: relax_balance_steps %.4g, relax_gas_fraction %.3g, compression_factor "
      "%.3g, expansion_factor %.3g, shear_factor %.3g, compression_stiffness %.3g, "
      "relax_holds_above_pressure %.3g\n",
      model.relax_balance_steps, model.relax_gas_fraction, model.compression_factor,
      model.expansion_factor, model.shear_factor, model.compression_stiffness,
      model.relax_holds_above_pressure);
  out << formatted(
      "  throughput per worker: %.3g particle-steps/s on a packing, %.3g relaxing a gas "
      "(assumed before: %.3g and %.3g)\n",
      model.particle_steps_per_second, model.gas_particle_steps_per_second,
      prior.particle_steps_per_second, prior.gas_particle_steps_per_second);
  const PlanEstimate before = estimate_plan(plan, prior, {});
  const PlanEstimate after = estimate_plan(plan, model, {});
  out << formatted("  %-22s %14s %14s %7s %14s %7s\n", "set (done jobs)", "measured",
                   "model before", "ratio", "model after", "ratio");
  double total[3] = {0.0, 0.0, 0.0};
  for (const JobSet& set : plan.sets) {
    double sums[3] = {0.0, 0.0, 0.0};
    for (const std::size_t k : set.jobs) {
      const StoredJob& stored = store.jobs().at(k);
      if (stored.status != JobStatus::done) {
        continue;
      }
      const auto grains = static_cast<double>(stored.grains);
      sums[0] += grains * static_cast<double>(stored.steps);
      sums[1] += grains * before.job_steps[k];
      sums[2] += grains * after.job_steps[k];
    }
    for (int i = 0; i < 3; ++i) {
      total[i] += sums[i];
    }
    if (sums[0] > 0.0) {
      out << formatted("  %-22s %14.4g %14.4g %7.2f %14.4g %7.2f\n", set.name.c_str(), sums[0],
                       sums[1], sums[1] / sums[0], sums[2], sums[2] / sums[0]);
    }
  }
  out << formatted("  %-22s %14.4g %14.4g %7.2f %14.4g %7.2f  particle-steps\n", "all", total[0],
                   total[1], total[1] / total[0], total[2], total[2] / total[0]);
}

}  // namespace

CostModel calibrate_cost_model(const std::string& store_path, std::ostream* report) {
  const StoreReader store(store_path);
  const CampaignPlan plan =
      plan_campaign(store.campaign(), store_path, false, store.results_version());
  std::vector<MeasuredJob> measured;
  std::vector<double> final_phi(plan.jobs.size(), 0.0);
  for (const StoredJob& stored : store.jobs()) {
    if (stored.status != JobStatus::done || stored.index >= plan.jobs.size()) {
      continue;
    }
    const PlannedJob& job = plan.jobs[stored.index];
    MeasuredJob m;
    m.job = job.index;
    // A job starts where its source job's specimen ended (jobs come after their sources).
    m.start_phi = job.source ? final_phi[job.source->job] : 0.0;
    m.outcomes = store.outcomes(stored);
    m.stage_phi.assign(job.job.stages.size(), {0.0, 0.0});
    std::vector<bool> seen(job.job.stages.size(), false);
    for (const core::Row& row : store.rows(stored)) {
      const auto i = static_cast<std::size_t>(row.stage);
      if (i < seen.size()) {
        m.stage_phi[i].second = row.solid_fraction;
        if (!seen[i]) {
          m.stage_phi[i].first = row.solid_fraction;
          seen[i] = true;
        }
        final_phi[job.index] = row.solid_fraction;
      }
    }
    m.grains = static_cast<double>(stored.grains);
    m.steps = static_cast<double>(stored.steps);
    m.wall_seconds = stored.wall_seconds;
    measured.push_back(std::move(m));
  }
  const CostModel prior = calibrated_cost_model();
  CostModel path_model = prior;  // loading at its strain path's steps, a gas at its cap
  fit_loading(plan, measured, path_model);
  path_model.compression_factor = path_model.expansion_factor = path_model.shear_factor = 1.0;
  path_model.relax_gas_fraction = 1.0;
  std::map<StageKind, KindFit> fits;
  for (MeasuredJob& m : measured) {
    add_job(plan.jobs[m.job].job, m, path_model, fits);
  }
  const CostModel model = fitted(path_model, fits, measured);
  if (report) {
    print_fit(*report, store_path, plan, store, fits, prior, model);
  }
  return model;
}

}  // namespace jam::campaign
