#pragma once
/// @file
/// The paper's answers from a campaign store: per compression test the jamming density (Eq. 4
/// with C = Z and C = Z⁴, and the first-threshold value), φ_jm, the varying-friction map, the
/// specimens, the critical states with their p'–φ line and their distance to the loosest-jammed
/// compression line, and the octahedral failure envelopes. Works on partial stores.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "critical/compression_line_distance.hpp"
#include "critical/critical_state_line.hpp"
#include "critical/steady_state.hpp"
#include "envelope/failure_envelopes.hpp"
#include "jamming/jamming_fit.hpp"
#include "jamming/minimal_jamming_density.hpp"
#include "plan/systematic_errors.hpp"
#include "store/store_reader.hpp"

namespace jam::analysis {

/// p' = p/E above which a compressed specimen counts as jammed for the first-threshold φ_j.
inline constexpr double jamming_threshold_pressure = 1e-5;
/// Compression tests whose branch reaches this p' (long jammed branch) define φ_jm.
inline constexpr double long_branch_pressure = 0.01;

/// A job's place in the campaign.
struct JobLabel {
  std::string set;
  std::size_t set_index = 0;
  std::size_t job = 0;
};

/// One isotropic compression of a specimen inserted at φ_0.
struct CompressionTest {
  JobLabel label;
  double phi_0 = 0.0;
  double strain_rate = 0.0;                  ///< [1/s]
  std::optional<double> phi_j_threshold;     ///< φ where p' first exceeds the threshold
  JammingFit fit_z, fit_z4;                  ///< Eq. 4 with C = Z and with C = Z⁴
  double final_pressure = 0.0;               ///< p' at the end of the compression
  std::vector<double> phi, pressure, z, z4;  ///< the compression's rows
};

/// A specimen prepared with friction μ_0, then relaxed at μ = 0.5 (paper §5).
struct FrictionPoint {
  JobLabel label;
  double phi_0l = 0.0, mu_0 = 0.0;
  double pressure = 0.0, phi = 0.0;  ///< after the μ = 0.5 relaxation
};

/// A saved specimen.
struct SpecimenPoint {
  JobLabel label;
  campaign::JobRole role = campaign::JobRole::other;  ///< of the job that saved it
  std::string name;
  double phi = 0.0, pressure = 0.0, z4 = 0.0;
};

/// An isotropic expansion (unloading) curve.
struct UnloadingCurve {
  JobLabel label;
  std::vector<double> phi, pressure;
};

/// The end of one isochoric shear test.
struct CriticalState {
  JobLabel label;
  std::string source_set;  ///< the set whose specimen it sheared
  double b = 0.0;
  SteadyState steady;  ///< the detector's verdict and window
  bool liquefied = false;
  double phi = 0.0, pressure = 0.0, deviatoric = 0.0;  ///< window means (p' and q over E)
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();  ///< σ1 ≥ σ2 ≥ σ3 of the mean stress / E
  std::optional<core::Outcome> runner_outcome;          ///< how the shear stage itself ended
  std::vector<double> axial_strain;                     ///< ε_1 of the stage, per row
  std::vector<std::array<double, 6>> stress;            ///< σ/E per row
  std::vector<double> pressure_series, deviatoric_series;
};

/// Everything the report and the figures show.
struct CampaignAnalysis {
  std::string store_path, campaign_name, campaign_hash;
  std::size_t jobs = 0, done = 0, failed = 0, pending = 0;
  std::vector<std::string> failures;                         ///< "set index: reason"
  std::int64_t smallest_specimen = 0, largest_specimen = 0;  ///< grains
  std::vector<double> loading_rates;                         ///< distinct |rates| [1/s]
  /// The campaign file's expected bias of each answer (plan/systematic_errors.hpp); none stated:
  /// empty.
  campaign::SystematicErrors systematic_errors;

  std::vector<CompressionTest> compressions;
  MinimalJammingDensity phi_jm;                 ///< over long-branch tests, φ_j from the Z⁴ fit
  std::optional<std::size_t> loosest, densest;  ///< long-branch compressions of least/most φ_j

  std::vector<FrictionPoint> friction;
  std::vector<SpecimenPoint> specimens;
  std::vector<UnloadingCurve> unloading;

  std::vector<CriticalState> critical_states;
  CriticalStateLineFit critical_state_line;  ///< over the steady, not liquefied, states
  CompressionLineDistance csl_vs_loosest_jammed;
  /// The loosest jammed line the critical states are compared with: the loosest test's branch
  /// (p' ≥ the jamming threshold, increasing), continued above loosest_line_measured_to by its
  /// Eq. 4 fit.
  std::pair<std::vector<double>, std::vector<double>> loosest_line;  ///< φ, p'
  double loosest_line_measured_to = 0.0;
  EnvelopeFit mohr_coulomb, lade_duncan, matsuoka_nakai;
  FrictionAngle friction_angle;
  std::string best_envelope;         ///< the criterion of least rms radial residual
  std::vector<std::string> missing;  ///< what the store does not (yet) allow to compute
};

/// The compression test to compare with one of the paper's: among those reaching p' ≥
/// long_branch_pressure (all tests when none does), the one whose φ_0 is nearest; none when
/// there is no compression test.
const CompressionTest* reference_test(const CampaignAnalysis& analysis, double phi_0);

/// Reads every finished job of the store and computes the answers.
CampaignAnalysis analyse_campaign(const campaign::StoreReader& store);

}  // namespace jam::analysis
