#pragma once
/// @file
/// The paper's answers from a campaign store: per compression test the jamming density (Eq. 4
/// with C = Z and C = Z⁴, and the first-threshold value), φ_jm, the varying-friction map, the
/// specimens, the critical states with their p'–φ line and their distance to the loosest-jammed
/// compression line, and the octahedral failure envelopes. Works on partial stores.

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "critical/critical_state_line.hpp"
#include "critical/line_coincidence.hpp"
#include "critical/loosest_jammed_line.hpp"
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
  std::int64_t grains = 0;  ///< of its specimen
  std::string store;        ///< the path of the store it was read from
};

/// One isotropic compression of a specimen inserted at φ_0.
struct CompressionTest {
  JobLabel label;
  double phi_0 = 0.0;
  double strain_rate = 0.0;               ///< [1/s]
  std::optional<double> phi_j_threshold;  ///< φ where p' first exceeds the threshold
  JammingFit fit_z, fit_z4;               ///< Eq. 4 with C = Z and with C = Z⁴
  double final_pressure = 0.0;            ///< p' at the end of the compression
  /// A long-branch test at or below φ_jm's knee: one of the tests the loosest jammed line and
  /// φ_jm are made of.
  bool on_plateau = false;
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
  /// Empty when every loading before the save reached one of its targets; otherwise how the
  /// last one ended instead ("isotropic stages[4] ended at solid_fraction_limit before p' = 1"):
  /// the specimen is not the state its set asked for.
  std::string short_of_target;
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
  double axial_rate = 0.0;  ///< ε̇_1 of the shear [1/s]
  SteadyState steady;       ///< the detector's verdict and window
  bool liquefied = false;
  double phi = 0.0, pressure = 0.0, deviatoric = 0.0;  ///< window means (p' and q over E)
  /// The uncertainty of p' over the steady window: p'·√(scatter² + (trend/2)²), the relative
  /// rms scatter about its line and half its relative change across the window (0 unless steady).
  double pressure_error = 0.0;
  Eigen::Vector3d principal = Eigen::Vector3d::Zero();  ///< σ1 ≥ σ2 ≥ σ3 of the mean stress / E
  std::optional<core::Outcome> runner_outcome;          ///< how the shear stage itself ended
  std::vector<double> axial_strain;                     ///< ε_1 of the stage, per row
  std::vector<std::array<double, 6>> stress;            ///< σ/E per row
  std::vector<double> pressure_series, deviatoric_series;
  /// F_a per row (core/observe/fabric.hpp); NaN where not recorded (rows of format 1).
  std::vector<double> fabric_series;
  /// F_a over the steady or liquefied window's rows with a load-bearing network (0 if none has
  /// one), else at the last row; NaN when not recorded.
  double fabric = std::numeric_limits<double>::quiet_NaN();
};

/// Everything the report and the figures show.
struct CampaignAnalysis {
  std::string store_path, campaign_name, campaign_hash;
  std::size_t jobs = 0, done = 0, failed = 0, pending = 0;
  std::vector<std::string> failures;                         ///< "set index: reason"
  std::int64_t smallest_specimen = 0, largest_specimen = 0;  ///< grains
  std::vector<double> loading_rates;                         ///< distinct |rates| [1/s]
  /// Distinct μ in force on the rows of compressions and shears (the paper's: 0.5).
  std::vector<double> loading_frictions;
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
  /// The further stores analysed with this one (analyse_campaign's others), in order.
  std::vector<std::string> merged_store_paths;
  /// The loosest jammed line: the plateau tests' measured branches averaged at equal p'; none
  /// without a φ_jm plateau.
  std::optional<LoosestJammedLine> loosest_jammed_line;
  /// The line sampled for the table and figure 6: p', φ_LJ, its standard error.
  std::vector<std::array<double, 3>> loosest_jammed_samples;
  /// The steady critical states (in critical_states order) against the line.
  LineCoincidence csl_vs_loosest_jammed;
  /// The second reading: Eq. 4 at φ_j = φ_jm (p_0, γ_p the plateau tests' means, C their mean Z⁴
  /// at the same φ − φ_j), sampled as (φ, p'), and the steady states against it (no line error).
  std::pair<std::vector<double>, std::vector<double>> eq4_line_at_phi_jm;
  LineCoincidence csl_vs_eq4_line;
  std::vector<std::size_t> steady_states;  ///< indices into critical_states of the compared set
  EnvelopeFit mohr_coulomb, lade_duncan, matsuoka_nakai;
  FrictionAngle friction_angle;
  std::string best_envelope;         ///< the criterion of least rms radial residual
  std::vector<std::string> missing;  ///< what the store does not (yet) allow to compute
};

/// The compression test to compare with one of the paper's: among those reaching p' ≥
/// long_branch_pressure (all tests when none does), the one whose φ_0 is nearest; none when
/// there is no compression test.
const CompressionTest* reference_test(const CampaignAnalysis& analysis, double phi_0);

/// Reads every finished job of the store and computes the answers. With others, the jobs of
/// those stores are read too and the answers computed over all of them: one study split into
/// campaigns that each fit a session (e.g. compression tests in one, shear tests in another,
/// for the critical states against the loosest jammed line of the same grains). The campaign's
/// name, hash and systematic errors are the first store's. Throws campaign::StoreError when
/// two stores hold a job of the same set and index (the tables would not tell them apart; parts
/// of one set hold different indices) or when their specimen sizes do not overlap within 10 %
/// (the answers depend on N).
CampaignAnalysis analyse_campaign(const campaign::StoreReader& store,
                                  const std::vector<const campaign::StoreReader*>& others = {});

}  // namespace jam::analysis
