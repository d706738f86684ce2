// Welch PSD, 1/3-octave band RMS, requirement curves and means against
// analytic values (docs/analysis.md "Tests").
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "arisim/numeric/fft.hpp"
#include "arisim/analysis/spectrum.hpp"

using namespace arisim::analysis;
using arisim::numeric::fft;

namespace {
constexpr double kPi = 3.14159265358979323846;

Eigen::MatrixXd sine(int n, double fs, double amp, double f_hz, double phase = 0.3) {
  Eigen::MatrixXd x(n, 1);
  for (int i = 0; i < n; ++i) x(i, 0) = amp * std::sin(2 * kPi * f_hz * i / fs + phase);
  return x;
}

int band_of(const BandRms& b, int n) {
  for (size_t i = 0; i < b.bands.size(); ++i)
    if (b.bands[i].index == n) return static_cast<int>(i);
  return -1;
}
}  // namespace

TEST(Fft, MatchesDirectDftForPowerOfTwoAndOtherLengths) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int n : {1, 2, 8, 12, 97, 100, 1000}) {
    std::vector<std::complex<double>> x(n);
    for (auto& v : x) v = {g(rng), g(rng)};
    const auto X = fft(x);
    double err = 0, scale = 0;
    for (int k = 0; k < n; ++k) {
      std::complex<double> s = 0;
      for (int j = 0; j < n; ++j) s += x[j] * std::polar(1.0, -2 * kPi * double((long long)k * j % n) / n);
      err = std::max(err, std::abs(s - X[k]));
      scale = std::max(scale, std::abs(s));
    }
    EXPECT_LT(err, 1e-10 * std::max(1.0, scale)) << "n = " << n;
  }
}

TEST(Welch, SegmentBookkeeping) {
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(1000, 2);
  WelchOptions o;
  o.segment_samples = 200;
  o.overlap = 0.5;
  const Psd p = welch_psd(x, 50.0, o);
  EXPECT_EQ(p.segment_samples, 200);
  EXPECT_EQ(p.step, 100);
  EXPECT_EQ(p.segments, 9);  // (1000 - 200) / 100 + 1
  EXPECT_DOUBLE_EQ(p.df, 0.25);
  EXPECT_EQ(p.frequency.size(), 101);
  EXPECT_DOUBLE_EQ(p.frequency[100], 25.0);
  EXPECT_EQ(p.density.cols(), 2);
  EXPECT_THROW(welch_psd(x, 50.0, {200, 1.0}), std::invalid_argument);
  EXPECT_THROW(welch_psd(x, 0.0, {200, 0.5}), std::invalid_argument);
}

// Parseval, exactly: one segment, no overlap: sum_k P_k df = sum (w (x - mean))^2 / sum w^2.
TEST(Welch, ParsevalIdentityForOneSegmentIsExact) {
  for (int n : {256, 1001}) {  // even (Nyquist bin) and odd lengths
    std::mt19937 rng(11);
    std::normal_distribution<double> g(3.0, 2.0);
    Eigen::MatrixXd x(n, 1);
    for (int i = 0; i < n; ++i) x(i, 0) = g(rng);
    const Psd p = welch_psd(x, 10.0, {0, 0.0});
    const Eigen::VectorXd w = hann_window(n);
    const double m = x.col(0).mean();
    const double expect = (w.array() * (x.col(0).array() - m)).square().sum() / w.squaredNorm();
    EXPECT_NEAR(p.density.col(0).sum() * p.df, expect, 1e-12 * expect) << "n = " << n;
  }
}

// Parseval, statistically: white noise, many segments: integral of the PSD = variance within 1 %.
TEST(Welch, ParsevalPsdIntegralEqualsVarianceOfWhiteNoise) {
  const int n = 200000;
  const double fs = 100.0, sigma = 3e-5;
  std::mt19937 rng(12345);
  std::normal_distribution<double> g(2e-4, sigma);  // with a mean, which the PSD must not see
  Eigen::MatrixXd x(n, 1);
  for (int i = 0; i < n; ++i) x(i, 0) = g(rng);
  const Psd p = welch_psd(x, fs, {5000, 0.5});  // 50 s segments (Bluestein length), 79 segments
  const double var = (x.col(0).array() - x.col(0).mean()).square().sum() / n;
  const double integral = p.density.col(0).sum() * p.df;
  std::printf("[ parseval ] integral %.6e, variance %.6e, ratio %.6f, segments %d\n", integral, var, integral / var,
              p.segments);
  EXPECT_NEAR(integral / var, 1.0, 0.01);
  // white: the one-sided level is 2 sigma^2 / fs everywhere (within 5 % averaged over 1 Hz blocks)
  EXPECT_NEAR(p.density.col(0).segment(1000, 50).mean() / (2 * sigma * sigma / fs), 1.0, 0.05);
}

TEST(BandRms, SinusoidAtBandCentreGivesAmplitudeOverSqrt2) {
  const double fs = 200.0, amp = 2.5;
  for (int n : {0, 7, 13}) {  // 1 Hz (on a bin), 5.012 Hz and 19.95 Hz (off-bin)
    const double f = std::pow(10.0, n / 10.0);
    const Psd p = welch_psd(sine(80000, fs, amp, f), fs, {20000, 0.5});  // 400 s, 100 s segments
    const BandRms b = third_octave_band_rms(p);
    const int i = band_of(b, n);
    ASSERT_GE(i, 0);
    const double expect = amp / std::sqrt(2.0);
    std::printf("[ sine ] f %.4f Hz: band RMS %.6f, A/sqrt2 %.6f, rel err %.2e\n", f, b.magnitude[i], expect,
                b.magnitude[i] / expect - 1);
    EXPECT_NEAR(b.magnitude[i] / expect, 1.0, 0.01) << "n = " << n;
    EXPECT_NEAR(b.axes(i, 0), b.magnitude[i], 1e-15);
    double elsewhere = 0;
    for (int j = 0; j < static_cast<int>(b.bands.size()); ++j)
      if (j != i) elsewhere += b.magnitude[j] * b.magnitude[j];
    std::printf("[ sine ]   mean square in all other bands / (A^2/2) = %.2e\n", elsewhere / (expect * expect));
    EXPECT_LT(elsewhere / (expect * expect), 1e-4) << "n = " << n;
  }
}

TEST(BandRms, VectorMagnitudeIsRootSumOfAxisMeanSquares) {
  const double fs = 100.0;
  const int n = 20000;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 3);
  x.col(0) = sine(n, fs, 3.0, 1.0).col(0);
  x.col(1) = sine(n, fs, 4.0, 1.0, 1.1).col(0);
  const BandRms b = third_octave_band_rms(welch_psd(x, fs, {10000, 0.5}));
  const int i = band_of(b, 0);
  ASSERT_GE(i, 0);
  EXPECT_NEAR(b.axes(i, 0), 3.0 / std::sqrt(2.0), 0.01 * 3.0 / std::sqrt(2.0));
  EXPECT_NEAR(b.axes(i, 1), 4.0 / std::sqrt(2.0), 0.01 * 4.0 / std::sqrt(2.0));
  EXPECT_LT(b.axes(i, 2), 1e-12);
  EXPECT_NEAR(b.magnitude[i], 5.0 / std::sqrt(2.0), 0.01 * 5.0 / std::sqrt(2.0));
  EXPECT_NEAR(b.magnitude[i] * b.magnitude[i], b.axes.row(i).squaredNorm(), 1e-12);
}

TEST(BandRms, PartialBinsAreApportionedLinearly) {
  Psd p;
  p.fs = 20.0;
  p.df = 1.0;
  p.segment_samples = 20;
  p.frequency = Eigen::VectorXd::LinSpaced(11, 0, 10);
  p.density = p.frequency;  // P_k = k, bin k covers [k - 1/2, k + 1/2]
  EXPECT_NEAR(integrate_psd(p, 0, 2.6, 3.4), 0.8 * 3, 1e-12);             // inside one bin
  EXPECT_NEAR(integrate_psd(p, 0, 2.2, 2.7), 0.3 * 2 + 0.2 * 3, 1e-12);   // across a bin boundary
  EXPECT_NEAR(integrate_psd(p, 0, 2.3, 5.8), 0.2 * 2 + 3 + 4 + 5 + 0.3 * 6, 1e-12);
  p.density.setOnes();
  EXPECT_NEAR(integrate_psd(p, 0, 1.234, 7.891), 7.891 - 1.234, 1e-12);  // flat PSD: the band width
}

TEST(Bands, PimsCentresAndEdges) {
  const Band b = pims_band(0);
  EXPECT_DOUBLE_EQ(b.center, 1.0);
  EXPECT_NEAR(b.lower, std::pow(10.0, -1.0 / 20.0), 1e-15);  // 0.891251
  EXPECT_NEAR(b.upper, std::pow(10.0, 1.0 / 20.0), 1e-15);   // 1.122018
  EXPECT_NEAR(b.lower, 0.8912509381, 1e-10);
  EXPECT_NEAR(b.upper, 1.1220184543, 1e-10);
  EXPECT_NEAR(pims_band(10).center, 10.0, 1e-12);
  EXPECT_NEAR(pims_band(-20).center, 0.01, 1e-15);
  for (int n = -30; n < 30; ++n) EXPECT_NEAR(pims_band(n).upper, pims_band(n + 1).lower, 1e-12 * pims_band(n).upper);
  const auto rb = requirement_bands();
  ASSERT_EQ(rb.size(), 45u);  // thesis Sec. 2.2: 45 bands spanning 0.01-300 Hz
  EXPECT_NEAR(rb.front().center, 0.01, 1e-15);
  EXPECT_NEAR(rb.back().center, 251.188643, 1e-5);
  EXPECT_LT(rb.back().upper, 300.0);
}

TEST(Bands, OnlyResolvedBandsAreReported) {
  // df = 0.01 Hz (100 s segments), Nyquist 50 Hz: n = -19 (lower 0.01122) .. 16 (upper 44.67)
  const double fs = 100.0;
  const Psd p = welch_psd(Eigen::MatrixXd::Random(20000, 1), fs, {10000, 0.5});
  const BandRms b = third_octave_band_rms(p);
  ASSERT_FALSE(b.bands.empty());
  EXPECT_EQ(b.bands.front().index, -19);
  EXPECT_EQ(b.bands.back().index, 16);
  EXPECT_FALSE(band_resolved(pims_band(-20), 0.01, 50.0));
  EXPECT_TRUE(band_resolved(pims_band(-19), 0.01, 50.0));
  EXPECT_FALSE(band_resolved(pims_band(17), 0.01, 50.0));
  // a stricter rule: bands at least 4 bins wide (lower edge >= 15.45 bins = 0.1545 Hz): from n = -7 (0.1995 Hz)
  const BandRms b4 = third_octave_band_rms(p, lower_edge_bins_for_width(4.0));
  EXPECT_EQ(b4.bands.front().index, -7);
  EXPECT_NEAR((b4.bands.front().upper - b4.bands.front().lower) / p.df, 4.6, 0.05);
}

// A tone on bin k0 under the periodic Hann window puts exactly 2/3 of its power in
// bin k0 and 1/6 in each of k0 +- 1.  In a band only 2.3 bins wide (0.1 Hz band,
// df = 0.01 Hz) the partial-bin rule then captures 2/3 + (o_lo + o_hi)/6, with
// o_lo, o_hi the fractions of bins k0 -+ 1 inside the band.
TEST(BandRms, NarrowBandCapturesTheAnalyticHannFraction) {
  const double fs = 20.0, amp = 1.0, df = 0.01;
  const Psd p = welch_psd(sine(6000, fs, amp, 0.1), fs, {2000, 0.5});  // 100 s segments
  const BandRms b = third_octave_band_rms(p);
  const int i = band_of(b, -10);
  ASSERT_GE(i, 0);
  const Band band = pims_band(-10);
  const double o_lo = (0.095 - band.lower) / df, o_hi = (band.upper - 0.105) / df;
  const double frac = 2.0 / 3.0 + (o_lo + o_hi) / 6.0;  // 0.88461
  std::printf("[ narrow ] 0.1 Hz band: captured power fraction %.6f, analytic %.6f\n",
              b.magnitude[i] * b.magnitude[i] / 0.5, frac);
  EXPECT_NEAR(b.magnitude[i] * b.magnitude[i] / 0.5, frac, 1e-9);
  double total = 0;  // the rest is in the neighbouring bands, not lost
  for (int j = 0; j < b.magnitude.size(); ++j) total += b.magnitude[j] * b.magnitude[j];
  EXPECT_NEAR(total / 0.5, 1.0, 1e-9);
}

TEST(Requirement, CurvesAtKnownFrequencies) {
  EXPECT_DOUBLE_EQ(requirement_ug("iss", 0.05), 1.8);
  EXPECT_DOUBLE_EQ(requirement_ug("iss", 1.0), 18.0);
  EXPECT_DOUBLE_EQ(requirement_ug("iss", 10.0), 180.0);
  EXPECT_DOUBLE_EQ(requirement_ug("iss", 200.0), 1800.0);
  EXPECT_DOUBLE_EQ(requirement_ug("iss", 0.01), 1.8);
  EXPECT_NEAR(requirement_ug("iss", pims_band(-10).center), 1.8, 1e-12);  // continuous at 0.1 Hz
  EXPECT_NEAR(requirement_ug("iss", pims_band(20).center), 1800.0, 1e-9);  // and at 100 Hz
  EXPECT_DOUBLE_EQ(requirement_ug("thesis", 0.05), 1.0);
  EXPECT_DOUBLE_EQ(requirement_ug("thesis", 1.0), 10.0);
  EXPECT_DOUBLE_EQ(requirement_ug("thesis", 10.0), 100.0);
  EXPECT_DOUBLE_EQ(requirement_ug("thesis", 200.0), 1000.0);
  EXPECT_TRUE(std::isnan(requirement_ug("iss", 400.0)));
  EXPECT_THROW(requirement_ug("pims", 1.0), std::invalid_argument);
}

TEST(Mean, ConstantOffsetIsReportedExactly) {
  const double c = 3.0 * 9.80665e-6;  // 3 ug in m/s^2
  Eigen::MatrixXd x = Eigen::MatrixXd::Constant(12345, 3, c);
  x.col(1).setConstant(-0.1);
  const Eigen::VectorXd m = column_means(x);
  EXPECT_EQ(m[0], c);
  EXPECT_EQ(m[1], -0.1);
  // a constant has no vibratory content
  const BandRms b = third_octave_band_rms(welch_psd(x, 100.0, {0, 0.5}));
  EXPECT_EQ(b.magnitude.maxCoeff(), 0.0);  // segment means are exact for constants
  // offset plus a sine over whole periods: the mean is the offset
  Eigen::MatrixXd y = sine(10000, 100.0, 5e-5, 1.0);
  y.array() += c;
  EXPECT_NEAR(column_means(y)[0], c, 1e-18);
}
