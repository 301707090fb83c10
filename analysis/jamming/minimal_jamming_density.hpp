#pragma once
/// @file
/// The minimal jamming density φ_jm: the plateau of φ_j(φ_0) at small insertion density φ_0
/// (SPEC §4.3, paper Fig. 2a: φ_j stays at φ_jm = 0.575 for loose insertions and rises towards 0.63
/// for dense ones).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace jam::analysis {

/// How the plateau is found and its uncertainty estimated.
struct MinimalJammingDensityOptions {
  std::size_t minimum_plateau_tests = 3;  ///< tests at or below the knee, at least
  std::size_t minimum_rising_tests = 2;   ///< tests above the knee, at least
  std::size_t bootstrap_resamples = 1000;
  std::uint64_t seed = 1361;  ///< of the bootstrap's std::mt19937_64
  /// The quantile of the plateau tests' φ_j taken as the paper's "minimal possible" φ_jm.
  double minimal_quantile = 0.1;
};

/// φ_jm of a set of compression tests.
struct MinimalJammingDensity {
  double phi_jm = std::numeric_limits<double>::quiet_NaN();  ///< mean φ_j of the plateau tests
  /// Standard deviation of φ_jm over the bootstrap resamples (knee found anew in each).
  double standard_error = std::numeric_limits<double>::quiet_NaN();
  /// The paper's reading, "the minimal possible jamming density, no matter how small φ_0": the
  /// minimal_quantile of the plateau tests' φ_j (linear between order statistics, Hyndman and
  /// Fan's type 7), a lower envelope of the plateau rather than its mean.
  double phi_jm_minimal = std::numeric_limits<double>::quiet_NaN();
  /// Standard deviation of phi_jm_minimal over the same bootstrap resamples.
  double minimal_standard_error = std::numeric_limits<double>::quiet_NaN();
  double knee = std::numeric_limits<double>::quiet_NaN();   ///< the plateau is φ_0 ≤ knee
  double slope = std::numeric_limits<double>::quiet_NaN();  ///< dφ_j/dφ_0 above the knee
  std::size_t plateau_tests = 0;
  std::size_t bootstrap_resamples = 0;  ///< resamples that had a knee (the others are skipped)
  std::string reason;                   ///< why there is no φ_jm; empty when there is
};

/// φ_jm from one (φ_0, φ_j) pair per compression test (only tests whose jamming fit converged).
///
/// The knee is found by a continuous two-segment least-squares fit, constant then linear:
/// φ_j ≈ c + s·max(0, φ_0 − knee), the knee taken over the distinct φ_0 of the tests that leave
/// minimum_plateau_tests at or below it and minimum_rising_tests above it; the one of least
/// residual wins (the smallest such φ_0 on a tie). φ_jm is the plain mean of φ_j over the tests
/// with φ_0 ≤ knee. Its standard error comes from a bootstrap over tests: bootstrap_resamples
/// resamples with replacement, index = draw mod n with std::mt19937_64(seed) (bias below n/2⁶⁴;
/// the same seed gives the same numbers with any standard library), knee and mean found anew;
/// phi_jm_minimal and its error from the plateau's φ_j and the same resamples.
/// Throws std::invalid_argument when the lengths differ, a value is not finite, or
/// minimal_quantile lies outside [0, 1].
MinimalJammingDensity minimal_jamming_density(const std::vector<double>& initial_solid_fraction,
                                              const std::vector<double>& jamming_solid_fraction,
                                              const MinimalJammingDensityOptions& options = {});

}  // namespace jam::analysis
