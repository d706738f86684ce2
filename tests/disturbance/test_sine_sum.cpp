// The tabulated sum of sines (disturbance/sine_sum.hpp) against its direct
// line-by-line sum, its kinematic consistency, its determinism and bounded
// cache; the station motion's and the harmonics force's use of it; the
// measured CSV record's O(1) cell lookup and its exact integrals.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/disturbance/sine_sum.hpp"
#include "arisim/disturbance/station_motion.hpp"
#include "table_errors.hpp"

using namespace arisim;

namespace {
constexpr double kTwoPi = 6.283185307179586;

// n lines, frequencies log-uniform over [f_lo, f_hi] (both ends included), signed weights.
std::vector<SineSum::Line> random_lines(int n, double f_lo, double f_hi, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<SineSum::Line> lines;
  for (int k = 0; k < n; ++k) {
    const double f = n == 1 ? f_hi : (k == 0 ? f_lo : k == 1 ? f_hi : f_lo * std::pow(f_hi / f_lo, u(gen)));
    lines.push_back({u(gen) < 0.5 ? -0.6 : 0.8, 1e-6 * (0.1 + u(gen)), kTwoPi * f, kTwoPi * u(gen)});
  }
  return lines;
}

using Errors = TableErrors;

Errors compare(const SineSum& s, double t0, double t1, int samples, unsigned seed = 42) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> when(t0, t1);
  std::vector<double> times(static_cast<size_t>(samples));
  for (double& t : times) t = when(gen);
  std::sort(times.begin(), times.end());  // as an integrator asks (any order gives the same bits: below)
  Errors e;
  for (double t : times) {
    const ScalarKinematics d = s.direct_sum(t), q = s.at(t);
    e.add(d, q);
  }
  return e;
}

void expect_equal_to_direct_sum(int n, double f_lo, double f_hi, double t0, double t1, const char* label) {
  const SineSum s(random_lines(n, f_lo, f_hi, 7 + n), SineSum::Mode::Table);
  ASSERT_TRUE(s.tabulated());
  const Errors e = compare(s, t0, t1, 4000);
  std::printf("%s: %d lines %g-%g Hz over [%g, %g] s; |table - direct| / peak: x %.2e, v %.2e, a %.2e\n", label, n,
              f_lo, f_hi, t0, t1, e.x / e.x0, e.v / e.v0, e.a / e.a0);
  EXPECT_LT(e.x / e.x0, 1e-9) << label;
  EXPECT_LT(e.v / e.v0, 1e-9) << label;
  EXPECT_LT(e.a / e.a0, 1e-9) << label;
}
}  // namespace

// Up to 1 kHz (an output rate above 2 kHz resolves it) and down to 1 mHz,
// before t = 0 and after, and near the end of an hour-long run.
TEST(SineSum, EqualsTheDirectSumOfItsSines) {
  for (int n : {1, 10, 100, 1000}) expect_equal_to_direct_sum(n, 1e-3, 1e3, -5.0, 100.0, "wide band");
  expect_equal_to_direct_sum(300, 0.01, 30.0, 3500.0, 3600.0, "hour-long run");
  expect_equal_to_direct_sum(50, 9.5, 10.0, 0.0, 50.0, "narrow band");
}

// Inside a cell v and a are the derivatives of x: central differences converge
// to them at O(dt^2); across cells the polynomials agree to their truncation.
TEST(SineSum, VelocityAndAccelerationAreDerivativesOfPosition) {
  const SineSum s(random_lines(40, 0.1, 10.0, 3), SineSum::Mode::Table);
  const double dt = 1e-4;  // (w dt)^2 / 6 at 10 Hz: 6.6e-6
  const DerivativeErrors d = derivative_errors(s, {0.013, 0.37, 17.0, 101.25, 777.7}, dt);
  EXPECT_LT(d.v, 1e-5);
  EXPECT_LT(d.a, 1e-5);
  // at a cell boundary: just before and just after
  double jump = 0, peak = 0;
  const double h = s.cell_width();
  for (int k = 1; k < 200; ++k) {
    const double n = 37.0 * k;  // the boundary between cells n - 1 and n: the first t with floor(t / h) = n
    double tb = n * h;
    while (std::floor(tb / h) < n) tb = std::nextafter(tb, 1e300);
    while (std::floor(std::nextafter(tb, 0.0) / h) >= n) tb = std::nextafter(tb, 0.0);
    const ScalarKinematics lo = s.at(std::nextafter(tb, 0.0)), hi = s.at(tb);
    jump = std::max(jump, std::abs(hi.a - lo.a));
    peak = std::max(peak, std::abs(hi.a));
  }
  std::printf("largest jump of a at a cell boundary: %.2e of its peak\n", jump / peak);
  EXPECT_LT(jump / peak, 1e-11);
}

// A value depends on t alone: any order of calls, evictions and recomputed
// blocks included, gives the same bits, and so does another object; the cache
// stays at kCachedBlocks blocks however long the run.
TEST(SineSum, SameInputSameBitsInAnyOrderWithABoundedCache) {
  const auto lines = random_lines(200, 0.05, 20.0, 11);
  const SineSum a(lines), b(lines);
  ASSERT_TRUE(a.tabulated());
  const double block = SineSum::kCellsPerBlock * a.cell_width();
  std::vector<double> times;
  for (int i = 0; i < 400; ++i) times.push_back(0.013 + i * 0.61 * block);  // 245 blocks
  std::vector<ScalarKinematics> forward;
  for (double t : times) forward.push_back(a.at(t));
  const int distinct = static_cast<int>(std::floor(times.back() / a.cell_width()) / SineSum::kCellsPerBlock) + 1;
  EXPECT_EQ(a.blocks_computed(), distinct);  // a forward walk computes each block once
  std::mt19937 gen(5);
  std::vector<size_t> order(times.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), gen);
  for (size_t i : order) {
    const ScalarKinematics p = a.at(times[i]), q = b.at(times[i]);
    EXPECT_EQ(p.x, forward[i].x);
    EXPECT_EQ(p.v, forward[i].v);
    EXPECT_EQ(p.a, forward[i].a);
    EXPECT_EQ(q.a, forward[i].a);
  }
  EXPECT_GT(a.blocks_computed(), 2 * distinct);  // the shuffled calls recomputed evicted blocks
}

// Below kTableFrom lines the automatic mode is the direct sum itself.
TEST(SineSum, FewLinesAreSummedDirectly) {
  const auto lines = random_lines(static_cast<int>(SineSum::kTableFrom) - 1, 0.1, 5.0, 2);
  const SineSum s(lines);
  EXPECT_FALSE(s.tabulated());
  for (double t : {0.0, 0.7, 123.4}) EXPECT_EQ(s.at(t).a, s.direct_sum(t).a);
  EXPECT_TRUE(SineSum(random_lines(static_cast<int>(SineSum::kTableFrom), 0.1, 5.0, 2)).tabulated());
}

// The station motion: many sines on every axis (one oblique), both kinds, two
// envelopes, against the per-sine formulas of station_motion.hpp.
TEST(SineSum, StationMotionEqualsTheSumOfItsSines) {
  StationMotionSpec spec;
  std::mt19937 gen(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 60; ++k) {
    SineSpec s;
    s.kind = k % 3 == 0 ? MotionKind::Rotation : MotionKind::Translation;
    s.axis = k % 7 == 0 ? Vec3(1, 2, 2) : Vec3::Unit(k % 3);
    s.amplitude = 1e-6 * (0.2 + u(gen));
    s.frequency = 0.02 * std::pow(1000.0, u(gen));
    s.phase = kTwoPi * u(gen);
    if (k % 4 == 0) {
      s.start = 2.0;
      s.ramp = 5.0;
    }
    spec.sines.push_back(s);
  }
  const StationMotion m(spec);
  auto reference = [&](double t, bool rotation) {
    Kinematics3 k;
    for (const SineSpec& s : spec.sines) {
      if ((s.kind == MotionKind::Rotation) != rotation) continue;
      const Vec3 axis = s.axis.normalized();
      const double w = kTwoPi * s.frequency, arg = w * t + s.phase;
      const double a = s.amplitude * std::sin(arg), v = -s.amplitude / w * std::cos(arg), x = -a / (w * w);
      const Envelope env{s.start, s.ramp};
      const double e = env.value(t), e1 = env.rate(t), e2 = env.curvature(t);
      k.a += axis * (e2 * x + 2 * e1 * v + e * a);
      k.v += axis * (e1 * x + e * v);
      k.x += axis * (e * x);
    }
    return k;
  };
  double err[3] = {0, 0, 0}, peak[3] = {0, 0, 0};
  for (int i = 0; i < 3000; ++i) {
    const double t = 0.01 * i + 0.003;
    for (bool rotation : {false, true}) {
      const Kinematics3 got = rotation ? m.rotation(t) : m.translation(t), want = reference(t, rotation);
      const Vec3 d[3] = {got.x - want.x, got.v - want.v, got.a - want.a}, w[3] = {want.x, want.v, want.a};
      for (int q = 0; q < 3; ++q) {
        err[q] = std::max(err[q], d[q].cwiseAbs().maxCoeff());
        peak[q] = std::max(peak[q], w[q].cwiseAbs().maxCoeff());
      }
    }
  }
  std::printf("station motion, 60 sines: |table - direct| / peak: x %.2e, v %.2e, a %.2e\n", err[0] / peak[0],
              err[1] / peak[1], err[2] / peak[2]);
  for (int q = 0; q < 3; ++q) EXPECT_LT(err[q] / peak[q], 1e-9);
}

// A few sines, always on: the very same bits as the per-sine sum (what runs
// with a handful of sines computed before the table existed).
TEST(SineSum, StationMotionWithFewSinesIsUnchanged) {
  StationMotionSpec spec;
  for (int k = 0; k < 3; ++k) {
    SineSpec s;
    s.axis = Vec3::Unit(k == 2 ? 0 : k);
    s.amplitude = 1e-6 * (k + 1);
    s.frequency = 0.1 * (k + 1);
    s.phase = 0.3 * k;
    spec.sines.push_back(s);
  }
  const StationMotion m(spec);
  for (double t : {0.0, 1.3, 77.7}) {
    Kinematics3 k;
    for (const SineSpec& s : spec.sines) {
      const double w = kTwoPi * s.frequency, arg = w * t + s.phase;
      k.a += s.axis * (s.amplitude * std::sin(arg));
      k.v += s.axis * (-s.amplitude / w * std::cos(arg));
      k.x += s.axis * (-s.amplitude / (w * w) * std::sin(arg));
    }
    const Kinematics3 got = m.translation(t);
    EXPECT_EQ(got.a, k.a);
    EXPECT_EQ(got.v, k.v);
    EXPECT_EQ(got.x, k.x);
  }
}

// A harmonics force: bit for bit point_force_magnitude with few harmonics,
// within 1e-9 of the peak from the table with many (an exercise-like 1.2 Hz
// fundamental, 200 harmonics: up to 240 Hz).
TEST(SineSum, HarmonicsForceEqualsItsSumOfHarmonics) {
  PointForceSpec f;
  f.shape = ForceShape::Harmonics;
  f.frequency = 1.2;
  f.ramp = 3.0;
  for (int k = 0; k < 3; ++k) f.harmonics.push_back({10.0 / (k + 1), 0.5 * k});
  const PointForceMagnitude few(f);
  for (double t : {0.0, 0.4, 2.9, 3.1, 100.0}) EXPECT_EQ(few.at(t), point_force_magnitude(f, t));
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  f.harmonics.clear();
  for (int k = 0; k < 200; ++k) f.harmonics.push_back({10.0 * u(gen) / (k + 1), kTwoPi * u(gen)});
  const PointForceMagnitude many(f);
  double err = 0, peak = 0;
  for (int i = 0; i < 5000; ++i) {
    const double t = 0.0173 * i;
    err = std::max(err, std::abs(many.at(t) - point_force_magnitude(f, t)));
    peak = std::max(peak, std::abs(point_force_magnitude(f, t)));
  }
  std::printf("harmonics force, 200 harmonics: |table - direct| / peak %.2e\n", err / peak);
  EXPECT_LT(err / peak, 1e-9);
}

namespace {
// A record of a(t) = c t (every axis its own c), linear between any samples:
// the exact integrals from rest at t = 0 are v = c t^2 / 2 and x = c t^3 / 6.
StationMotionSpec ramp_record(int n, double dt, double jitter) {
  StationMotionSpec spec;
  CsvSeriesSpec csv;
  std::mt19937 gen(4);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int i = 0; i < n; ++i) {
    const double t = i == 0 ? 0.0 : (i + u(gen)) * dt;
    csv.t.push_back(t);
    csv.a.push_back(Vec3(1e-6, -2e-6, 3e-6) * t);
  }
  spec.csv = csv;
  return spec;
}
}  // namespace

// The CSV record: exact for an acceleration linear in t on a uniform and on a
// jittered grid, and the same bits whatever the order of the calls (the cell
// found by index arithmetic, by the walk from the last cell or by bisection).
TEST(CsvRecord, IntegralsAreExactAndTheLookupIsOrderIndependent) {
  for (double jitter : {0.0, 0.3}) {
    const StationMotionSpec spec = ramp_record(100001, 1e-3, jitter);
    const StationMotion seq(spec), rnd(spec);
    const double t_end = spec.csv->t.back();
    std::vector<double> times;
    std::mt19937 gen(8);
    std::uniform_real_distribution<double> when(0.0, t_end);
    for (int i = 0; i < 20000; ++i) times.push_back(when(gen));
    std::vector<double> sorted = times;
    std::sort(sorted.begin(), sorted.end());
    double worst = 0;
    const Vec3 c(1e-6, -2e-6, 3e-6);
    for (double t : sorted) {
      const Kinematics3 k = seq.translation(t);
      worst = std::max({worst, (k.a - c * t).norm() / (c.norm() * t_end),
                        (k.v - c * t * t / 2).norm() / (c.norm() * t_end * t_end / 2),
                        (k.x - c * t * t * t / 6).norm() / (c.norm() * t_end * t_end * t_end / 6)});
    }
    std::printf("CSV record, jitter %.1f: worst |record - exact| / peak %.2e\n", jitter, worst);
    EXPECT_LT(worst, 1e-12);
    for (double t : times) {
      const Kinematics3 p = rnd.translation(t), q = seq.translation(t);
      EXPECT_EQ(p.x, q.x);
      EXPECT_EQ(p.v, q.v);
      EXPECT_EQ(p.a, q.a);
    }
  }
}
