#include "compare/paired_differences.hpp"

#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace jam::analysis {

namespace {

// A compression test's identity: its job's set and set index, and its place in that job.
using TestKey = std::tuple<std::string, std::size_t, std::size_t>;

std::map<TestKey, const CompressionTest*> converged_tests(const CampaignAnalysis& a) {
  std::map<TestKey, const CompressionTest*> tests;
  std::map<std::pair<std::string, std::size_t>, std::size_t> seen;
  for (const auto& t : a.compressions) {
    const std::size_t place = seen[{t.label.set, t.label.set_index}]++;
    if (t.fit_z4.converged && std::isfinite(t.fit_z4.law.phi_j)) {
      tests[{t.label.set, t.label.set_index, place}] = &t;
    }
  }
  return tests;
}

std::map<std::pair<std::string, std::size_t>, const CriticalState*> steady_states(
    const CampaignAnalysis& a) {
  std::map<std::pair<std::string, std::size_t>, const CriticalState*> states;
  for (const auto& s : a.critical_states) {
    if (s.steady.status == SteadyStateStatus::steady && s.pressure > 0.0) {
      states[{s.label.set, s.label.set_index}] = &s;
    }
  }
  return states;
}

}  // namespace

PairedDifference mean_paired_difference(const std::vector<double>& differences) {
  PairedDifference out;
  out.pairs = differences.size();
  if (differences.empty()) {
    return out;
  }
  double sum = 0.0;
  for (const double d : differences) {
    if (!std::isfinite(d)) {
      throw std::invalid_argument("mean_paired_difference: a difference is not finite");
    }
    sum += d;
  }
  const auto n = static_cast<double>(differences.size());
  out.mean = sum / n;
  if (differences.size() >= 2) {
    double squares = 0.0;
    for (const double d : differences) {
      squares += (d - out.mean) * (d - out.mean);
    }
    out.standard_error = std::sqrt(squares / (n - 1.0) / n);
  }
  return out;
}

PairedDifferences paired_differences(const CampaignAnalysis& reference,
                                     const CampaignAnalysis& candidate) {
  std::vector<double> phi_j, q_over_p, ln_p;
  const auto reference_tests = converged_tests(reference);
  for (const auto& [key, test] : converged_tests(candidate)) {
    if (const auto match = reference_tests.find(key); match != reference_tests.end()) {
      phi_j.push_back(test->fit_z4.law.phi_j - match->second->fit_z4.law.phi_j);
    }
  }
  const auto reference_states = steady_states(reference);
  for (const auto& [key, state] : steady_states(candidate)) {
    if (const auto match = reference_states.find(key); match != reference_states.end()) {
      const CriticalState& r = *match->second;
      q_over_p.push_back(state->deviatoric / state->pressure - r.deviatoric / r.pressure);
      ln_p.push_back(std::log(state->pressure) - std::log(r.pressure));
    }
  }
  return {mean_paired_difference(phi_j), mean_paired_difference(q_over_p),
          mean_paired_difference(ln_p)};
}

}  // namespace jam::analysis
