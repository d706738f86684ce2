// ARIS geometry, LTI toolkit, controller and closed loop.
#include "arisim/aris/controller.hpp"
#include "arisim/aris/geometry.hpp"
#include "arisim/aris/lti.hpp"
#include "arisim/elements/stiffness.hpp"
#include "common/fixtures.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

using namespace arisim;
using namespace arisim::aris;
using Eigen::MatrixXd;

namespace {
using test::kFt;
using test::kIn;
using test::kLbf;
using test::kMassSlug;
using test::kSlug;
constexpr double kTwoPi = 6.283185307179586;

// Baseline heavy rack (Appendix B / F), SI.
Mat6 baseline_M() { return rigid_body_mass_matrix(kMassSlug * kSlug, test::baseline_inertia_si()); }
Mat6 baseline_Kumb() {
  Mat6 k = Mat6::Zero();
  k.block<3, 3>(0, 0) = test::baseline_ktr_si().asDiagonal();
  k.block<3, 3>(3, 3) = test::baseline_ktor_si().asDiagonal();
  return transfer_to_origin(k, test::baseline_d_si());
}
Vec3 baseline_rp() { return test::baseline_rp_si(); }

double db(std::complex<double> h) { return 20.0 * std::log10(std::abs(h)); }

void print6(const char* title, const Mat6& m) {
  std::printf("%s\n", title);
  for (int i = 0; i < 6; ++i) {
    std::printf("   ");
    for (int j = 0; j < 6; ++j) std::printf(" %9.3f", m(i, j));
    std::printf("\n");
  }
}
}  // namespace

// ============================================================== geometry
TEST(ArisGeometry, ModtocgAndPushrodLengths) {
  const Vec3 m = thesis_modtocg_inches();
  EXPECT_NEAR(m.x(), 0.14, 1e-12);
  EXPECT_NEAR(m.y(), 57.142, 1e-12);
  EXPECT_NEAR(m.z(), 0.278, 1e-12);
  const ArisGeometry g = build_geometry();
  const double table[8] = {23.3, 20.2, 23.3, 20.2, 15.4, 15.4, 25.4, 25.4};
  std::printf("pushrod lengths |rend - ract| [in]:");
  for (int j = 0; j < 8; ++j) {
    std::printf(" %.3f", g.rod_length[j] / kIn);
    EXPECT_NEAR(g.rod_length[j] / kIn, table[j], 0.1) << j;
    EXPECT_NEAR(g.rdnorm[j].norm(), 1.0, 1e-14);
    EXPECT_NEAR(g.rarm[j].norm(), 1.0, 1e-14);
  }
  std::printf("\nrarm . rdnorm (the local frames are not orthogonal, as in the thesis code):");
  for (int j = 0; j < 8; ++j) std::printf(" %.3f", g.rarm[j].dot(g.rdnorm[j]));
  std::printf("\n");
}

TEST(ArisGeometry, MappingIdentities) {
  const ArisGeometry g = build_geometry();
  const MatrixXd a = g.Tmtox * g.Twtom * g.Txtow;
  const MatrixXd b = g.Tutox * g.Tdelxtou;
  const MatrixXd c = g.Tptox * g.Txtop;
  EXPECT_LT((a - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((b - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((c - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-12);
  std::printf("identity errors: Tmtox Twtom Txtow %.2e, Tutox Tdelxtou %.2e, Tptox Txtop %.2e\n",
              (a - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(),
              (b - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(),
              (c - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff());
  // Rows of Twtom are unit, each on the right head; Txtow at a head: a + alpha x r.
  const Vec3 acc(0.1, -0.2, 0.3), alpha(0.01, 0.02, -0.03);
  Vec6 x;
  x << acc, alpha;
  for (int h = 0; h < 3; ++h) {
    const Vec3 ah = (g.Txtow * x).segment<3>(3 * h);
    EXPECT_LT((ah - (acc + alpha.cross(g.spec.head[h]))).norm(), 1e-15);
  }
  // Tutox column j = [rdnorm; ract x rdnorm]; Txtop row j = rdnorm . (translation of ract).
  const Vec6 mo = (Vec6() << 1e-3, -2e-3, 3e-3, 1e-4, 2e-4, -3e-4).finished();
  for (int j = 0; j < 8; ++j) {
    const Vec3 d = mo.head<3>() + mo.tail<3>().cross(g.spec.ract[j]);
    EXPECT_NEAR((g.Txtop * mo)(j), g.rdnorm[j].dot(d), 1e-16);
    EXPECT_LT((g.Tutox.col(j).tail<3>() - g.spec.ract[j].cross(g.rdnorm[j])).norm(), 1e-15);
  }
}

TEST(ArisGeometry, FailedActuatorEight) {
  ArisGeometrySpec s = thesis_geometry_spec();
  s.failed[7] = true;
  const ArisGeometry g = build_geometry(s);
  EXPECT_EQ(g.Tutox.col(7).norm(), 0.0);
  EXPECT_LT(g.Tdelxtou.row(7).norm(), 1e-12);
  EXPECT_LT((g.Tutox * g.Tdelxtou - Mat6::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  // Three failures that leave rank < 6 are refused.
  s.failed = {true, true, true, true, false, false, false, false};
  EXPECT_THROW(build_geometry(s), std::exception);
}

TEST(ArisGeometry, ActuatorStiffnessAppendixB) {
  const ArisGeometry g = build_geometry();
  const Mat6 kt = stiffness_to_thesis_units(g.K_act);
  print6("K_act at the CM, thesis units (lbf/ft, lbf, lbf ft/rad):", kt);
  EXPECT_LT((g.K_act - g.K_act.transpose()).cwiseAbs().maxCoeff(), 1e-9 * g.K_act.cwiseAbs().maxCoeff());
  Mat6 kmu;
  kmu << 64.5, 3.6, 2.6, 4.5, -194, 31, 3.6, 54.5, 0, 145, -12, -17, 2.6, 0, 49.2, -20, 11, 5, 4.5, 145,
      -20, 503, -29, -54, -194, -12, 11, -29, 662, -86, 31, -17, 5, -54, -86, 72.4;
  const Mat6 umb = kmu - kt;
  std::printf("diag(Kmu - K_act): %.2f %.2f %.2f %.2f %.2f %.2f (Appendix B: 60.0 47.2 44.3)\n", umb(0, 0),
              umb(1, 1), umb(2, 2), umb(3, 3), umb(4, 4), umb(5, 5));
  EXPECT_NEAR(umb(0, 0), 60.0, 0.2);
  EXPECT_NEAR(umb(1, 1), 47.2, 0.2);
  EXPECT_NEAR(umb(2, 2), 44.3, 0.2);
  // Round trip of the unit conversion.
  EXPECT_LT((stiffness_from_thesis_units(kt) - g.K_act).norm(), 1e-12 * g.K_act.norm());
}

// ============================================================== LTI
TEST(ArisLti, SecondOrderFilter40Hz) {
  const TransferFunction f({63167.0}, {1.0, 355.0, 63167.0});
  EXPECT_NEAR(f.dc_gain(), 1.0, 1e-15);
  // -3 dB corner by bisection on |H| = 1/sqrt(2).
  double lo = 1.0, hi = 1000.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = std::sqrt(lo * hi);
    (std::abs(f.freq_hz(mid)) > std::sqrt(0.5) ? lo : hi) = mid;
  }
  const double fc = std::sqrt(lo * hi);
  std::printf("40 Hz filter: DC gain %.6f, -3 dB corner %.4f Hz, |H(40 Hz)| = %.4f dB\n", f.dc_gain(), fc,
              db(f.freq_hz(40.0)));
  EXPECT_NEAR(fc, 40.0, 0.4);
  EXPECT_NEAR(db(f.freq_hz(fc)), -3.0103, 1e-6);
  // The realization has the same response.
  const Lti ss = f.realize();
  for (double fr : {0.1, 10.0, 40.0, 400.0})
    EXPECT_LT(std::abs(ss.freq_hz(fr)(0, 0) - f.freq_hz(fr)), 1e-12) << fr;
  EXPECT_EQ(ss.states(), 2);
}

TEST(ArisLti, ImproperRejectedWithClearError) {
  try {
    TransferFunction({1.0, 0.0, 0.0}, {1.0, 1.0}, "pure derivative");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("improper"), std::string::npos) << m;
    EXPECT_NE(m.find("deg(num) = 2 > deg(den) = 1"), std::string::npos) << m;
    std::printf("error: %s\n", m.c_str());
  }
  EXPECT_THROW(TransferFunction({1.0}, {0.0}), std::invalid_argument);
}

TEST(ArisLti, ZerosPolesGain) {
  const TransferFunction comp = transfer_function(ArisControllerSpec().accel_comp);
  const auto z = comp.zeros();
  const auto p = comp.poles();
  ASSERT_EQ(z.size(), 2u);
  ASSERT_EQ(p.size(), 3u);
  double zs = z[0].real() + z[1].real(), ps = 0;
  for (auto c : p) ps += c.real();
  EXPECT_NEAR(zs, -0.5, 1e-9);
  EXPECT_NEAR(ps, -0.708, 1e-6);
  EXPECT_NEAR(comp.gain(), 20.0, 1e-12);
  EXPECT_NEAR(comp.dc_gain(), 20 * 0.1 * 0.4 / (0.04 * 0.04 * 0.628), 1e-9);
  const Lti cs = comp.realize(), cc = comp.realize_canonical();
  for (double fr : {0.0, 0.001, 0.01, 0.1, 10.0}) {
    EXPECT_LT(std::abs(cs.freq_hz(fr)(0, 0) - comp.freq_hz(fr)), 1e-9 * std::abs(comp.freq_hz(fr)));
    EXPECT_LT(std::abs(cc.freq_hz(fr)(0, 0) - comp.freq_hz(fr)), 1e-9 * std::abs(comp.freq_hz(fr)));
  }
  std::printf("accel compensator DC gain %.2f (%.2f dB), |C(j 2pi 0.01 Hz)| = %.2f dB\n",
              comp.dc_gain(), 20 * std::log10(comp.dc_gain()), db(comp.freq_hz(0.01)));
  // minreal cancels a common root.
  const TransferFunction t = TransferFunction::from_zpk({{-2.0, 0}}, {{-2.0, 0}, {-5.0, 0}}, 3.0).minreal();
  EXPECT_EQ(t.order(), 1);
  EXPECT_LT(std::abs(t.eval({0.0, 1.0}) - 3.0 / std::complex<double>(5.0, 1.0)), 1e-12);
}

TEST(ArisLti, SeriesParallelFeedbackMatchHandDerived) {
  const TransferFunction g1({1.0}, {1.0, 1.0}), g2({2.0}, {1.0, 3.0});
  const Lti a = g1.realize(), b = g2.realize();
  const Lti ser = series(a, b), par = parallel(a, b);
  const Lti fb = feedback(ser, Lti::gain(MatrixXd::Identity(1, 1)));  // negative unity
  const Lti pfb = feedback(a, b, +1);                                  // positive, H = G2
  for (double w : {0.01, 0.3, 1.0, 7.0, 100.0}) {
    const std::complex<double> s(0.0, w);
    EXPECT_LT(std::abs(ser.eval(s)(0, 0) - 2.0 / ((s + 1.0) * (s + 3.0))), 1e-12);
    EXPECT_LT(std::abs(par.eval(s)(0, 0) - (3.0 * s + 5.0) / ((s + 1.0) * (s + 3.0))), 1e-12);
    EXPECT_LT(std::abs(fb.eval(s)(0, 0) - 2.0 / (s * s + 4.0 * s + 5.0)), 1e-12);
    // G/(1 - G H) = (s+3)/((s+1)(s+3) - 2) = (s+3)/(s^2+4s+1)
    EXPECT_LT(std::abs(pfb.eval(s)(0, 0) - (s + 3.0) / (s * s + 4.0 * s + 1.0)), 1e-12);
    EXPECT_LT(std::abs((g1 * g2).feedback(TransferFunction::constant(1.0)).eval(s) - fb.eval(s)(0, 0)), 1e-12);
  }
  // MIMO: feedback(G, H) = (I + G H)^-1 G for a 2x2 G with feedthrough and a dynamic H.
  Lti G;
  G.A = (MatrixXd(2, 2) << -1, 0.5, -0.3, -2).finished();
  G.B = (MatrixXd(2, 2) << 1, 0, 0.2, 1).finished();
  G.C = (MatrixXd(2, 2) << 1, 0.1, 0, 1).finished();
  G.D = (MatrixXd(2, 2) << 0.1, 0, 0.05, 0.2).finished();
  const Lti H = append(TransferFunction({3.0}, {1.0, 4.0}).realize(), TransferFunction({1.0, 1.0}, {1.0, 2.0}).realize());
  const Lti cl = feedback(G, H);
  for (double w : {0.05, 1.0, 20.0}) {
    const std::complex<double> s(0.0, w);
    const Eigen::MatrixXcd g = G.eval(s), h = H.eval(s);
    const Eigen::MatrixXcd ref = (Eigen::MatrixXcd::Identity(2, 2) + g * h).inverse() * g;
    EXPECT_LT((cl.eval(s) - ref).norm(), 1e-12) << w;
  }
  // replicate: blkdiag of identical branches.
  const Lti r = replicate(g1, 3);
  EXPECT_EQ(r.inputs(), 3);
  EXPECT_EQ(r.states(), 3);
  const Eigen::MatrixXcd rv = r.eval({0.0, 2.0});
  EXPECT_LT(std::abs(rv(1, 1) - g1.eval({0.0, 2.0})), 1e-14);
  EXPECT_EQ(std::abs(rv(0, 1)), 0.0);
}

TEST(ArisLti, EllipticEighthOrder) {
  for (double fp : {25.0, 250.0}) {
    const TransferFunction e = elliptic_lowpass(8, fp, 0.5, 60.0);
    EXPECT_EQ(e.order(), 8);
    EXPECT_NEAR(db(e.freq_hz(fp)), -0.5, 1e-6);
    EXPECT_NEAR(db(e.freq_hz(0.0)), -0.5, 1e-9);  // even order: DC at the ripple floor
    double pmax = -1e9, pmin = 1e9;
    for (int i = 0; i <= 2000; ++i) {
      const double d = db(e.freq_hz(fp * i / 2000.0));
      pmax = std::max(pmax, d);
      pmin = std::min(pmin, d);
    }
    EXPECT_LT(pmax, 1e-6);
    EXPECT_GT(pmin, -0.5 - 1e-6);
    // Stopband edge: first frequency above fp where |H| <= -60 dB.
    double fs = fp;
    while (db(e.freq_hz(fs)) > -60.0) fs *= 1.0005;
    double smax = -1e9;
    for (int i = 0; i <= 4000; ++i) smax = std::max(smax, db(e.freq_hz(fs * std::pow(100.0, i / 4000.0))));
    EXPECT_LT(smax, -60.0 + 1e-6);
    for (auto p : e.poles()) EXPECT_LT(p.real(), 0.0);
    // The sectioned realization reproduces H and keeps the poles accurate.
    const Lti ss = e.realize();
    EXPECT_EQ(ss.states(), 8);
    for (double fr : {0.0, 1.0, fp * 0.9, fp, fp * 1.2, fp * 10})
      EXPECT_LT(std::abs(ss.freq_hz(fr)(0, 0) - e.freq_hz(fr)), 1e-9 * std::max(1e-3, std::abs(e.freq_hz(fr)))) << fr;
    const Eigen::VectorXcd ev = ss.poles();
    for (int i = 0; i < ev.size(); ++i) EXPECT_LT(ev(i).real(), 0.0);
    std::printf("elliptic n=8 fp=%.0f Hz 0.5 dB/60 dB: passband [%.4f, %.4f] dB, stopband edge %.2f Hz "
                "(%.3f fp), max stopband %.2f dB, -3 dB at ",
                fp, pmin, pmax, fs, fs / fp, smax);
    double f3 = fp;
    while (db(e.freq_hz(f3)) > -3.0) f3 *= 1.0005;
    std::printf("%.2f Hz\n", f3);
  }
}

// ============================================================== controller
TEST(ArisController, StiffnessCompensationModes) {
  const Mat6 M = baseline_M();
  const ArisGeometry g = build_geometry();
  const Mat6 K = baseline_Kumb() + g.K_act;
  for (const char* mode : {"diagonal", "full"}) {
    ArisControllerSpec s;
    s.pk_mass = std::string(mode) == "full" ? PkMass::Full : PkMass::Diagonal;
    const ArisController c = build_controller(g, s, M, K);
    const Mat6 kc = K + c.pk;
    Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> es(0.5 * (kc + kc.transpose()), M);
    const Vec6 w = es.eigenvalues().cwiseSqrt();
    std::printf("pk_mass=%s: modes of M^-1(K+pk) [rad/s]: %.9f %.9f %.9f %.9f %.9f %.9f\n", mode, w(0), w(1),
                w(2), w(3), w(4), w(5));
    if (std::string(mode) == "full") {
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(w(i), 1.4, 1e-9);
    } else {
      // The thesis code's form makes K + pk = diag(w^2 M_ii) exactly, but the
      // baseline inertia has products (Iyz = -7.15 slug ft^2), so the modes are
      // spread around 1.4 rad/s (reported, docs/aris.md).
      Mat6 off = kc;
      off.diagonal().setZero();
      EXPECT_EQ(off.cwiseAbs().maxCoeff(), 0.0);
      for (int i = 0; i < 6; ++i) EXPECT_NEAR(kc(i, i), 1.96 * M(i, i), 1e-9 * M(i, i));
      EXPECT_NEAR(w.minCoeff(), 1.4, 0.1);
      EXPECT_NEAR(w.maxCoeff(), 1.4, 0.1);
    }
  }
}

// The plant alone reproduces the passive thesis model (docs/linear-model.md Sec. 6).
TEST(ArisController, PassivePlantMatchesLinearModel) {
  const Mat6 M = baseline_M(), K = baseline_Kumb();
  const Lti p = rack_plant(M, K, modal_damping(M, K, 0.015), baseline_rp());
  double peak = -1e9, fpk = 0;
  for (int i = 0; i <= 3000; ++i) {
    const double f = 0.01 * std::pow(100.0, i / 3000.0);
    const double d = db(p.freq_hz(f)(0, 0));
    if (d > peak) peak = d, fpk = f;
  }
  std::printf("passive plant: x->x peak %.2f dB at %.4f Hz (linear model: 27.04 dB at 0.0692 Hz)\n", peak, fpk);
  EXPECT_NEAR(peak, 27.04, 0.05);
  EXPECT_NEAR(db(p.freq_hz(1e-4)(0, 0)), 0.0, 1e-3);
  const double fth = db(p.freq_hz(10.0)(0, 6) * (kLbf / kFt));
  EXPECT_NEAR(fth, -34.799, 0.01);
}

TEST(ArisController, ClosedLoopBaseline) {
  const ArisClosedLoop cl = build_closed_loop(baseline_M(), baseline_Kumb(), 0.015, baseline_rp());
  const Lti& L = cl.loop;
  std::printf("controller: %d states, closed loop: %d states, %d inputs, %d outputs\n", cl.controller.ss.states(),
              L.states(), L.inputs(), L.outputs());
  EXPECT_EQ(L.outputs(), 12 + 14);
  const Eigen::VectorXcd ev = L.poles();
  double maxre = -1e9;
  for (int i = 0; i < ev.size(); ++i) maxre = std::max(maxre, ev(i).real());
  std::printf("closed loop: max Re(eig) = %.6e\n", maxre);
  EXPECT_LT(maxre, 0.0);
  // station x -> rack x accel.
  const double d_low = db(L.freq_hz(1e-3)(0, 0));
  double peak = -1e9, fpk = 0;
  for (int i = 0; i <= 4000; ++i) {
    const double f = 1e-3 * std::pow(1e4, i / 4000.0);
    const double d = db(L.freq_hz(f)(0, 0));
    if (d > peak) peak = d, fpk = f;
  }
  std::printf("closed loop x->x: %.3f dB at 1e-3 Hz, peak %.3f dB at %.4f Hz\n", d_low, peak, fpk);
  for (double f : {0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0}) {
    const auto h = L.freq_hz(f)(0, 0);
    const auto hy = L.freq_hz(f)(0, 1), hz = L.freq_hz(f)(0, 2), hty = L.freq_hz(f)(0, 4);
    std::printf("  f %7.3f Hz  x->x %8.2f dB %7.1f deg | y->x %8.2f  z->x %8.2f  thy->x %8.2f dB\n", f, db(h),
                std::arg(h) * 180 / M_PI, db(hy), db(hz), db(hty));
  }
  EXPECT_NEAR(d_low, 0.0, 1.0);
  EXPECT_LT(peak, 2.0);
  // onboard force x -> rack x accel, thesis units.
  const double ref = 20 * std::log10(1.0 / kMassSlug);
  for (double f : {0.01, 0.1, 1.0, 10.0})
    std::printf("  force.x->accel.x %6.2f Hz: %.2f dB (thesis units; 20log10(1/M_R) = %.2f)\n", f,
                db(L.freq_hz(f)(0, 6) * (kLbf / kFt)), ref);
  EXPECT_NEAR(db(L.freq_hz(10.0)(0, 6) * (kLbf / kFt)), ref, 3.0);
}

// The thesis's closed-loop claims do not hinge on how the scanned transfer
// functions were read: under each alternative reading or option (the table in
// docs/aris.md) the loop stays stable, x->x stays within 1 dB of unity at
// 1e-3 Hz with no peak above +2 dB, the onboard force -> x acceleration at
// 10 Hz stays within 3 dB of 20 log10(1/M_R), and the isolation at 1 Hz and the
// force response at 10 Hz move by less than 1 dB from the thesis readings'.
TEST(ArisController, ReadingSensitivity) {
  struct Case {
    const char* name;
    ArisControllerSpec spec;
  };
  std::vector<Case> cases;
  cases.push_back({"baseline (thesis readings)", {}});
  {
    ArisControllerSpec s;
    s.elliptic = tf_poly({3.84e5}, {1.0, 1131.0, 3.84e5});
    cases.push_back({"elliptic approx 3.84e5/(s^2+1131s+3.84e5)", s});
  }
  {
    ArisControllerSpec s;
    const TransferFunction e = elliptic_lowpass(8, 25.0, 0.5, 60.0);
    s.elliptic = tf_zpk(e.zeros(), e.poles(), e.gain());
    cases.push_back({"8th-order elliptic 25 Hz (0.5 dB/60 dB)", s});
  }
  {
    ArisControllerSpec s;
    s.pk_mass = PkMass::Full;
    cases.push_back({"pk = w^2 M - K (full M)", s});
  }
  {
    ArisControllerSpec s;
    s.deriv_pole = kTwoPi * 100.0;
    cases.push_back({"PID derivative pole 100 Hz", s});
  }
  double base_at1 = 0.0, base_force10 = 0.0;  // the thesis readings' values
  for (const Case& c : cases) {
    const ArisClosedLoop cl = build_closed_loop(baseline_M(), baseline_Kumb(), 0.015, baseline_rp(), thesis_geometry_spec(), c.spec);
    const Eigen::VectorXcd ev = cl.loop.poles();
    double maxre = -1e9;
    for (int i = 0; i < ev.size(); ++i) maxre = std::max(maxre, ev(i).real());
    double peak = -1e9, fpk = 0;
    for (int i = 0; i <= 800; ++i) {
      const double f = 1e-3 * std::pow(1e4, i / 800.0);
      const double d = db(cl.loop.freq_hz(f)(0, 0));
      if (d > peak) peak = d, fpk = f;
    }
    const double low = db(cl.loop.freq_hz(1e-3)(0, 0)), at1 = db(cl.loop.freq_hz(1.0)(0, 0));
    const double force10 = db(cl.loop.freq_hz(10.0)(0, 6) * (kLbf / kFt));
    std::printf("%-45s max Re %.3e | x->x %.2f dB @1e-3 Hz, peak %.2f dB @%.4f Hz, %.2f dB @1 Hz | F->a @10 Hz %.2f dB\n",
                c.name, maxre, low, peak, fpk, at1, force10);
    EXPECT_LT(maxre, 0.0) << c.name;
    EXPECT_NEAR(low, 0.0, 1.0) << c.name;
    EXPECT_LT(peak, 2.0) << c.name;
    EXPECT_NEAR(force10, 20 * std::log10(1.0 / kMassSlug), 3.0) << c.name;
    if (&c == &cases.front()) {
      base_at1 = at1;
      base_force10 = force10;
    }
    EXPECT_NEAR(at1, base_at1, 1.0) << c.name;
    EXPECT_NEAR(force10, base_force10, 1.0) << c.name;
  }
}
