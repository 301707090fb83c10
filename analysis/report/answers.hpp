#pragma once
/// @file
/// The answers of one campaign that a comparison of stores puts side by side, each a number with
/// its statistical error where the analysis gives one (report/campaign_analysis.hpp).

#include <limits>
#include <string>
#include <vector>

#include "report/campaign_analysis.hpp"

namespace jam::analysis {

/// One answer of one store.
struct Answer {
  std::string name;
  double value = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the store does not give it
  /// One standard error (the answer's unit); NaN when the analysis gives none.
  double stat_error = std::numeric_limits<double>::quiet_NaN();
  std::string detail;  ///< where it comes from (which test, how many states)
  /// The job it is read from ("set index"); empty for an answer of the whole campaign.
  std::string job;
  /// The expected bias of the campaign's settings (the campaign file's systematic_errors, the
  /// answer's unit, campaign − converged protocol); NaN when the campaign states none.
  double systematic_error = std::numeric_limits<double>::quiet_NaN();
  /// One standard error of systematic_error; NaN when not stated.
  double systematic_uncertainty = std::numeric_limits<double>::quiet_NaN();
  std::string systematic_basis;  ///< what the systematic error adds up; empty without one
};

/// How near φ_0 a compression test must lie to stand for one of the paper's (0.5233, 0.5762).
inline constexpr double reference_phi_0_tolerance = 0.01;

/// The answers of a campaign, in this order: phi_jm (the plateau mean); phi_jm_minimal (its 10 %
/// quantile, the paper's "minimal possible" reading); phi_j_0.5233 and phi_j_0.5762 (Eq. 4 with
/// C = Z⁴ of reference_test at that φ_0; error: the fit's standard error and the scatter of
/// single tests about φ_jm's constant-then-linear φ_j(φ_0), in quadrature; none when no test lies
/// within reference_phi_0_tolerance of that φ_0); friction_angle_deg
/// (Mohr–Coulomb, degrees); M_b0, M_b0.5, M_b1 (critical q/p' of the Mohr–Coulomb fit at
/// b = 0, 0.5, 1, envelope/stress_ratio.hpp, error propagated from that of sin φ);
/// csl_signed_mean_dphi (the steady critical states' mean signed Δφ from the loosest jammed
/// line, with its error: csl_vs_loosest_jammed);
/// liquefied_fraction (liquefied shear tests over all shear tests, no error). Each carries the
/// systematic error the campaign file states for it.
std::vector<Answer> campaign_answers(const CampaignAnalysis& analysis);

/// The definition of an answer (also of the paired ones, paired_phi_j, paired_q_over_p and
/// paired_ln_p), for the output files. Throws std::invalid_argument for an unknown name.
const std::string& answer_definition(const std::string& name);

}  // namespace jam::analysis
