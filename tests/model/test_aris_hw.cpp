// ARIS hardware and controller configuration (docs/aris.md Sec. 6): the
// aris.controller.* keys reach the controller, the stability check before a
// run, force limits, accelerometers at their heads, sensor noise, and the
// discrete-time controller.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "arisim/aris/controller.hpp"
#include "arisim/aris/discretize.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/aris_stability.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"
#include "common/cli_run.hpp"
#include "common/thesis_units.hpp"

using namespace arisim;

namespace {
constexpr double kTwoPi = 6.283185307179586;
const std::string kDir = std::string(ARISIM_SOURCE_DIR) + "/scenarios/";

Scenario load(const std::string& name, const std::vector<std::string>& set = {}) {
  return load_scenario(kDir + name, set);
}

std::string load_error(const std::vector<std::string>& set) {
  try {
    load("baseline_aris.yaml", set);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// u(jw) of the controller from the rack CM x acceleration, every actuator.
Eigen::VectorXcd accel_to_u(const Scenario& s, double f) {
  const ArisSetup a = build_aris_setup(s, s.aris.front());
  return a.controller.ss.freq_hz(f).block(0, 0, 8, 1);
}

// Max |y| over a dataset.
double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
}  // namespace

// ---------------------------------------------------------------- keys
TEST(ArisKeys, TransferFunctionReachesTheController) {
  // accel_filter given as zeros/poles/gain with a complex pair: the controller's
  // accel -> force response changes by exactly H_new / H_default at every frequency
  const std::vector<std::string> set = {
      "aris.controller.accel_filter={zeros: [], poles: [[-100 rad/s, 150 rad/s]], gain: 32500}"};
  const Scenario s0 = load("baseline_aris.yaml"), s1 = load("baseline_aris.yaml", set);
  const aris::TransferFunction h = aris::transfer_function(s1.aris.front().controller.accel_filter);
  ASSERT_EQ(h.poles().size(), 2u);  // the conjugate is added
  const auto H = [](double f) {
    const std::complex<double> sj(0.0, kTwoPi * f);
    return 32500.0 / ((sj + 100.0 - std::complex<double>(0, 150)) * (sj + 100.0 + std::complex<double>(0, 150)));
  };
  for (double f : {0.01, 0.3, 5.0, 40.0}) {
    const std::complex<double> h_def = aris::transfer_function(s0.aris.front().controller.accel_filter).freq_hz(f);
    const Eigen::VectorXcd u0 = accel_to_u(s0, f), u1 = accel_to_u(s1, f);
    Eigen::Index j;
    u0.cwiseAbs().maxCoeff(&j);
    const std::complex<double> ratio = u1[j] / u0[j], want = H(f) / h_def;
    EXPECT_NEAR(std::abs(ratio / want - 1.0), 0.0, 1e-8) << f << " Hz";
  }
  // num/den form, the PID and the loop switches
  const Scenario s2 = load("baseline_aris.yaml", {"aris.controller.lag={num: [1, 2], den: [1, 4]}",
                                                 "aris.controller.pid={p: 0.05, i: 0.01, d: 5, derivative_pole: 100 rad/s}",
                                                 "aris.controller.position_loop=false"});
  EXPECT_NEAR(std::abs(aris::transfer_function(s2.aris.front().controller.lag).freq_hz(0.0)), 0.5, 1e-15);
  EXPECT_EQ(s2.aris.front().controller.kp, 0.05);
  EXPECT_EQ(s2.aris.front().controller.deriv_pole, 100.0);
  EXPECT_FALSE(s2.aris.front().controller.position_loop);
  for (double f : {0.05, 2.0}) {
    const Eigen::VectorXcd u0 = accel_to_u(s0, f), u2 = accel_to_u(s2, f);
    const std::complex<double> sj(0.0, kTwoPi * f);
    EXPECT_NEAR(std::abs(u2[0] / u0[0] - (sj + 2.0) / (sj + 4.0)), 0.0, 1e-8);
  }
}

TEST(ArisKeys, EllipticDesignMeetsItsSpecification) {
  const Scenario s = load("rme_high_gain.yaml");
  const aris::TransferFunction e = aris::transfer_function(s.aris.front().controller.elliptic);
  ASSERT_EQ(e.order(), 8);
  // passband 0..25 Hz within 0.5 dB (DC = -0.5 dB for even order), edge at -0.5 dB
  double pmin = 1e9, pmax = -1e9;
  for (double f = 0.0; f <= 25.0; f += 0.01) {
    const double db = 20 * std::log10(std::abs(e.freq_hz(f)));
    pmin = std::min(pmin, db), pmax = std::max(pmax, db);
  }
  EXPECT_GT(pmin, -0.5 - 1e-6);
  EXPECT_LT(pmax, 1e-6);
  // stopband: at and above the first frequency where |H| reaches -60 dB it never rises above -60 dB
  double fs = 0;
  for (double f = 25.0; f < 200.0 && fs == 0; f += 0.001)
    if (20 * std::log10(std::abs(e.freq_hz(f))) <= -60.0) fs = f;
  ASSERT_GT(fs, 25.0);
  double smax = -1e9;
  for (double f = fs; f < 5000.0; f *= 1.001) smax = std::max(smax, 20 * std::log10(std::abs(e.freq_hz(f))));
  EXPECT_LT(smax, -60.0 + 1e-3);
  std::printf("8th-order elliptic 25 Hz: passband %.4f..%.4f dB, -60 dB reached at %.3f Hz (ratio %.4f), stopband max %.3f dB\n",
              pmin, pmax, fs, fs / 25.0, smax);
}

TEST(ArisKeys, BrokenInputsNameTheKey) {
  std::string e = load_error({"aris.controller.lag={num: [1, 0, 0], den: [1, 1]}"});
  EXPECT_NE(e.find("aris.controller.lag"), std::string::npos) << e;
  EXPECT_NE(e.find("improper"), std::string::npos) << e;
  e = load_error({"aris.controller.accel_comp={zeros: [1 rad/s], poles: [2 rad/s]}"});
  EXPECT_NE(e.find("aris.controller.accel_comp.gain"), std::string::npos) << e;
  e = load_error({"aris.controller.elliptic={elliptic: {order: 8, passband: 25 Hz, ripple: 3 dB, stopband: 2 dB}}"});
  EXPECT_NE(e.find("aris.controller.elliptic.elliptic.stopband"), std::string::npos) << e;
  e = load_error({"aris.controller.pk={zero: [[6, 1]]}"});
  EXPECT_NE(e.find("aris.controller.pk.zero"), std::string::npos) << e;
  e = load_error({"aris.force_limit=[1 N, 2 N]"});
  EXPECT_NE(e.find("aris.force_limit"), std::string::npos) << e;
  // three actuators out leave a rank-deficient Tutox: refused at load
  e = load_error({"aris.failed_actuators=[1, 2, 3]"});
  EXPECT_NE(e.find("aris.failed_actuators: singular actuator geometry"), std::string::npos) << e;
}

// ---------------------------------------------------------------- stability
TEST(ArisStability, ShippedLoopsAreStableAndAWrongSignIsNot) {
  for (const char* name : {"baseline_aris.yaml", "rme_high_gain.yaml", "rme_baseline_robust.yaml"}) {
    const LoopStability st = aris_loop_stability(load(name));
    std::printf("%s: %s\n", name, st.message.c_str());
    EXPECT_TRUE(st.stable) << name << ": " << st.message;
    EXPECT_LT(st.max_real, 0.0);
  }
  const LoopStability bad = aris_loop_stability(load("baseline_aris.yaml", {"aris.loop_gain=-1"}));
  std::printf("loop_gain -1: %s\n", bad.message.c_str());
  EXPECT_FALSE(bad.stable);
  EXPECT_GT(bad.max_real, 0.0);
  EXPECT_NE(bad.message.find("UNSTABLE"), std::string::npos);
  // the same pole from the plain linear loop of build_closed_loop (no damping difference matters for the sign)
  const LoopStability d = aris_loop_stability(load("baseline_aris.yaml", {"aris.controller.sample_rate=1000 Hz"}));
  std::printf("baseline at 1 kHz: %s\n", d.message.c_str());
  EXPECT_TRUE(d.stable);
}

// ---------------------------------------------------------------- discrete controller
TEST(ArisDiscrete, ZohOfAFirstOrderBlockIsTheExponential) {
  aris::Lti g;
  const double a = -3.7, T = 0.01;
  g.A = Eigen::MatrixXd::Constant(1, 1, a);
  g.B = Eigen::MatrixXd::Constant(1, 1, 2.0);
  g.C = Eigen::MatrixXd::Constant(1, 1, 1.0);
  g.D = Eigen::MatrixXd::Zero(1, 1);
  const aris::Lti d = aris::zoh(g, T);
  EXPECT_NEAR(d.A(0, 0), std::exp(a * T), 1e-15);
  EXPECT_NEAR(d.B(0, 0), 2.0 * (std::exp(a * T) - 1.0) / a, 1e-15);
}

TEST(ArisDiscrete, LoopAtOneKilohertzMatchesTheContinuousOne) {
  const Scenario s = load("baseline_aris.yaml");
  const ArisSetup a = build_aris_setup(s, s.aris.front());
  const aris::ArisClosedLoop cl =
      aris::close_aris_loop(a.M, a.K_umb, a.K, a.C_umb, Vec3::Zero(), a.geometry, a.controller);
  // The sampled loop differs from the continuous one by O(T): the held command
  // delays the direct stiffness path pk z by ~T/2, a delayed spring, i.e. a
  // damping change of |pk| T / 2.  So the difference must shrink 10x from 1 kHz to 10 kHz.
  std::map<double, double> worst_at;
  for (double rate : {10000.0, 1000.0, 200.0}) {
    const double T = 1.0 / rate;
    const aris::Lti d = aris::discrete_aris_loop(cl, T);
    double worst = 0.0;
    for (double f : {0.01, 0.03, 0.1, 0.3, 1.0, 3.0}) {
      // station x acceleration -> rack CM x acceleration
      const std::complex<double> hc = cl.loop.freq_hz(f)(0, 0);
      const std::complex<double> z = std::exp(std::complex<double>(0.0, kTwoPi * f * T));
      Eigen::MatrixXcd zi = -d.A.cast<std::complex<double>>();
      zi.diagonal().array() += z;
      const std::complex<double> hd =
          (d.C.row(0).cast<std::complex<double>>() * zi.partialPivLu().solve(d.B.col(0).cast<std::complex<double>>()))(0, 0) +
          d.D(0, 0);
      const double diff = 20 * std::log10(std::abs(hd) / std::abs(hc));
      std::printf("discrete %.0f Hz vs continuous, f %5.2f Hz: %8.3f dB vs %8.3f dB, diff %+.4f dB, phase %+.3f deg\n",
                  rate, f, 20 * std::log10(std::abs(hd)), 20 * std::log10(std::abs(hc)), diff,
                  std::arg(hd / hc) * 180 / 3.141592653589793);
      worst = std::max(worst, std::abs(diff));
    }
    worst_at[rate] = worst;
  }
  std::printf("worst |discrete - continuous| over 0.01-3 Hz: 10 kHz %.4f dB, 1 kHz %.4f dB, 200 Hz %.4f dB\n",
              worst_at[10000.0], worst_at[1000.0], worst_at[200.0]);
  EXPECT_LT(worst_at[1000.0], 0.3);
  EXPECT_LT(worst_at[10000.0], 0.15 * worst_at[1000.0]);
  EXPECT_GT(worst_at[200.0], 3.0 * worst_at[1000.0]);
}

TEST(ArisDiscrete, NonlinearRunAtOneKilohertzMatchesTheContinuousRun) {
  // 20 s of the shipped scenario (0.1 Hz station sine): rack CM specific force, discrete vs continuous
  auto series = [](const Scenario& s) {
    OrbitalModel m(s);
    Simulator sim(m);
    const int rack = m.body_index("rack");
    const TermSwitches on = specific_force_terms(s);
    std::vector<double> fx;
    sim.run(s.duration, 0.05, [&](const Sample& smp) {
      fx.push_back(sample_body(m, rack, smp, m.orbit().at(smp.time()), on).specific_force_cm.x());
    });
    return fx;
  };
  // DOPRI5 for both: a 1 kHz controller restarts the integrator every 1 ms, and
  // each CVODE restart recomputes its Jacobian (11x slower here, docs/aris.md)
  const std::vector<double> c = series(load("baseline_aris.yaml", {"duration=20 s", "integrator.method=dopri5"}));
  const std::vector<double> d = series(
      load("baseline_aris.yaml", {"duration=20 s", "integrator.method=dopri5", "aris.controller.sample_rate=1 kHz"}));
  ASSERT_EQ(c.size(), d.size());
  double dmax = 0.0, cmax = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    dmax = std::max(dmax, std::abs(c[i] - d[i]));
    cmax = std::max(cmax, std::abs(c[i] - c[0]));
  }
  std::printf("20 s, 1 kHz discrete vs continuous: max |f_x diff| %.3g ug, max |f_x - f_x(0)| %.3g ug\n",
              dmax / kMicroG, cmax / kMicroG);
  EXPECT_LT(dmax, 0.02 * cmax);
}

// ---------------------------------------------------------------- force limit
TEST(ArisLimits, TinyLimitHoldsAndIsCounted) {
  const std::string out = std::string(ARISIM_BINARY_DIR) + "/aris_limit_test.h5";
  const double limit = 8e-4;  // N; the shipped run reaches 2.0 mN in its first 20 s (0.023 N over 100 s)
  const Scenario s = load("baseline_aris.yaml", {"duration=20 s", "aris.force_limit=8e-4 N"});
  RunOptions opt;
  opt.output_path = out;
  const RunResult r = run_to_file(s, opt);
  const Eigen::MatrixXd u = h5_read_matrix(out, "/aris/actuator_force");
  ASSERT_EQ(u.cols(), 8);
  EXPECT_EQ(u.rows(), r.stats.samples);
  EXPECT_LE(max_abs(u), limit * (1 + 1e-12));
  EXPECT_GT(r.aris_saturated_samples, 0);
  const auto attr = h5_read_number_attribute(out, "/aris", "saturated_samples");
  ASSERT_TRUE(attr.has_value());
  EXPECT_EQ(*attr, static_cast<double>(r.aris_saturated_samples));
  EXPECT_EQ(h5_read_string_attribute(out, "/aris/actuator_force", "units"), "N");
  std::printf("force limit %.3g N: max |u| %.4g N, %ld of %ld samples saturated\n", limit, max_abs(u),
              r.aris_saturated_samples, r.stats.samples);
  // no limit: never saturated, and the forces exceed the tiny limit (so the test above means something)
  const RunResult r0 = run_to_file(load("baseline_aris.yaml", {"duration=20 s"}), opt);
  EXPECT_EQ(r0.aris_saturated_samples, 0);
  std::printf("no limit: max |u| %.4g N\n", max_abs(h5_read_matrix(out, "/aris/actuator_force")));
  EXPECT_GT(max_abs(h5_read_matrix(out, "/aris/actuator_force")), 2 * limit);
}

// ---------------------------------------------------------------- accelerometers
namespace {
void all_terms(Scenario& s, bool on) {
  for (const auto& t : kTermTable) s.terms.*t.flag = on;
}

std::vector<Vec3> rack_force_series(const Scenario& s, double dt) {
  OrbitalModel m(s);
  Simulator sim(m);
  const int rack = m.body_index("rack");
  const TermSwitches on = specific_force_terms(s);
  std::vector<Vec3> f;
  sim.run(s.duration, dt, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
    f.push_back(sample_body(m, rack, smp, m.orbit().at(st.getTime()), on).specific_force_cm);
  });
  return f;
}
}  // namespace

TEST(ArisSensors, HeadsAndCmAgreeWithTheOrbitalTermsOff) {
  // the 0.1 ug, 0.1 Hz station sine of the shipped scenario, 20 s, every orbital term off:
  // the heads read the rigid-body transfer of the CM's acceleration (Txtow), up to w x (w x r)
  // (a tight explicit integration, so that the comparison sees the sensors, not the tolerance)
  const std::vector<std::string> tight = {"duration=20 s", "integrator.method=dopri5", "integrator.accuracy=1e-9"};
  auto with = [&](const char* loc) {
    std::vector<std::string> o = tight;
    o.push_back(std::string("aris.sensors.accelerometers.location=") + loc);
    return o;
  };
  Scenario h = load("baseline_aris.yaml", with("heads"));
  Scenario c = load("baseline_aris.yaml", with("cm"));
  all_terms(h, false);
  all_terms(c, false);
  const std::vector<Vec3> fh = rack_force_series(h, 0.05), fc = rack_force_series(c, 0.05);
  ASSERT_EQ(fh.size(), fc.size());
  double dmax = 0.0, amax = 0.0;
  for (size_t i = 0; i < fh.size(); ++i) {
    dmax = std::max(dmax, (fh[i] - fc[i]).cwiseAbs().maxCoeff());
    amax = std::max(amax, (fc[i] - fc[0]).cwiseAbs().maxCoeff());
  }
  std::printf("heads vs cm, terms off, 20 s: max |diff| %.3g ug of a %.3g ug response\n", dmax / kMicroG,
              amax / kMicroG);
  EXPECT_LT(dmax, 1e-4 * amax);
}

TEST(ArisSensors, HeadsSeeTheTidalAndCentripetalGradient) {
  // At the equilibrium the rack is at rest in LVLH: a point p reads
  // f_L = diag(0, n^2, -3 n^2) p (Hill: along-track tidal and centripetal cancel,
  // cross-track -n^2 y, radial 3 n^2 along nadir), so head h's axis i reads
  // a_i . R^T diag(0, n^2, -3 n^2) R r_h more than the CM does.
  Scenario h = load("baseline_aris.yaml", {"aris.sensors.accelerometers.location=heads"});
  Scenario c = load("baseline_aris.yaml", {"aris.sensors.accelerometers.location=cm"});
  ASSERT_TRUE(h.terms.tidal_gravity && h.terms.centripetal);
  const OrbitalModel mh(h), mc(c);
  SimTK::State sh = mh.initial_state(), sc = mc.initial_state();
  mh.realize_acceleration(sh);
  mc.realize_acceleration(sc);
  const Vec8 wh = mh.aris()->axis_readings(sh), wc = mc.aris()->axis_readings(sc);
  const double n = std::sqrt(h.orbit.mu / std::pow(h.orbit.semi_major_axis, 3));
  const Mat3 R = to_eigen(mh.bodies()[mh.body_index("rack")].term.mobod.getBodyRotation(sh).asMat33());
  const Mat3 T = Eigen::Vector3d(0.0, n * n, -3.0 * n * n).asDiagonal();
  const aris::ArisGeometrySpec g = aris::thesis_geometry_spec();
  double worst = 0.0;
  for (int i = 0; i < 8; ++i) {
    const Vec3 r = g.head[g.axis_head[i]];
    const double want = g.axis[i].dot(R.transpose() * T * R * r);
    worst = std::max(worst, std::abs((wh[i] - wc[i]) - want));
    if (i == 0)
      std::printf("axis 1 at head 1: heads - cm = %.6g ug, analytic %.6g ug\n", (wh[i] - wc[i]) / kMicroG,
                  want / kMicroG);
    EXPECT_NEAR(wh[i] - wc[i], want, 1e-3 * std::abs(want) + 1e-13) << "axis " << i + 1;
  }
  std::printf("heads - cm vs r . (tidal + centripetal gradient): worst miss %.3g m/s^2\n", worst);
}

TEST(ArisSensors, NoiseHasItsDensityAndIsReproducible) {
  const std::string out = std::string(ARISIM_BINARY_DIR) + "/aris_noise_test.h5";
  const double nd = 10 * kMicroG;  // 10 ug/sqrt(Hz)
  auto run = [&](long seed) {
    // (DOPRI5: held noise restarts the integrator every 2 ms, see ArisDiscrete above)
    const Scenario s = load("baseline_aris.yaml", {"duration=2 s", "output.rate=500 Hz", "aris.record_states=true",
                                                   "integrator.method=dopri5",
                                                   "aris.sensors.accelerometers.noise_density=10 ug",
                                                   "aris.sensors.accelerometers.noise_rate=500 Hz",
                                                   "aris.sensors.accelerometers.seed=" + std::to_string(seed)});
    RunOptions opt;
    opt.output_path = out;
    run_to_file(s, opt);
    return std::make_pair(h5_read_matrix(out, "/aris/actuator_force"), h5_read_matrix(out, "/aris/controller_states"));
  };
  const auto a = run(5), b = run(5), c = run(6);
  EXPECT_EQ((a.first - b.first).cwiseAbs().maxCoeff(), 0.0);  // same seed, same run
  EXPECT_GT((a.first - c.first).cwiseAbs().maxCoeff(), 0.0);
  // the held noise (last 8 states), one recorded sample per noise interval (row 0 repeats row 1):
  // independent N(0, nd^2 f/2) draws at f = 500 Hz
  const Eigen::MatrixXd noise = a.second.rightCols(8).bottomRows(a.second.rows() - 1);
  const double rms = std::sqrt(noise.array().square().mean()), want = nd * std::sqrt(500.0 / 2.0);
  // one-sided PSD of a held white sequence at low frequency: 2 sigma^2 / f
  const double density = std::sqrt(2.0 * rms * rms / 500.0);
  std::printf("noise: %ld draws, rms %.4g ug (want %.4g), density %.4g ug/rtHz (given %.4g)\n",
              static_cast<long>(noise.size()), rms / kMicroG, want / kMicroG, density / kMicroG, nd / kMicroG);
  EXPECT_NEAR(rms / want, 1.0, 0.04);  // 8000 draws: 1 sigma of the rms is 0.8 %
  // white: neighbouring draws of the generator uncorrelated
  double c1 = 0.0, c0 = 0.0;
  for (long k = 0; k < 20000; ++k) {
    const double x = aris_gaussian(5, k, 0), y = aris_gaussian(5, k + 1, 0);
    c1 += x * y, c0 += x * x;
  }
  EXPECT_LT(std::abs(c1 / c0), 0.03);
  EXPECT_NEAR(c0 / 20000, 1.0, 0.03);
}

// ---------------------------------------------------------------- the CLI refuses an unstable loop
TEST(ArisStability, RunRefusesAnUnstableLoopUnlessAllowed) {
  if (!std::filesystem::exists(arisim::test::arisim_binary())) GTEST_SKIP() << "build/arisim not built";
  const std::string out = std::string(ARISIM_BINARY_DIR) + "/aris_unstable_test.h5";
  const std::vector<std::string> base = {"run", kDir + "baseline_aris.yaml", "--no-progress", "--duration", "0.2",
                                         "-o", out, "--set", "aris.loop_gain=-1"};
  const arisim::test::CommandResult refused = arisim::test::run_arisim_argv(base);
  EXPECT_EQ(refused.status, 2) << refused.output();
  EXPECT_NE(refused.output().find("UNSTABLE: largest real part 12.76"), std::string::npos) << refused.output();
  EXPECT_NE(refused.output().find("--allow-unstable"), std::string::npos) << refused.output();
  std::vector<std::string> allow = base;
  allow.push_back("--allow-unstable");
  const arisim::test::CommandResult allowed = arisim::test::run_arisim_argv(allow);
  EXPECT_EQ(allowed.status, 0) << allowed.output();
}

// ---------------------------------------------------------------- RME scenarios
TEST(ArisRme, TotalStiffnessAtTheCmIsKmuAndBothRun) {
  Mat6 kmu_thesis;
  kmu_thesis << 64.5, 3.6, 2.6, 4.5, -194, 31, 3.6, 54.5, 0, 145, -12, -17, 2.6, 0, 49.2, -20, 11, 5, 4.5, 145, -20,
      503, -29, -54, -194, -12, 11, -29, 662, -86, 31, -17, 5, -54, -86, 72.4;
  const Mat6 kmu = aris::stiffness_from_thesis_units(kmu_thesis);
  for (const char* name : {"rme_high_gain.yaml", "rme_baseline_robust.yaml"}) {
    Scenario s = load(name, {"duration=5 s"});
    const ArisSetup a = build_aris_setup(s, s.aris.front());
    // the controller's plant stiffness and the model's elements at the CM: both Kmu
    EXPECT_LT((a.K - kmu).cwiseAbs().maxCoeff(), 1e-9 * kmu.cwiseAbs().maxCoeff()) << name;
    EXPECT_FALSE(s.aris.front().passive_stiffness);
    EXPECT_TRUE(a.geometry.spec.failed[7]);
    EXPECT_NEAR(s.racks[0].mass, 27.6 * arisim::test::kSlug, 1e-9);
    OrbitalModel m(s);
    Simulator sim(m);
    double umax = 0.0;
    bool finite = true;
    sim.run(s.duration, 0.05, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
      const Vec8 u = m.aris()->actuator_forces(st);
      finite = finite && u.allFinite();
      umax = std::max(umax, u.cwiseAbs().maxCoeff());
      EXPECT_EQ(u[7], 0.0);  // actuator #8 is out
    });
    EXPECT_TRUE(finite) << name;
    std::printf("%s: 5 s run, max |u| %.4g N\n", name, umax);
  }
}
