// The linearised orbital terms the thesis drops (ThesisTerms), against
// Hill/Clohessy-Wiltshire and the classical gravity-gradient attitude equations,
// and the Coriolis study of Sec. 8.4 on the passive baseline rack.
#include "arisim/elements/stiffness.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/modes.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "common/fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>

using namespace arisim;
using namespace arisim::linear;
using namespace arisim::test;

namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kA = 100.0, kB = 120.0, kC = 80.0;  // Ixx, Iyy, Izz (Lagrange-stable: B > A > C)

double orbit_rate(const Scenario& s) {
  return std::sqrt(s.orbit.mu / std::pow(s.orbit.semi_major_axis, 3));
}

// A rack with principal axes along LVLH x, y, z (inertia diag(A, B, C) in LVLH)
// on an isotropic spring at its CM: K = blkdiag(k I, kt I), no damping.  The
// rack frame is rotated by `station_att` (L->S) and `rack_att` (S->R); the
// inertia is given in those rack axes, so the physical system is the same.
Scenario spring_rack(double k, double kt, const Vec3& station_att, const Vec3& rack_att) {
  Scenario s;
  s.orbit = baseline_orbit();
  s.station.attitude = station_att;
  RackSpec r;
  r.name = "rack";
  r.mass = 800.0;
  r.attitude = rack_att;
  const Mat3 R = body123(station_att) * body123(rack_att);
  r.inertia = R.transpose() * Vec3(kA, kB, kC).asDiagonal() * R;
  s.racks.push_back(r);
  UmbilicalSpec u;
  u.rack = "rack";
  u.stiffness.setZero();
  u.stiffness.block<3, 3>(0, 0) = k * Mat3::Identity();
  u.stiffness.block<3, 3>(3, 3) = kt * Mat3::Identity();
  s.umbilicals.push_back(u);
  return s;
}

std::vector<double> quad_roots_S(double a, double b, double c) {  // a S^2 + b S + c = 0, real roots
  const double d = std::sqrt(b * b - 4 * a * c);
  return {(-b - d) / (2 * a), (-b + d) / (2 * a)};
}

// Analytic frequencies [Hz] of the spring rack with every orbital term on.
//  cross-track:  s^2 + w0^2 + n^2 = 0
//  in-plane:     (s^2 + w0^2)(s^2 + w0^2 - 3 n^2) + 4 n^2 s^2 = 0          (CW + spring)
//  pitch:        B s^2 + 3 n^2 (A - C) + kt = 0
//  roll/yaw:     (A s^2 + 4 n^2 (B - C) + kt)(C s^2 + n^2 (B - A) + kt)
//                + n^2 (B - A - C)^2 s^2 = 0
std::vector<double> analytic_hz(double n, double m, double k, double kt) {
  const double w02 = k / m, n2 = n * n;
  std::vector<double> S = {-(w02 + n2)};
  for (double r : quad_roots_S(1.0, 2 * w02 + n2, w02 * (w02 - 3 * n2))) S.push_back(r);
  S.push_back(-(3 * n2 * (kA - kC) + kt) / kB);
  const double k1 = 4 * n2 * (kB - kC) + kt, k3 = n2 * (kB - kA) + kt;
  for (double r : quad_roots_S(kA * kC, kA * k3 + kC * k1 + n2 * std::pow(kB - kA - kC, 2), k1 * k3))
    S.push_back(r);
  std::vector<double> f;
  for (double s2 : S) f.push_back(std::sqrt(-s2) / kTwoPi);
  std::sort(f.begin(), f.end());
  return f;
}

ThesisOptions all_terms() {
  ThesisOptions o;
  o.terms.coriolis = o.terms.centripetal_perturbed = o.terms.gravity_gradient = true;
  o.terms.gravity_gradient_torque = o.terms.rotational_coupling = true;
  return o;
}

}  // namespace

// Every term on, spring rack: the six frequencies equal Hill/CW (translation)
// and the classical gravity-gradient libration with gyroscopic coupling
// (rotation), each shifted by the spring.  A wrong sign of the centripetal term
// (e.g. +m|W|^2 instead of m[W x]^2) moves the in-plane pair; a wrong factor in
// the GG torque or the gyroscopic terms moves the roll/yaw pair.
TEST(OrbitalTerms, HillAndLibrationFrequencies) {
  Scenario s = spring_rack(0, 0, Vec3::Zero(), Vec3::Zero());
  const double n = orbit_rate(s);
  const double m = s.racks[0].mass, k = 9 * n * n * m, kt = 3 * n * n * kB;
  s = spring_rack(k, kt, Vec3::Zero(), Vec3::Zero());
  const std::vector<double> expect = analytic_hz(n, m, k, kt);
  const ThesisModel tm = build_thesis_model(s, 0, all_terms());
  EXPECT_TRUE(tm.augmented);
  EXPECT_EQ(tm.ss.A.rows(), 24);
  const ModalResult r = modes(tm);
  std::printf("spring rack, all terms, n = %.6e rad/s:\n", n);
  for (int j = 0; j < 6; ++j) {
    std::printf("  mode %d  %.9e Hz  analytic %.9e Hz  zeta %.1e\n", j, r.damped_hz[j], expect[j],
                r.damping_ratio[j]);
    EXPECT_NEAR(r.damped_hz[j], expect[j], 1e-8 * expect[j]) << j;
    EXPECT_NEAR(r.damping_ratio[j], 0.0, 1e-8) << j;
  }
}

// The same physical rack with rotated station and rack frames: frequencies unchanged.
// (Checks that Omega, the nadir and the station attitude are all rotated with
// the same R_LR0 = R_LS R_SR, in the right direction.)
TEST(OrbitalTerms, AttitudeInvariance) {
  Scenario s = spring_rack(0, 0, Vec3::Zero(), Vec3::Zero());
  const double n = orbit_rate(s), m = s.racks[0].mass, k = 9 * n * n * m, kt = 3 * n * n * kB;
  const std::vector<double> expect = analytic_hz(n, m, k, kt);
  const ModalResult r =
      modes(build_thesis_model(spring_rack(k, kt, Vec3(0.3, -0.5, 0.9), Vec3(-0.7, 0.2, 1.3)), 0,
                               all_terms()));
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(r.damped_hz[j], expect[j], 1e-8 * expect[j]) << j;
}

// Each term alone, against the matrix stated in the header (nadir-pointing,
// diagonal inertia, Omega = (0, -n, 0), e = (0, 0, -1)).
TEST(OrbitalTerms, MatricesOneByOne) {
  const Scenario s = spring_rack(1.0, 1.0, Vec3::Zero(), Vec3::Zero());
  const double n = orbit_rate(s), n2 = n * n, m = s.racks[0].mass;
  auto build = [&](auto set) {
    ThesisOptions o;
    set(o.terms);
    return build_thesis_model(s, 0, o);
  };
  const double tol = 1e-15;
  {
    const ThesisModel t = build([](ThesisTerms& x) { x.coriolis = true; });
    Mat3 g = Mat3::Zero();
    g(0, 2) = -2 * m * n;  // x'' - 2 n z'
    g(2, 0) = 2 * m * n;   // z'' + 2 n x'
    EXPECT_LT((t.G.block<3, 3>(0, 0) - g).norm(), tol * m * n);
    EXPECT_TRUE(t.Kx.isZero(0));
  }
  {
    const ThesisModel t = build([](ThesisTerms& x) { x.centripetal_perturbed = true; });
    EXPECT_LT((t.Kx.block<3, 3>(0, 0) - Mat3(Vec3(-m * n2, 0, -m * n2).asDiagonal())).norm(), tol);
  }
  {
    const ThesisModel t = build([](ThesisTerms& x) { x.gravity_gradient = true; });
    EXPECT_LT((t.Kx.block<3, 3>(0, 0) - Mat3(Vec3(m * n2, m * n2, -2 * m * n2).asDiagonal())).norm(),
              tol);
  }
  {
    const ThesisModel t = build([](ThesisTerms& x) { x.gravity_gradient_torque = true; });
    const Mat3 e = Vec3(3 * n2 * (kB - kC), 3 * n2 * (kA - kC), 0).asDiagonal();
    EXPECT_LT((t.Kx.block<3, 3>(3, 3) - e).norm(), 1e-12 * e.norm());
  }
  {
    const ThesisModel t = build([](ThesisTerms& x) { x.rotational_coupling = true; });
    const Mat3 e = Vec3(n2 * (kB - kC), 0, n2 * (kB - kA)).asDiagonal();
    EXPECT_LT((t.Kx.block<3, 3>(3, 3) - e).norm(), 1e-12 * e.norm());
    Mat3 g = Mat3::Zero();
    g(0, 2) = n * (kB - kA - kC);  // A phi'' + n (B - A - C) psi'
    g(2, 0) = n * (kA + kC - kB);  // C psi'' + n (A + C - B) phi'
    EXPECT_LT((t.G.block<3, 3>(3, 3) - g).norm(), 1e-12 * g.norm());
  }
}

// With every term in the equations, "consistent" (contact force / m) and
// "kinematic" (x'' plus all kinematic terms) specific force are the same
// thing (Newton); with a term off they differ.
TEST(OrbitalTerms, SpecificForceConventions) {
  const Scenario s = baseline_scenario();
  ThesisOptions a = all_terms(), b = all_terms();
  b.specific_force = SpecificForceMode::Kinematic;
  const ThesisModel ma = build_thesis_model(s, 0, a), mb = build_thesis_model(s, 0, b);
  EXPECT_LT((ma.ss.C - mb.ss.C).norm(), 1e-14 * ma.ss.C.norm());
  EXPECT_LT((ma.ss.D - mb.ss.D).norm(), 1e-14 * ma.ss.D.norm());
  a.terms.coriolis = false;
  b.terms.coriolis = false;
  const ThesisModel mc = build_thesis_model(s, 0, a), md = build_thesis_model(s, 0, b);
  EXPECT_GT((mc.ss.C - md.ss.C).norm(), 1e-6);
  // consistent f = contact/m: with coriolis on it is still -(K z + C z')/m + F/m
  ThesisOptions c;
  c.terms.coriolis = true;
  c.terms.omega_override = Vec3(1.1e-3, 1.1e-3, 1.1e-3);
  const ThesisModel me = build_thesis_model(s, 0, c), mf = build_thesis_model(s);
  EXPECT_LT((me.ss.C.topLeftCorner(3, 12) - mf.ss.C.topLeftCorner(3, 12)).norm(), 1e-12);
  EXPECT_TRUE(me.ss.C.block(0, 12, 3, 12).isZero(1e-12));
}

// (e) Sec. 8.4: all orbit-rate components 1.1e-3 rad/s in the Coriolis term.
// What physics fixes, checked to 1e-9: with and without Coriolis the response
// equals the direct frequency-domain solve
//   (-w^2 M + jw (C + G) + K) x = (jw C + K) y,   G = 2 m [Omega x] (tr block),
//   f = contact/m = -w^2 x_tr + jw 2 Omega x x_tr.
// Reported (printout, not asserted): how much y->x and z->x rise; the thesis
// (closed loop) saw up to +40 dB, never above -80 dB, phase up to 145 deg.
// Asserted: x->x barely changes (diagonal damping dominates, thesis), and the
// cross responses do change.
TEST(OrbitalTerms, CoriolisSec84) {
  const Scenario s = baseline_scenario();
  ThesisOptions o;
  o.terms.coriolis = true;
  o.terms.omega_override = Vec3(1.1e-3, 1.1e-3, 1.1e-3);
  const ThesisModel m0 = build_thesis_model(s), m1 = build_thesis_model(s, 0, o);
  const FreqRespSolver s0(m0.ss), s1(m1.ss);
  const Mat6 M = m0.M, K = m0.K_umb, C = m0.C_umb;
  const Vec3 w = *o.terms.omega_override;
  Mat6 G = Mat6::Zero();
  G.block<3, 3>(0, 0) = 2 * m0.mass * skew(w);
  EXPECT_LT((m1.G - G).norm(), 1e-14 * G.norm());
  const double cmin = Eigen::SelfAdjointEigenSolver<Mat3>(C.block<3, 3>(0, 0)).eigenvalues().minCoeff();
  std::printf("Coriolis coefficient 2 m |Omega_i| = %.3f N s/m; translational damping: "
              "diag %.3f %.3f %.3f, smallest eigenvalue %.3f, largest off-diagonal %.3f N s/m\n",
              2 * m0.mass * 1.1e-3, C(0, 0), C(1, 1), C(2, 2), cmin,
              std::max({std::abs(C(0, 1)), std::abs(C(0, 2)), std::abs(C(1, 2))}));

  ThesisOptions orel = o;
  orel.terms.coriolis_relative = true;
  const ThesisModel m2 = build_thesis_model(s, 0, orel);
  EXPECT_FALSE(m2.augmented);
  EXPECT_LT((m2.G_rel - G).norm(), 1e-14 * G.norm());
  const FreqRespSolver s2(m2.ss);

  const auto f = logspace_hz(1e-3, 10, 801);
  const int out = parse_output_name("rack.accel.x");
  using cd = std::complex<double>;
  using V6 = Eigen::Matrix<cd, 6, 1>;
  using M6 = Eigen::Matrix<cd, 6, 6>;
  for (int in = 0; in < 3; ++in) {
    for (int variant = 1; variant <= 2; ++variant) {
      const FreqRespSolver& sv = variant == 1 ? s1 : s2;
      double ddb_max = -1e9, ddb_min = 1e9, dph = 0, lvl0 = -1e9, lvl1 = -1e9, fmax = 0;
      for (size_t k = 0; k < f.size(); ++k) {
        const double wr = kTwoPi * f[k];
        const cd jw(0, wr);
        V6 y = V6::Zero();
        y(in) = -1.0 / (wr * wr);
        const M6 Zk = (-wr * wr * M).cast<cd>() + K.cast<cd>();
        // no Coriolis: Eq. 73
        const V6 x0 = (Zk + jw * C.cast<cd>()).partialPivLu().solve((jw * C.cast<cd>() + K.cast<cd>()) * y);
        const cd a0 = -wr * wr * x0(0);
        cd a1;
        if (variant == 1) {  // physics: G on x'; f = contact/m = x'' + 2 Omega x x'
          const V6 x = (Zk + jw * (C + G).cast<cd>()).partialPivLu().solve((jw * C.cast<cd>() + K.cast<cd>()) * y);
          const Mat3 W2 = 2.0 * skew(w);
          a1 = -wr * wr * x(0) + jw * (W2.cast<cd>() * x.head<3>())(0);
        } else {  // lumped into C: (C + G) (x' - y'); f = x''
          const V6 x = (Zk + jw * (C + G).cast<cd>()).partialPivLu().solve((jw * (C + G).cast<cd>() + K.cast<cd>()) * y);
          a1 = -wr * wr * x(0);
        }
        const cd h0 = s0.evaluate_input(f[k], in)(out);
        const cd h1 = sv.evaluate_input(f[k], in)(out);
        ASSERT_LT(std::abs(h0 - a0), 1e-9 * std::abs(a0) + 1e-13) << in << " " << f[k];
        ASSERT_LT(std::abs(h1 - a1), 1e-9 * std::abs(a1) + 1e-13) << in << " " << f[k] << " v" << variant;
        const double ddb = 20 * std::log10(std::abs(h1) / std::abs(h0));
        if (ddb > ddb_max) ddb_max = ddb, fmax = f[k];
        ddb_min = std::min(ddb_min, ddb);
        dph = std::max(dph, std::abs(std::arg(h1 / h0)) * 180 / M_PI);
        lvl0 = std::max(lvl0, 20 * std::log10(std::abs(h0)));
        lvl1 = std::max(lvl1, 20 * std::log10(std::abs(h1)));
      }
      std::printf("  [%s] %s -> rack.accel.x, 1e-3..10 Hz: change %+.1f .. %+.1f dB (max at %.4f Hz), "
                  "phase change up to %.0f deg; peak level %.1f dB without, %.1f dB with\n",
                  variant == 1 ? "on x'  " : "on x'-y'", m0.ss.input_names[in].c_str(), ddb_min, ddb_max,
                  fmax, dph, lvl0, lvl1);
      if (in == 0) {
        EXPECT_LT(std::max(ddb_max, -ddb_min), 0.5);  // diagonal damping dominates
      } else {
        EXPECT_GT(std::max(ddb_max, -ddb_min), 1.0);  // the cross response does change
      }
    }
  }
}
