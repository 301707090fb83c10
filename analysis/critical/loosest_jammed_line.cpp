#include "critical/loosest_jammed_line.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace jam::analysis {

namespace {

CompressionBranch kept_branch(const CompressionBranch& branch, double jammed_pressure,
                              std::size_t index) {
  const std::string which = "LoosestJammedLine: branch " + std::to_string(index);
  if (branch.solid_fraction.size() != branch.pressure.size()) {
    throw std::invalid_argument(which + ": solid_fraction and pressure differ in length");
  }
  CompressionBranch kept;
  for (std::size_t k = 0; k < branch.pressure.size(); ++k) {
    const double phi = branch.solid_fraction[k];
    const double p = branch.pressure[k];
    if (!std::isfinite(phi) || !std::isfinite(p)) {
      throw std::invalid_argument(which + ": a non-finite value at sample " + std::to_string(k));
    }
    if (p >= jammed_pressure && (kept.pressure.empty() || p > kept.pressure.back())) {
      kept.solid_fraction.push_back(phi);
      kept.pressure.push_back(p);
    }
  }
  if (kept.pressure.size() < 2) {
    throw std::invalid_argument(
        which + ": fewer than 2 samples at or above p' = " + std::to_string(jammed_pressure));
  }
  return kept;
}

double solid_fraction_at(const CompressionBranch& b, double p) {
  const auto above = std::lower_bound(b.pressure.begin(), b.pressure.end(), p);
  const std::size_t hi =
      std::clamp<std::size_t>(above - b.pressure.begin(), 1, b.pressure.size() - 1);
  const std::size_t lo = hi - 1;
  const double fraction = (p - b.pressure[lo]) / (b.pressure[hi] - b.pressure[lo]);
  return b.solid_fraction[lo] + fraction * (b.solid_fraction[hi] - b.solid_fraction[lo]);
}

}  // namespace

LoosestJammedLine::LoosestJammedLine(const std::vector<CompressionBranch>& branches,
                                     double jammed_pressure) {
  if (branches.empty()) {
    throw std::invalid_argument("LoosestJammedLine: no branch");
  }
  measured_from_ = -std::numeric_limits<double>::infinity();
  measured_to_ = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < branches.size(); ++k) {
    branches_.push_back(kept_branch(branches[k], jammed_pressure, k));
    measured_from_ = std::max(measured_from_, branches_.back().pressure.front());
    measured_to_ = std::min(measured_to_, branches_.back().pressure.back());
  }
}

std::optional<LinePoint> LoosestJammedLine::at(double pressure) const {
  if (!(pressure >= measured_from_ && pressure <= measured_to_)) {
    return std::nullopt;
  }
  const double n = static_cast<double>(branches_.size());
  double sum = 0.0;
  std::vector<double> phi;
  for (const auto& b : branches_) {
    phi.push_back(solid_fraction_at(b, pressure));
    sum += phi.back();
  }
  const double mean = sum / n;
  if (branches_.size() < 2) {
    return LinePoint{mean, std::numeric_limits<double>::quiet_NaN()};
  }
  double squares = 0.0;
  for (const double f : phi) {
    squares += (f - mean) * (f - mean);
  }
  return LinePoint{mean, std::sqrt(squares / (n - 1.0) / n)};
}

}  // namespace jam::analysis
