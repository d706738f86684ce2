// The thesis's passive model (Eq. 73, Sec. 8.2) for the baseline heavy rack.
#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/modes.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "common/fixtures.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <chrono>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>

using namespace arisim;
using namespace arisim::linear;
using namespace arisim::test;

namespace {

constexpr double kTwoPi = 6.283185307179586;

// The thesis's aggregate K, written from its block form (not transfer_to_origin):
// [K_tr, K_tr D'; D K_tr, D' K_tr D + K_tor], D = [d x].
Mat6 thesis_K() {
  const Mat3 ktr = baseline_ktr_si().asDiagonal();
  const Mat3 ktor = baseline_ktor_si().asDiagonal();
  const Vec3 d = baseline_d_si();
  Mat3 D;
  D << 0, -d.z(), d.y(), d.z(), 0, -d.x(), -d.y(), d.x(), 0;
  Mat6 k;
  k << ktr, ktr * D.transpose(), D * ktr, D.transpose() * ktr * D + ktor;
  return k;
}

Mat6 thesis_M() {
  Mat6 m = Mat6::Zero();
  m.block<3, 3>(0, 0) = kMassSlug * kSlug * Mat3::Identity();
  m.block<3, 3>(3, 3) = baseline_inertia_si();
  return m;
}

// Squared natural frequencies by Cholesky reduction: L^-1 K L^-T, M = L L^T.
Vec6 independent_w2() {
  const Mat6 M = thesis_M(), K = thesis_K();
  Eigen::LLT<Mat6> llt(M);
  const Mat6 L = llt.matrixL();
  const Mat6 Li = L.inverse();
  const Mat6 S = Li * K * Li.transpose();
  Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (S + S.transpose()));
  return es.eigenvalues();  // ascending
}

}  // namespace

// (a) Undamped modes = eig(M^-1 K) computed here independently, to 1e-9 relative.
// First mode 0.04-0.1 Hz (thesis: "in the vicinity of 0.07 Hz"), highest
// 0.3-0.8 Hz (thesis: "approximately 0.5 Hz").  Damping ratios all 0.015.
TEST(ThesisPassive, ModesBaseline) {
  const ThesisModel m = build_thesis_model(baseline_scenario());
  EXPECT_FALSE(m.augmented);
  EXPECT_EQ(m.ss.A.rows(), 12);
  EXPECT_LT((m.K_umb - thesis_K()).norm(), 1e-12 * thesis_K().norm());
  const ModalResult r = modes(m);
  const Vec6 w2 = independent_w2();
  ASSERT_EQ(r.undamped_hz.size(), 6u);
  ASSERT_EQ(r.damped_hz.size(), 6u);
  std::printf("baseline modes:\n  j  undamped_hz   damped_hz    zeta\n");
  for (int j = 0; j < 6; ++j) {
    const double f = std::sqrt(w2(j)) / kTwoPi;
    EXPECT_NEAR(r.undamped_hz[j], f, 1e-9 * f) << j;
    EXPECT_NEAR(r.damping_ratio[j], 0.015, 1e-9) << j;
    // damped frequency of a modally damped mode: w sqrt(1 - zeta^2)
    EXPECT_NEAR(r.damped_hz[j], f * std::sqrt(1 - 0.015 * 0.015), 1e-9 * f) << j;
    std::printf("  %d  %.6f     %.6f     %.6f   shape [", j, r.undamped_hz[j], r.damped_hz[j],
                r.damping_ratio[j]);
    for (int i = 0; i < 6; ++i) std::printf("%s%+.3f", i ? ", " : "", r.shapes[j](i));
    std::printf("]\n");
    EXPECT_DOUBLE_EQ(r.shapes[j].cwiseAbs().maxCoeff(), 1.0);
    EXPECT_DOUBLE_EQ(r.shapes[j].maxCoeff(), 1.0);
  }
  EXPECT_GT(r.undamped_hz.front(), 0.04);
  EXPECT_LT(r.undamped_hz.front(), 0.1);
  EXPECT_GT(r.undamped_hz.back(), 0.3);
  EXPECT_LT(r.undamped_hz.back(), 0.8);
  // shapes are eigenvectors of M^-1 K
  const Mat6 MK = thesis_M().inverse() * thesis_K();
  for (int j = 0; j < 6; ++j) {
    const double w2j = std::pow(kTwoPi * r.undamped_hz[j], 2);
    EXPECT_LT((MK * r.shapes[j] - w2j * r.shapes[j]).norm(), 1e-9 * w2j) << j;
  }
  std::ostringstream js;
  write_modes_json(js, r);
  EXPECT_EQ(js.str().rfind("{\"undamped_hz\": [", 0), 0u);
  EXPECT_NE(js.str().find("\"shapes\": [["), std::string::npos);
}

// (d) Appendix D damping: C symmetric and phi^T C phi = diag(2 zeta w_j) for the
// mass-normalised phi.
TEST(ThesisPassive, ModalDampingDiagonal) {
  const ThesisModel m = build_thesis_model(baseline_scenario());
  const Mat6 C = m.C_umb;
  EXPECT_LT((C - C.transpose()).norm(), 1e-14 * C.norm());
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> es(thesis_K(), thesis_M());
  const Mat6 phi = es.eigenvectors();
  const Mat6 c = phi.transpose() * C * phi;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(c(i, i), 2 * 0.015 * std::sqrt(es.eigenvalues()(i)), 1e-10 * c(i, i)) << i;
    for (int j = 0; j < 6; ++j)
      if (i != j) {
        EXPECT_LT(std::abs(c(i, j)), 1e-10 * std::sqrt(c(i, i) * c(j, j))) << i << j;
      }
  }
}

// Two umbilicals: each damps its own modes and C is the sum, whether they share
// one zeta or not (the rule the full model simulates, model/rack_at_cm.hpp).
// Analytic case: K_2 = a K_1 at the same point has the modes of K_1, with
// c_j = 2 zeta w_j (1 + sqrt(a)) m_j on the total stiffness (1 + a) k_j, so
// every mode has zeta (1 + sqrt(a)) / sqrt(1 + a) (0.020908 for a = 0.5), not
// zeta: the thesis's Appendix D on the aggregate would give 0.015.
TEST(ThesisPassive, ModalDampingPerUmbilical) {
  Scenario s = baseline_scenario();
  UmbilicalSpec u2 = s.umbilicals[0];
  u2.name = "u2";
  u2.stiffness *= 0.5;  // same point, proportional K: same modes
  s.umbilicals.push_back(u2);
  const double expect_zeta = 0.015 * (1.0 + std::sqrt(0.5)) / std::sqrt(1.5);
  for (double z : modes(build_thesis_model(s)).damping_ratio) EXPECT_NEAR(z, expect_zeta, 1e-9);
  const Mat6 M = thesis_M();
  for (double zeta2 : {0.015, 0.05}) {
    s.umbilicals[1].point = Vec3(0.3, 0.2, 0.5);
    s.umbilicals[1].damping_ratio = zeta2;
    const ThesisModel m = build_thesis_model(s);
    const Mat6 expect =
        modal_damping(M, transfer_to_origin(s.umbilicals[0].stiffness, s.umbilicals[0].point), 0.015) +
        modal_damping(M, transfer_to_origin(s.umbilicals[1].stiffness, s.umbilicals[1].point), zeta2);
    EXPECT_LT((m.C_umb - expect).norm(), 1e-12 * expect.norm()) << zeta2;
  }
}

// H(jw) of the state-space equals the direct 6x6 solve of Eq. 73 in the
// frequency domain, every input/output pair:
//   (-w^2 M + jw C + K) x = (jw C + K) y + F_w,  y = -Ty u / w^2,
//   rack.accel/angaccel = -w^2 x,  rack.pos/rot = x - y.
TEST(ThesisPassive, MatchesDirectFrequencySolve) {
  Scenario s = baseline_scenario();
  s.racks[0].attitude = Vec3(0.02, -0.03, 0.05);
  const ThesisModel m = build_thesis_model(s);
  const FreqRespSolver solver(m.ss);
  const Mat3 Rrs = body123(s.racks[0].attitude).transpose();
  const Vec3 c = baseline_d_si();
  const Vec3 rp = baseline_rp_si();
  Eigen::Matrix<double, 6, 9> Ty = Eigen::Matrix<double, 6, 9>::Zero(), Tf = Ty;
  Ty.block<3, 3>(0, 0) = Rrs;
  Ty.block<3, 3>(0, 3) = skew(c) * Rrs;
  Ty.block<3, 3>(3, 3) = Rrs;
  Tf.block<3, 3>(0, 6) = Mat3::Identity();
  Tf.block<3, 3>(3, 6) = skew(rp);
  const Mat6 M = thesis_M(), K = thesis_K(), C = m.C_umb;
  double worst = 0;
  for (double f : {1e-3, 0.03, 0.0712, 0.2, 0.5, 3.0, 40.0}) {
    const double w = kTwoPi * f;
    const std::complex<double> jw(0, w);
    const Eigen::Matrix<std::complex<double>, 6, 6> Z =
        (-w * w * M).cast<std::complex<double>>() + jw * C.cast<std::complex<double>>() +
        K.cast<std::complex<double>>();
    const Eigen::Matrix<std::complex<double>, 6, 6> Zc =
        jw * C.cast<std::complex<double>>() + K.cast<std::complex<double>>();
    const Eigen::Matrix<std::complex<double>, 6, 9> Y = (-Ty / (w * w)).cast<std::complex<double>>();
    const Eigen::Matrix<std::complex<double>, 6, 9> X =
        Z.partialPivLu().solve(Zc * Y + Tf.cast<std::complex<double>>());
    Eigen::MatrixXcd H(12, 9);
    H.topRows(6) = -w * w * X;
    H.bottomRows(6) = X - Y;
    const Eigen::MatrixXcd G = solver.evaluate(f);
    for (int o = 0; o < 12; ++o)
      for (int i = 0; i < 9; ++i) {
        const double scale = H.row(o).cwiseAbs().maxCoeff();
        const double err = std::abs(G(o, i) - H(o, i)) / scale;
        worst = std::max(worst, err);
        EXPECT_LT(err, 1e-9) << "f=" << f << " " << m.ss.output_names[o] << " <- " << m.ss.input_names[i];
      }
  }
  std::printf("state-space vs direct solve, worst relative error: %.2e\n", worst);
}

// (b) station.accel.x -> rack.accel.x: unity (0 dB within 0.01 dB) at 1e-4 Hz
// (|H| - 1 ~ (f/f1)^2 ~ 1e-6), resonant peak near the first mode with about
// +30 dB (thesis Fig. 12: "a factor of (approximately) thirty"; 1/(2 zeta) =
// 33.3 = 30.5 dB for a single mode), checked 25-35 dB.
TEST(ThesisPassive, TransmissibilityX) {
  const ThesisModel m = build_thesis_model(baseline_scenario());
  const int in = parse_input_name("station.accel.x"), out = parse_output_name("rack.accel.x");
  const auto f = logspace_hz(1e-4, 100, 3001);
  const FreqResp r = freqresp(m.ss, in, out, f);
  EXPECT_EQ(r.units, "1");
  EXPECT_NEAR(r.magnitude_db.front(), 0.0, 0.01);
  EXPECT_NEAR(r.phase_deg.front(), 0.0, 0.5);
  size_t k = 0;
  for (size_t i = 0; i < f.size(); ++i)
    if (r.magnitude_db[i] > r.magnitude_db[k]) k = i;
  const ModalResult md = modes(m);
  std::printf("x->x: %.4f dB at 1e-4 Hz; peak %.2f dB at %.4f Hz (first mode %.4f Hz)\n",
              r.magnitude_db.front(), r.magnitude_db[k], f[k], md.undamped_hz[0]);
  for (double fp : {0.01, 0.1, 0.5, 1.0, 10.0, 20.0, 100.0}) {
    size_t i = 0;
    while (i + 1 < f.size() && f[i] < fp * (1 - 1e-9)) ++i;
    std::printf("  x->x  %8.3f Hz  %8.2f dB  %8.1f deg\n", f[i], r.magnitude_db[i], r.phase_deg[i]);
  }
  EXPECT_GT(r.magnitude_db[k], 25.0);
  EXPECT_LT(r.magnitude_db[k], 35.0);
  // the peak sits on the lowest mode with a large x component (the first mode,
  // 0.050 Hz, is y/theta_x), within half a bandwidth 2 zeta f
  int jx = 0;
  while (jx < 5 && std::abs(md.shapes[jx](0)) < 0.5) ++jx;
  std::printf("  lowest mode with |x| >= 0.5: %d at %.4f Hz\n", jx, md.undamped_hz[jx]);
  EXPECT_EQ(jx, 1);
  EXPECT_NEAR(f[k], md.undamped_hz[jx], 0.015 * md.undamped_hz[jx]);
  // above the highest mode: roll-off close to -40 dB/decade (1 -> 10 Hz), then
  // flattening toward -20 dB/decade where jwC dominates K
  auto db_at = [&](double fp) {
    size_t i = 0;
    while (f[i] < fp * (1 - 1e-9)) ++i;
    return r.magnitude_db[i];
  };
  const double s1 = db_at(10) - db_at(1), s2 = db_at(100) - db_at(10);
  std::printf("  slope 1-10 Hz %.1f dB/dec, 10-100 Hz %.1f dB/dec\n", s1, s2);
  EXPECT_LT(s1, -30.0);
  EXPECT_GT(s2, s1);
}

// (c) rack.force.x -> rack.accel.x in thesis units tends to 1/M_R:
// 20 log10(1/54.916) = -34.79 dB ((ft/s^2)/lbf); at 10 Hz within 0.5 dB.
TEST(ThesisPassive, OnboardForceFreeMass) {
  const ThesisModel m = build_thesis_model(baseline_scenario());
  const int in = parse_input_name("rack.force.x"), out = parse_output_name("rack.accel.x");
  const auto f = logspace_hz(1e-3, 100, 501);
  const FreqResp si = freqresp(m.ss, in, out, f);
  const FreqResp th = to_thesis_units(si);
  EXPECT_EQ(si.units, "(m/s^2)/N");
  EXPECT_EQ(th.units, "(ft/s^2)/lbf");
  const double expect = 20 * std::log10(1 / kMassSlug);
  EXPECT_NEAR(expect, -34.79, 0.005);
  size_t i10 = 0, i1 = 0, kmax = 0;
  for (size_t i = 0; i < f.size(); ++i) {
    if (f[i] < 10.0 * (1 - 1e-9)) i10 = i + 1;
    if (f[i] < 1.0 * (1 - 1e-9)) i1 = i + 1;
    if (th.magnitude_db[i] > th.magnitude_db[kmax]) kmax = i;
  }
  std::printf("force.x->accel.x (thesis units): %.3f dB at %.2f Hz, %.3f dB at %.2f Hz, "
              "peak %.2f dB at %.4f Hz; 20log10(1/M_R) = %.3f dB\n",
              th.magnitude_db[i1], f[i1], th.magnitude_db[i10], f[i10], th.magnitude_db[kmax],
              f[kmax], expect);
  EXPECT_NEAR(th.magnitude_db[i10], expect, 0.5);
  // SI value of the same limit: 1/m [kg] -> -58.08 dB
  EXPECT_NEAR(si.magnitude_db[i10], 20 * std::log10(1 / (kMassSlug * kSlug)), 0.5);
  // accel/accel thesis scale is 1; angaccel -> accel is ft per m
  EXPECT_DOUBLE_EQ(thesis_scale("station.accel.x", "rack.accel.y"), 1.0);
  EXPECT_NEAR(thesis_scale("station.angaccel.x", "rack.accel.x"), 1 / kFt, 1e-12);
  EXPECT_EQ(to_thesis_units(freqresp(m.ss, parse_input_name("station.angaccel.x"), 0, {1.0})).units,
            "(ft/s^2)/(rad/s^2)");
}

// Station inputs are given in station axes: with a rack attitude S->R, an input
// along the station vector R_SR e_x is the rack-axes x input of the
// zero-attitude model (same rack, same umbilical in rack axes).
TEST(ThesisPassive, StationAxesInput) {
  Scenario s0 = baseline_scenario();
  Scenario s1 = s0;
  s1.racks[0].attitude = Vec3(0.1, -0.2, 0.3);
  const ThesisModel m0 = build_thesis_model(s0), m1 = build_thesis_model(s1);
  const Mat3 Rsr = body123(s1.racks[0].attitude);
  const FreqRespSolver a(m0.ss), b(m1.ss);
  for (double f : {0.01, 0.07, 0.3, 2.0})
    for (int ax = 0; ax < 3; ++ax) {
      const Eigen::VectorXcd h0 = a.evaluate_input(f, ax);          // rack-axes input ax
      const Eigen::VectorXcd h0r = a.evaluate_input(f, 3 + ax);    // angaccel
      const Eigen::MatrixXcd G1 = b.evaluate(f);
      const Eigen::VectorXcd h1 = G1.leftCols(3) * Rsr.col(ax).cast<std::complex<double>>();
      const Eigen::VectorXcd h1r = G1.middleCols(3, 3) * Rsr.col(ax).cast<std::complex<double>>();
      EXPECT_LT((h1 - h0).norm(), 1e-10 * h0.norm()) << f << " " << ax;
      EXPECT_LT((h1r - h0r).norm(), 1e-10 * h0r.norm()) << f << " " << ax;
    }
  // the body123 convention is Simbody's BodyRotationSequence X, Y, Z
  const Mat3 R = body123(Vec3(0.3, 0, 0));
  EXPECT_NEAR(R(2, 1), std::sin(0.3), 1e-15);
  EXPECT_NEAR(R(1, 2), -std::sin(0.3), 1e-15);
}

// Fig. 13: station.angaccel.x about the umbilical centroid; below resonance the
// rack follows the station: rack.angaccel.x / station.angaccel.x -> 1, and the
// rack CM (rigidly carried about the centroid c) gets alpha x (0 - c):
// rack.accel.y / station.angaccel.x -> (c x e_x)_y = c_z.
TEST(ThesisPassive, AngularInputAboutCentroid) {
  const ThesisModel m = build_thesis_model(baseline_scenario());
  const FreqRespSolver sv(m.ss);
  const Eigen::VectorXcd h = sv.evaluate_input(1e-4, parse_input_name("station.angaccel.x"));
  const Vec3 c = baseline_d_si();
  EXPECT_NEAR(std::abs(h(parse_output_name("rack.angaccel.x"))), 1.0, 1e-4);
  EXPECT_NEAR(h(parse_output_name("rack.accel.y")).real(), c.z(), 1e-4 * std::abs(c.z()));
  EXPECT_NEAR(h(parse_output_name("rack.accel.z")).real(), -c.y(), 1e-4 * std::abs(c.z()));
  const FreqResp r = sv.response(parse_input_name("station.angaccel.x"),
                                 parse_output_name("rack.angaccel.x"), logspace_hz(1e-3, 10, 400));
  double pk = -1e9, fpk = 0;
  for (size_t i = 0; i < r.magnitude_db.size(); ++i)
    if (r.magnitude_db[i] > pk) pk = r.magnitude_db[i], fpk = r.frequency_hz[i];
  std::printf("thx->thx (Fig. 13): peak %.2f dB at %.4f Hz, %.2f dB at 10 Hz\n", pk, fpk,
              r.magnitude_db.back());
}

TEST(ThesisPassive, NamesAndErrors) {
  EXPECT_EQ(parse_input_name("station.accel.x"), 0);
  EXPECT_EQ(parse_input_name("rack.force.z"), 8);
  EXPECT_EQ(parse_output_name("rack.pos.y"), 7);
  try {
    parse_input_name("station.acc.x");
    FAIL();
  } catch (const InputError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("station.acc.x"), std::string::npos);
    EXPECT_NE(w.find("station.angaccel.y"), std::string::npos);
    EXPECT_NE(w.find("rack.force.z"), std::string::npos);
  }
  EXPECT_THROW(parse_output_name("rack.accel"), InputError);
  EXPECT_THROW(build_thesis_model(baseline_scenario(), 1), InputError);
  ThesisOptions o;
  Scenario s = baseline_scenario();
  s.orbit.semi_major_axis = 0;
  o = {};
  o.terms.coriolis = true;
  EXPECT_THROW(build_thesis_model(s, 0, o), InputError);
  o.terms.omega_override = Vec3(1.1e-3, 1.1e-3, 1.1e-3);
  EXPECT_NO_THROW(build_thesis_model(s, 0, o));
  EXPECT_EQ(si_unit("rack.pos.x"), "m");
  EXPECT_EQ(pair_units("station.angaccel.x", "rack.accel.x"), "(m/s^2)/(rad/s^2)");
}

// Default force point: first disturber on the rack, else r_p.
TEST(ThesisPassive, ForcePointDefault) {
  Scenario s = baseline_scenario();
  EXPECT_LT((build_thesis_model(s).force_point - baseline_rp_si()).norm(), 1e-15);
  DisturberSpec d;
  d.body = "station";
  d.position = Vec3(9, 9, 9);
  s.disturbers.push_back(d);
  d.body = "rack";
  d.position = Vec3(0.1, 0.2, 0.3);
  s.disturbers.push_back(d);
  const ThesisModel m = build_thesis_model(s);
  EXPECT_EQ(m.force_point, Vec3(0.1, 0.2, 0.3));
  // torque r x F enters: rack.force.y -> rack.angaccel via I^-1 (r x e_y) at high f
  const Eigen::VectorXcd h = FreqRespSolver(m.ss).evaluate_input(1e3, parse_input_name("rack.force.y"));
  const Vec3 expect = baseline_inertia_si().inverse() * Vec3(0.1, 0.2, 0.3).cross(Vec3::UnitY());
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(h(3 + i).real(), expect(i), 1e-3 * expect.norm());
}

TEST(ThesisPassive, JsonAndTiming) {
  const ThesisModel m = build_thesis_model(baseline_scenario());
  const auto f = logspace_hz(1e-3, 100, 300);
  auto t0 = std::chrono::steady_clock::now();
  const FreqRespSolver sv(m.ss);
  const auto all = sv.all(f);  // 9 inputs x 12 outputs
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < 6; ++i)
    for (int o = 0; o < 6; ++o) (void)freqresp(m.ss, i, o, f);
  const double dt2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("timing: all 9x12 pairs x 300 freqs (one reduction) %.4f s; "
              "36 separate freqresp() calls x 300 freqs %.4f s\n", dt, dt2);
  ASSERT_EQ(all.size(), 9u);
  ASSERT_EQ(all[0].size(), 12u);
  std::ostringstream js;
  write_freqresp_json(js, all[0][0]);
  const std::string s = js.str();
  for (const char* k : {"\"frequency_hz\": [", "\"magnitude\": [", "\"magnitude_db\": [",
                        "\"phase_deg\": [", "\"units\": \"1\""})
    EXPECT_NE(s.find(k), std::string::npos) << k;
  // phase unwrapping: the result does not depend on the grid (a resonance
  // with zeta = 0.015 turns the phase by ~90 deg between two of these 300
  // points); x->x ends near -95 deg at 100 Hz (jw C / (-w^2 M): -90 deg, less
  // the K/(jw C) remainder), not at +265.
  const FreqResp fine = freqresp(m.ss, 0, 0, logspace_hz(1e-3, 100, 30001));
  EXPECT_NEAR(all[0][0].phase_deg.back(), fine.phase_deg.back(), 1e-9);
  EXPECT_GT(fine.phase_deg.back(), -180.0);
  EXPECT_LT(fine.phase_deg.back(), -90.0);
  for (size_t i = 1; i < fine.phase_deg.size(); ++i)
    ASSERT_LT(std::abs(fine.phase_deg[i] - fine.phase_deg[i - 1]), 20.0) << i;
  // synthetic: h_k = exp(-j k 50 deg) unwraps to -50 k
  std::vector<std::complex<double>> h;
  std::vector<double> ff;
  for (int k = 0; k < 20; ++k) {
    h.push_back(std::polar(2.0, -k * 50.0 * M_PI / 180));
    ff.push_back(k + 1.0);
  }
  const FreqResp syn = make_freqresp("rack.force.x", "rack.pos.x", ff, h);
  for (int k = 0; k < 20; ++k) EXPECT_NEAR(syn.phase_deg[k], -50.0 * k, 1e-9);
  EXPECT_NEAR(syn.magnitude_db[3], 20 * std::log10(2.0), 1e-12);
  EXPECT_EQ(syn.units, "m/N");
}
