// The plateau of φ_j(φ_0) on synthetic campaigns shaped like the paper's Fig. 2a.

#include "jamming/minimal_jamming_density.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/gaussian_noise.hpp"

namespace jam::analysis {
namespace {

constexpr double plateau = 0.575;
constexpr double knee = 0.57;
constexpr double rise = 0.9;  // dφ_j/dφ_0 above the knee: φ_j = 0.629 at φ_0 = 0.63

// 61 tests with φ_0 = 0.45, 0.453, …, 0.63; Gaussian noise of the given size on φ_j.
struct Campaign {
  std::vector<double> phi_0, phi_j;
};

Campaign campaign(double noise) {
  Campaign c;
  test::GaussianNoise gauss(noise, 42);
  for (int i = 0; i <= 60; ++i) {
    const double phi_0 = 0.45 + 0.003 * i;
    c.phi_0.push_back(phi_0);
    c.phi_j.push_back(plateau + rise * std::max(0.0, phi_0 - knee) + gauss());
  }
  return c;
}

TEST(MinimalJammingDensity, ExactPlateauIsFoundWithItsKnee) {
  const Campaign c = campaign(0.0);
  const MinimalJammingDensity m = minimal_jamming_density(c.phi_0, c.phi_j);
  ASSERT_TRUE(m.reason.empty()) << m.reason;
  EXPECT_EQ(m.knee, c.phi_0[40]);  // 0.45 + 0.003·40 = 0.57
  EXPECT_EQ(m.plateau_tests, 41u);
  EXPECT_NEAR(m.phi_jm, plateau, 1e-12);
  EXPECT_NEAR(m.slope, rise, 1e-9);
  // Every resample has a knee. Its plateau mean is exact unless the resample misses the knee's
  // test, when the best knee may take one rising test onto the plateau: a small error remains.
  EXPECT_EQ(m.bootstrap_resamples, 1000u);
  EXPECT_GT(m.standard_error, 0.0);
  EXPECT_LT(m.standard_error, 1e-4);
}

TEST(MinimalJammingDensity, NoisyPlateauWithABootstrapError) {
  const double noise = 1e-3;
  const Campaign c = campaign(noise);
  const MinimalJammingDensity m = minimal_jamming_density(c.phi_0, c.phi_j);
  ASSERT_TRUE(m.reason.empty()) << m.reason;
  EXPECT_NEAR(m.knee, knee, 0.01);
  EXPECT_NEAR(m.slope, rise, 0.1);
  EXPECT_NEAR(static_cast<double>(m.plateau_tests), 41.0, 4.0);
  // The bootstrap error is about σ/√(plateau tests), and φ_jm lies within a few of it.
  const double expected = noise / std::sqrt(static_cast<double>(m.plateau_tests));
  EXPECT_GT(m.standard_error, 0.5 * expected);
  EXPECT_LT(m.standard_error, 2.0 * expected);
  EXPECT_LT(std::abs(m.phi_jm - plateau), 4.0 * m.standard_error);
  // Deterministic for a seed; another seed changes the error only by bootstrap noise.
  EXPECT_EQ(minimal_jamming_density(c.phi_0, c.phi_j).standard_error, m.standard_error);
  MinimalJammingDensityOptions other;
  other.seed = 7;
  const MinimalJammingDensity m7 = minimal_jamming_density(c.phi_0, c.phi_j, other);
  EXPECT_NE(m7.standard_error, m.standard_error);
  EXPECT_NEAR(m7.standard_error, m.standard_error, 0.2 * m.standard_error);
  EXPECT_EQ(m7.phi_jm, m.phi_jm);
}

TEST(MinimalJammingDensity, ReportsTooFewTestsAndRejectsMalformedInput) {
  // Four tests cannot leave 3 on the plateau and 2 above.
  const MinimalJammingDensity few =
      minimal_jamming_density({0.5, 0.55, 0.6, 0.62}, {0.575, 0.575, 0.6, 0.62});
  EXPECT_FALSE(few.reason.empty());
  EXPECT_TRUE(std::isnan(few.phi_jm));
  // Equal φ_0 everywhere: no knee either.
  EXPECT_FALSE(minimal_jamming_density(std::vector<double>(8, 0.5), std::vector<double>(8, 0.58))
                   .reason.empty());
  // Five distinct tests are enough.
  const MinimalJammingDensity five =
      minimal_jamming_density({0.5, 0.52, 0.54, 0.6, 0.62}, {0.575, 0.576, 0.574, 0.6, 0.62});
  ASSERT_TRUE(five.reason.empty()) << five.reason;
  EXPECT_EQ(five.knee, 0.54);
  EXPECT_NEAR(five.phi_jm, 0.575, 1e-12);
  EXPECT_THROW(minimal_jamming_density({0.5}, {}), std::invalid_argument);
  EXPECT_THROW(minimal_jamming_density({0.5, std::nan("")}, {0.58, 0.58}), std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
