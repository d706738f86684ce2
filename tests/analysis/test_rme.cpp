// RME comparison (analysis/rme.hpp), the closed-loop state space, and the
// amplitude-dependent umbilical (elements/amplitude_stiffness.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "arisim/analysis/rme.hpp"
#include "arisim/aris/controller.hpp"
#include "arisim/elements/amplitude_stiffness.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/aris/geometry.hpp"
#include "rme_fixture.hpp"

using namespace arisim;
using namespace arisim::analysis;

namespace {
Scenario baseline_aris() { return load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml"); }
void all_terms_off(Scenario& s) {
  for (const auto& info : kTermTable) s.terms.*info.flag = false;
}
}  // namespace

// ============================================================== band scheme
TEST(RmeBands, EdgesAndCentresAreTheThesisCodes) {
  const RmeBandScheme b = rme_band_scheme();
  ASSERT_EQ(b.edges_hz.size(), 37u);
  ASSERT_EQ(b.centers_hz.size(), 36u);
  // wtob(13) = 6 / 2^12, wbord = logspace over 12 octaves, 3 per octave
  EXPECT_NEAR(b.edges_hz.front(), 6.0 / 4096.0, 1e-15);
  EXPECT_NEAR(b.edges_hz.back(), 6.0, 1e-12);
  for (int k = 0; k < 37; ++k) EXPECT_NEAR(b.edges_hz[k], 6.0 * std::pow(2.0, (k - 36) / 3.0), 1e-12 * b.edges_hz[k]);
  // every third edge is an octave edge 6 / 2^n of wtob
  for (int n = 0; n <= 12; ++n) EXPECT_NEAR(b.edges_hz[36 - 3 * n], 6.0 / std::pow(2.0, n), 1e-12);
  // wcf(15) and wcf(29): arithmetic means of their edges, 0.04204 and 1.0676 Hz
  EXPECT_NEAR(b.centers_hz[14], 0.5 * 6.0 * (std::pow(2.0, -22.0 / 3) + std::pow(2.0, -21.0 / 3)), 1e-14);
  EXPECT_NEAR(b.centers_hz[14], 0.042040, 5e-6);
  EXPECT_NEAR(b.centers_hz[28], 1.06775, 5e-5);
  std::printf("flight bands wcf(15:29) [Hz]:");
  for (int j = 14; j < 29; ++j) std::printf(" %.4g", b.centers_hz[j]);
  std::printf("\n");
  const auto g = rme_grid_hz();
  ASSERT_EQ(g.size(), 150u);
  EXPECT_NEAR(g.front(), 1e-3 / 6.28, 1e-18);
  EXPECT_NEAR(g.back(), 100.0 / 6.28, 1e-12);
}

TEST(RmeBands, AveragesConstantAndPowerLawAsTheCodeDoes) {
  const RmeBandScheme b = rme_band_scheme();
  const auto g = rme_grid_hz();
  std::vector<double> c(g.size(), 0.25), pw(g.size());
  const double p = -2.0;
  for (size_t i = 0; i < g.size(); ++i) pw[i] = std::pow(g[i], p);
  const RmeBandAverage ac = rme_band_average(b, g, c), ap = rme_band_average(b, g, pw);
  // grid f_i = f0 r^i; band j holds i in [ceil(log(e_j/f0)/log r), floor(log(e_j+1/f0)/log r)]
  const double f0 = g[0], lr = std::log(10.0) * 5.0 / 149.0;
  int total = 0;
  for (int j = 14; j < 29; ++j) {
    const int lo = static_cast<int>(std::ceil(std::log(b.edges_hz[j] / f0) / lr - 1e-9));
    const int hi = static_cast<int>(std::floor(std::log(b.edges_hz[j + 1] / f0) / lr + 1e-9));
    const int n = hi - lo + 1;
    EXPECT_EQ(ac.count[j], n) << j;
    EXPECT_GE(n, 2);
    EXPECT_LE(n, 4);
    total += n;
    EXPECT_NEAR(ac.mean[j], 0.25, 1e-15);
    // mean of a geometric sequence: f_lo^p (r^(p n) - 1) / (n (r^p - 1))
    const double flo = f0 * std::exp(lr * lo), rp = std::exp(lr * p);
    const double analytic = std::pow(flo, p) * (std::pow(rp, n) - 1.0) / (n * (rp - 1.0));
    EXPECT_NEAR(ap.mean[j], analytic, 1e-12 * analytic) << j;
  }
  std::printf("grid points in the 15 flight bands: %d\n", total);
}

// ============================================================== closed loop
TEST(RmeClosedLoop, NamedStateSpaceIsTheArisClosedLoop) {
  const Scenario s = baseline_aris();
  const ThesisClosedLoop cl = thesis_closed_loop(s);
  const RackSpec& rk = s.racks[0];
  const Mat6 M = rigid_body_mass_matrix(rk.mass, rk.inertia);
  const Mat6 K = transfer_to_origin(s.umbilicals[0].stiffness, s.umbilicals[0].point);
  const aris::ArisClosedLoop ref = aris::build_closed_loop(M, K, 0.015, cl.thesis.force_point);
  const linear::FreqRespSolver sol(cl.ss);
  for (double f : {1e-3, 0.05, 1.0}) {
    const Eigen::MatrixXcd h = sol.evaluate(f), hr = ref.loop.freq_hz(f);
    // two evaluations of an 86-state system (Hessenberg solve vs LU; measured up to 2e-5 apart for the
    // force columns at 1e-3 Hz, near the loop integrators); a wrong input mapping would be O(1) off:
    // relative to the largest entry of the column among outputs of the same kind (accelerations, displacements)
    for (int i : {0, 1, 2, 6, 7, 8})
      for (int g = 0; g < 2; ++g) {
        const double scale = hr.col(i).segment(6 * g, 6).cwiseAbs().maxCoeff();
        for (int o = 6 * g; o < 6 * g + 6; ++o)
          EXPECT_LT(std::abs(h(o, i) - hr(o, i)), 1e-4 * scale) << f << " " << i << " " << o;
      }
  }
  // station x -> rack x about 0 dB at 1e-3 Hz; force -> accel ~ 1/M_R at 10 Hz (ft/s^2 per lbf: -34.8 dB)
  const double d0 = 20 * std::log10(std::abs(sol.evaluate_input(1e-3, 0)[0]));
  const double df = 20 * std::log10(std::abs(sol.evaluate_input(10.0, 6)[0]) * linear::thesis_scale("rack.force.x", "rack.accel.x"));
  std::printf("closed loop: x->x at 1e-3 Hz %.3f dB; Fx->ax at 10 Hz %.2f dB (20 log10(1/54.916) = %.2f)\n", d0, df,
              20 * std::log10(1 / 54.916));
  EXPECT_NEAR(d0, 0.0, 0.5);
  EXPECT_NEAR(df, 20 * std::log10(1 / 54.916), 3.0);
}

// ============================================================== RME comparison
TEST(RmeFixture, PlantStiffnessIsTheMeasuredKmu) {
  const Scenario s = test::rme_fixture();
  const ArisSetup st = build_aris_setup(s, s.aris.front());
  const Mat6 kt = aris::stiffness_to_thesis_units(st.K);
  const Mat6 kmu = test::rme_kmu_thesis_units();
  std::printf("fixture umbilical stiffness at the CM (SI, Kmu - K_act), as in rme_fixture.yaml:\n");
  for (int i = 0; i < 6; ++i) {
    std::printf("        - [");
    for (int j = 0; j < 6; ++j) std::printf("%s%.10g", j ? ", " : "", s.umbilicals[0].stiffness(i, j));
    std::printf("]\n");
  }
  EXPECT_LT((kt - kmu).cwiseAbs().maxCoeff(), 1e-6 * kmu.cwiseAbs().maxCoeff());
  EXPECT_EQ(s.aris.front().controller.loop_gain, 2.0);
  EXPECT_EQ(s.aris.front().failed_actuators, std::vector<int>{8});
}

TEST(Rme, ThesisModelFifteenBandsThreeAxesFinite) {
  RmeOptions o;
  o.full = false;
  const RmeResult r = rme_compare(test::rme_fixture(), o);
  ASSERT_EQ(r.center_hz.size(), 15u);
  ASSERT_EQ(r.axes.size(), 3u);
  for (const auto& a : r.axes) {
    ASSERT_EQ(a.thesis_db.size(), 15u);
    ASSERT_EQ(a.flight_db.size(), 15u);
    for (int j = 0; j < 15; ++j) EXPECT_TRUE(std::isfinite(a.thesis_db[j])) << a.axis << j;
    std::printf("axis %s: RMS(thesis - flight) %.2f dB; band 15 %.2f dB (flight %.2f), band 29 %.2f dB (flight %.2f)\n",
                a.axis.c_str(), a.rms_thesis, a.thesis_db[0], a.flight_db[0], a.thesis_db[14], a.flight_db[14]);
    // isolation: every band below 0 dB and falling with frequency overall
    for (int j = 0; j < 15; ++j) EXPECT_LT(a.thesis_db[j], 0.0);
    EXPECT_LT(a.thesis_db[14], a.thesis_db[0] - 10.0);
  }
}

// Full nonlinear model (sine dwell) with the orbital terms off against the
// thesis closed loop in one band: they differ only by the model's
// nonlinearity and numerics.  Tolerance 0.1 dB (test_aris_full measures ~0.02 dB
// for the baseline rack).
TEST(Rme, FullModelAgreesWithThesisModelWithTermsOff) {
  Scenario s = test::rme_fixture();
  all_terms_off(s);
  RmeOptions o;
  o.bands = {2};  // band 17, 0.067 Hz: the largest difference of the bands tried (band 25: 0.006 dB)
  o.settle_min = 10.0;
  o.fit_min = 20.0;
  const RmeResult r = rme_compare(s, o);
  ASSERT_EQ(r.axes.size(), 3u);
  for (const auto& a : r.axes)
    for (size_t j = 0; j < r.bands.size(); ++j) {
      std::printf("axis %s band %d (%.4g Hz): thesis %.3f dB, full %.3f dB, diff %+.4f dB\n", a.axis.c_str(),
                  r.bands[j] + 15, r.center_hz[j], a.thesis_db[j], a.full_db[j], a.full_db[j] - a.thesis_db[j]);
      EXPECT_TRUE(std::isfinite(a.full_db[j]));
      EXPECT_NEAR(a.full_db[j], a.thesis_db[j], 0.1) << a.axis << " band " << r.bands[j] + 15;
    }
}

// ============================================================== amplitude-dependent umbilical
TEST(AmplitudeUmbilical, ScalarLawLimitsGradientAndDescribingFunction) {
  const double dk = 500.0, x0 = 1e-3;
  // small and large amplitudes: secant stiffness f/x -> dk and -> 0
  EXPECT_NEAR(softening_force(dk, x0, 1e-7) / 1e-7, dk, 1e-5 * dk);
  EXPECT_LT(std::abs(softening_force(dk, x0, 10e-3) / 10e-3), 1e-20 * dk);
  EXPECT_NEAR(softening_tangent(dk, x0, 0.0), dk, 1e-12);
  // force = dV/dx, tangent = df/dx (central differences)
  for (double x : {-2.5e-3, -4e-4, 3e-4, 1e-3, 1.7e-3}) {
    const double h = 1e-8;
    const double dv = (softening_potential(dk, x0, x + h) - softening_potential(dk, x0, x - h)) / (2 * h);
    const double df = (softening_force(dk, x0, x + h) - softening_force(dk, x0, x - h)) / (2 * h);
    EXPECT_NEAR(dv, softening_force(dk, x0, x), 1e-6 * dk * x0);
    EXPECT_NEAR(df, softening_tangent(dk, x0, x), 1e-5 * dk);
  }
  // describing function: Bessel closed form vs the first Fourier coefficient by quadrature
  for (double A : {1e-6, 3e-4, 1e-3, 2.5e-3, 1e-2, 0.2}) {
    const int n = 20000;
    double s = 0.0;
    for (int k = 0; k < n; ++k) {
      const double t = 2 * M_PI * (k + 0.5) / n;
      s += softening_force(dk, x0, A * std::sin(t)) * std::sin(t);
    }
    const double quad = s * (2 * M_PI / n) / (M_PI * A);
    std::printf("describing stiffness at A = %.3g m: closed form %.6g, quadrature %.6g N/m\n", A,
                softening_describing(dk, x0, A), quad);
    EXPECT_NEAR(softening_describing(dk, x0, A), quad, 1e-9 * dk);
  }
  EXPECT_NEAR(softening_describing(dk, x0, 0.0), dk, 1e-12);
  // the asymptotic branch joins the Bessel one
  const double Aj = 2 * x0 * std::sqrt(500.0);
  EXPECT_NEAR(softening_describing(dk, x0, Aj * (1 - 1e-9)), softening_describing(dk, x0, Aj * (1 + 1e-9)),
              1e-6 * softening_describing(dk, x0, Aj));
}

namespace {
// The baseline rack on its umbilical, station prescribed, orbital terms off,
// no damping: a free oscillation from an initial offset.
Scenario free_oscillation(bool amplitude) {
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_passive.yaml");
  all_terms_off(s);
  s.station_motion = StationMotionSpec{};
  s.disturbers.clear();
  s.forces.clear();
  s.umbilicals[0].damping_ratio.reset();
  s.umbilicals[0].damping.setZero();
  if (amplitude) s.umbilicals[0].amplitude_dependence = AmplitudeDependenceSpec{3.0, 1e-3, 1e-3};
  s.racks[0].initial_offset = Vec3(1.5e-3, -1e-3, 2e-3);
  s.racks[0].initial_rotation = Vec3(1e-3, -2e-3, 1.5e-3);
  s.integrator.method = IntegratorMethod::Dopri5;  // error control at 1e-12 (the scenario's own encke has none)
  s.integrator.accuracy = 1e-12;
  s.integrator.max_step = 0.05;
  return s;
}
double energy(const OrbitalModel& m, const SimTK::State& s) {
  double e = 0.0;
  for (const auto& b : m.bodies()) {
    if (b.prescribed) continue;
    const auto& mb = b.term.mobod;
    const Vec3 v = to_eigen(mb.findStationVelocityInGround(s, to_simtk(b.term.com_B)));
    const Mat3 R = to_eigen(mb.getBodyRotation(s).asMat33());
    const Vec3 w = to_eigen(mb.getBodyAngularVelocity(s));
    e += 0.5 * b.term.mass * v.squaredNorm() + 0.5 * w.dot(R * b.term.inertia_B * R.transpose() * w);
  }
  for (const auto& u : m.umbilicals()) e += u.impl->calcPotentialEnergy(s);
  return e;
}
}  // namespace

TEST(AmplitudeUmbilical, ConservesEnergyInAFreeOscillation) {
  for (bool amp : {false, true}) {
    const Scenario s = free_oscillation(amp);
    OrbitalModel m(s);
    Simulator sim(m);
    SimTK::State s0 = m.initial_state();
    m.realize_acceleration(s0);
    const double e0 = energy(m, s0);
    double worst = 0.0, vmax = 0.0;
    sim.run(60.0, 0.1, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
      worst = std::max(worst, std::abs(energy(m, st) - e0));
      vmax = std::max(vmax, m.umbilicals()[0].impl->read(st).xdot.head<3>().norm());
    });
    std::printf("%s umbilical: energy %.6e J, max |E - E0| %.3e J (relative %.2e) over 60 s, max |v| %.3g m/s\n",
                amp ? "amplitude-dependent" : "linear", e0, worst, worst / e0, vmax);
    EXPECT_GT(vmax, 1e-4);  // it does oscillate
    EXPECT_LT(worst / e0, 1e-7);
  }
}

TEST(AmplitudeUmbilical, ForceMatchesSmallAndLargeStiffness) {
  // the element's wrench for a pure translation along z at the connection point
  for (double factor : {2.0, 3.0}) {
    Scenario s = free_oscillation(true);
    s.umbilicals[0].amplitude_dependence->small_motion_factor = factor;
    const double kzz = s.umbilicals[0].stiffness(2, 2), x0 = 1e-3;
    for (double d : {1e-6, 20e-3}) {
      s.racks[0].initial_offset = Vec3(0, 0, d);
      s.racks[0].initial_rotation.setZero();
      OrbitalModel m(s);
      SimTK::State st = m.initial_state();
      m.realize_acceleration(st);
      const UmbilicalReading r = m.umbilicals()[0].impl->read(st);
      const double kz = -r.wrench[2] / r.x[2];
      const double expect = d < x0 ? factor * kzz : kzz;
      std::printf("factor %.1f, offset %.3g m: delta_z %.4g m, -f_z/delta_z = %.6g N/m (K_zz %.6g, expected %.6g)\n",
                  factor, d, r.x[2], kz, kzz, expect);
      // offsets move the rack CM; at the connection point delta_z equals d (no rotation)
      EXPECT_NEAR(r.x[2], d, 1e-12);
      EXPECT_NEAR(kz, expect, 1e-4 * expect);
    }
  }
}

TEST(AmplitudeUmbilical, LoaderReadsAndRejects) {
  const std::string base = baseline_aris().source_text;
  const Scenario ok = load_scenario_text(base, "x.yaml",
                                         {"umbilicals[0].amplitude_dependence={small_motion_factor: 2, transition: 1 mm}"});
  ASSERT_TRUE(ok.umbilicals[0].amplitude_dependence);
  EXPECT_EQ(ok.umbilicals[0].amplitude_dependence->small_motion_factor, 2.0);
  EXPECT_NEAR(ok.umbilicals[0].amplitude_dependence->transition, 1e-3, 1e-15);
  EXPECT_EQ(ok.umbilicals[0].amplitude_dependence->rotation_transition, 0.0);
  auto err = [&](const std::string& v) {
    try {
      load_scenario_text(base, "x.yaml", {"umbilicals[0].amplitude_dependence=" + v});
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string e1 = err("{small_motion_factor: 0.5, transition: 1 mm}");
  EXPECT_NE(e1.find(">= 1"), std::string::npos) << e1;
  const std::string e2 = err("{small_motion_factor: 2}");
  EXPECT_NE(e2.find("transition"), std::string::npos) << e2;
  const std::string e3 = err("{small_motion_factor: 2, transition: 1 s}");
  EXPECT_NE(e3.find("transition"), std::string::npos) << e3;
  const std::string e4 = err("{small_motion_factor: 2, transition: 1 mm, transiton: 2 mm}");
  EXPECT_NE(e4.find("transiton"), std::string::npos) << e4;
  std::printf("errors:\n  %s\n  %s\n  %s\n  %s\n", e1.c_str(), e2.c_str(), e3.c_str(), e4.c_str());
}

// Linear analysis with the describing function: at station amplitudes far
// below the transition the effective stiffness is K_small, far above it K_large.
TEST(AmplitudeUmbilical, DescribingFunctionLoopBetweenTheTwoLimits) {
  Scenario s = test::rme_fixture();
  s.umbilicals[0].amplitude_dependence = AmplitudeDependenceSpec{2.0, 1e-3, 0.0};
  const double f = 0.05;
  auto mag = [&](const ThesisClosedLoop& cl) {
    return std::abs(linear::FreqRespSolver(cl.ss).evaluate_input(f, 2)[2]);
  };
  const double nominal = mag(thesis_closed_loop(without_amplitude_dependence(s)));
  ClosedLoopOptions co;
  Mat6 ks = s.umbilicals[0].stiffness;
  for (int i = 0; i < 3; ++i) ks(i, i) *= 2.0;
  co.K_umb_plant = ks;
  const double small = mag(thesis_closed_loop(s, co));
  const double tiny = mag(amplitude_closed_loop(s, {}, 2, f, 1e-9, 30));
  const double huge = mag(amplitude_closed_loop(s, {}, 2, f, 1.0, 30));
  const double mid = mag(amplitude_closed_loop(s, {}, 2, f, 1e-3, 30));
  std::printf("z->z at %.3g Hz: K_large %.3f dB, K_small %.3f dB; describing function at 1e-9 m/s^2 %.3f dB, "
              "1e-3 m/s^2 %.3f dB, 1 m/s^2 %.3f dB\n",
              f, 20 * std::log10(nominal), 20 * std::log10(small), 20 * std::log10(tiny), 20 * std::log10(mid),
              20 * std::log10(huge));
  EXPECT_NEAR(tiny, small, 1e-6 * small);
  EXPECT_NEAR(huge, nominal, 1e-3 * nominal);
  EXPECT_GT(small, nominal);  // a stiffer umbilical isolates less
}
