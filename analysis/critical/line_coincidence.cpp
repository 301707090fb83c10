#include "critical/line_coincidence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "statistics/student_t.hpp"

namespace jam::analysis {

namespace {

// dφ_LJ/dp'·δp': half the line's change over [p − δp', p + δp'] clipped to the measured range.
double slope_times_error(const LoosestJammedLine& line, double p, double error) {
  if (error == 0.0) {
    return 0.0;
  }
  const double lo = std::max(p - error, line.measured_from());
  const double hi = std::min(p + error, line.measured_to());
  if (!(hi > lo)) {
    return 0.0;
  }
  return (line.at(hi)->solid_fraction - line.at(lo)->solid_fraction) / (hi - lo) * error;
}

std::string format(const char* pattern, double x) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, x);
  return text;
}

std::string verdict_of(const LineCoincidence& c) {
  const std::string beyond = c.outside_line == 0
                                 ? ""
                                 : "; " + std::to_string(c.outside_line) +
                                       (c.outside_line == 1 ? " state lies" : " states lie") +
                                       " beyond the measured line, not compared";
  if (c.compared == 0) {
    return "undecided: no critical state lies within the measured loosest jammed line" + beyond;
  }
  const std::string states = std::to_string(c.compared) + (c.compared == 1 ? " state" : " states");
  const double percent = 100.0 * c.confidence;
  const std::string side = c.signed_mean_dphi < 0.0 ? " looser" : " denser";
  std::string sentence = "the critical states lie " + format("%.4f", std::abs(c.signed_mean_dphi)) +
                         " ± " + format("%.4f", c.signed_mean_dphi_error) + side +
                         " than the loosest jammed line (" + states;
  if (!std::isfinite(c.p_value)) {
    return sentence + "): undecided, the distance has no error" + beyond;
  }
  sentence += ", p = " + format("%.2g", c.p_value) + "): ";
  sentence += c.coincidence_rejected
                  ? "coincidence rejected at " + format("%.0f", percent) + " %"
                  : "consistent with coincidence at " + format("%.0f", percent) + " %";
  return sentence + beyond;
}

}  // namespace

LineCoincidence coincidence_with_line(const LoosestJammedLine& line,
                                      const std::vector<StatePoint>& states, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    throw std::invalid_argument("coincidence_with_line: confidence must lie in (0, 1)");
  }
  LineCoincidence c;
  c.confidence = confidence;
  double sum = 0.0, sum_abs = 0.0, max_abs = 0.0, sum_line_error = 0.0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const StatePoint& s = states[k];
    if (!std::isfinite(s.solid_fraction) || !std::isfinite(s.pressure) ||
        !std::isfinite(s.pressure_error) || s.pressure_error < 0.0) {
      throw std::invalid_argument("coincidence_with_line: state " + std::to_string(k) +
                                  " has a non-finite value or a negative pressure_error");
    }
    StateDistance d;
    if (const auto point = line.at(s.pressure)) {
      d.compared = true;
      d.line_solid_fraction = point->solid_fraction;
      d.line_error = point->standard_error;
      d.dphi = s.solid_fraction - point->solid_fraction;
      const double through_slope = slope_times_error(line, s.pressure, s.pressure_error);
      d.dphi_error = std::hypot(std::isfinite(d.line_error) ? d.line_error : 0.0, through_slope);
      ++c.compared;
      sum += d.dphi;
      sum_abs += std::abs(d.dphi);
      max_abs = std::max(max_abs, std::abs(d.dphi));
      sum_line_error += d.line_error;
    } else {
      ++c.outside_line;
    }
    c.states.push_back(d);
  }
  if (c.compared > 0) {
    const double n = static_cast<double>(c.compared);
    c.signed_mean_dphi = sum / n;
    c.mean_abs_dphi = sum_abs / n;
    c.max_abs_dphi = max_abs;
    const double line_error = sum_line_error / n;  // NaN when the line is one test
    const double line_dof = static_cast<double>(line.tests()) - 1.0;
    if (c.compared == 1) {
      const auto& only = *std::find_if(c.states.begin(), c.states.end(),
                                       [](const StateDistance& d) { return d.compared; });
      c.signed_mean_dphi_error = std::isfinite(line_error) ? only.dphi_error : NAN;
      c.degrees_of_freedom = line_dof;
    } else {
      double squares = 0.0;
      for (const auto& d : c.states) {
        if (d.compared) {
          squares += (d.dphi - c.signed_mean_dphi) * (d.dphi - c.signed_mean_dphi);
        }
      }
      const double states_term = squares / (n - 1.0) / n;
      const double line_term = std::isfinite(line_error) ? line_error * line_error : 0.0;
      c.signed_mean_dphi_error = std::sqrt(states_term + line_term);
      const double denominator = states_term * states_term / (n - 1.0) +
                                 (line_term > 0.0 ? line_term * line_term / line_dof : 0.0);
      c.degrees_of_freedom =
          denominator > 0.0 ? (states_term + line_term) * (states_term + line_term) / denominator
                            : n - 1.0;
    }
    if (c.signed_mean_dphi_error > 0.0) {
      c.p_value =
          two_sided_p_value(c.signed_mean_dphi / c.signed_mean_dphi_error, c.degrees_of_freedom);
      c.coincidence_rejected = c.p_value < 1.0 - confidence;
    }
  }
  c.verdict = verdict_of(c);
  return c;
}

}  // namespace jam::analysis
