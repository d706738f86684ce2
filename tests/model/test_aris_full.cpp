// The ARIS controller as a Simbody force element with its own states
// (model/aris_force.hpp, docs/aris.md Sec. 5): the shipped closed loop runs
// stably, and the full model's station x -> rack x transmissibility agrees
// with the linear closed loop of aris::build_closed_loop.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>

#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/aris/controller.hpp"
#include "arisim/disturbance/station_motion.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"

using namespace arisim;

namespace {
constexpr double kTwoPi = 6.283185307179586;
Scenario shipped() { return load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml"); }

struct RunStats {
  double max_f = 0.0, rms_late = 0.0, max_u = 0.0;
  bool finite = true;
};

RunStats run_stats(const Scenario& s) {
  OrbitalModel m(s);
  Simulator sim(m);
  const int rack = m.body_index("rack");
  const TermSwitches on = specific_force_terms(s);
  RunStats r;
  Vec3 f0 = Vec3::Zero();
  bool first = true;
  double sum2 = 0.0;
  long n = 0;
  sim.run(s.duration, 0.05, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
    const Vec3 f = sample_body(m, rack, smp, m.orbit().at(st.getTime()), on).specific_force_cm;
    if (first) f0 = f, first = false;
    const Vec3 d = f - f0;
    r.finite = r.finite && f.allFinite();
    r.max_f = std::max(r.max_f, d.cwiseAbs().maxCoeff());
    if (st.getTime() > 0.5 * s.duration) sum2 += d.squaredNorm(), ++n;
    if (m.aris()) {
      const auto u = m.aris()->actuator_forces(st);
      r.finite = r.finite && u.allFinite();
      r.max_u = std::max(r.max_u, u.cwiseAbs().maxCoeff());
    }
  });
  r.rms_late = std::sqrt(sum2 / std::max(1L, n));
  return r;
}
}  // namespace

TEST(ArisFull, ShippedScenarioRunsStable) {
  const Scenario s = shipped();
  ASSERT_TRUE(!s.aris.empty() && s.aris.front().enabled);
  EXPECT_EQ(s.duration, 100.0);
  {
    const OrbitalModel m(s);
    ASSERT_NE(m.aris(), nullptr);
    EXPECT_EQ(m.aris()->num_states(), 74);
    EXPECT_EQ(m.initial_state().getNZ(), 74);
    EXPECT_LT(m.equilibrium().residual, 1e-12);
  }
  const RunStats a = run_stats(s);
  Scenario p = s;
  p.aris.clear();
  const RunStats b = run_stats(p);
  std::printf("baseline_aris 100 s: max |f - f(0)| %.4g ug, RMS over 50-100 s %.4g ug, max |u| %.4g N\n",
              a.max_f / kMicroG, a.rms_late / kMicroG, a.max_u);
  std::printf("baseline_passive:   max |f - f(0)| %.4g ug, RMS over 50-100 s %.4g ug\n", b.max_f / kMicroG,
              b.rms_late / kMicroG);
  EXPECT_TRUE(a.finite);
  // 0.1 ug station sine at 0.1 Hz: bounded well below the input level
  EXPECT_LT(a.max_f, 1.0 * kMicroG);
  EXPECT_LT(a.rms_late, b.rms_late);  // the controller isolates at 0.1 Hz (passive: near resonance)
}

// The controller states' tolerances (ArisForceImpl::state_atol) control the error:
// halving the accuracy moves the rack specific force by far less than 1e-4 ug.
TEST(ArisFull, HalvingToleranceChangesSpecificForceBelow1e4MicroG) {
  auto record = [](double accuracy) {
    Scenario s = shipped();
    s.integrator.accuracy = accuracy;
    OrbitalModel m(s);
    Simulator sim(m);
    const int rack = m.body_index("rack");
    const TermSwitches on = specific_force_terms(s);
    std::vector<Vec3> f;
    sim.run(s.duration, 0.1, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
      f.push_back(sample_body(m, rack, smp, m.orbit().at(st.getTime()), on).specific_force_cm);
    });
    return f;
  };
  const auto a = record(1e-9), b = record(5e-10);
  ASSERT_EQ(a.size(), b.size());
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).cwiseAbs().maxCoeff());
  std::printf("baseline_aris: max |f(1e-9) - f(5e-10)| = %.3g ug\n", d / kMicroG);
  EXPECT_LT(d, 1e-4 * kMicroG);
}

TEST(ArisFull, SineDwellMatchesLinearClosedLoop) {
  Scenario base = shipped();
  for (const auto& info : kTermTable) base.terms.*info.flag = false;
  base.station_motion.sines.clear();
  base.points.clear();
  base.integrator.max_step = 0.05;
  const RackSpec& rk = base.racks[0];
  const Mat6 M = rigid_body_mass_matrix(rk.mass, rk.inertia);
  const Mat6 K_umb = transfer_to_origin(base.umbilicals[0].stiffness, base.umbilicals[0].point);
  const Vec3 r_p(0.5334, 0.484632, 0.966216);
  const aris::ArisClosedLoop cl = aris::build_closed_loop(M, K_umb, 0.015, r_p);
  const aris::Lti& L = cl.loop;
  const int nx = L.states();
  ASSERT_EQ(nx, 12 + 74);
  // the one sine dwell (analysis/sine_dwell.hpp): station x sine of w^2 1e-4 m,
  // 20 s (at least one period) discarded, 40 s (at least 2 periods) fitted,
  // started on the linear closed loop's steady state: Im(X amp e^{jwt}) at t = 0
  linear::SineOptions so;
  so.settle_time = 20.0;
  so.min_settle_periods = 1;
  so.min_fit_time = 40.0;
  so.start = [&](Scenario& s, ModelStart& start, double f, double amp) {
    Eigen::MatrixXcd Mj = -L.A.cast<std::complex<double>>();
    Mj.diagonal().array() += std::complex<double>(0.0, kTwoPi * f);
    const Eigen::VectorXcd X = Mj.partialPivLu().solve(L.B.col(0).cast<std::complex<double>>());
    const Eigen::VectorXd x0 = amp * X.imag();
    const StationMotion sm(s.station_motion);
    const auto y0 = sm.translation(0.0);
    s.racks[0].initial_offset = x0.segment<3>(0) + y0.x;
    s.racks[0].initial_rotation = x0.segment<3>(3);
    s.racks[0].initial_velocity = x0.segment<3>(6) + y0.v;
    s.racks[0].initial_angular_velocity = x0.segment<3>(9);
    start.aris_states[s.aris.front().rack].assign(x0.data() + 12, x0.data() + nx);
  };
  const std::vector<double> freqs = {0.01, 0.1, 1.0};
  const linear::SineDwellResult r = analysis::sine_dwell(base, 0, 0, freqs, {}, so);
  double worst = 0.0;
  for (const linear::SineDwellPoint& p : r.points) {
    const double f = p.frequency_hz;
    const std::complex<double> hl = L.freq_hz(f)(0, 0);
    const double db = 20 * std::log10(std::abs(p.h)), dbl = 20 * std::log10(std::abs(hl));
    const double ph = std::arg(p.h / hl) * 180 / M_PI;
    std::printf("f %6.3f Hz: full %8.3f dB, linear %8.3f dB, diff %+.4f dB, phase diff %+.3f deg, fit residual %.2e\n",
                f, db, dbl, db - dbl, ph, p.residual_rel);
    worst = std::max(worst, std::abs(db - dbl));
    EXPECT_LT(std::abs(db - dbl), 0.5) << f << " Hz";
  }
  std::printf("worst |full - linear| = %.4f dB\n", worst);
}

TEST(ArisFull, LoaderChecksTheArisSection) {
  const Scenario s = shipped();
  const std::string text = s.source_text;
  auto load_with = [&](const std::vector<std::string>& set) { return load_scenario_text(text, "baseline_aris.yaml", set); };
  const Scenario ok = load_with({"aris.failed_actuators=[8]", "aris.loop_gain=2"});
  ASSERT_FALSE(ok.aris.empty());
  EXPECT_EQ(ok.aris.front().failed_actuators, std::vector<int>{8});
  EXPECT_EQ(ok.aris.front().controller.loop_gain, 2.0);
  try {
    load_with({"aris.enbled=true"});
    FAIL() << "unknown key accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'enabled'"), std::string::npos) << e.what();
  }
  EXPECT_ANY_THROW(load_with({"aris.rack=nope"}));
  EXPECT_ANY_THROW(load_with({"aris.failed_actuators=[9]"}));
  EXPECT_ANY_THROW(load_with({"aris.failed_actuators=[1, 1]"}));
  // a failed actuator (#8, as on the RME) still builds and runs
  Scenario f = ok;
  f.duration = 5.0;
  f.aris.front().controller.loop_gain = 1.0;
  OrbitalModel m(f);
  Simulator sim(m);
  bool finite = true;
  sim.run(f.duration, 0.5, [&](const Sample& smp) {
    const SimTK::State& st = smp.state(); finite = finite && m.aris()->actuator_forces(st).allFinite(); });
  EXPECT_TRUE(finite);
}
