// Linearisation of the full Simbody model (linear/linearize_full.hpp) against
// the thesis model, the sine dwell on the nonlinear model, and the effect of
// the orbital terms.
#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/linear/modes.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"
#include "common/fixtures.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

using namespace arisim;
using namespace arisim::linear;

namespace {

Scenario terms_off(Scenario s) {
  for (const auto& t : kTermTable) s.terms.*(t.flag) = false;
  return s;
}

double wrap180(double d) { return d - 360.0 * std::round(d / 360.0); }

struct PairDiff {
  double db = 0.0, deg = 0.0;  // largest |difference|
  double f_db = 0.0;           // where the dB difference is largest
};

// Cancellation factor of H = C X + D at f (X = (jw - A)^-1 B_i): the size of the
// terms that cancel over |H|.  An acceleration output at low frequency is the
// small difference of large terms (M^-1 F - M^-1 K z ~ w^2 z): its relative
// accuracy is this factor times the relative accuracy of A, B, C, D (~1e-10 for
// the finite differences).  Points with a factor above kMaxCancel are not
// resolved to 0.01 dB by any finite-difference linearisation; they are
// counted, and compared in absolute terms instead.
constexpr double kMaxCancel = 1e6;
double cancellation(const aris::Lti& ss, int i, int o, double f, std::complex<double>* h = nullptr) {
  Eigen::MatrixXcd M = -ss.A.cast<std::complex<double>>();
  M.diagonal().array() += std::complex<double>(0.0, 2.0 * M_PI * f);
  const Eigen::VectorXcd x = M.partialPivLu().solve(ss.B.col(i).cast<std::complex<double>>());
  double terms = std::abs(ss.D(o, i));
  std::complex<double> sum = ss.D(o, i);
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    terms += std::abs(ss.C(o, j) * x(j));
    sum += ss.C(o, j) * x(j);
  }
  if (h) *h = sum;
  return terms / std::max(std::abs(sum), 1e-300);
}

PairDiff compare(const FreqResp& a, const FreqResp& b, const std::vector<bool>* use = nullptr) {
  PairDiff d;
  for (size_t k = 0; k < a.frequency_hz.size(); ++k) {
    if (use && !(*use)[k]) continue;
    const double ddb = std::abs(a.magnitude_db[k] - b.magnitude_db[k]);
    if (ddb > d.db) {
      d.db = ddb;
      d.f_db = a.frequency_hz[k];
    }
    d.deg = std::max(d.deg, std::abs(wrap180(a.phase_deg[k] - b.phase_deg[k])));
  }
  return d;
}

}  // namespace

// full_outputs() reproduces sim/outputs.hpp sample_body (this library cannot
// call it: it sits below sim), at a perturbed, moving state with every term on.
TEST(FullOutputs, MatchSampleBody) {
  Scenario sc = test::baseline();
  sc.racks[0].initial_offset = Vec3(1e-3, -2e-3, 5e-4);
  sc.racks[0].initial_rotation = Vec3(2e-3, 1e-3, -3e-3);
  sc.racks[0].initial_velocity = Vec3(1e-4, 2e-4, -1e-4);
  sc.racks[0].initial_angular_velocity = Vec3(-1e-4, 3e-4, 2e-4);
  for (const char* mode : {"consistent", "kinematic"}) {
    sc.output.specific_force = *enum_from_string<SpecificForceMode>(mode);
    OrbitalModel m(sc);
    const SimTK::State& s = m.initial_state();
    const RealizedSample smp(m, s);
    const int rb = m.body_index("rack");
    const BodySample b = sample_body(m, rb, smp, m.orbit().at(s.getTime()), specific_force_terms(sc));
    const Eigen::VectorXd o = full_outputs(m, rb, smp);
    EXPECT_LT((o.segment<3>(0) - b.specific_force_cm).norm(), 1e-14 * (1.0 + b.specific_force_cm.norm())) << mode;
    EXPECT_LT((o.segment<3>(3) - b.angular_acceleration).norm(), 1e-14 * (1.0 + b.angular_acceleration.norm())) << mode;
    // relative motion: the station is at rest, so pos/rot are the offsets themselves
    EXPECT_LT((o.segment<3>(6) - sc.racks[0].initial_offset).norm(), 1e-12);
    EXPECT_LT((o.segment<3>(9) - sc.racks[0].initial_rotation).norm(), 1e-12);
  }
}

// Central differences: halving every step changes A and C by < 1e-9 relative
// (B and D are exact: calcAcceleration and the integrator map), and the
// frequency responses by < 1e-4 dB where they are resolved (see cancellation()).
TEST(Linearize, StepHalvingChangesLittle) {
  for (bool off : {true, false}) {
    const Scenario sc = off ? terms_off(test::baseline()) : test::baseline();
    FullLinearOptions o;
    const FullLinearModel a = linearize_full(sc, o);
    o.step_scale = 0.5;
    const FullLinearModel b = linearize_full(sc, o);
    const double dA = (a.ss.A - b.ss.A).cwiseAbs().maxCoeff() / a.ss.A.cwiseAbs().maxCoeff();
    const double dC = (a.ss.C - b.ss.C).cwiseAbs().maxCoeff() / a.ss.C.cwiseAbs().maxCoeff();
    std::printf("terms %s: step halving changes A by %.2e, C by %.2e (relative to max entry); residual %.2e\n",
                off ? "off" : "on ", dA, dC, a.equilibrium_residual);
    EXPECT_LT(dA, 1e-9);
    EXPECT_LT(dC, 1e-9);
    EXPECT_EQ(a.ss.A.rows(), 24);
    // the frequency response moves by much less than the test tolerance
    const FreqRespSolver fa(a.ss), fb(b.ss);
    const auto f = logspace_hz(1e-3, 10, 60);
    double worst = 0.0;
    std::string where;
    for (int i = 0; i < 9; ++i)
      for (int j = 0; j < 6; ++j) {
        std::vector<bool> use(f.size());
        for (size_t k = 0; k < f.size(); ++k) use[k] = cancellation(a.ss, i, j, f[k]) <= kMaxCancel;
        const PairDiff d = compare(fa.response(i, j, f), fb.response(i, j, f), &use);
        if (d.db > worst) {
          worst = d.db;
          where = input_names()[i] + " -> " + output_names()[j] + " at " + std::to_string(d.f_db) + " Hz";
        }
      }
    std::printf("  worst dB change over 9x6 pairs: %.2e (%s)\n", worst, where.c_str());
    EXPECT_LT(worst, 1e-4);
  }
}

// (a) Every orbital term off, station prescribed: the linearised full model is
// the thesis model.  Every input (9) x output (12) pair within 0.01 dB and
// 0.1 deg from 1e-3 to 10 Hz.
TEST(Linearize, TermsOffEqualsThesisModel) {
  const Scenario sc = terms_off(test::baseline());
  const FullLinearModel full = linearize_full(sc);
  const ThesisModel th = build_thesis_model(sc);
  ASSERT_LT((full.force_point - th.force_point).norm(), 1e-15);
  ASSERT_LT((full.angaccel_center - th.angaccel_center).norm(), 1e-15);
  const FreqRespSolver sf(full.ss), st(th.ss);
  const auto f = logspace_hz(1e-3, 10, 200);
  double worst_db = 0.0, worst_deg = 0.0, worst_abs = 0.0, worst_cancel = 0.0;
  std::string worst_pair;
  int excluded = 0, excluded_pairs = 0;
  for (int i = 0; i < 9; ++i)
    for (int o = 0; o < 12; ++o) {
      const FreqResp a = sf.response(i, o, f), b = st.response(i, o, f);
      std::vector<bool> use(f.size(), true);
      bool any = false;
      for (size_t k = 0; k < f.size(); ++k) {
        std::complex<double> ht, hf;
        const double c = cancellation(th.ss, i, o, f[k], &ht);
        cancellation(full.ss, i, o, f[k], &hf);
        if (c > kMaxCancel) {
          use[k] = false;
          any = true;
          ++excluded;
          // unresolved point: the difference is at the level of the cancelling terms x 1e-9
          worst_abs = std::max(worst_abs, std::abs(hf - ht) / (c * std::abs(ht)));
          EXPECT_LT(std::abs(hf - ht), 1e-9 * c * std::abs(ht)) << input_names()[i] << " -> " << output_names()[o];
        } else {
          worst_cancel = std::max(worst_cancel, c);
        }
      }
      if (any) {
        ++excluded_pairs;
        std::printf("  %s -> %s: points with cancellation > %.0e excluded from the dB check\n",
                    input_names()[i].c_str(), output_names()[o].c_str(), kMaxCancel);
      }
      const PairDiff d = compare(a, b, &use);
      EXPECT_LT(d.db, 0.01) << input_names()[i] << " -> " << output_names()[o] << " at " << d.f_db << " Hz";
      EXPECT_LT(d.deg, 0.1) << input_names()[i] << " -> " << output_names()[o];
      if (d.db > worst_db) {
        worst_db = d.db;
        worst_pair = input_names()[i] + " -> " + output_names()[o];
      }
      worst_deg = std::max(worst_deg, d.deg);
    }
  std::printf("terms off, full vs thesis, 9x12 pairs, 200 freqs 1e-3..10 Hz: worst %.2e dB (%s), worst %.2e deg\n"
              "  (largest cancellation factor checked %.1e; %d of %d points in %d pairs above %.0e, there\n"
              "  |H_full - H_thesis| <= %.1e x the cancelling terms)\n",
              worst_db, worst_pair.c_str(), worst_deg, worst_cancel, excluded, 9 * 12 * 200, excluded_pairs,
              kMaxCancel, worst_abs);
}

// (c) Modes of the linearised full model with the terms off = the thesis's
// undamped frequencies to 1e-6 relative (damped ones and zeta too).
TEST(Linearize, TermsOffModesEqualThesis) {
  const Scenario sc = terms_off(test::baseline());
  const FullModalResult fm = full_modes(linearize_full(sc));
  const ModalResult tm = modes(build_thesis_model(sc));
  ASSERT_EQ(fm.undamped_hz.size(), 6u);
  ASSERT_EQ(fm.damped_hz.size(), 6u);
  for (int j = 0; j < 6; ++j) {
    const double rel = std::abs(fm.undamped_hz[j] / tm.undamped_hz[j] - 1.0);
    std::printf("  mode %d  full %.9f Hz  thesis %.9f Hz  rel %.1e  damped %.9f / %.9f  zeta %.6f / %.6f\n", j,
                fm.undamped_hz[j], tm.undamped_hz[j], rel, fm.damped_hz[j], tm.damped_hz[j], fm.damping_ratio[j],
                tm.damping_ratio[j]);
    EXPECT_LT(rel, 1e-6);
    EXPECT_LT(std::abs(fm.damped_hz[j] / tm.damped_hz[j] - 1.0), 1e-6);
    EXPECT_NEAR(fm.damping_ratio[j], tm.damping_ratio[j], 1e-6);
    EXPECT_LT((fm.shapes[j] - Eigen::VectorXd(tm.shapes[j])).cwiseAbs().maxCoeff(), 1e-5);
  }
}

// (b) Sine dwell on the nonlinear model = the linearised full model to 0.05 dB
// (and 0.5 deg) for station.accel.x -> rack.accel.x, at small amplitude.  Every
// orbital term on.  One point is run from rest with a long discard instead of
// the analytic steady start, so that the check does not rest on the linear
// model's initial state.
TEST(SineDwell, AgreesWithLinearisation) {
  const Scenario sc = test::baseline();
  const int in = parse_input_name("station.accel.x"), out = parse_output_name("rack.accel.x");
  const FullLinearModel lin = linearize_full(sc);
  const FreqRespSolver solver(lin.ss);
  const std::vector<double> f = {0.0691, 0.2, 1.0};
  const auto t0 = std::chrono::steady_clock::now();
  SineOptions so;
  so.min_fit_time = 15.0;
  const SineDwellResult r = analysis::sine_dwell(sc, in, out, f, {}, so);
  const FreqResp l = solver.response(in, out, f);
  for (size_t k = 0; k < f.size(); ++k) {
    const auto& p = r.points[k];
    std::printf("  sine %.4f Hz  A %.3e m/s^2  %d periods  sine %.4f dB %.3f deg  linear %.4f dB %.3f deg  "
                "residual %.1e\n",
                f[k], p.amplitude, p.periods, r.resp.magnitude_db[k], r.resp.phase_deg[k], l.magnitude_db[k],
                l.phase_deg[k], p.residual_rel);
    EXPECT_LT(std::abs(r.resp.magnitude_db[k] - l.magnitude_db[k]), 0.05) << f[k];
    EXPECT_LT(std::abs(wrap180(r.resp.phase_deg[k] - l.phase_deg[k])), 0.5) << f[k];
  }
  // from rest: discard ~5 slowest time constants (211 s each, docs/model.md §9.7)
  SineOptions rest;
  rest.steady_start = false;
  rest.settle_time = 1000.0;
  rest.fit_periods = 4;
  const SineDwellResult r2 = analysis::sine_dwell(sc, in, out, {0.2}, {}, rest);
  const FreqResp l2 = solver.response(in, out, {0.2});
  std::printf("  from rest, %.0f s discarded: sine %.4f dB %.3f deg  linear %.4f dB %.3f deg\n",
              r2.points[0].settle_s, r2.resp.magnitude_db[0], r2.resp.phase_deg[0], l2.magnitude_db[0],
              l2.phase_deg[0]);
  EXPECT_LT(std::abs(r2.resp.magnitude_db[0] - l2.magnitude_db[0]), 0.05);
  EXPECT_LT(std::abs(wrap180(r2.resp.phase_deg[0] - l2.phase_deg[0])), 0.5);
  std::printf("  sine dwell wall time %.1f s\n",
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

// (d) Every orbital term on: how the responses change (printed: the table in
// docs/linear-model.md).  Asserted, from the physics of the terms:
//  - the direct transmissibilities of station motion (x->x, y->y, z->z,
//    theta->theta) change by less than 1 dB, x->x by less than 0.05 dB (the
//    thesis: the diagonal damping dominates);
//  - the translational cross-couplings (station.accel.i -> rack.accel.j, i != j)
//    rise by more than 40 dB at 1e-3 Hz, where the station displacement a/w^2
//    is large and the Coriolis and tidal terms act on it;
//  - for station.accel inputs the full model agrees with the thesis model with
//    its five linearised terms on (an independent linear model) to 0.2 dB.
TEST(Linearize, TermsOnReport) {
  const Scenario on = test::baseline();
  const Scenario off = terms_off(on);
  const FreqRespSolver son(linearize_full(on).ss), soff(linearize_full(off).ss);
  // the thesis model with its linearised orbital terms (physical Coriolis)
  ThesisOptions to;
  to.terms.coriolis = to.terms.centripetal_perturbed = to.terms.gravity_gradient = true;
  to.terms.gravity_gradient_torque = to.terms.rotational_coupling = true;
  const FreqRespSolver sth(build_thesis_model(on, 0, to).ss);
  const auto f = logspace_hz(1e-3, 10, 300);
  std::printf("all terms on vs off (full model, baseline fixture), 1e-3..10 Hz, 300 points;\n"
              "last columns: full (terms on) vs the thesis model with its 5 linearised terms on:\n");
  std::printf("  %-20s %-16s %10s %10s %10s %9s %12s %12s %9s %9s\n", "input", "output", "max +dB", "max -dB", "at Hz",
              "max deg", "peak off dB", "|dB| vs th+", "at Hz", "deg");
  double xx = 0.0;
  for (int i = 0; i < 9; ++i)
    for (int o = 0; o < 6; ++o) {
      const FreqResp a = son.response(i, o, f), b = soff.response(i, o, f), c = sth.response(i, o, f);
      const PairDiff dt = compare(a, c);
      double up = 0.0, dn = 0.0, fat = 0.0, deg = 0.0, peak = -1e300;
      for (size_t k = 0; k < f.size(); ++k) {
        const double d = a.magnitude_db[k] - b.magnitude_db[k];
        if (d > up) {
          up = d;
          fat = f[k];
        }
        if (d < dn) dn = d;
        deg = std::max(deg, std::abs(wrap180(a.phase_deg[k] - b.phase_deg[k])));
        peak = std::max(peak, b.magnitude_db[k]);
      }
      if (i == 0 && o == 0) xx = std::max(up, -dn);
      std::printf("  %-20s %-16s %+10.3f %+10.3f %10.4f %9.2f %12.2f %12.3f %9.4f %9.2f\n", input_names()[i].c_str(),
                  output_names()[o].c_str(), up, dn, fat, deg, peak, dt.db, dt.f_db, dt.deg);
      const std::string pair = input_names()[i] + " -> " + output_names()[o];
      if (i < 6 && o == i) {  // direct transmissibility
        EXPECT_LT(std::max(up, -dn), 1.0) << pair;
      }
      if (i < 3 && o < 3 && o != i) {  // translational cross-coupling, at 1e-3 Hz
        EXPECT_GT(a.magnitude_db[0] - b.magnitude_db[0], 40.0) << pair;
      }
      if (i < 3) {
        EXPECT_LT(dt.db, 0.2) << pair << " at " << dt.f_db << " Hz";
      }
    }
  EXPECT_LT(xx, 0.05);
}

// A free station: freqresp's linearisation prescribes it and says so; modes
// can keep it free (its 6 DOFs join the state).
TEST(Linearize, FreeStation) {
  Scenario sc = test::baseline();
  sc.station.mode = StationMode::Free;
  sc.station.attitude_kp = Vec3(1e5, 1e5, 1e5);
  sc.station.attitude_kd = Vec3(1e7, 1e7, 1e7);
  const FullLinearModel p = linearize_full(sc);
  EXPECT_TRUE(p.station_prescribed_for_analysis);
  bool noted = false;
  for (const auto& n : p.notes) noted = noted || n.find("prescribed") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_EQ(p.ss.A.rows(), 24);
  FullLinearOptions o;
  o.prescribe_free_station = false;
  const FullLinearModel fr = linearize_full(sc, o);
  EXPECT_FALSE(fr.station_prescribed_for_analysis);
  EXPECT_EQ(fr.n_mech, 12);
  EXPECT_EQ(fr.ss.A.rows(), 24);
  const FullModalResult m = full_modes(fr);
  EXPECT_EQ(m.undamped_hz.size(), 12u);
  // the rack modes survive (station 500x heavier): one mode near each thesis mode
  const ModalResult tm = modes(build_thesis_model(terms_off(sc)));
  for (double ft : tm.undamped_hz) {
    double best = 1e9;
    for (double ff : m.undamped_hz) best = std::min(best, std::abs(ff / ft - 1.0));
    EXPECT_LT(best, 0.01) << ft;
  }
}
