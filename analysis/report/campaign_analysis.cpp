#include "report/campaign_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>
#include <span>
#include <variant>

#include "jamming/threshold_jamming_density.hpp"
#include "numeric/least_squares_line.hpp"
#include "plan/campaign_plan.hpp"

namespace jam::analysis {

namespace {

using campaign::JobStatus;
using campaign::StoredJob;

// Indices of the stages of a kind.
template <class Stage>
std::vector<std::size_t> stages_of(const core::Job& job) {
  std::vector<std::size_t> at;
  for (std::size_t k = 0; k < job.stages.size(); ++k) {
    if (std::holds_alternative<Stage>(job.stages[k])) {
      at.push_back(k);
    }
  }
  return at;
}

std::vector<core::Row> rows_of_stage(const std::vector<core::Row>& rows, std::size_t stage) {
  std::vector<core::Row> out;
  for (const auto& r : rows) {
    if (r.stage == static_cast<std::int32_t>(stage)) {
      out.push_back(r);
    }
  }
  return out;
}

Eigen::Vector3d principal_of(const std::array<double, 6>& s) {
  Eigen::Matrix3d m;
  m << s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(m, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d ascending = solver.eigenvalues();
  return {ascending[2], ascending[1], ascending[0]};
}

JobLabel label_of(const StoredJob& job) {
  return {job.set, job.set_index, job.index};
}

// Eq. 4 on the jammed branch: the rows with a load-bearing network (Z⁴ > 0). In a fast
// compression the gas before jamming carries a dynamic pressure and collisions give it Z > 0;
// Eq. 4 describes neither, so both variants use the rows where the network exists.
JammingFit fit_on_network(const CompressionTest& test, const std::vector<double>& coordination) {
  std::vector<double> f, p, c;
  for (std::size_t k = 0; k < test.phi.size(); ++k) {
    if (test.z4[k] > 0.0) {
      f.push_back(test.phi[k]);
      p.push_back(test.pressure[k]);
      c.push_back(coordination[k]);
    }
  }
  return fit_jamming(f, p, c);
}

void add_compression(CampaignAnalysis& a, const StoredJob& stored, const core::Job& job,
                     const std::vector<core::Row>& rows) {
  const auto inserts = stages_of<core::InsertStage>(job);
  for (const std::size_t k : stages_of<core::IsotropicStage>(job)) {
    const auto& stage = std::get<core::IsotropicStage>(job.stages[k]);
    if (stage.strain_rate <= 0.0 || inserts.empty()) {
      continue;
    }
    CompressionTest test;
    test.label = label_of(stored);
    test.phi_0 = std::get<core::InsertStage>(job.stages[inserts.front()]).solid_fraction;
    test.strain_rate = stage.strain_rate;
    // The loading only: rows up to the largest φ (a relaxation after it keeps the volume).
    for (const auto& r : rows_of_stage(rows, k)) {
      if (!test.phi.empty() && r.solid_fraction <= test.phi.back()) {
        break;
      }
      test.phi.push_back(r.solid_fraction);
      test.pressure.push_back(r.pressure);
      test.z.push_back(r.coordination);
      test.z4.push_back(r.non_rattler_coordination);
    }
    if (test.phi.empty()) {
      continue;
    }
    test.final_pressure = test.pressure.back();
    test.phi_j_threshold =
        threshold_jamming_density(test.phi, test.pressure, jamming_threshold_pressure);
    test.fit_z = fit_on_network(test, test.z);
    test.fit_z4 = fit_on_network(test, test.z4);
    a.compressions.push_back(std::move(test));
  }
}

void add_unloading(CampaignAnalysis& a, const StoredJob& stored, const core::Job& job,
                   const std::vector<core::Row>& rows) {
  for (const std::size_t k : stages_of<core::IsotropicStage>(job)) {
    if (std::get<core::IsotropicStage>(job.stages[k]).strain_rate >= 0.0) {
      continue;
    }
    UnloadingCurve curve;
    curve.label = label_of(stored);
    for (const auto& r : rows_of_stage(rows, k)) {
      curve.phi.push_back(r.solid_fraction);
      curve.pressure.push_back(r.pressure);
    }
    a.unloading.push_back(std::move(curve));
  }
}

// Insert, relax at μ_0 > 0, then a relaxation at another friction: the varying-friction map.
void add_friction_point(CampaignAnalysis& a, const StoredJob& stored, const core::Job& job,
                        const std::vector<core::Row>& rows) {
  const auto relaxes = stages_of<core::RelaxStage>(job);
  const auto inserts = stages_of<core::InsertStage>(job);
  const auto& first = std::get<core::RelaxStage>(job.stages[relaxes[0]]);
  const auto ended = rows_of_stage(rows, relaxes[1]);
  if (ended.empty()) {
    return;
  }
  FrictionPoint point;
  point.label = label_of(stored);
  point.phi_0l = std::get<core::InsertStage>(job.stages[inserts.front()]).solid_fraction;
  point.mu_0 = first.friction;
  point.pressure = ended.back().pressure;
  point.phi = ended.back().solid_fraction;
  a.friction.push_back(point);
}

void add_specimens(CampaignAnalysis& a, const StoredJob& stored, campaign::JobRole role,
                   const core::Job& job, const std::vector<core::Row>& rows) {
  for (const std::size_t k : stages_of<core::SaveStage>(job)) {
    const core::Row* last = nullptr;
    for (const auto& r : rows) {
      if (r.stage < static_cast<std::int32_t>(k)) {
        last = &r;
      }
    }
    if (last) {
      a.specimens.push_back({label_of(stored), role, std::get<core::SaveStage>(job.stages[k]).name,
                             last->solid_fraction, last->pressure, last->non_rattler_coordination});
    }
  }
}

void add_critical_state(CampaignAnalysis& a, const campaign::StoreReader& store,
                        const StoredJob& stored, const core::Job& job,
                        const std::vector<core::Row>& rows) {
  const auto shears = stages_of<core::ShearStage>(job);
  if (shears.empty()) {
    return;
  }
  const std::size_t k = shears.back();
  const auto& stage = std::get<core::ShearStage>(job.stages[k]);
  const auto stage_rows = rows_of_stage(rows, k);
  if (stage_rows.size() < 2) {
    return;
  }
  CriticalState state;
  state.label = label_of(stored);
  state.b = stage.b;
  if (stored.source_index >= 0) {
    state.source_set = store.jobs().at(static_cast<std::size_t>(stored.source_index)).set;
  }
  std::map<std::string, std::vector<double>> columns;
  const char* names[6] = {"stress_xx", "stress_yy", "stress_zz",
                          "stress_xy", "stress_xz", "stress_yz"};
  const double start = stage_rows.front().strain[0];
  for (const auto& r : stage_rows) {
    state.axial_strain.push_back(r.strain[0] - start);
    state.pressure_series.push_back(r.pressure);
    state.deviatoric_series.push_back(r.deviatoric);
    state.stress.push_back(r.stress);
    columns["phi"].push_back(r.solid_fraction);
    for (int c = 0; c < 6; ++c) {
      columns[names[c]].push_back(r.stress[static_cast<std::size_t>(c)]);
    }
  }
  SteadyStateOptions options;
  options.window = stage.window;
  options.tolerance = stage.tolerance;
  options.liquefied_pressure = stage.liquefied_pressure;
  try {
    state.steady = steady_state(state.axial_strain, state.pressure_series, state.deviatoric_series,
                                columns, options);
  } catch (const std::invalid_argument& e) {
    a.missing.push_back(stored.set + " " + std::to_string(stored.set_index) +
                        ": no steady-state test (" + e.what() + ")");
    return;
  }
  state.liquefied = state.steady.status == SteadyStateStatus::liquefied;
  if (state.steady.status == SteadyStateStatus::steady || state.liquefied) {
    std::array<double, 6> mean{};
    for (int c = 0; c < 6; ++c) {
      mean[static_cast<std::size_t>(c)] = state.steady.means.at(names[c]);
    }
    state.phi = state.steady.means.at("phi");
    state.pressure = state.steady.pressure.mean;
    state.deviatoric = state.steady.deviatoric.mean;
    state.principal = principal_of(mean);
  } else {
    state.phi = stage_rows.back().solid_fraction;
    state.pressure = stage_rows.back().pressure;
    state.deviatoric = stage_rows.back().deviatoric;
    state.principal = principal_of(stage_rows.back().stress);
  }
  for (const auto& o : store.outcomes(stored)) {
    if (o.stage == core::StageKind::shear) {
      state.runner_outcome = o.outcome;
    }
  }
  a.critical_states.push_back(std::move(state));
}

void fit_campaign(CampaignAnalysis& a) {
  std::vector<double> phi_0, phi_j;
  std::vector<std::size_t> long_tests;
  for (std::size_t k = 0; k < a.compressions.size(); ++k) {
    const auto& t = a.compressions[k];
    if (t.final_pressure >= long_branch_pressure && t.fit_z4.converged) {
      long_tests.push_back(k);
      phi_0.push_back(t.phi_0);
      phi_j.push_back(t.fit_z4.law.phi_j);
    }
  }
  if (long_tests.empty()) {
    a.missing.push_back("no compression test with a converged Eq. 4 fit reaching p' >= " +
                        std::to_string(long_branch_pressure) + ": no phi_jm");
  } else {
    a.phi_jm = minimal_jamming_density(phi_0, phi_j);
    if (!a.phi_jm.reason.empty()) {
      a.missing.push_back("phi_jm: " + a.phi_jm.reason);
    }
    const auto by_phi_j = [&](std::size_t x, std::size_t y) {
      return a.compressions[x].fit_z4.law.phi_j < a.compressions[y].fit_z4.law.phi_j;
    };
    a.loosest = *std::min_element(long_tests.begin(), long_tests.end(), by_phi_j);
    a.densest = *std::max_element(long_tests.begin(), long_tests.end(), by_phi_j);
  }

  std::vector<double> phi, pressure;
  std::vector<Eigen::Vector3d> principal;
  for (const auto& s : a.critical_states) {
    if (s.steady.status == SteadyStateStatus::steady && s.pressure > 0.0) {
      phi.push_back(s.phi);
      pressure.push_back(s.pressure);
      principal.push_back(s.principal);
    }
  }
  if (phi.empty()) {
    a.missing.push_back(
        "no shear test reached a steady (critical) state: no critical state "
        "line, no envelope");
    return;
  }
  a.critical_state_line = fit_critical_state_line(phi, pressure);
  if (!a.critical_state_line.converged) {
    a.missing.push_back("critical state line: " + a.critical_state_line.reason);
  }
  a.mohr_coulomb = fit_failure_envelope(FailureCriterion::mohr_coulomb, principal);
  a.lade_duncan = fit_failure_envelope(FailureCriterion::lade_duncan, principal);
  a.matsuoka_nakai = fit_failure_envelope(FailureCriterion::matsuoka_nakai, principal);
  if (a.mohr_coulomb.converged) {
    a.friction_angle = analysis::friction_angle(a.mohr_coulomb);
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto* fit : {&a.mohr_coulomb, &a.lade_duncan, &a.matsuoka_nakai}) {
    if (fit->converged && fit->rms_radial_residual < best) {
      best = fit->rms_radial_residual;
      a.best_envelope = fit == &a.mohr_coulomb  ? "mohr_coulomb"
                        : fit == &a.lade_duncan ? "lade_duncan"
                                                : "matsuoka_nakai";
    }
  }
  if (!a.loosest) {
    a.missing.push_back("no loosest-jammed compression line: no csl_vs_loosest_jammed");
    return;
  }
  // The loosest jammed line: its jammed branch, made monotone in p' (a running maximum).
  const auto& loosest = a.compressions[*a.loosest];
  std::vector<double> curve_phi, curve_p;
  for (std::size_t k = 0; k < loosest.phi.size(); ++k) {
    const double p = loosest.pressure[k];
    if (p >= jamming_threshold_pressure && (curve_p.empty() || p > curve_p.back())) {
      curve_phi.push_back(loosest.phi[k]);
      curve_p.push_back(p);
    }
  }
  // Sheared at constant volume, dense specimens end above the compression's last p': continue
  // the line with its Eq. 4 fit (C = Z⁴), Z⁴ carried on linearly in φ from the last quarter of
  // the branch, up to twice the largest critical p'.
  a.loosest_line_measured_to = curve_p.empty() ? 0.0 : curve_p.back();
  const double highest = *std::max_element(pressure.begin(), pressure.end());
  if (loosest.fit_z4.converged && curve_p.size() >= 8 && highest > curve_p.back()) {
    const std::size_t n = loosest.phi.size(), from = n - std::max<std::size_t>(n / 4, 4);
    const core::StraightLine z4 = core::least_squares_line(std::span(loosest.phi).subspan(from),
                                                           std::span(loosest.z4).subspan(from));
    for (double f = curve_phi.back() + 1e-4; f < 0.74; f += 1e-4) {
      const double p = jamming_pressure(loosest.fit_z4.law, f, z4.intercept + z4.slope * f);
      if (!(p > curve_p.back())) {
        break;
      }
      curve_phi.push_back(f);
      curve_p.push_back(p);
      if (p > 2.0 * highest) {
        break;
      }
    }
  }
  a.loosest_line = {curve_phi, curve_p};
  if (curve_p.size() >= 2) {
    a.csl_vs_loosest_jammed = distance_to_compression_line(curve_phi, curve_p, phi, pressure);
  }
}

}  // namespace

const CompressionTest* reference_test(const CampaignAnalysis& a, double phi_0) {
  const bool any_long = std::any_of(a.compressions.begin(), a.compressions.end(), [](auto& t) {
    return t.final_pressure >= long_branch_pressure;
  });
  const CompressionTest* best = nullptr;
  for (const auto& t : a.compressions) {
    if (any_long && t.final_pressure < long_branch_pressure) {
      continue;
    }
    if (!best || std::abs(t.phi_0 - phi_0) < std::abs(best->phi_0 - phi_0)) {
      best = &t;
    }
  }
  return best;
}

CampaignAnalysis analyse_campaign(const campaign::StoreReader& store) {
  CampaignAnalysis a;
  a.store_path = store.path();
  a.campaign_name = store.campaign_name();
  a.campaign_hash = store.campaign_hash();
  const campaign::CampaignPlan plan =
      campaign::plan_campaign(store.campaign(), store.path(), false, store.results_version());
  if (plan.jobs.size() != store.jobs().size()) {
    throw campaign::StoreError(store.path() + ": the stored campaign expands to " +
                               std::to_string(plan.jobs.size()) + " jobs, the job table has " +
                               std::to_string(store.jobs().size()));
  }
  for (const auto& stored : store.jobs()) {
    if (stored.index >= plan.jobs.size() || plan.jobs[stored.index].hash != stored.hash) {
      throw campaign::StoreError(store.path() + ": job " + std::to_string(stored.index) +
                                 " of the job table is not the stored campaign's job (hash " +
                                 stored.hash + ")");
    }
  }
  a.jobs = store.jobs().size();
  if (store.campaign().contains("systematic_errors")) {
    a.systematic_errors =
        campaign::read_systematic_errors(store.campaign().at("systematic_errors"), store.path());
  }
  std::set<double> rates;
  a.smallest_specimen = std::numeric_limits<std::int64_t>::max();
  for (const auto& stored : store.jobs()) {
    a.smallest_specimen = std::min(a.smallest_specimen, stored.grains);
    a.largest_specimen = std::max(a.largest_specimen, stored.grains);
    const core::Job& job = plan.jobs[stored.index].job;
    for (const auto& stage : job.stages) {
      if (const auto* iso = std::get_if<core::IsotropicStage>(&stage)) {
        rates.insert(std::abs(iso->strain_rate));
      } else if (const auto* shear = std::get_if<core::ShearStage>(&stage)) {
        rates.insert(shear->axial_rate);
      }
    }
    if (stored.status == JobStatus::failed) {
      ++a.failed;
      a.failures.push_back(stored.set + " " + std::to_string(stored.set_index) + ": " +
                           stored.failure);
      continue;
    }
    if (stored.status == JobStatus::pending) {
      ++a.pending;
      continue;
    }
    ++a.done;
    const auto rows = store.rows(stored);
    // The role as stored with the job; a store from before roles were stored: the plan's.
    const campaign::JobRole role = stored.role.value_or(plan.jobs[stored.index].role);
    switch (role) {
      case campaign::JobRole::compression_test:
        add_compression(a, stored, job, rows);
        break;
      case campaign::JobRole::loose_specimen:
        add_unloading(a, stored, job, rows);
        break;
      case campaign::JobRole::varying_friction:
        add_friction_point(a, stored, job, rows);
        break;
      case campaign::JobRole::shear_test:
        add_critical_state(a, store, stored, job, rows);
        break;
      case campaign::JobRole::dense_specimen:
      case campaign::JobRole::other:
        break;
    }
    add_specimens(a, stored, role, job, rows);
  }
  a.loading_rates.assign(rates.begin(), rates.end());
  if (a.pending > 0) {
    a.missing.push_back(std::to_string(a.pending) + " of " + std::to_string(a.jobs) +
                        " jobs not run yet: the answers cover the finished ones");
  }
  fit_campaign(a);
  return a;
}

}  // namespace jam::analysis
