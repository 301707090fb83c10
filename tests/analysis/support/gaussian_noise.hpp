#pragma once
/// @file
/// Reproducible Gaussian noise for the synthetic data of the analysis tests.

#include <cstdint>
#include <random>

namespace jam::analysis::test {

/// Draws of N(0, sigma) from a seeded engine; exactly 0 when sigma is 0 (exact data).
class GaussianNoise {
 public:
  GaussianNoise(double sigma, std::uint64_t seed)
      : sigma_(sigma), engine_(seed), gauss_(0.0, sigma > 0.0 ? sigma : 1.0) {}
  double operator()() { return sigma_ > 0.0 ? gauss_(engine_) : 0.0; }

 private:
  double sigma_;
  std::mt19937_64 engine_;
  std::normal_distribution<double> gauss_;
};

}  // namespace jam::analysis::test
