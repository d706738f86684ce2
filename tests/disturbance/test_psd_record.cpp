// The tabulated PSD record (disturbance/psd_record.hpp) against its direct
// sine-by-sine sum, its kinematic consistency, and its determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "arisim/disturbance/psd_record.hpp"
#include "arisim/disturbance/station_motion.hpp"
#include "table_errors.hpp"

using namespace arisim;

namespace {
RandomSpec flat_band(int components, unsigned seed) {  // the shipped RME input: 1 ug^2/Hz, 0.02-2 Hz
  RandomSpec r;
  r.psd_frequency = {0.02, 2.0};
  r.psd_value = {kMicroG * kMicroG, kMicroG * kMicroG};
  r.f_min = 0.02;
  r.f_max = 2.0;
  r.components = components;
  r.seed = seed;
  return r;
}

RandomSpec sloped_band() {  // a wide band with a PSD that falls 40 dB, odd N
  RandomSpec r;
  r.psd_frequency = {0.01, 1.0, 30.0};
  r.psd_value = {1e-8, 1e-9, 1e-12};
  r.f_min = 0.01;
  r.f_max = 30.0;
  r.components = 1201;
  r.seed = 3;
  return r;
}

using Errors = TableErrors;

Errors compare(const PsdRecord& p, double t_end, int samples) {
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> when(0.0, t_end);
  Errors e;
  for (int i = 0; i < samples; ++i) {
    const double t = when(gen);
    const ScalarKinematics d = p.direct_sum(t), q = p.at(t);
    e.add(d, q);
  }
  return e;
}

void expect_equal_to_direct_sum(const RandomSpec& r, double t_end, const char* label) {
  const PsdRecord p(r);
  const Errors e = compare(p, t_end, 20000);
  std::printf("%s: %d sines, %d grid points; |table - direct| / peak: x %.2e, v %.2e, a %.2e\n", label,
              p.components(), p.grid_points(), e.x / e.x0, e.v / e.v0, e.a / e.a0);
  EXPECT_LT(e.x / e.x0, 1e-9) << label;
  EXPECT_LT(e.v / e.v0, 1e-9) << label;
  EXPECT_LT(e.a / e.a0, 1e-9) << label;
}
}  // namespace

TEST(PsdRecord, EqualsTheDirectSumOfItsSines) {
  expect_equal_to_direct_sum(flat_band(400, 11), 3600.0, "flat 0.02-2 Hz");
  expect_equal_to_direct_sum(flat_band(1, 11), 1000.0, "one sine");
  expect_equal_to_direct_sum(sloped_band(), 3600.0, "sloped 0.01-30 Hz");
  expect_equal_to_direct_sum(sloped_band(), 40.0, "sloped 0.01-30 Hz, first 40 s");
}

// v and a are the derivatives of x (one C^3 interpolant times the exact carrier):
// central differences of the table converge to them at O(h^2).
TEST(PsdRecord, VelocityAndAccelerationAreDerivativesOfPosition) {
  const PsdRecord p(flat_band(400, 5));
  // (w h)^2 / 6 at 2 Hz and h = 1 ms is 2.6e-5
  const DerivativeErrors d = derivative_errors(p, {0.3, 17.0, 101.25, 777.7, 2500.0}, 1e-3);
  EXPECT_LT(d.v, 3e-5);
  EXPECT_LT(d.a, 3e-5);
}

// The same seed gives the same record bit for bit; another seed another record.
TEST(PsdRecord, SameSeedSameRecord) {
  const PsdRecord a(flat_band(400, 11)), b(flat_band(400, 11)), c(flat_band(400, 12));
  for (double t : {0.0, 1.5, 333.3, 1e4}) {
    EXPECT_EQ(a.at(t).a, b.at(t).a);
    EXPECT_EQ(a.at(t).x, b.at(t).x);
    EXPECT_NE(a.at(t).a, c.at(t).a);
  }
}

// The record's mean square is the PSD's integral: N A^2 / 2 = S (f_max - f_min).
TEST(PsdRecord, MeanSquareIsTheIntegralOfThePsd) {
  const RandomSpec r = flat_band(400, 7);
  const PsdRecord p(r);
  // one period of the record holds every sine an integer number of times... almost:
  // average over many periods instead
  double ms = 0;
  const int n = 200000;
  const double t_end = 20 * p.period();
  for (int i = 0; i < n; ++i) {
    const double a = p.at((i + 0.5) * t_end / n).a;
    ms += a * a / n;
  }
  const double expected = r.psd_value[0] * (r.f_max - r.f_min);
  EXPECT_NEAR(ms / expected, 1.0, 0.01);
}

// The station motion sums the records on their axes.
TEST(PsdRecord, StationMotionUsesTheRecordOnItsAxis) {
  StationMotionSpec spec;
  RandomSpec r = flat_band(400, 11);
  r.axis = Vec3(0, 3, 4);  // normalised to (0, 0.6, 0.8)
  spec.random.push_back(r);
  const StationMotion m(spec);
  const PsdRecord p(r);
  const Kinematics3 k = m.translation(12.5);
  EXPECT_EQ(k.a.x(), 0.0);
  EXPECT_DOUBLE_EQ(k.a.y(), 0.6 * p.at(12.5).a);
  EXPECT_DOUBLE_EQ(k.a.z(), 0.8 * p.at(12.5).a);
  EXPECT_EQ(m.rotation(12.5).a.norm(), 0.0);
}
