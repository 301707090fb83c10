#include "report/campaign_analysis.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <set>
#include <span>
#include <sstream>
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

JobLabel label_of(const StoredJob& job, const campaign::StoreReader& store) {
  return {job.set, job.set_index, job.index, job.grains, store.path()};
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

void add_compression(CampaignAnalysis& a, const campaign::StoreReader& store,
                     const StoredJob& stored, const core::Job& job,
                     const std::vector<core::Row>& rows) {
  const auto inserts = stages_of<core::InsertStage>(job);
  for (const std::size_t k : stages_of<core::IsotropicStage>(job)) {
    const auto& stage = std::get<core::IsotropicStage>(job.stages[k]);
    if (stage.strain_rate <= 0.0 || inserts.empty()) {
      continue;
    }
    CompressionTest test;
    test.label = label_of(stored, store);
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

void add_unloading(CampaignAnalysis& a, const campaign::StoreReader& store, const StoredJob& stored,
                   const core::Job& job, const std::vector<core::Row>& rows) {
  for (const std::size_t k : stages_of<core::IsotropicStage>(job)) {
    if (std::get<core::IsotropicStage>(job.stages[k]).strain_rate >= 0.0) {
      continue;
    }
    UnloadingCurve curve;
    curve.label = label_of(stored, store);
    for (const auto& r : rows_of_stage(rows, k)) {
      curve.phi.push_back(r.solid_fraction);
      curve.pressure.push_back(r.pressure);
    }
    a.unloading.push_back(std::move(curve));
  }
}

// Insert, relax at μ_0 > 0, then a relaxation at another friction: the varying-friction map.
void add_friction_point(CampaignAnalysis& a, const campaign::StoreReader& store,
                        const StoredJob& stored, const core::Job& job,
                        const std::vector<core::Row>& rows) {
  const auto relaxes = stages_of<core::RelaxStage>(job);
  const auto inserts = stages_of<core::InsertStage>(job);
  const auto& first = std::get<core::RelaxStage>(job.stages[relaxes[0]]);
  const auto ended = rows_of_stage(rows, relaxes[1]);
  if (ended.empty()) {
    return;
  }
  FrictionPoint point;
  point.label = label_of(stored, store);
  point.phi_0l = std::get<core::InsertStage>(job.stages[inserts.front()]).solid_fraction;
  point.mu_0 = first.friction;
  point.pressure = ended.back().pressure;
  point.phi = ended.back().solid_fraction;
  a.friction.push_back(point);
}

// How the last isotropic loading before stage `save` ended when it reached none of its targets
// (outcome solid_fraction_limit or step_limit); empty when it reached one, or there is none.
std::string shortfall_before(const core::Job& job, const std::vector<core::StageOutcome>& outcomes,
                             std::size_t save) {
  std::optional<std::size_t> loading;
  std::size_t loadings_before = 0;  // isotropic stages before `loading`
  for (std::size_t k = 0, seen = 0; k < save; ++k) {
    if (std::holds_alternative<core::IsotropicStage>(job.stages[k])) {
      loading = k;
      loadings_before = seen++;
    }
  }
  if (!loading) {
    return "";
  }
  std::size_t seen = 0;
  for (const auto& o : outcomes) {
    if (o.stage != core::StageKind::isotropic || seen++ != loadings_before) {
      continue;
    }
    if (o.outcome != core::Outcome::solid_fraction_limit &&
        o.outcome != core::Outcome::step_limit) {
      return "";
    }
    const auto& stage = std::get<core::IsotropicStage>(job.stages[*loading]);
    std::ostringstream note;
    note << "isotropic stages[" << *loading << "] ended at " << core::outcome_name(o.outcome)
         << " before";
    if (stage.target_pressure > 0.0) {
      note << " p' = " << stage.target_pressure;
    }
    if (stage.target_solid_fraction > 0.0) {
      note << (stage.target_pressure > 0.0 ? " or" : "")
           << " phi = " << stage.target_solid_fraction;
    }
    if (stage.target_strain > 0.0) {
      note << (stage.target_pressure > 0.0 || stage.target_solid_fraction > 0.0 ? " or" : "")
           << " volumetric strain " << stage.target_strain;
    }
    return note.str();
  }
  return "";
}

void add_specimens(CampaignAnalysis& a, const campaign::StoreReader& store, const StoredJob& stored,
                   campaign::JobRole role, const core::Job& job,
                   const std::vector<core::Row>& rows) {
  const std::vector<core::StageOutcome> outcomes = store.outcomes(stored);
  for (const std::size_t k : stages_of<core::SaveStage>(job)) {
    const core::Row* last = nullptr;
    for (const auto& r : rows) {
      if (r.stage < static_cast<std::int32_t>(k)) {
        last = &r;
      }
    }
    if (last) {
      a.specimens.push_back({label_of(stored, store), role,
                             std::get<core::SaveStage>(job.stages[k]).name, last->solid_fraction,
                             last->pressure, last->non_rattler_coordination,
                             shortfall_before(job, outcomes, k)});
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
  state.label = label_of(stored, store);
  state.b = stage.b;
  state.axial_rate = stage.axial_rate;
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
    state.fabric_series.push_back(r.fabric_anisotropy);
    state.stress.push_back(r.stress);
    columns["phi"].push_back(r.solid_fraction);
    for (int c = 0; c < 6; ++c) {
      columns[names[c]].push_back(r.stress[static_cast<std::size_t>(c)]);
    }
  }
  const bool fabric_recorded =
      std::ranges::all_of(state.fabric_series, [](double f) { return std::isfinite(f); });
  if (fabric_recorded) {
    columns["fabric_anisotropy"] = state.fabric_series;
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
    if (state.steady.status == SteadyStateStatus::steady) {
      state.pressure_error =
          std::abs(state.pressure) * std::hypot(state.steady.pressure.relative_scatter,
                                                0.5 * state.steady.pressure.relative_trend);
    }
    state.deviatoric = state.steady.deviatoric.mean;
    state.principal = principal_of(mean);
    if (fabric_recorded) {
      // Over the window's rows with a load-bearing network (F_a > 0): a row without one has no
      // fabric to average, and counting it as 0 would read as an isotropic network.
      double sum = 0.0;
      int with_network = 0;
      for (std::size_t r = state.steady.first_sample;
           r < state.steady.first_sample + state.steady.samples; ++r) {
        if (state.fabric_series[r] > 0.0) {
          sum += state.fabric_series[r];
          ++with_network;
        }
      }
      state.fabric = with_network > 0 ? sum / with_network : 0.0;
    }
  } else {
    state.phi = stage_rows.back().solid_fraction;
    state.pressure = stage_rows.back().pressure;
    state.deviatoric = stage_rows.back().deviatoric;
    state.principal = principal_of(stage_rows.back().stress);
    state.fabric = stage_rows.back().fabric_anisotropy;
  }
  for (const auto& o : store.outcomes(stored)) {
    if (o.stage == core::StageKind::shear) {
      state.runner_outcome = o.outcome;
    }
  }
  a.critical_states.push_back(std::move(state));
}

// The plateau tests' branches: each test's rows (φ, p').
std::vector<CompressionBranch> plateau_branches(const CampaignAnalysis& a) {
  std::vector<CompressionBranch> branches;
  for (const auto& t : a.compressions) {
    if (t.on_plateau) {
      branches.push_back({t.phi, t.pressure});
    }
  }
  return branches;
}

// Eq. 4 at φ_j = φ_jm: p_0 and γ_p the plateau tests' means, C their mean Z⁴ at the same
// φ − φ_j (each test's Z⁴ interpolated linearly in φ on its rows), sampled every 2e-4 in φ from
// φ_jm over the span every plateau test covers above its own φ_j.
std::pair<std::vector<double>, std::vector<double>> eq4_line_at(const CampaignAnalysis& a,
                                                                double phi_jm) {
  JammingLaw law{phi_jm, 0.0, 0.0};
  std::vector<const CompressionTest*> tests;
  double span = std::numeric_limits<double>::infinity();
  for (const auto& t : a.compressions) {
    if (t.on_plateau) {
      tests.push_back(&t);
      law.p_0 += t.fit_z4.law.p_0;
      law.gamma_p += t.fit_z4.law.gamma_p;
      span = std::min(span, t.phi.back() - t.fit_z4.law.phi_j);
    }
  }
  std::pair<std::vector<double>, std::vector<double>> line;
  if (tests.empty() || !(span > 0.0)) {
    return line;
  }
  law.p_0 /= static_cast<double>(tests.size());
  law.gamma_p /= static_cast<double>(tests.size());
  for (double excess = 2e-4; excess <= span; excess += 2e-4) {
    double coordination = 0.0;
    for (const CompressionTest* t : tests) {
      const double phi = t->fit_z4.law.phi_j + excess;
      const auto above = std::lower_bound(t->phi.begin(), t->phi.end(), phi);
      const std::size_t hi = std::clamp<std::size_t>(above - t->phi.begin(), 1, t->phi.size() - 1);
      const double w = (phi - t->phi[hi - 1]) / (t->phi[hi] - t->phi[hi - 1]);
      coordination +=
          (t->z4[hi - 1] + w * (t->z4[hi] - t->z4[hi - 1])) / static_cast<double>(tests.size());
    }
    const double p = jamming_pressure(law, phi_jm + excess, coordination);
    if (p > 0.0 && (line.second.empty() || p > line.second.back())) {
      line.first.push_back(phi_jm + excess);
      line.second.push_back(p);
    }
  }
  return line;
}

// The steady critical states against the loosest jammed line and against Eq. 4 at φ_jm.
void compare_with_lines(CampaignAnalysis& a) {
  std::vector<StatePoint> states;
  for (std::size_t k = 0; k < a.critical_states.size(); ++k) {
    const auto& s = a.critical_states[k];
    if (s.steady.status == SteadyStateStatus::steady && s.pressure > 0.0) {
      a.steady_states.push_back(k);
      states.push_back({s.phi, s.pressure, s.pressure_error});
    }
  }
  const std::vector<CompressionBranch> branches = plateau_branches(a);
  if (branches.empty()) {
    a.missing.push_back(
        "no plateau of phi_j(phi_0): no loosest jammed line, no "
        "csl_vs_loosest_jammed");
    return;
  }
  try {
    a.loosest_jammed_line.emplace(branches, jamming_threshold_pressure);
  } catch (const std::invalid_argument& e) {
    a.missing.push_back(std::string("loosest jammed line: ") + e.what());
    return;
  }
  const LoosestJammedLine& line = *a.loosest_jammed_line;
  // Samples for the table and figure: 200 steps evenly in ln p' over the measured range.
  if (line.measured_to() > line.measured_from()) {
    const double from = std::log(line.measured_from()), to = std::log(line.measured_to());
    for (int k = 0; k <= 200; ++k) {
      const double p = k == 200 ? line.measured_to() : std::exp(from + (to - from) * k / 200.0);
      if (const auto point = line.at(p)) {
        a.loosest_jammed_samples.push_back({p, point->solid_fraction, point->standard_error});
      }
    }
  }
  if (!states.empty()) {
    a.csl_vs_loosest_jammed = coincidence_with_line(line, states);
  }
  a.eq4_line_at_phi_jm = eq4_line_at(a, a.phi_jm.phi_jm);
  if (a.eq4_line_at_phi_jm.first.size() >= 2 && !states.empty()) {
    const LoosestJammedLine eq4({{a.eq4_line_at_phi_jm.first, a.eq4_line_at_phi_jm.second}}, 0.0);
    a.csl_vs_eq4_line = coincidence_with_line(eq4, states);
  }
}

// φ_j of the compression tests, φ_jm and its plateau, the loosest and densest tests.
void fit_jamming_answers(CampaignAnalysis& a) {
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
    if (a.phi_jm.reason.empty()) {
      for (const std::size_t k : long_tests) {
        a.compressions[k].on_plateau = a.compressions[k].phi_0 <= a.phi_jm.knee;
      }
    }
  }
}

// The critical state line, the envelopes, and the states against the loosest jammed line.
void fit_campaign(CampaignAnalysis& a) {
  compare_with_lines(a);  // also picks the steady states (a.steady_states)
  std::vector<double> phi, pressure;
  std::vector<Eigen::Vector3d> principal;
  for (const std::size_t k : a.steady_states) {
    const CriticalState& s = a.critical_states[k];
    phi.push_back(s.phi);
    pressure.push_back(s.pressure);
    principal.push_back(s.principal);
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

namespace {

// Every finished job of the store read by its role; nothing fitted yet.
CampaignAnalysis read_campaign(const campaign::StoreReader& store) {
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
  std::set<double> rates, frictions;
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
    for (const auto& r : rows) {  // the friction in force while compressing or shearing
      if (r.stage < 0 || static_cast<std::size_t>(r.stage) >= job.stages.size()) {
        continue;
      }
      const auto& stage = job.stages[static_cast<std::size_t>(r.stage)];
      const auto* iso = std::get_if<core::IsotropicStage>(&stage);
      if ((iso && iso->strain_rate > 0.0) || std::holds_alternative<core::ShearStage>(stage)) {
        frictions.insert(r.friction);
      }
    }
    // The role as stored with the job; a store from before roles were stored: the plan's.
    const campaign::JobRole role = stored.role.value_or(plan.jobs[stored.index].role);
    switch (role) {
      case campaign::JobRole::compression_test:
        add_compression(a, store, stored, job, rows);
        break;
      case campaign::JobRole::loose_specimen:
        add_unloading(a, store, stored, job, rows);
        break;
      case campaign::JobRole::varying_friction:
        add_friction_point(a, store, stored, job, rows);
        break;
      case campaign::JobRole::shear_test:
        add_critical_state(a, store, stored, job, rows);
        break;
      case campaign::JobRole::dense_specimen:
      case campaign::JobRole::other:
        break;
    }
    add_specimens(a, store, stored, role, job, rows);
  }
  a.loading_rates.assign(rates.begin(), rates.end());
  a.loading_frictions.assign(frictions.begin(), frictions.end());
  if (a.pending > 0) {
    a.missing.push_back(std::to_string(a.pending) + " of " + std::to_string(a.jobs) +
                        " jobs not run yet: the answers cover the finished ones");
  }
  return a;
}

// The jobs of a store as (set, index).
std::set<std::pair<std::string, std::size_t>> job_labels(const campaign::StoreReader& store) {
  std::set<std::pair<std::string, std::size_t>> labels;
  for (const auto& job : store.jobs()) {
    labels.emplace(job.set, job.set_index);
  }
  return labels;
}

// Appends the jobs read from another store to a.
void merge(CampaignAnalysis& a, CampaignAnalysis&& other) {
  const auto append = [](auto& to, auto& from) {
    to.insert(to.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
  };
  a.merged_store_paths.push_back(other.store_path);
  a.jobs += other.jobs;
  a.done += other.done;
  a.failed += other.failed;
  a.pending += other.pending;
  append(a.failures, other.failures);
  a.smallest_specimen = std::min(a.smallest_specimen, other.smallest_specimen);
  a.largest_specimen = std::max(a.largest_specimen, other.largest_specimen);
  append(a.loading_frictions, other.loading_frictions);
  std::sort(a.loading_frictions.begin(), a.loading_frictions.end());
  a.loading_frictions.erase(std::unique(a.loading_frictions.begin(), a.loading_frictions.end()),
                            a.loading_frictions.end());
  append(a.loading_rates, other.loading_rates);
  std::sort(a.loading_rates.begin(), a.loading_rates.end());
  a.loading_rates.erase(std::unique(a.loading_rates.begin(), a.loading_rates.end()),
                        a.loading_rates.end());
  append(a.compressions, other.compressions);
  append(a.friction, other.friction);
  append(a.specimens, other.specimens);
  append(a.unloading, other.unloading);
  append(a.critical_states, other.critical_states);
  append(a.missing, other.missing);
}

}  // namespace

CampaignAnalysis analyse_campaign(const campaign::StoreReader& store,
                                  const std::vector<const campaign::StoreReader*>& others) {
  CampaignAnalysis a = read_campaign(store);
  std::set<std::pair<std::string, std::size_t>> labels = job_labels(store);
  for (const campaign::StoreReader* other : others) {
    for (const auto& [set, index] : job_labels(*other)) {
      if (!labels.emplace(set, index).second) {
        throw campaign::StoreError(other->path() + ": its job " + set + " " +
                                   std::to_string(index) +
                                   " is also a job of another store analysed with it; the "
                                   "tables would not tell them apart (parts of one set must "
                                   "hold different jobs: \"part\" in campaigns/README.md)");
      }
    }
    CampaignAnalysis more = read_campaign(*other);
    const double low = 0.9 * static_cast<double>(a.smallest_specimen);
    const double high = 1.1 * static_cast<double>(a.largest_specimen);
    if (more.done > 0 && a.done > 0 &&
        (static_cast<double>(more.largest_specimen) < low ||
         static_cast<double>(more.smallest_specimen) > high)) {
      throw campaign::StoreError(
          other->path() + ": its specimens have " + std::to_string(more.smallest_specimen) +
          " to " + std::to_string(more.largest_specimen) + " grains, those analysed with it " +
          std::to_string(a.smallest_specimen) + " to " + std::to_string(a.largest_specimen) +
          ": the answers depend on the size, so they are not analysed together");
    }
    merge(a, std::move(more));
  }
  fit_jamming_answers(a);
  fit_campaign(a);
  return a;
}

}  // namespace jam::analysis
