#include "jamming/minimal_jamming_density.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <utility>

namespace jam::analysis {

namespace {

/// One test: (φ_0, φ_j).
using Test = std::pair<double, double>;

struct Plateau {
  double knee;
  double slope;
  double mean;
  double minimal;  // the lower quantile of the plateau's φ_j
  std::size_t tests;
};

// The q-quantile of the values, linear between order statistics (type 7).
double quantile(std::vector<double> values, double q) {
  std::sort(values.begin(), values.end());
  const double h = q * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

// Standard deviation of the estimates (at least 2).
double spread(const std::vector<double>& estimates) {
  double mean = 0.0;
  for (double e : estimates) {
    mean += e / static_cast<double>(estimates.size());
  }
  double variance = 0.0;
  for (double e : estimates) {
    variance += (e - mean) * (e - mean) / static_cast<double>(estimates.size() - 1);
  }
  return std::sqrt(variance);
}

/// The two-segment fit over candidate knees, on tests sorted by φ_0. Suffix sums over the tests
/// above each candidate give every candidate's residual in O(1).
std::optional<Plateau> find_plateau(const std::vector<Test>& tests,
                                    const MinimalJammingDensityOptions& options) {
  const std::size_t n = tests.size();
  double mean_y = 0.0;
  for (const Test& t : tests) {
    mean_y += t.second / static_cast<double>(n);
  }
  double total_yy = 0.0;  // Σ y², y = φ_j − mean (centred: Σ y = 0 over all tests)
  for (const Test& t : tests) {
    total_yy += (t.second - mean_y) * (t.second - mean_y);
  }
  // Suffix sums over the tests above the candidate: count, Σx, Σx², Σy, Σxy.
  double count = 0.0, sum_x = 0.0, sum_xx = 0.0, sum_y = 0.0, sum_xy = 0.0;
  std::optional<std::size_t> best;
  double best_rss = std::numeric_limits<double>::infinity();
  double best_slope = 0.0;
  for (std::size_t m = n; m-- > 0;) {
    // Candidates end a group of equal φ_0 (the knee is the last test of the plateau).
    const bool candidate = m + 1 < n && tests[m].first < tests[m + 1].first &&
                           m + 1 >= options.minimum_plateau_tests &&
                           n - m - 1 >= options.minimum_rising_tests;
    if (candidate) {
      // Regress y on u = max(0, x − k); u = x − k over the suffix, 0 elsewhere.
      const double k = tests[m].first;
      const double su = sum_x - count * k;
      const double suu = sum_xx - 2.0 * k * sum_x + count * k * k;
      const double suy = sum_xy - k * sum_y;
      const double det = static_cast<double>(n) * suu - su * su;
      if (det > 0.0) {
        const double slope = static_cast<double>(n) * suy / det;
        const double rss = total_yy - slope * suy;  // Σ y = 0, so the constant adds nothing
        if (rss <= best_rss) {
          best_rss = rss;
          best = m;
          best_slope = slope;
        }
      }
    }
    const double x = tests[m].first;
    const double y = tests[m].second - mean_y;
    count += 1.0;
    sum_x += x;
    sum_xx += x * x;
    sum_y += y;
    sum_xy += x * y;
  }
  if (!best) {
    return std::nullopt;
  }
  double plateau_sum = 0.0;
  std::vector<double> plateau_phi_j;
  for (std::size_t i = 0; i <= *best; ++i) {
    plateau_sum += tests[i].second;
    plateau_phi_j.push_back(tests[i].second);
  }
  const std::size_t plateau_tests = *best + 1;
  return Plateau{tests[*best].first, best_slope, plateau_sum / static_cast<double>(plateau_tests),
                 quantile(plateau_phi_j, options.minimal_quantile), plateau_tests};
}

std::optional<Plateau> sort_and_find(std::vector<Test> tests,
                                     const MinimalJammingDensityOptions& options) {
  std::sort(tests.begin(), tests.end());
  return find_plateau(tests, options);
}

}  // namespace

MinimalJammingDensity minimal_jamming_density(const std::vector<double>& initial_solid_fraction,
                                              const std::vector<double>& jamming_solid_fraction,
                                              const MinimalJammingDensityOptions& options) {
  if (initial_solid_fraction.size() != jamming_solid_fraction.size()) {
    throw std::invalid_argument(
        "minimal_jamming_density: initial_solid_fraction and jamming_solid_fraction differ in "
        "length");
  }
  if (!(options.minimal_quantile >= 0.0 && options.minimal_quantile <= 1.0)) {
    throw std::invalid_argument("minimal_jamming_density: minimal_quantile must lie in [0, 1]");
  }
  std::vector<Test> tests;
  for (std::size_t k = 0; k < initial_solid_fraction.size(); ++k) {
    if (!std::isfinite(initial_solid_fraction[k]) || !std::isfinite(jamming_solid_fraction[k])) {
      throw std::invalid_argument(
          "minimal_jamming_density: initial_solid_fraction or jamming_solid_fraction holds a "
          "non-finite value at test " +
          std::to_string(k));
    }
    tests.emplace_back(initial_solid_fraction[k], jamming_solid_fraction[k]);
  }
  MinimalJammingDensity result;
  const std::optional<Plateau> plateau = sort_and_find(tests, options);
  if (!plateau) {
    result.reason = "no knee: " + std::to_string(tests.size()) +
                    " tests leave too few distinct phi_0 at or below and above every candidate "
                    "(needs at least " +
                    std::to_string(options.minimum_plateau_tests + options.minimum_rising_tests) +
                    " tests of distinct phi_0: " + std::to_string(options.minimum_plateau_tests) +
                    " on the plateau and " + std::to_string(options.minimum_rising_tests) +
                    " above it)";
    return result;
  }
  result.phi_jm = plateau->mean;
  result.phi_jm_minimal = plateau->minimal;
  result.knee = plateau->knee;
  result.slope = plateau->slope;
  result.plateau_tests = plateau->tests;

  std::mt19937_64 engine(options.seed);
  std::vector<double> estimates, minimal_estimates;
  std::vector<Test> resample(tests.size());
  for (std::size_t b = 0; b < options.bootstrap_resamples; ++b) {
    for (Test& t : resample) {
      t = tests[engine() % tests.size()];
    }
    if (const std::optional<Plateau> p = sort_and_find(resample, options)) {
      estimates.push_back(p->mean);
      minimal_estimates.push_back(p->minimal);
    }
  }
  result.bootstrap_resamples = estimates.size();
  if (estimates.size() >= 2) {
    result.standard_error = spread(estimates);
    result.minimal_standard_error = spread(minimal_estimates);
  }
  return result;
}

}  // namespace jam::analysis
