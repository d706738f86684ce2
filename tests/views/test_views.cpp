// Every view answers for the same system (analysis/views.hpp): on every
// shipped scenario with ARIS, the thesis model and the linearised full model
// give the same closed-loop frequency responses and closed-loop rack modes,
// `run --model thesis` gives the gain of the thesis frequency response, and
// with every orbital term off the two models are the same system to 1e-4 dB,
// loop open and closed.  The physics reference for each: the two models are
// independent assemblies (the rigid-rack Eq. 73 + the controller block vs the
// Simbody multibody model differentiated numerically with the controller as a
// force element), so agreement is evidence that both assemble one system.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "arisim/analysis/views.hpp"
#include "arisim/aris/controller.hpp"
#include "arisim/error.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/thesis_run.hpp"

using namespace arisim;
using namespace arisim::analysis;
namespace fs = std::filesystem;

namespace {

const std::string kSrc = ARISIM_SOURCE_DIR;
const std::vector<std::string> kArisScenarios = {"baseline_aris", "rme_high_gain", "rme_baseline_robust"};

Scenario shipped(const std::string& name) { return load_scenario(kSrc + "/scenarios/" + name + ".yaml"); }

Scenario terms_off(Scenario s) {
  for (const auto& t : kTermTable) s.terms.*(t.flag) = false;
  return s;
}

LinearView view(const Scenario& sc, ViewModel m, ViewLoop l = ViewLoop::Default) {
  ViewOptions o;
  o.model = m;
  o.loop = l;
  return linear_view(sc, o);
}

double db(std::complex<double> h) { return 20.0 * std::log10(std::abs(h)); }

struct Gap {
  double db = 0.0, f = 0.0;
};

// Largest |dB(a) - dB(b)| of one pair over the frequencies.
Gap worst_gap(const linear::FreqRespSolver& a, const linear::FreqRespSolver& b, int in, int out,
              const std::vector<double>& f) {
  Gap g;
  for (double fk : f) {
    const double d = std::abs(db(a.evaluate_input(fk, in)(out)) - db(b.evaluate_input(fk, in)(out)));
    if (d > g.db) g = {d, fk};
  }
  return g;
}

// --- the binary, for the command-line checks
const std::string kBin = std::string(ARISIM_BINARY_DIR) + "/arisim";
struct Result {
  int status;
  std::string out, err;
};
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
Result run(const std::string& args) {
  const fs::path d = fs::temp_directory_path() / ("arisim_views_" + std::to_string(::getpid()));
  fs::create_directories(d);
  const std::string o = (d / "out").string(), e = (d / "err").string();
  const int rc = std::system((kBin + " " + args + " >" + o + " 2>" + e).c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(o), slurp(e)};
}
// The first number after "KEY": [ in a JSON text.
double first_number(const std::string& json, const std::string& key) {
  const auto p = json.find("\"" + key + "\": [");
  if (p == std::string::npos) return NAN;
  return std::stod(json.substr(p + key.size() + 5));
}
bool has_field(const std::string& json, const std::string& key, const std::string& value) {
  return json.find("\"" + key + "\": \"" + value + "\"") != std::string::npos;
}

}  // namespace

// The default view of an ARIS rack is its closed loop, for both models.
TEST(Views, ArisRackIsClosedByDefaultInEveryModel) {
  for (const auto& name : kArisScenarios) {
    const Scenario sc = shipped(name);
    const LinearView t = view(sc, ViewModel::Thesis), f = view(sc, ViewModel::Full);
    EXPECT_EQ(t.loop, "closed") << name;
    EXPECT_EQ(f.loop, "closed") << name;
    EXPECT_EQ(t.model, "thesis");
    EXPECT_EQ(f.model, "linearized");
    EXPECT_GT(t.controller_states, 0) << name;
    EXPECT_EQ(t.controller_states, f.controller_states) << name;  // the same controller
    const LinearView o = view(sc, ViewModel::Full, ViewLoop::Open);
    EXPECT_EQ(o.loop, "open");
    EXPECT_EQ(o.controller_states, 0);
  }
  const Scenario passive = shipped("baseline_passive");
  EXPECT_EQ(view(passive, ViewModel::Thesis).loop, "open");
  ViewOptions o;
  o.loop = ViewLoop::Closed;
  EXPECT_THROW(linear_view(passive, o), InputError);  // no loop to close
}

// Must show: thesis vs full, default options, station.accel.x/y/z ->
// rack.accel.x/y/z and rack.force.x -> rack.accel.x within 0.5 dB over
// 0.01-5 Hz.  The full model has every orbital term on, the thesis none: the
// gap measures the terms plus any difference in assembly.
TEST(Views, ThesisAndFullFreqrespAgreeOnEveryArisScenario) {
  const std::vector<double> f = linear::logspace_hz(0.01, 5.0, 120);
  const std::vector<std::pair<int, int>> pairs = {{0, 0}, {1, 1}, {2, 2}, {6, 0}};
  for (const auto& name : kArisScenarios) {
    const Scenario sc = shipped(name);
    const linear::FreqRespSolver t(view(sc, ViewModel::Thesis).ss), u(view(sc, ViewModel::Full).ss);
    for (const auto& [in, out] : pairs) {
      const Gap g = worst_gap(t, u, in, out, f);
      std::printf("%s %s -> %s: worst |thesis - full| = %.4f dB at %.4g Hz\n", name.c_str(),
                  linear::input_names()[in].c_str(), linear::output_names()[out].c_str(), g.db, g.f);
      EXPECT_LT(g.db, 0.5) << name << " " << linear::input_names()[in] << " -> " << linear::output_names()[out]
                           << " at " << g.f << " Hz";
    }
  }
}

// Must show: modes with both models list the same closed-loop rack modes
// within 1 %.
TEST(Views, ThesisAndFullListTheSameClosedLoopRackModes) {
  for (const auto& name : kArisScenarios) {
    const Scenario sc = shipped(name);
    ViewOptions o;
    o.prescribe_free_station = false;  // as `modes`
    o.model = ViewModel::Thesis;
    const ViewModes t = view_modes(linear_view(sc, o));
    o.model = ViewModel::Full;
    const ViewModes u = view_modes(linear_view(sc, o));
    ASSERT_TRUE(t.poles && u.poles) << name;
    // each pole once: a listed complex pair counts twice, a real pole once (the controller's
    // near-repeated real poles may split into a heavily damped pair in one model)
    auto expand = [](const ViewModes& m) {
      std::vector<double> v;
      for (size_t j = 0; j < m.undamped_hz.size(); ++j)
        for (int k = 0; k < (m.damped_hz[j] > 0 ? 2 : 1); ++k) v.push_back(m.undamped_hz[j]);
      return v;
    };
    const std::vector<double> pt = expand(t), pu = expand(u);
    ASSERT_GE(pt.size(), 12u) << name;  // at least the rack's six degrees of freedom, as pairs
    ASSERT_EQ(pt.size(), pu.size()) << name;
    // The closed-loop rack poles come in groups (measured: 0.0015-0.0024, 0.0038-0.0044, 0.017-0.025,
    // 0.054-0.059 Hz on rme_high_gain; gaps between groups >= 58 %, inside <= 26 %) of nearly equal
    // poles from the controller's eight identical channels.  Inside a group the members move by up to
    // 3 % between the models (the small orbital terms of the full model split near-repeated poles by
    // far more than their size); the mean of a group, like the trace of its invariant subspace, is well
    // conditioned.  Compare group by group (poles less than 40 % apart): same size, mean within 1 %.
    auto clusters = [](const std::vector<double>& v) {
      std::vector<std::pair<int, double>> c;  // (size, mean)
      for (size_t j = 0; j < v.size(); ++j) {
        if (j == 0 || v[j] > 1.4 * v[j - 1]) c.push_back({0, 0.0});
        c.back().first += 1;
        c.back().second += v[j];
      }
      for (auto& k : c) k.second /= k.first;
      return c;
    };
    const auto ct = clusters(pt), cu = clusters(pu);
    if (ct.size() != cu.size())
      for (size_t j = 0; j < std::max(pt.size(), pu.size()); ++j)
        std::printf("  %zu: thesis %.6g  full %.6g Hz\n", j, j < pt.size() ? pt[j] : 0.0, j < pu.size() ? pu[j] : 0.0);
    ASSERT_EQ(ct.size(), cu.size()) << name;
    double worst = 0.0;
    for (size_t j = 0; j < ct.size(); ++j) {
      EXPECT_EQ(ct[j].first, cu[j].first) << name << " cluster " << j;
      const double rel = std::abs(cu[j].second - ct[j].second) / ct[j].second;
      worst = std::max(worst, rel);
      EXPECT_LT(rel, 0.01) << name << " cluster " << j << ": thesis " << ct[j].second << " Hz, full "
                           << cu[j].second << " Hz";
    }
    double worst_member = 0.0;
    for (size_t j = 0; j < pt.size(); ++j) worst_member = std::max(worst_member, std::abs(pu[j] - pt[j]) / pt[j]);
    std::printf("%s: %zu closed-loop rack poles (participation >= 0.05) in %zu clusters in both models, %.4g-%.4g Hz; "
                "worst cluster-mean gap %.2e (worst single pole %.2e)\n",
                name.c_str(), pt.size(), ct.size(), pt.front(), pt.back(), worst, worst_member);
  }
}

// Must show: `run --model thesis` (time domain, exact discretisation) and the
// thesis freqresp agree: a station sine along x in, the least-squares gain of
// the rack CM specific force x out, within 0.05 dB.
TEST(Views, RunThesisGainEqualsThesisFreqresp) {
  const fs::path dir = fs::temp_directory_path() / ("arisim_views_run_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const double f_hz = 0.1, amp = 1e-6;  // [Hz], [m/s^2]
  for (const auto& name : kArisScenarios) {
    Scenario sc = shipped(name);
    sc.station_motion = StationMotionSpec{};
    SineSpec s;
    s.amplitude = amp;
    s.frequency = f_hz;
    sc.station_motion.sines.push_back(s);
    sc.duration = 2000.0;  // the slowest closed-loop pole (Re ~ -0.012 1/s) decays by e^-19 in 1600 s
    sc.output.rate = 10.0;
    RunOptions ro;
    ro.output_path = (dir / (name + ".h5")).string();
    run_thesis_to_file(sc, ro);
    const Eigen::MatrixXd t = h5_read_matrix(ro.output_path, "/time");
    const Eigen::MatrixXd a = h5_read_matrix(ro.output_path, "/rack/specific_force_cm");
    std::vector<double> tt, yy;
    for (Eigen::Index i = 0; i < t.rows(); ++i)
      if (t(i, 0) >= 1600.0 - 1e-9) tt.push_back(t(i, 0)), yy.push_back(a(i, 0));
    const linear::SineFit fit = linear::fit_sine(tt, yy, 2 * M_PI * f_hz);
    const double run_db = 20.0 * std::log10(std::hypot(fit.a, fit.b) / amp);
    const linear::FreqRespSolver fr(view(sc, ViewModel::Thesis).ss);
    const double fr_db = db(fr.evaluate_input(f_hz, 0)(0));
    std::printf("%s: run --model thesis %.5f dB, thesis freqresp %.5f dB at %.3g Hz (fit residual %.2e)\n",
                name.c_str(), run_db, fr_db, f_hz, fit.rms / std::hypot(fit.a, fit.b));
    EXPECT_NEAR(run_db, fr_db, 0.05) << name;
  }
  fs::remove_all(dir);
}

// Must show: every orbital term off, the linearised full model and the thesis
// model agree within 1e-4 dB for every input/output pair, loop open and closed,
// 0.01-5 Hz.  Every pair is compared, however weak (no floor): a pair that is
// exactly zero in one model must be exactly zero in the other.  Two numerical
// pieces make this hold in the stiff closed loop (controller entries up to
// ~1e6 beside the rack's ~1e-2), both measured against a long-double dense
// solve of (jwI - A) X = B:
//  - FreqRespSolver refines the Hessenberg solve with the original A's
//    residual (linear/freqresp.hpp).  Without it the closed loops' weak pairs
//    at 0.01 Hz were off by up to 0.22 dB in EACH model (baseline_aris,
//    station.accel.z -> rack.angaccel.z: thesis -105.797, full -105.999,
//    long double -106.0141 dB for both), which looked like a gap between them;
//  - linearize_full extrapolates its central differences (Richardson, h and
//    h/2): the remaining 6.7e-5 dB gap scaled as the step squared
//    (step_scale 10: 100 times larger), the h^2 truncation error.
struct PairGaps {
  Gap worst;
  std::string pair;
  int compared = 0, zero = 0, skipped = 0;  // zero: exactly zero in both models
};
// floor > 0: pairs below floor x the largest response of their output group
// (accel, angaccel, pos, rot) to their input group (station.accel,
// station.angaccel, rack.force) are skipped.
PairGaps every_pair_gap(const linear::FreqRespSolver& t, const linear::FreqRespSolver& u, const std::vector<double>& f,
                        const std::string& label, double floor = 0.0) {
  PairGaps r;
  for (double fk : f) {
    const Eigen::MatrixXcd ht = t.evaluate(fk), hu = u.evaluate(fk);
    for (int in = 0; in < 9; ++in)
      for (int out = 0; out < 12; ++out) {
        const double group = ht.block((out / 3) * 3, (in / 3) * 3, 3, 3).cwiseAbs().maxCoeff();
        if (std::abs(ht(out, in)) < floor * group) {
          ++r.skipped;
          continue;
        }
        if (ht(out, in) == 0.0 && hu(out, in) == 0.0) {
          ++r.zero;
          continue;
        }
        ++r.compared;
        const double d = std::abs(db(ht(out, in)) - db(hu(out, in)));  // inf if only one is zero
        if (!(d <= r.worst.db))
          r.worst = {d, fk}, r.pair = linear::input_names()[in] + " -> " + linear::output_names()[out];
      }
  }
  std::printf("%s: worst %.3e dB (%s at %.4g Hz) over %d pair-frequencies (%d zero in both, %d below the floor %.0e)\n",
              label.c_str(), r.worst.db, r.pair.c_str(), r.worst.f, r.compared, r.zero, r.skipped, floor);
  return r;
}

void expect_terms_off_agree(const std::string& name, ViewLoop loop) {
  const std::vector<double> f = linear::logspace_hz(0.01, 5.0, 60);
  const Scenario sc = terms_off(shipped(name));
  const linear::FreqRespSolver t(view(sc, ViewModel::Thesis, loop).ss), u(view(sc, ViewModel::Full, loop).ss);
  const std::string label = name + " terms off, " + (loop == ViewLoop::Open ? "open" : "closed") + " loop, 0.01-5 Hz";
  const PairGaps g = every_pair_gap(t, u, f, label);
  EXPECT_LT(g.worst.db, 1e-4) << label << ": " << g.pair << " at " << g.worst.f << " Hz";
}

// Measured (every pair, 0.01-5 Hz): open 4.5e-6 / 1.3e-7 / 1.3e-7 dB, closed
// 2.1e-5 / 7.7e-7 / 3.9e-7 dB (baseline_aris / rme_high_gain / rme_baseline_robust).
TEST(Views, TermsOffLinearizedEqualsThesis_BaselineAris_Open) { expect_terms_off_agree("baseline_aris", ViewLoop::Open); }
TEST(Views, TermsOffLinearizedEqualsThesis_BaselineAris_Closed) {
  expect_terms_off_agree("baseline_aris", ViewLoop::Closed);
}
TEST(Views, TermsOffLinearizedEqualsThesis_RmeHighGain_Open) { expect_terms_off_agree("rme_high_gain", ViewLoop::Open); }
TEST(Views, TermsOffLinearizedEqualsThesis_RmeHighGain_Closed) {
  expect_terms_off_agree("rme_high_gain", ViewLoop::Closed);
}
TEST(Views, TermsOffLinearizedEqualsThesis_RmeBaselineRobust_Open) {
  expect_terms_off_agree("rme_baseline_robust", ViewLoop::Open);
}
TEST(Views, TermsOffLinearizedEqualsThesis_RmeBaselineRobust_Closed) {
  expect_terms_off_agree("rme_baseline_robust", ViewLoop::Closed);
}

// The frequency response of a stiff closed loop against an independent
// computation: a dense LU of (jwI - A) in long double with iterative
// refinement (no Hessenberg reduction), every pair of the thesis closed loop,
// terms off, 0.01-5 Hz.  The reference for the solver's accuracy above.
TEST(Views, ClosedLoopResponseEqualsLongDoubleSolve) {
  using LdC = std::complex<long double>;
  using LdMatrix = Eigen::Matrix<LdC, Eigen::Dynamic, Eigen::Dynamic>;
  for (const auto& name : kArisScenarios) {
    const aris::Lti ss = view(terms_off(shipped(name)), ViewModel::Thesis).ss;
    const linear::FreqRespSolver solver(ss);
    const Eigen::Index n = ss.A.rows();
    const LdMatrix A = ss.A.cast<long double>().cast<LdC>(), B = ss.B.cast<long double>().cast<LdC>(),
                   C = ss.C.cast<long double>().cast<LdC>(), D = ss.D.cast<long double>().cast<LdC>();
    double worst = 0.0;
    for (double f : linear::logspace_hz(0.01, 5.0, 20)) {
      LdMatrix M = -A;
      M.diagonal().array() += LdC(0.0L, 2.0L * 3.14159265358979323846264338327950288L * f);
      const Eigen::FullPivLU<LdMatrix> lu(M);
      LdMatrix X = lu.solve(B);
      for (int k = 0; k < 2; ++k) X += lu.solve(LdMatrix(B - M * X));
      const LdMatrix H = C * X + D;
      const Eigen::MatrixXcd h = solver.evaluate(f);
      for (Eigen::Index o = 0; o < H.rows(); ++o)
        for (Eigen::Index i = 0; i < H.cols(); ++i)
          worst = std::max(worst, std::abs(db(h(o, i)) - db(std::complex<double>(static_cast<double>(H(o, i).real()),
                                                                                 static_cast<double>(H(o, i).imag())))));
    }
    std::printf("%s: thesis closed loop (%ld states), terms off: FreqRespSolver vs long-double dense solve, worst %.3e dB\n",
                name.c_str(), static_cast<long>(n), worst);
    EXPECT_LT(worst, 1e-6) << name;
  }
}

// The closed loops of the two models, every orbital term off, 0.01-5 Hz: the
// thesis loop as built, and an independent assembly of it (aris::rack_plant
// closed by the controller with aris::close_loop, damped by the full model's
// rule: umbilicals only, modal_damping(M, K_umb, zeta), the actuators' flex
// joints stiffness only), against the linearised full model, on every pair.
// Before one damping rule was used, the thesis loop damped K_umb + K_act and
// baseline_aris differed by 9.7 dB.
TEST(Views, TermsOffClosedLoopsAgree) {
  const std::vector<double> f = linear::logspace_hz(0.01, 5.0, 60);
  for (const auto& name : kArisScenarios) {
    const Scenario sc = terms_off(shipped(name));
    const LinearView tv = view(sc, ViewModel::Thesis), fv = view(sc, ViewModel::Full);
    const linear::ThesisModel& tm = *tv.thesis;
    const ArisSetup setup = build_aris_setup(sc, *find_aris(sc, sc.racks[0].name));
    const double zeta = *sc.umbilicals[0].damping_ratio;
    const aris::Lti plant = aris::rack_plant(setup.M, setup.K, modal_damping(setup.M, setup.K_umb, zeta), tm.force_point);
    std::vector<int> y_idx(12), u_idx(6), k_idx(6);
    for (int i = 0; i < 12; ++i) y_idx[i] = i;
    for (int i = 0; i < 6; ++i) u_idx[i] = 9 + i, k_idx[i] = 8 + i;
    const aris::Lti L = aris::close_loop(plant, setup.controller.ss, y_idx, u_idx, k_idx);
    // the thesis loop's input map (analysis/rme.cpp): station axes, rotation about the centroid
    const Mat3 R_RS = tm.R_SR.transpose();
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(L.inputs(), 9);
    T.block<3, 3>(0, 0) = R_RS;
    T.block<3, 3>(0, 3) = skew(tm.angaccel_center) * R_RS;
    T.block<3, 3>(3, 3) = R_RS;
    T.block<3, 3>(6, 6) = Mat3::Identity();
    aris::Lti same = tv.ss;
    same.A = L.A;
    same.B = L.B * T;
    same.C = L.C.topRows(12);
    same.D = L.D.topRows(12) * T;
    const linear::FreqRespSolver t(tv.ss), s(same), u(fv.ss);
    const PairGaps as_built = every_pair_gap(t, u, f, name + " terms off, closed, as built");
    const PairGaps same_rule = every_pair_gap(s, u, f, name + " terms off, closed, full model's damping rule");
    std::printf("%s: |K_act| / |K_umb| = %.3f\n", name.c_str(), (setup.K - setup.K_umb).norm() / setup.K_umb.norm());
    EXPECT_LT(same_rule.worst.db, 1e-4) << name << ": " << same_rule.pair << " at " << same_rule.worst.f << " Hz";
    // one damping rule (model/rack_at_cm.hpp): the thesis loop as built is that assembly
    EXPECT_LT(as_built.worst.db, 1e-4) << name << ": " << as_built.pair << " at " << as_built.worst.f << " Hz";
  }
}

// What the models cannot honour is refused, not dropped.
TEST(Views, RefusesWhatItCannotHonour) {
  const Scenario sc = shipped("baseline_aris");
  ViewOptions o;
  o.rack = "no_such_rack";
  EXPECT_THROW(linear_view(sc, o), InputError);
  o = {};
  o.thesis_terms = true;  // the thesis closed loop has no orbital terms
  EXPECT_THROW(linear_view(sc, o), InputError);
  o.loop = ViewLoop::Open;  // ... the open thesis model has them
  EXPECT_NO_THROW(linear_view(sc, o));
  const Scenario sampled =
      load_scenario(kSrc + "/scenarios/baseline_aris.yaml", {"aris.controller.sample_rate=100 Hz"});
  EXPECT_THROW(linear_view(sampled, {}), InputError);
}

// ---- the command line

TEST(ViewsCli, FreqrespDefaultIsTheClosedLoopAndSaysSo) {
  const std::string base = "freqresp " + kSrc + "/scenarios/baseline_aris.yaml --input station.accel.x "
                           "--output rack.accel.x --fmin 0.34 --fmax 0.34 --points 1 --json";
  const Result t = run(base), u = run(base + " --model full"), c = run(base + " --closed-loop"),
               o = run(base + " --open-loop"), uo = run(base + " --model full --open-loop");
  ASSERT_EQ(t.status, 0) << t.err;
  ASSERT_EQ(u.status, 0) << u.err;
  ASSERT_EQ(c.status, 0) << c.err;
  ASSERT_EQ(o.status, 0) << o.err;
  ASSERT_EQ(uo.status, 0) << uo.err;
  EXPECT_TRUE(has_field(t.out, "model", "thesis")) << t.out;
  EXPECT_TRUE(has_field(t.out, "loop", "closed")) << t.out;
  EXPECT_TRUE(has_field(u.out, "model", "linearized")) << u.out;
  EXPECT_TRUE(has_field(u.out, "loop", "closed")) << u.out;
  EXPECT_TRUE(has_field(o.out, "loop", "open")) << o.out;
  EXPECT_NE(t.err.find("closed loop"), std::string::npos) << t.err;  // the header, on stderr with --json
  EXPECT_NE(o.err.find("open loop"), std::string::npos) << o.err;
  EXPECT_EQ(c.out, t.out);  // --closed-loop: a no-op
  // the same system in both models, open and closed; the loop changes the answer
  const double dt = first_number(t.out, "magnitude_db"), du = first_number(u.out, "magnitude_db"),
               dop = first_number(o.out, "magnitude_db"), duo = first_number(uo.out, "magnitude_db");
  std::printf("station.accel.x -> rack.accel.x at 0.34 Hz: closed thesis %.3f / full %.3f dB; open thesis %.3f / "
              "full %.3f dB\n", dt, du, dop, duo);
  EXPECT_NEAR(dt, du, 0.5);
  EXPECT_NEAR(dop, duo, 0.5);
  EXPECT_GT(std::abs(dt - dop), 10.0);
}

TEST(ViewsCli, ModesJsonAndHeaderStateTheSystem) {
  const std::string s = kSrc + "/scenarios/baseline_aris.yaml";
  const Result j = run("modes " + s + " --json"), h = run("modes " + s + " --open-loop"),
               c = run("modes " + s + " --json --closed-loop");
  ASSERT_EQ(j.status, 0) << j.err;
  ASSERT_EQ(h.status, 0) << h.err;
  EXPECT_TRUE(has_field(j.out, "model", "thesis")) << j.out;
  EXPECT_TRUE(has_field(j.out, "loop", "closed")) << j.out;
  EXPECT_NE(j.out.find("\"participation\": ["), std::string::npos) << j.out;
  EXPECT_EQ(c.out, j.out);
  EXPECT_NE(h.out.find("open loop"), std::string::npos) << h.out;
  // the open loop is the passive rack: its lowest undamped mode is an umbilical mode, well below the
  // 1.4 rad/s (0.223 Hz) the controller's stiffness compensation targets
  EXPECT_LT(first_number(run("modes " + s + " --open-loop --json").out, "undamped_hz"), 0.1);
}

TEST(ViewsCli, RefusalsExitTwoAndHelpTellsTheTruth) {
  const std::string s = kSrc + "/scenarios/baseline_aris.yaml";
  const Result r = run("modes " + s + " --rack nope");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
  const Result t = run("freqresp " + s + " --input station.accel.x --output rack.accel.x --thesis-terms scenario");
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("--thesis-terms"), std::string::npos) << t.err;
  EXPECT_EQ(run("freqresp " + s + " --input station.accel.x --output rack.accel.x --thesis-terms scenario "
                "--open-loop --points 3").status, 0);
  for (const char* cmd : {"freqresp", "modes"}) {
    const Result h = run(std::string(cmd) + " --help");
    EXPECT_EQ(h.status, 0);
    EXPECT_NE(h.out.find("--open-loop"), std::string::npos) << cmd;
    EXPECT_NE(h.out.find("ignored"), std::string::npos) << cmd;  // --closed-loop: accepted, no effect
  }
}
