#pragma once
// Hand-made pieces of a CampaignAnalysis for the comparison tests.

#include <string>

#include "report/campaign_analysis.hpp"

namespace jam::analysis {

// A compression test of job (set, index) whose Eq. 4 fit (C = Z⁴) converged, or not, at phi_j.
inline CompressionTest compression(const std::string& set, std::size_t index, double phi_j,
                                   bool converged = true, double phi_0 = 0.55,
                                   double final_pressure = 0.02, double error = 1e-4) {
  CompressionTest t;
  t.label = {set, index, 0, 0, ""};
  t.phi_0 = phi_0;
  t.final_pressure = final_pressure;
  t.fit_z4.law.phi_j = phi_j;
  t.fit_z4.standard_error.phi_j = error;
  t.fit_z4.converged = converged;
  return t;
}

// The end of a shear test of job (set, index): p' and q' over E, with the detector's verdict.
inline CriticalState shear_end(const std::string& set, std::size_t index, double pressure,
                               double deviatoric,
                               SteadyStateStatus status = SteadyStateStatus::steady) {
  CriticalState s;
  s.label = {set, index, 0, 0, ""};
  s.pressure = pressure;
  s.deviatoric = deviatoric;
  s.steady.status = status;
  s.liquefied = status == SteadyStateStatus::liquefied;
  return s;
}

}  // namespace jam::analysis
