// Each orbital term alone against its analytic value for a known state.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arisim/orbit/reference_orbit.hpp"
#include "arisim/orbit/terms.hpp"

using namespace arisim;

namespace {
FrameState circular_frame(double r = 6778137.0) {
  OrbitSpec o;
  o.semi_major_axis = r;
  ReferenceOrbit orb(o, Vec3::Zero(), 10.0);
  return orb.at(0.0);
}
}  // namespace

TEST(Terms, TidalMatchesLongDoubleDifference) {
  const FrameState fs = circular_frame();
  const Vec3 p(3.0, -1.5, 12.0);
  const Vec3 f = tidal_force(2.0, p, fs);
  // reference: g(R0+p) - g(R0) in long double (80-bit, 64-bit mantissa)
  long double R[3] = {0, 0, -fs.r}, r[3];
  for (int i = 0; i < 3; ++i) r[i] = R[i] + p[i];
  auto g = [&](const long double* x, int i) {
    long double n = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    return -(long double)fs.mu * x[i] / (n * n * n);
  };
  for (int i = 0; i < 3; ++i) {
    const long double ref = 2.0L * (g(r, i) - g(R, i));
    EXPECT_NEAR(f[i], (double)ref, 1e-9 * std::abs((double)ref) + 1e-18) << i;
  }
  // and its linear (Hill) limit: n^2 (-x, -y, 2z) per unit mass, to O(p/R)
  const double n2 = fs.mu / std::pow(fs.r, 3);
  EXPECT_NEAR(f.x() / 2.0, -n2 * p.x(), 1e-5 * n2 * p.norm());
  EXPECT_NEAR(f.z() / 2.0, 2.0 * n2 * p.z(), 1e-5 * n2 * p.norm());
}

TEST(Terms, RotatingFrameTerms) {
  FrameState fs = circular_frame();
  fs.omega = Vec3(1e-4, -1.1e-3, 2e-4);
  fs.omega_dot = Vec3(3e-9, -1e-9, 2e-9);
  const Vec3 p(1.0, 2.0, 3.0), v(1e-3, -2e-3, 5e-4);
  const double m = 4.0;
  // hand values: w x (w x p) = w (w.p) - |w|^2 p
  const Vec3 wwp = fs.omega * fs.omega.dot(p) - fs.omega.squaredNorm() * p;
  EXPECT_LT((centripetal_force(m, p, fs) + m * wwp).norm(), 1e-20);
  const Vec3 wxv(fs.omega.y() * v.z() - fs.omega.z() * v.y(), fs.omega.z() * v.x() - fs.omega.x() * v.z(),
                 fs.omega.x() * v.y() - fs.omega.y() * v.x());
  EXPECT_LT((coriolis_force(m, v, fs) + 2.0 * m * wxv).norm(), 1e-20);
  EXPECT_LT((tangential_force(m, p, fs) + m * fs.omega_dot.cross(p)).norm(), 1e-24);
  fs.a_ext = Vec3(1e-6, 0, -2e-7);
  EXPECT_LT((frame_acceleration_force(m, fs) + m * fs.a_ext).norm(), 1e-22);
}

TEST(Terms, GravityGradientTorqueOfTiltedBody) {
  // A body pitched by theta about y (orbit normal), principal moments Ix, Iy, Iz:
  // tau_y = -(3/2) n^2 (Ix - Iz) sin(2 theta) (restoring for Ix > Iz) -- sign in our axes
  const FrameState fs = circular_frame();
  const double n2 = fs.mu / std::pow(fs.r, 3);
  const double Ix = 300, Iy = 250, Iz = 100, th = 0.05;
  const Mat3 Rb = Eigen::AngleAxisd(th, Vec3::UnitY()).toRotationMatrix();
  const Mat3 I = Rb * Vec3(Ix, Iy, Iz).asDiagonal() * Rb.transpose();
  const Vec3 tau = gravity_gradient_torque(I, Vec3::Zero(), fs);
  EXPECT_NEAR(tau.y(), -1.5 * n2 * (Ix - Iz) * std::sin(2 * th), 1e-12 * n2 * Ix);
  EXPECT_NEAR(tau.x(), 0.0, 1e-15);
  EXPECT_NEAR(tau.z(), 0.0, 1e-15);
}

TEST(Terms, GravityGradientForceIsGradientOfPotential) {
  const FrameState fs = circular_frame();
  const Mat3 I = (Mat3() << 300, 5, -2, 5, 250, 7, -2, 7, 100).finished();
  auto V2 = [&](const Vec3& p) {
    const Vec3 R = fs.R0 + p;
    const double n = R.norm();
    const Vec3 u = R / n;
    return -fs.mu / (2 * n * n * n) * (I.trace() - 3 * u.dot(I * u));
  };
  const Vec3 p(1, 2, 3);
  const Vec3 F = gravity_gradient_force(I, p, fs);
  for (int i = 0; i < 3; ++i) {
    Vec3 h = Vec3::Zero();
    h[i] = 50.0;  // potential varies on the scale of R: a large step keeps the difference accurate
    const double dV = (V2(p + h) - V2(p - h)) / 100.0;
    EXPECT_NEAR(F[i], -dV, 1e-6 * F.norm()) << i;
  }
}

TEST(Terms, RotationalCouplingHandValue) {
  FrameState fs = circular_frame();
  fs.omega = Vec3(0, -1.1e-3, 0);
  fs.omega_dot = Vec3(0, 2e-9, 0);
  const Mat3 I = Vec3(300, 250, 100).asDiagonal();
  const Vec3 w(1e-3, 0, 0);
  // w_L = (0,-n,0), W = w_L + w:  -I w_L' - I(w_L x w) - w_L x Iw - w x I w_L - w_L x I w_L
  const double n = 1.1e-3;
  // I w_L' = (0, 250*2e-9, 0); w_L x w = (0,-n,0)x(1e-3,0,0) = (0,0, n*1e-3); I(.) = (0,0,100 n 1e-3)
  // w_L x Iw = (0,-n,0)x(0.3,0,0) = (0,0,0.3 n); w x I w_L = (1e-3,0,0)x(0,-250n,0) = (0,0,-0.25 n)
  // w_L x I w_L = 0 (principal axis)
  const Vec3 expect(0, -250 * 2e-9, -(100 * n * 1e-3) - 0.3 * n + 0.25 * n);
  EXPECT_LT((rotational_coupling_torque(I, w, fs) - expect).norm(), 1e-18);
}

TEST(ReferenceOrbit, KeplerRatesAndTangentialZeroWhenCircular) {
  OrbitSpec o;
  o.semi_major_axis = 6778137.0;
  ReferenceOrbit circ(o, Vec3::Zero(), 10.0);
  const FrameState fs = circ.at(1234.5);
  const double n = std::sqrt(o.mu / std::pow(o.semi_major_axis, 3));
  EXPECT_NEAR(fs.omega.y(), -n, 1e-15);
  EXPECT_EQ(fs.omega_dot.norm(), 0.0);
  EXPECT_EQ(tangential_force(1.0, Vec3(1, 2, 3), fs).norm(), 0.0);
  // eccentric: h = r^2 fdot conserved, and fddot = -2 rdot fdot / r
  o.eccentricity = 0.01;
  ReferenceOrbit ecc(o, Vec3::Zero(), 10.0);
  const FrameState a = ecc.at(100.0), b = ecc.at(2000.0);
  EXPECT_NEAR(a.r * a.r * a.omega.y(), b.r * b.r * b.omega.y(), 1e-9 * std::abs(a.r * a.r * a.omega.y()));
  const double dt = 1e-2;
  const FrameState c1 = ecc.at(700.0 - dt), c2 = ecc.at(700.0 + dt), c = ecc.at(700.0);
  EXPECT_NEAR(c.omega_dot.y(), (c2.omega.y() - c1.omega.y()) / (2 * dt), 1e-8 * std::abs(c.omega_dot.y()));
}

TEST(ReferenceOrbit, NumericWithoutForceEqualsKepler) {
  OrbitSpec o;
  o.semi_major_axis = 6778137.0;
  o.eccentricity = 0.001;
  ReferenceOrbit k(o, Vec3::Zero(), 6000.0);
  ReferenceOrbit nu(o, Vec3(1e-30, 0, 0), 6000.0);  // numeric path, negligible force
  ASSERT_FALSE(nu.keplerian());
  for (double t : {0.0, 1000.3, 5400.0}) {
    EXPECT_NEAR(k.at(t).r, nu.at(t).r, 1e-6) << t;
    EXPECT_NEAR(k.at(t).omega.y(), nu.at(t).omega.y(), 1e-14) << t;
    EXPECT_NEAR(k.at(t).omega_dot.y(), nu.at(t).omega_dot.y(), 1e-14) << t;
  }
}

// The numeric orbit is propagated in blocks on demand: a query far ahead, then
// back, then far ahead again gives the same values as a sequential walk (an
// evicted block is recomputed from its stored start), memory stays within the
// fixed cache over 100 orbits, and the orbit still agrees with Kepler there.
TEST(ReferenceOrbit, NumericBlocksAreBoundedAndOrderIndependent) {
  OrbitSpec o;
  o.semi_major_axis = 6778137.0;
  o.eccentricity = 0.001;
  const double T = 2 * M_PI * std::sqrt(o.semi_major_axis * o.semi_major_axis * o.semi_major_axis / o.mu);
  ReferenceOrbit k(o, Vec3::Zero(), 0.0);
  ReferenceOrbit walk(o, Vec3(1e-30, 0, 0), 0.0);
  ReferenceOrbit jump(o, Vec3(1e-30, 0, 0), 0.0);
  std::vector<double> times;
  for (double t = 0; t < 100 * T; t += 97.3) times.push_back(t);
  std::vector<double> r_walk;
  for (double t : times) r_walk.push_back(walk.at(t).r);
  EXPECT_LE(walk.cached_samples(), ReferenceOrbit::kCachedBlocks * (ReferenceOrbit::kBlock + 1));
  // Jumps: last, first, middle, ... (every block evicted and recomputed many times).
  for (size_t i = 0; i < times.size(); ++i) {
    const size_t idx = (i % 2 == 0) ? times.size() - 1 - i / 2 : i / 2;
    EXPECT_EQ(jump.at(times[idx]).r, r_walk[idx]) << times[idx];
  }
  EXPECT_LE(jump.cached_samples(), ReferenceOrbit::kCachedBlocks * (ReferenceOrbit::kBlock + 1));
  // 100 orbits: RK4 at 0.25 s against Kepler's equation.
  for (double t : {50 * T + 11.0, 100 * T - 3.0}) {
    EXPECT_NEAR(k.at(t).r, walk.at(t).r, 1e-5) << t;
    EXPECT_NEAR(k.at(t).omega.y(), walk.at(t).omega.y(), 1e-13) << t;
  }
}
