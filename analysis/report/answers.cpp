#include "report/answers.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>

#include "envelope/stress_ratio.hpp"
#include "report/paper_values.hpp"

namespace jam::analysis {

namespace {

// The scatter of one test's φ_j about the constant-then-linear φ_j(φ_0) of the φ_jm analysis:
// √(Σ r²/(n − 3)) over the long-branch tests whose Eq. 4 fit converged (three parameters: the
// plateau, the knee and the slope). NaN without φ_jm or with fewer than four tests. One test's
// φ_j at a given φ_0 is uncertain by this much, whatever its fit's standard error.
double single_test_scatter(const CampaignAnalysis& a) {
  const MinimalJammingDensity& m = a.phi_jm;
  if (!std::isfinite(m.phi_jm) || !std::isfinite(m.knee) || !std::isfinite(m.slope)) {
    return NAN;
  }
  double sum = 0.0;
  std::size_t n = 0;
  for (const auto& t : a.compressions) {
    if (t.final_pressure >= long_branch_pressure && t.fit_z4.converged) {
      const double r = t.fit_z4.law.phi_j - (m.phi_jm + m.slope * std::max(0.0, t.phi_0 - m.knee));
      sum += r * r;
      ++n;
    }
  }
  return n > 3 ? std::sqrt(sum / static_cast<double>(n - 3)) : NAN;
}

Answer jamming_density_at(const CampaignAnalysis& a, const std::string& name, double phi_0) {
  Answer answer;
  answer.name = name;
  const CompressionTest* test = reference_test(a, phi_0);
  if (!test) {
    answer.detail = "no compression test";
    return answer;
  }
  if (std::abs(test->phi_0 - phi_0) > reference_phi_0_tolerance) {
    char far[120];
    std::snprintf(far, sizeof far, "no test within %.2g of this phi_0 (the nearest: %.4f)",
                  reference_phi_0_tolerance, test->phi_0);
    answer.detail = far;
    return answer;
  }
  char detail[160];
  std::snprintf(detail, sizeof detail, "%s %zu, phi_0 = %.4f%s", test->label.set.c_str(),
                test->label.set_index, test->phi_0,
                test->fit_z4.converged ? "" : ", Eq. 4 fit did not converge");
  answer.detail = detail;
  answer.job = test->label.set + " " + std::to_string(test->label.set_index);
  if (test->fit_z4.converged) {
    answer.value = test->fit_z4.law.phi_j;
    const double scatter = single_test_scatter(a);
    answer.stat_error = std::isfinite(scatter)
                            ? std::hypot(test->fit_z4.standard_error.phi_j, scatter)
                            : test->fit_z4.standard_error.phi_j;
  }
  return answer;
}

// M(b) of the Mohr–Coulomb fit; its error δM = |dM/ds|·δ(sin φ), dM/ds by central difference.
Answer stress_ratio_at(const CampaignAnalysis& a, const std::string& name, double b) {
  Answer answer;
  answer.name = name;
  const EnvelopeFit& fit = a.mohr_coulomb;
  if (!fit.converged) {
    answer.detail = "no Mohr-Coulomb fit";
    return answer;
  }
  const auto ratio = [&](double s) {
    return critical_stress_ratio(FailureCriterion::mohr_coulomb, s, b);
  };
  answer.value = ratio(fit.constant);
  const double step = 1e-6;
  if (fit.constant - step > 0.0 && fit.constant + step < 1.0) {
    const double slope = (ratio(fit.constant + step) - ratio(fit.constant - step)) / (2 * step);
    answer.stat_error = std::abs(slope) * fit.standard_error;
  }
  answer.detail = "Mohr-Coulomb over " + std::to_string(fit.points) + " critical states";
  return answer;
}

}  // namespace

std::vector<Answer> campaign_answers(const CampaignAnalysis& a) {
  // An answer of the whole campaign, read from no single job.
  const auto whole = [](std::string name, double value, double stat_error, std::string detail) {
    Answer answer;
    answer.name = std::move(name);
    answer.value = value;
    answer.stat_error = stat_error;
    answer.detail = std::move(detail);
    return answer;
  };
  std::vector<Answer> answers;
  answers.push_back(whole("phi_jm", a.phi_jm.phi_jm, a.phi_jm.standard_error,
                          std::to_string(a.phi_jm.plateau_tests) + " tests on the plateau"));
  answers.push_back(
      whole("phi_jm_minimal", a.phi_jm.phi_jm_minimal, a.phi_jm.minimal_standard_error,
            "10 % quantile of " + std::to_string(a.phi_jm.plateau_tests) + " plateau tests"));
  answers.push_back(jamming_density_at(a, "phi_j_0.5233", paper::reference_compressions[0].phi_0));
  answers.push_back(jamming_density_at(a, "phi_j_0.5762", paper::reference_compressions[1].phi_0));
  answers.push_back(
      whole("friction_angle_deg", a.friction_angle.degrees, a.friction_angle.standard_error,
            "Mohr-Coulomb over " + std::to_string(a.mohr_coulomb.points) + " critical states"));
  answers.push_back(stress_ratio_at(a, "M_b0", 0.0));
  answers.push_back(stress_ratio_at(a, "M_b0.5", 0.5));
  answers.push_back(stress_ratio_at(a, "M_b1", 1.0));
  const LineCoincidence& line = a.csl_vs_loosest_jammed;
  answers.push_back(whole("csl_signed_mean_dphi", line.signed_mean_dphi,
                          line.signed_mean_dphi_error,
                          std::to_string(line.compared) + " critical states, " +
                              std::to_string(line.outside_line) + " beyond the line"));
  std::size_t liquefied = 0;
  for (const auto& s : a.critical_states) {
    liquefied += s.liquefied;
  }
  const auto tests = a.critical_states.size();
  answers.push_back(
      whole("liquefied_fraction",
            tests ? static_cast<double>(liquefied) / static_cast<double>(tests) : NAN, NAN,
            std::to_string(liquefied) + " of " + std::to_string(tests) + " shear tests"));
  for (auto& answer : answers) {
    const auto stated = a.systematic_errors.answers.find(answer.name);
    if (stated != a.systematic_errors.answers.end()) {
      answer.systematic_error = stated->second.value;
      answer.systematic_uncertainty = stated->second.uncertainty;
      answer.systematic_basis = stated->second.basis;
    }
  }
  return answers;
}

const std::string& answer_definition(const std::string& name) {
  static const std::map<std::string, std::string> definitions = {
      {"phi_jm",
       "minimal jamming density: mean phi_j (Eq. 4, C = Z4) of the plateau tests, "
       "error by bootstrap over tests (analysis/README.md)"},
      {"phi_j_0.5233",
       "phi_j of the Eq. 4 fit with C = Z4 of the compression test whose phi_0 "
       "is nearest 0.5233 (among those reaching p' >= 0.01); error: its fit's standard error and "
       "the scatter of single tests about the phi_j(phi_0) line of phi_jm (rms, 3 parameters)"},
      {"phi_j_0.5762",
       "phi_j of the Eq. 4 fit with C = Z4 of the compression test whose phi_0 "
       "is nearest 0.5762 (among those reaching p' >= 0.01); error: its fit's standard error and "
       "the scatter of single tests about the phi_j(phi_0) line of phi_jm (rms, 3 parameters)"},
      {"friction_angle_deg",
       "friction angle [deg] of the Mohr-Coulomb envelope fitted to the "
       "steady critical states, error delta(sin phi)/cos phi"},
      {"M_b0", "critical q/p' at b = 0 on the Mohr-Coulomb envelope, 6 sin phi/(3 - sin phi)"},
      {"M_b0.5", "critical q/p' at b = 0.5 on the Mohr-Coulomb envelope, sqrt(3) sin phi"},
      {"M_b1", "critical q/p' at b = 1 on the Mohr-Coulomb envelope, 6 sin phi/(3 + sin phi)"},
      {"phi_jm_minimal",
       "the paper's 'minimal possible' jamming density: the 10 % quantile of the plateau tests' "
       "phi_j (Eq. 4, C = Z4; linear between order statistics), error by the same bootstrap"},
      {"csl_signed_mean_dphi",
       "mean phi_state - phi_LJ(p'_state) of the steady critical states within the loosest "
       "jammed line (the plateau tests' measured branches averaged at equal p'), negative = "
       "looser; error sqrt(sd^2/n + mean line error^2)"},
      {"liquefied_fraction", "liquefied shear tests over all shear tests; no statistical error"},
      {"paired_phi_j",
       "mean over compression tests of the same job (set, index) of "
       "phi_j(candidate) - phi_j(reference), Eq. 4 with C = Z4; error sd/sqrt(n)"},
      {"paired_q_over_p",
       "mean over shear tests of the same job steady in both of "
       "q/p'(candidate) - q/p'(reference); error sd/sqrt(n)"},
      {"paired_ln_p",
       "mean over shear tests of the same job steady in both of "
       "ln p'(candidate) - ln p'(reference), the relative change of the critical "
       "p' at (nearly) the same phi; error sd/sqrt(n)"}};
  const auto found = definitions.find(name);
  if (found == definitions.end()) {
    throw std::invalid_argument("answer_definition: no answer named " + name);
  }
  return found->second;
}

}  // namespace jam::analysis
