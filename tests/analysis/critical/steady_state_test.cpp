// The end-state detector of a shear test on synthetic series (paper §5).

#include "critical/steady_state.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "support/gaussian_noise.hpp"

namespace jam::analysis {
namespace {

// ε_1 = 0, 0.001, …, 0.3 (the paper's end of shear).
std::vector<double> strain() {
  std::vector<double> e;
  for (int k = 0; k <= 300; ++k) {
    e.push_back(0.001 * k);
  }
  return e;
}

// x = scale·(1 − exp(−ε/0.03))·(1 + trend·(ε − 0.3) + noise): a rise to a plateau by ε ≈ 0.15.
std::vector<double> series(double scale, double trend, double noise, std::uint64_t seed) {
  test::GaussianNoise gauss(noise, seed);
  std::vector<double> x;
  for (double e : strain()) {
    x.push_back(scale * (1.0 - std::exp(-e / 0.03)) * (1.0 + trend * (e - 0.3) + gauss()));
  }
  return x;
}

TEST(SteadyState, FindsTheCriticalStateOfANoisyPlateauWithTheMeansOfEveryColumn) {
  const std::vector<double> e = strain();
  const std::vector<double> p = series(0.01529, 0.0, 0.01, 1);
  const std::vector<double> q = series(0.0124, 0.0, 0.01, 2);
  const std::map<std::string, std::vector<double>> columns{
      {"phi", std::vector<double>(e.size(), 0.6016)},
      {"sigma_1", series(0.0196, 0.0, 0.01, 3)},
      {"sigma_3", series(0.0113, 0.0, 0.01, 4)}};
  const SteadyState s = steady_state(e, p, q, columns);
  EXPECT_EQ(s.status, SteadyStateStatus::steady);
  EXPECT_EQ(s.samples, 51u);  // ε_1 from 0.25 to 0.30
  EXPECT_EQ(s.first_sample, 250u);
  EXPECT_NEAR(s.strain_begin, 0.25, 1e-12);
  EXPECT_EQ(s.strain_end, 0.3);
  EXPECT_NEAR(s.pressure.mean, 0.01529, 0.01529 * 0.005);  // 1 % noise over 51 samples
  EXPECT_NEAR(s.deviatoric.mean, 0.0124, 0.0124 * 0.005);
  EXPECT_LT(s.pressure.relative_scatter, 0.015);
  EXPECT_GT(s.pressure.relative_scatter, 0.007);  // the 1 % noise is seen
  EXPECT_LT(s.pressure.relative_trend, 0.02);
  ASSERT_EQ(s.means.size(), 3u);
  EXPECT_NEAR(s.means.at("phi"), 0.6016, 1e-12);
  EXPECT_NEAR(s.means.at("sigma_1"), 0.0196, 0.0196 * 0.005);
  EXPECT_NEAR(s.means.at("sigma_3"), 0.0113, 0.0113 * 0.005);
}

TEST(SteadyState, RefusesADriftInPOrQ) {
  const std::vector<double> e = strain();
  const std::vector<double> flat = series(0.01, 0.0, 0.005, 1);
  // +10 % over the 0.05 window (trend 2 per unit strain): each sample within ±5 % of the mean,
  // but the trend is twice the tolerance.
  const std::vector<double> rising = series(0.01, 2.0, 0.0, 2);
  const SteadyState p_drifts = steady_state(e, rising, flat);
  EXPECT_EQ(p_drifts.status, SteadyStateStatus::drifting);
  EXPECT_NEAR(p_drifts.pressure.relative_trend, 0.1, 0.01);
  EXPECT_EQ(steady_state(e, flat, rising).status, SteadyStateStatus::drifting);
  // A drift of 3 % over the window is within the tolerance of 5 %.
  const std::vector<double> creeping = series(0.01, 0.6, 0.0, 3);
  EXPECT_EQ(steady_state(e, creeping, flat).status, SteadyStateStatus::steady);
  // … and outside a tolerance of 2 %.
  SteadyStateOptions tight;
  tight.tolerance = 0.02;
  EXPECT_EQ(steady_state(e, creeping, flat, {}, tight).status, SteadyStateStatus::drifting);
  // Noise of 8 % rms, no trend: too rough to call constant.
  EXPECT_EQ(steady_state(e, series(0.01, 0.0, 0.08, 4), flat).status, SteadyStateStatus::drifting);
  // Noise of 3 % rms (single samples up to about ±8 %), no trend: constant. A slow shear of
  // 2000 grains fluctuates like this at its critical state.
  const SteadyState noisy = steady_state(e, series(0.01, 0.0, 0.03, 5), flat);
  EXPECT_EQ(noisy.status, SteadyStateStatus::steady);
  EXPECT_NEAR(noisy.pressure.relative_scatter, 0.03, 0.008);
}

TEST(SteadyState, RecognisesLiquefaction) {
  const std::vector<double> e = strain();
  std::vector<double> p;
  std::vector<double> q;
  for (int k = 0; k < static_cast<int>(e.size()); ++k) {
    // p' falls from 1e-3 to ≈ 0 by ε_1 = 0.1, then flickers around 1e-8 (relatively very noisy).
    p.push_back(k < 100 ? 1e-3 * (1.0 - 0.01 * k) : 1e-8 * (1.0 + std::sin(0.7 * k)));
    q.push_back(2.0 * p.back());
  }
  const SteadyState s = steady_state(e, p, q);
  EXPECT_EQ(s.status, SteadyStateStatus::liquefied);
  EXPECT_LT(s.pressure.mean, 1e-6);
  // A window that still holds one sample above the threshold has not liquefied.
  p[280] = 2e-6;
  EXPECT_EQ(steady_state(e, p, q).status, SteadyStateStatus::drifting);
  // The threshold is an option.
  SteadyStateOptions high;
  high.liquefied_pressure = 1e-5;
  EXPECT_EQ(steady_state(e, p, q, {}, high).status, SteadyStateStatus::liquefied);
}

TEST(SteadyState, ShortSeriesAreTooShort) {
  const std::vector<double> e{0.0, 0.01, 0.02, 0.03, 0.04};  // less than one window
  const std::vector<double> p(e.size(), 0.01);
  const SteadyState s = steady_state(e, p, p);
  EXPECT_EQ(s.status, SteadyStateStatus::too_short);
  EXPECT_EQ(s.samples, 0u);
  EXPECT_TRUE(std::isnan(s.pressure.mean));
  // A full window with only three samples in it.
  const std::vector<double> sparse{0.0, 0.1, 0.2, 0.23, 0.26, 0.3};
  EXPECT_EQ(steady_state(sparse, std::vector<double>(6, 0.01), std::vector<double>(6, 0.01)).status,
            SteadyStateStatus::too_short);
  EXPECT_EQ(steady_state({}, {}, {}).status, SteadyStateStatus::too_short);
}

TEST(SteadyState, RejectsMalformedColumnsNamingThem) {
  const std::vector<double> e = strain();
  const std::vector<double> p(e.size(), 0.01);
  try {
    steady_state(e, p, p, {{"sigma_2", std::vector<double>(3, 0.01)}});
    FAIL() << "a short column was accepted";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("sigma_2"), std::string::npos) << error.what();
  }
  std::vector<double> backwards = e;
  std::swap(backwards[10], backwards[11]);
  EXPECT_THROW(steady_state(backwards, p, p), std::invalid_argument);
  std::vector<double> with_nan = p;
  with_nan[5] = std::nan("");
  EXPECT_THROW(steady_state(e, p, with_nan), std::invalid_argument);
}

}  // namespace
}  // namespace jam::analysis
