#include "critical/steady_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <span>
#include <stdexcept>

namespace jam::analysis {

namespace {

void validate_column(const std::string& name, const std::vector<double>& column, std::size_t size) {
  if (column.size() != size) {
    throw std::invalid_argument("steady_state: column '" + name +
                                "' differs in length from axial_strain");
  }
  if (!std::all_of(column.begin(), column.end(), [](double x) { return std::isfinite(x); })) {
    throw std::invalid_argument("steady_state: column '" + name + "' holds a non-finite value");
  }
}

double window_mean(const std::vector<double>& x, std::size_t first) {
  double sum = 0.0;
  for (std::size_t k = first; k < x.size(); ++k) {
    sum += x[k];
  }
  return sum / static_cast<double>(x.size() - first);
}

WindowStatistics statistics(const std::vector<double>& strain, const std::vector<double>& x,
                            std::size_t first) {
  return core::window_statistics(std::span(strain).subspan(first), std::span(x).subspan(first));
}

}  // namespace

SteadyState steady_state(const std::vector<double>& axial_strain,
                         const std::vector<double>& pressure, const std::vector<double>& deviatoric,
                         const std::map<std::string, std::vector<double>>& columns,
                         const SteadyStateOptions& options) {
  const std::size_t n = axial_strain.size();
  validate_column("axial_strain", axial_strain, n);
  validate_column("pressure", pressure, n);
  validate_column("deviatoric", deviatoric, n);
  for (const auto& [name, column] : columns) {
    validate_column(name, column, n);
  }
  if (std::adjacent_find(axial_strain.begin(), axial_strain.end(), std::greater<>()) !=
      axial_strain.end()) {
    throw std::invalid_argument("steady_state: axial_strain decreases");
  }

  SteadyState out;
  if (n == 0 || axial_strain.back() - axial_strain.front() < options.window) {
    return out;
  }
  const double window_start = axial_strain.back() - options.window;
  const auto first = static_cast<std::size_t>(
      std::lower_bound(axial_strain.begin(), axial_strain.end(), window_start) -
      axial_strain.begin());
  if (n - first < options.minimum_samples) {
    return out;
  }
  out.first_sample = first;
  out.samples = n - first;
  out.strain_begin = axial_strain[first];
  out.strain_end = axial_strain.back();
  out.pressure = statistics(axial_strain, pressure, first);
  out.deviatoric = statistics(axial_strain, deviatoric, first);
  for (const auto& [name, column] : columns) {
    out.means[name] = window_mean(column, first);
  }
  const bool liquefied =
      std::all_of(pressure.begin() + static_cast<std::ptrdiff_t>(first), pressure.end(),
                  [&](double p) { return p < options.liquefied_pressure; });
  if (liquefied) {
    out.status = SteadyStateStatus::liquefied;
  } else if (core::constant_over_window(out.pressure, options.tolerance) &&
             core::constant_over_window(out.deviatoric, options.tolerance)) {
    out.status = SteadyStateStatus::steady;
  } else {
    out.status = SteadyStateStatus::drifting;
  }
  return out;
}

}  // namespace jam::analysis
