#pragma once
/// @file
/// Paired differences of per-job answers between two stores of the same campaign that differ in
/// one knob. The variants keep the base campaign's seed (campaigns/studies/make_variants.py), so
/// the job of a set name and set index starts from the same random insertion in both: the
/// difference of a pair is the knob's effect on that specimen, free of the seed scatter that
/// separates two specimens.

#include <cstddef>
#include <limits>
#include <vector>

#include "report/campaign_analysis.hpp"

namespace jam::analysis {

/// The mean of paired differences, candidate − reference.
struct PairedDifference {
  double mean = std::numeric_limits<double>::quiet_NaN();  ///< NaN without pairs
  /// sd/√n with the sample standard deviation (n − 1); NaN with fewer than 2 pairs.
  double standard_error = std::numeric_limits<double>::quiet_NaN();
  std::size_t pairs = 0;  ///< n
};

/// Mean, standard error and count of differences (any unit, the differences' own). Throws
/// std::invalid_argument when a difference is not finite.
PairedDifference mean_paired_difference(const std::vector<double>& differences);

/// The three paired answers of a candidate store against the reference.
struct PairedDifferences {
  /// Δφ_j [-] of the Eq. 4 fit with C = Z⁴, per compression test of the same job (set, set
  /// index and place among the job's compressions) whose fit converged in both.
  PairedDifference phi_j;
  /// Δ(q/p') [-] of the critical state, per shear test of the same job steady in both (not
  /// liquefied, not drifting) with p' > 0.
  PairedDifference q_over_p;
  /// ln p'_candidate − ln p'_reference [-] (relative difference of the critical p' at nearly
  /// the same φ: the shear is isochoric), over the same shear tests as q_over_p.
  PairedDifference ln_p;
};

/// Pairs the done jobs of both analyses by set name and set index; a job done in only one of
/// them, a fit that did not converge and a shear test not steady in both are left out.
PairedDifferences paired_differences(const CampaignAnalysis& reference,
                                     const CampaignAnalysis& candidate);

}  // namespace jam::analysis
