#pragma once
// A hand-made compression branch for the loosest-jammed-line tests.

#include "critical/loosest_jammed_line.hpp"

namespace jam::analysis::test {

// A straight branch φ = phi_at_zero + slope·p' sampled at p' = 0, 0.001, ..., top.
inline CompressionBranch straight_branch(double phi_at_zero, double slope, double top) {
  CompressionBranch b;
  for (double p = 0.0; p <= top + 1e-12; p += 0.001) {
    b.solid_fraction.push_back(phi_at_zero + slope * p);
    b.pressure.push_back(p);
  }
  return b;
}

}  // namespace jam::analysis::test
