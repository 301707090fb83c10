#pragma once
/// @file
/// The loosest jammed line as a campaign measured it (SPEC §4.7): at each p', the mean solid
/// fraction of the compression tests on the plateau of φ_j(φ_0), each read off its own measured
/// compression branch, with the standard error over tests. Never extrapolated: outside the p'
/// range that every test's branch covers, the line has no value.

#include <cstddef>
#include <optional>
#include <vector>

namespace jam::analysis {

/// One compression test's measured branch: samples (φ, p' = p/E) in the order recorded.
struct CompressionBranch {
  std::vector<double> solid_fraction;
  std::vector<double> pressure;
};

/// The line at one p'.
struct LinePoint {
  double solid_fraction;  ///< φ_LJ(p'): mean over the tests of φ at p' on each branch
  double standard_error;  ///< sd/√n over the tests (NaN for one test)
};

/// The mean of several measured compression branches at equal p'.
class LoosestJammedLine {
 public:
  /// Each branch is kept from its first sample with p' ≥ jammed_pressure on, and made monotone
  /// in p' (a sample whose p' does not exceed every earlier kept one is dropped: the branch is
  /// read as φ(p'), its running maximum in p'). A branch with fewer than 2 such samples is
  /// refused. Throws std::invalid_argument then, when no branch is given, when a branch's two
  /// lengths differ, or when a value is not finite.
  LoosestJammedLine(const std::vector<CompressionBranch>& branches, double jammed_pressure);

  /// φ_LJ and its standard error at p', φ of each branch interpolated linearly in p' between the
  /// two samples that bracket p'; none outside [measured_from, measured_to].
  std::optional<LinePoint> at(double pressure) const;

  /// The largest first p' of the branches: below it some test has no measured φ.
  double measured_from() const { return measured_from_; }
  /// The smallest last p' of the branches: above it some test has no measured φ.
  double measured_to() const { return measured_to_; }
  /// The number of tests averaged.
  std::size_t tests() const { return branches_.size(); }

 private:
  std::vector<CompressionBranch> branches_;  // kept samples, p' strictly increasing
  double measured_from_ = 0.0;
  double measured_to_ = 0.0;
};

}  // namespace jam::analysis
