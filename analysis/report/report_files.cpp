#include "report/report_files.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "export/atomic_text_file.hpp"
#include "protocol/name_table.hpp"
#include "report/answer_errors.hpp"
#include "report/answers.hpp"
#include "report/paper_values.hpp"

namespace jam::analysis {

namespace {

using nlohmann::json;

json number(double x) {
  return std::isfinite(x) ? json(x) : json(nullptr);
}

json fit_json(const JammingFit& f) {
  return {{"phi_j", number(f.law.phi_j)},
          {"phi_j_error", number(f.standard_error.phi_j)},
          {"p_0", number(f.law.p_0)},
          {"p_0_error", number(f.standard_error.p_0)},
          {"gamma_p", number(f.law.gamma_p)},
          {"gamma_p_error", number(f.standard_error.gamma_p)},
          {"z_j", number(f.z_j)},
          {"rms_relative_residual", number(f.rms_relative_residual)},
          {"points", f.points},
          {"converged", f.converged},
          {"reason", f.reason}};
}

json envelope_json(const EnvelopeFit& f) {
  return {{"constant", number(f.constant)},
          {"constant_error", number(f.standard_error)},
          {"rms_radial_residual", number(f.rms_radial_residual)},
          {"points", f.points},
          {"converged", f.converged},
          {"reason", f.reason}};
}

json label_json(const JobLabel& l) {
  return {{"set", l.set},
          {"set_index", l.set_index},
          {"job", l.job},
          {"grains", l.grains},
          {"store", l.store}};
}

constexpr core::NameTable<SteadyStateStatus, 4> steady_state_names = {
    {{SteadyStateStatus::steady, "steady"},
     {SteadyStateStatus::liquefied, "liquefied"},
     {SteadyStateStatus::drifting, "drifting"},
     {SteadyStateStatus::too_short, "too_short"}}};

const char* status_text(SteadyStateStatus s) {
  return core::name_in(steady_state_names, s, "too_short");
}

// x to digits significant digits ("—" when it is no number).
std::string value(double x, int digits = 4) {
  if (!std::isfinite(x)) {
    return "—";
  }
  std::ostringstream text;
  text << std::setprecision(digits) << x;
  return text.str();
}

std::string with_error(double x, double error, int digits = 4) {
  return std::isfinite(error) ? value(x, digits) + " ± " + value(error, 2) : value(x, digits);
}

json campaign_json(const CampaignAnalysis& a) {
  return {{"name", a.campaign_name},
          {"hash", a.campaign_hash},
          {"store", a.store_path},
          {"merged_stores", a.merged_store_paths},
          {"jobs", a.jobs},
          {"done", a.done},
          {"failed", a.failed},
          {"pending", a.pending},
          {"failures", a.failures},
          {"grains", {a.smallest_specimen, a.largest_specimen}},
          {"loading_rates", a.loading_rates},
          {"loading_frictions", a.loading_frictions}};
}

json phi_jm_detail_json(const CampaignAnalysis& a) {
  return {{"definition",
           "mean phi_j (Eq. 4 fit with C = Z4) of the compression tests on the plateau of "
           "phi_j(phi_0), phi_0 <= knee, the knee found by a constant-then-linear least-squares "
           "fit; tests whose compression reaches p' >= 0.01; error by bootstrap over tests"},
          {"standard_error", number(a.phi_jm.standard_error)},
          {"minimal", number(a.phi_jm.phi_jm_minimal)},
          {"minimal_standard_error", number(a.phi_jm.minimal_standard_error)},
          {"minimal_definition",
           "the paper's 'minimal possible jamming density, no matter how small phi_0': the 10 % "
           "quantile of the plateau tests' phi_j (linear between order statistics), its error "
           "by the same bootstrap over tests"},
          {"knee", number(a.phi_jm.knee)},
          {"slope_above_knee", number(a.phi_jm.slope)},
          {"plateau_tests", a.phi_jm.plateau_tests},
          {"bootstrap_resamples", a.phi_jm.bootstrap_resamples},
          {"reason", a.phi_jm.reason}};
}

json jamming_json(const CampaignAnalysis& a) {
  json jamming = json::array();
  for (const auto& t : a.compressions) {
    jamming.push_back({{"job", label_json(t.label)},
                       {"phi_0", t.phi_0},
                       {"strain_rate", t.strain_rate},
                       {"phi_j_threshold", t.phi_j_threshold ? json(*t.phi_j_threshold) : json()},
                       {"final_p", t.final_pressure},
                       {"z", fit_json(t.fit_z)},
                       {"z4", fit_json(t.fit_z4)},
                       // The contract's flat keys, from the C = Z4 fit.
                       {"phi_j", number(t.fit_z4.law.phi_j)},
                       {"p_0", number(t.fit_z4.law.p_0)},
                       {"gamma_p", number(t.fit_z4.law.gamma_p)},
                       {"z_j", number(t.fit_z4.z_j)}});
  }
  return jamming;
}

json critical_state_line_json(const CriticalStateLineFit& csl) {
  return {{"form", "phi = phi_c + lambda * (p')^xi"},
          {"phi_c", number(csl.law.phi_c)},
          {"phi_c_error", number(csl.standard_error.phi_c)},
          {"lambda", number(csl.law.lambda)},
          {"lambda_error", number(csl.standard_error.lambda)},
          {"xi", number(csl.law.xi)},
          {"xi_error", number(csl.standard_error.xi)},
          {"rms_residual_phi", number(csl.rms_residual)},
          {"points", csl.points},
          {"converged", csl.converged},
          {"reason", csl.reason}};
}

json critical_states_json(const CampaignAnalysis& a) {
  json states = json::array();
  for (const auto& s : a.critical_states) {
    states.push_back(
        {{"job", label_json(s.label)},
         {"source_set", s.source_set},
         {"b", s.b},
         {"status", status_text(s.steady.status)},
         {"liquefied", s.liquefied},
         {"phi", s.phi},
         {"p", s.pressure},
         {"q", s.deviatoric},
         {"fabric_anisotropy", number(s.fabric)},
         {"principal_stresses", {s.principal[0], s.principal[1], s.principal[2]}},
         {"window", {number(s.steady.strain_begin), number(s.steady.strain_end)}},
         {"shear_stage_outcome", s.runner_outcome ? core::outcome_name(*s.runner_outcome) : ""}});
  }
  return states;
}

json coincidence_json(const LineCoincidence& c) {
  return {{"signed_mean_dphi", number(c.signed_mean_dphi)},
          {"signed_mean_dphi_error", number(c.signed_mean_dphi_error)},
          {"degrees_of_freedom", number(c.degrees_of_freedom)},
          {"p_value", number(c.p_value)},
          {"confidence", c.confidence},
          {"coincidence_rejected", c.coincidence_rejected},
          {"compared", c.compared},
          {"outside_line", c.outside_line},
          {"mean_abs_dphi", number(c.mean_abs_dphi)},
          {"max_abs_dphi", number(c.max_abs_dphi)},
          {"verdict", c.verdict}};
}

json csl_vs_loosest_jammed_json(const CampaignAnalysis& a) {
  json out = coincidence_json(a.csl_vs_loosest_jammed);
  const auto& line = a.loosest_jammed_line;
  out["steady_states"] = a.steady_states.size();
  out["line"] =
      "phi_LJ(p') = the mean over the compression tests on the plateau of phi_j(phi_0) (phi_0 <= "
      "the knee of phi_jm) of phi at p' on each test's measured compression branch (its rows "
      "from p' >= 1e-5 on, monotone in p', linear between rows), standard error sd/sqrt(n) over "
      "the tests; defined only where every such test's branch reaches, never extrapolated";
  out["dphi"] =
      "phi_state - phi_LJ(p'_state), negative = the state is looser; its error: the line's and "
      "the state's p' scatter over its steady window through the line's slope; the mean's error "
      "sqrt(sd^2/n + mean line error^2), t test with Welch-Satterthwaite degrees of freedom";
  out["line_tests"] = line ? line->tests() : 0;
  out["line_measured_from_p"] = line ? number(line->measured_from()) : json();
  out["line_measured_to_p"] = line ? number(line->measured_to()) : json();
  json states = json::array();
  for (std::size_t k = 0; k < a.csl_vs_loosest_jammed.states.size(); ++k) {
    const auto& d = a.csl_vs_loosest_jammed.states[k];
    const auto& s = a.critical_states[a.steady_states[k]];
    states.push_back({{"job", label_json(s.label)},
                      {"phi", s.phi},
                      {"p", s.pressure},
                      {"p_error", s.pressure_error},
                      {"compared", d.compared},
                      {"line_phi", number(d.line_solid_fraction)},
                      {"line_phi_error", number(d.line_error)},
                      {"dphi", number(d.dphi)},
                      {"dphi_error", number(d.dphi_error)}});
  }
  out["states"] = states;
  json eq4 = coincidence_json(a.csl_vs_eq4_line);
  eq4["line"] =
      "Eq. 4 at phi_j = phi_jm, p_0 and gamma_p the plateau tests' means (C = Z4 fits), C their "
      "mean Z4 at the same phi - phi_j; the mean's error from the states' scatter only";
  out["eq4_line_at_phi_jm"] = eq4;
  return out;
}

json varying_friction_json(const CampaignAnalysis& a) {
  json friction = json::array();
  for (const auto& f : a.friction) {
    friction.push_back({{"job", label_json(f.label)},
                        {"phi_0l", f.phi_0l},
                        {"mu_0", f.mu_0},
                        {"p", f.pressure},
                        {"phi", f.phi}});
  }
  return friction;
}

// A CSV table with 10 significant digits: the header (its line end included), then one line per
// item, written by row(out, item) without its line end.
template <class Items, class Row>
std::string csv_table(const char* header, const Items& items, Row row) {
  std::ostringstream out;
  out.precision(10);
  out << header;
  for (const auto& item : items) {
    row(out, item);
    out << '\n';
  }
  return out.str();
}

std::string jamming_table(const CampaignAnalysis& a) {
  return csv_table(
      "set,set_index,phi_0,strain_rate,phi_j_threshold,final_p,phi_j_z,phi_j_z_error,"
      "p_0_z,gamma_p_z,z_j_z,phi_j_z4,phi_j_z4_error,p_0_z4,gamma_p_z4,z_j_z4,on_plateau,grains,"
      "store\n",
      a.compressions, [](std::ostream& row_out, const auto& t) {
        row_out << t.label.set << ',' << t.label.set_index << ',' << t.phi_0 << ',' << t.strain_rate
                << ',' << (t.phi_j_threshold ? *t.phi_j_threshold : NAN) << ',' << t.final_pressure
                << ',' << t.fit_z.law.phi_j << ',' << t.fit_z.standard_error.phi_j << ','
                << t.fit_z.law.p_0 << ',' << t.fit_z.law.gamma_p << ',' << t.fit_z.z_j << ','
                << t.fit_z4.law.phi_j << ',' << t.fit_z4.standard_error.phi_j << ','
                << t.fit_z4.law.p_0 << ',' << t.fit_z4.law.gamma_p << ',' << t.fit_z4.z_j << ','
                << (t.on_plateau ? "true" : "false") << ',' << t.label.grains << ','
                << t.label.store;
      });
}

std::string critical_states_table(const CampaignAnalysis& a) {
  // Each state's distance from the loosest jammed line, where it was compared.
  std::vector<const StateDistance*> distance(a.critical_states.size(), nullptr);
  for (std::size_t k = 0; k < a.csl_vs_loosest_jammed.states.size(); ++k) {
    distance[a.steady_states[k]] = &a.csl_vs_loosest_jammed.states[k];
  }
  std::ostringstream out;
  out.precision(10);
  out << "set,set_index,source_set,b,status,phi,p,q,sigma_1,sigma_2,sigma_3,p_error,line_phi,"
         "line_phi_error,dphi,dphi_error,shear_rate,grains,fabric_anisotropy,store\n";
  for (std::size_t k = 0; k < a.critical_states.size(); ++k) {
    const auto& s = a.critical_states[k];
    const StateDistance none;
    const StateDistance& d = distance[k] ? *distance[k] : none;
    out << s.label.set << ',' << s.label.set_index << ',' << s.source_set << ',' << s.b << ','
        << status_text(s.steady.status) << ',' << s.phi << ',' << s.pressure << ',' << s.deviatoric
        << ',' << s.principal[0] << ',' << s.principal[1] << ',' << s.principal[2] << ','
        << s.pressure_error << ',' << d.line_solid_fraction << ',' << d.line_error << ',' << d.dphi
        << ',' << d.dphi_error << ',' << s.axial_rate << ',' << s.label.grains << ',' << s.fabric
        << ',' << s.label.store << '\n';
  }
  return out.str();
}

// The loosest jammed line as sampled: p', phi_LJ, its standard error.
std::string loosest_jammed_line_table(const CampaignAnalysis& a) {
  return csv_table("p,phi,phi_error\n", a.loosest_jammed_samples,
                   [](std::ostream& row_out, const auto& sample) {
                     row_out << sample[0] << ',' << sample[1] << ',' << sample[2];
                   });
}

std::string specimens_table(const CampaignAnalysis& a) {
  // load_bearing: a network of grains with 4 contacts or more survives rattler removal (Z⁴ > 0).
  // A specimen can carry p' > 0 without one: a gas's collisions, or a small frictional packing
  // whose 4-core is empty (every grain has fewer than 4 contacts once rattlers are peeled off,
  // though Z is about 5): analysis/README.md.
  // short_of_target: how the loading before the save ended when it reached none of its
  // targets (empty when it reached one).
  return csv_table("set,set_index,role,specimen,phi,p,z4,load_bearing,short_of_target\n",
                   a.specimens, [](std::ostream& row_out, const auto& s) {
                     row_out << s.label.set << ',' << s.label.set_index << ','
                             << campaign::role_name(s.role) << ',' << s.name << ',' << s.phi << ','
                             << s.pressure << ',' << s.z4 << ',' << (s.z4 > 0.0 ? "true" : "false")
                             << ',' << s.short_of_target;
                   });
}

// The saved specimens whose preparation reached none of its targets, one line each.
std::vector<std::string> specimens_short_of_target(const CampaignAnalysis& a) {
  std::vector<std::string> lines;
  for (const auto& s : a.specimens) {
    if (!s.short_of_target.empty()) {
      lines.push_back(s.label.set + " " + std::to_string(s.label.set_index) + " (" + s.name +
                      ", phi " + value(s.phi) + ", p' " + value(s.pressure) +
                      "): " + s.short_of_target +
                      "; saved and analysed as it is, not the state its set asked for");
    }
  }
  return lines;
}

std::string varying_friction_table(const CampaignAnalysis& a) {
  return csv_table("set,set_index,phi_0l,mu_0,p,phi\n", a.friction,
                   [](std::ostream& row_out, const auto& f) {
                     row_out << f.label.set << ',' << f.label.set_index << ',' << f.phi_0l << ','
                             << f.mu_0 << ',' << f.pressure << ',' << f.phi;
                   });
}

// The rows of report.md's table about jamming: φ_j of the paper's two tests, φ_jm, the densest.
void jamming_rows(const CampaignAnalysis& a, std::ostream& md) {
  // The same values and errors as the answers table below.
  const std::vector<Answer> answers = campaign_answers(a);
  const auto answer = [&](const std::string& name) -> const Answer& {
    return *std::find_if(answers.begin(), answers.end(),
                         [&](const Answer& x) { return x.name == name; });
  };
  const std::string names[] = {"phi_j_0.5233", "phi_j_0.5762"};
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& paper_test = paper::reference_compressions[k];
    const Answer& x = answer(names[k]);
    md << "| φ_j at φ_0 = " << paper_test.phi_0 << " (Eq. 4, C = Z⁴) | " << paper_test.phi_j
       << " | ";
    if (std::isfinite(x.value)) {
      const CompressionTest* t = reference_test(a, paper_test.phi_0);
      md << with_error(x.value, x.stat_error) << " (test at φ_0 = " << value(t->phi_0)
         << "; C = Z: " << value(t->fit_z.law.phi_j) << ")";
    } else {
      md << x.detail;
    }
    md << " |\n";
  }
  md << "| φ_jm, minimal jamming density: the plateau's mean | " << paper::minimal_jamming_density
     << " | " << with_error(a.phi_jm.phi_jm, a.phi_jm.standard_error) << " ("
     << a.phi_jm.plateau_tests << " tests on the plateau φ_0 ≤ " << value(a.phi_jm.knee) << ") |\n";
  md << "| φ_jm, the paper's \"minimal possible\": the plateau's 10 % quantile | "
     << paper::minimal_jamming_density << " | "
     << with_error(a.phi_jm.phi_jm_minimal, a.phi_jm.minimal_standard_error) << " |\n";
  md << "| densest jamming density | " << paper::densest_jamming_density << " | "
     << (a.densest ? value(a.compressions[*a.densest].fit_z4.law.phi_j) : std::string("—"))
     << " |\n";
}

// The rows of report.md's table about the critical states and the failure envelope.
void critical_state_rows(const CampaignAnalysis& a, std::ostream& md) {
  std::size_t steady = 0, liquefied = 0;
  for (const auto& s : a.critical_states) {
    steady += s.steady.status == SteadyStateStatus::steady;
    liquefied += s.liquefied;
  }
  md << "| shear tests: critical / liquefied / other | 80 sheared, some liquefy | " << steady
     << " / " << liquefied << " / " << a.critical_states.size() - steady - liquefied << " |\n";
  md << "| critical state line φ = φ_c + λ p'^ξ: φ_c | coincides with the loosest jammed line | "
     << (a.critical_state_line.converged ? with_error(a.critical_state_line.law.phi_c,
                                                      a.critical_state_line.standard_error.phi_c)
                                         : "no fit (" + a.critical_state_line.reason + ")")
     << " |\n";
  const LineCoincidence& line = a.csl_vs_loosest_jammed;
  md << "| critical states against the loosest jammed line: signed mean Δφ (negative = looser) | "
        "0 (they coincide) | "
     << with_error(line.signed_mean_dphi, line.signed_mean_dphi_error, 3) << " (" << line.compared
     << " of " << a.steady_states.size() << " steady states compared, " << line.outside_line
     << " beyond the measured line; p = " << value(line.p_value, 2) << ") |\n";
  md << "| the same against Eq. 4 at φ_jm | 0 | "
     << with_error(a.csl_vs_eq4_line.signed_mean_dphi, a.csl_vs_eq4_line.signed_mean_dphi_error, 3)
     << " (" << a.csl_vs_eq4_line.compared << " states) |\n";
  md << "| friction angle (Mohr–Coulomb) | about " << paper::friction_angle_deg
     << "° (sin φ = " << paper::sin_friction_angle << ") | "
     << with_error(a.friction_angle.degrees, a.friction_angle.standard_error, 3) << "° |\n";
  const double sin_phi = std::sin(a.friction_angle.degrees * M_PI / 180.0);
  md << "| M = q/p at b = 0, b = 1 | " << std::fixed << std::setprecision(3)
     << paper::stress_ratio_b0 << ", " << paper::stress_ratio_b1 << std::defaultfloat
     << std::setprecision(10) << " | " << value(6 * sin_phi / (3 - sin_phi), 3) << ", "
     << value(6 * sin_phi / (3 + sin_phi), 3) << " |\n";
  md << "| best envelope (least rms radial residual) | Coulomb-type | "
     << (a.best_envelope.empty() ? "—" : a.best_envelope) << " (MC "
     << value(a.mohr_coulomb.rms_radial_residual, 3) << ", LD "
     << value(a.lade_duncan.rms_radial_residual, 3) << ", MN "
     << value(a.matsuoka_nakai.rms_radial_residual, 3) << ") |\n\n";
}

// A section listing items, when there are any.
void list_section(const std::string& title, const std::vector<std::string>& items,
                  std::ostream& md) {
  if (items.empty()) {
    return;
  }
  md << "## " << title << "\n\n";
  for (const auto& item : items) {
    md << "- " << item << "\n";
  }
  md << "\n";
}

std::string report_markdown(const CampaignAnalysis& a, const std::vector<std::string>& figures) {
  std::ostringstream md;
  md.precision(10);
  md << "# " << a.campaign_name << ": jamming, critical state and failure envelope\n\n";
  md << "Store `" << a.store_path << "` (campaign hash " << a.campaign_hash << ")";
  for (const auto& other : a.merged_store_paths) {
    md << " with `" << other << "`";
  }
  md << ": " << a.done << " of " << a.jobs << " jobs done, " << a.failed << " failed, " << a.pending
     << " not run. Specimens of " << a.smallest_specimen << " to " << a.largest_specimen
     << " grains; loading rates";
  for (const double r : a.loading_rates) {
    md << " " << value(r) << "/s";
  }
  md << "; friction while loading μ =";
  bool paper_friction = !a.loading_frictions.empty();
  for (const double mu : a.loading_frictions) {
    md << " " << value(mu);
    paper_friction = paper_friction && mu == paper::loading_friction;
  }
  md << ". The paper: about 14 000 grains at 1/s, μ = " << paper::loading_friction << ".";
  if (!a.loading_frictions.empty() && !paper_friction) {
    md << " **This campaign loads at another friction than the paper: its values below are "
          "compared with the paper's at μ = "
       << paper::loading_friction << ".**";
  }
  md << "\n\n";
  md << "| quantity | paper | this campaign |\n|---|---|---|\n";
  jamming_rows(a, md);
  critical_state_rows(a, md);
  std::string verdict = a.csl_vs_loosest_jammed.verdict.empty()
                            ? std::string("undecided: no steady critical state")
                            : a.csl_vs_loosest_jammed.verdict;
  verdict[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(verdict[0])));
  md << "**The title claim.** " << verdict
     << " (the line: " << (a.loosest_jammed_line ? a.loosest_jammed_line->tests() : 0)
     << " plateau tests"
     << ").\n\n";
  md << answers_markdown(a);
  list_section("Missing", a.missing, md);
  list_section("Failed jobs", a.failures, md);
  list_section("Specimens short of their target", specimens_short_of_target(a), md);
  md << "## Figures\n\n";
  for (const auto& f : figures) {
    md << "![" << f << "](" << f << ")\n\n";
  }
  md << "Tables: `tables/jamming.csv`, `tables/critical_states.csv`, "
        "`tables/loosest_jammed_line.csv`, `tables/specimens.csv`, `tables/varying_friction.csv`; "
        "every number with its definition in `report.json`.\n";
  return md.str();
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  write_text_file_atomically(path.string(), [&](std::ostream& out) { out << text; });
}

}  // namespace

json report_json(const CampaignAnalysis& a) {
  json report;
  report["campaign"] = campaign_json(a);
  report["phi_jm"] = number(a.phi_jm.phi_jm);
  report["phi_jm_detail"] = phi_jm_detail_json(a);
  report["jamming"] = jamming_json(a);
  report["jamming_detail"] = {
      {"law", "p' = (phi C / phi_j) p_0 ln(phi/phi_j) [1 - gamma_p ln(phi/phi_j)] (Eq. 4)"},
      {"window",
       "p' in [1e-6, 0.02] on the jammed branch (the rows with a load-bearing network, "
       "Z4 > 0, for both C variants), residuals relative to p'"},
      {"threshold", jamming_threshold_pressure}};
  report["critical_state_line"] = critical_state_line_json(a.critical_state_line);
  report["critical_states"] = critical_states_json(a);
  report["critical_states_detail"] = {
      {"test",
       "steady: over the last window of axial strain (each shear stage's own window and "
       "tolerance, by default 0.05 and 5%), p' and q each change by at most the tolerance times "
       "their mean along their least-squares line and scatter about it by at most as much (rms), "
       "the test the shear stage stops on; liquefied: p' below the stage's liquefied_pressure "
       "(1e-6 E) over the whole window"},
      {"units", "p, q and principal stresses divided by E, compression positive"}};
  report["csl_vs_loosest_jammed"] = csl_vs_loosest_jammed_json(a);
  report["friction_angle_deg"] = number(a.friction_angle.degrees);
  report["friction_angle_error_deg"] = number(a.friction_angle.standard_error);
  report["mohr_coulomb"] = envelope_json(a.mohr_coulomb);
  report["lade_duncan"] = envelope_json(a.lade_duncan);
  report["matsuoka_nakai"] = envelope_json(a.matsuoka_nakai);
  report["best_envelope"] = a.best_envelope;
  report["varying_friction"] = varying_friction_json(a);
  report["missing"] = a.missing;
  report["specimens_short_of_target"] = specimens_short_of_target(a);
  report["answers"] = answers_json(a);
  return report;
}

void write_report_files(const CampaignAnalysis& a, const std::filesystem::path& folder,
                        const std::vector<std::string>& figures) {
  std::filesystem::create_directories(folder / "tables");
  write_text(folder / "report.json", report_json(a).dump(2) + "\n");
  write_text(folder / "tables" / "jamming.csv", jamming_table(a));
  write_text(folder / "tables" / "critical_states.csv", critical_states_table(a));
  write_text(folder / "tables" / "loosest_jammed_line.csv", loosest_jammed_line_table(a));
  write_text(folder / "tables" / "specimens.csv", specimens_table(a));
  write_text(folder / "tables" / "varying_friction.csv", varying_friction_table(a));
  write_text(folder / "report.md", report_markdown(a, figures));
}

}  // namespace jam::analysis
