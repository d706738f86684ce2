// The periodic steady state by shooting (sim/periodic_steady_state.hpp),
// against physics: the state after a long transient has decayed, the analytic
// steady state of a driven damped oscillator, periodicity of the recorded
// outputs, and refusal of forcing that is not periodic.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>

#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/sim/periodic_steady_state.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/sim/thesis_run.hpp"
#include "common/fixtures.hpp"

using namespace arisim;

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

SineSpec station_sine(double amplitude, double f_hz, Vec3 axis = Vec3::UnitX()) {
  SineSpec s;
  s.kind = MotionKind::Translation;
  s.axis = axis;
  s.amplitude = amplitude;
  s.frequency = f_hz;
  return s;
}

// The baseline rack (every orbital term on) with damping ratio 0.2 on every
// umbilical mode, so that its slowest transient decays with a time constant
// of 1 / (0.2 * 2 pi * 0.05 Hz) = 16 s: a 600 s discard (37 time constants)
// leaves exp(-37) = 1e-16 of it.  Driven by a 10 ug station sine at 0.1 Hz
// and a 0.05 N sine force at 0.3 Hz on the rack (common period 10 s).
Scenario damped_driven() {
  Scenario s = test::baseline();
  s.umbilicals[0].damping_ratio = 0.2;
  s.station_motion.sines.push_back(station_sine(10.0 * kMicroG, 0.1, Vec3(1, 0.5, -0.2).normalized()));
  PointForceSpec f;
  f.name = "shaker";
  f.body = "rack";
  f.point = Vec3(0.3, 0.2, 0.5);
  f.direction = Vec3(0, 0, 1);
  f.amplitude = 0.05;
  f.frequency = 0.3;
  s.forces.push_back(f);
  s.integrator.accuracy = 1e-11;
  return s;
}

// The state Y at t_end of a run from the model's own start.
std::vector<double> state_at(const OrbitalModel& m, double t_end) {
  std::vector<double> y;
  Simulator sim(m);
  sim.run(t_end, t_end, [&](const Sample& s) {
    if (std::abs(s.time() - t_end) < 1e-9) {
      const SimTK::Vector& Y = s.raw_state().getY();
      y.assign(&Y[0], &Y[0] + Y.size());
    }
  });
  return y;
}

// Per group of a free body (q: angles, translation; u: angular velocity, velocity):
// max |a - b| / max |b| over the group.
void expect_groups_equal(const OrbitalModel& m, const std::vector<double>& a, const std::vector<double>& b,
                         double rel) {
  const SimTK::State& s = m.initial_state();
  const int nq = s.getNQ();
  const auto& mb = m.bodies()[m.body_index("rack")].term.mobod;
  const int q0 = mb.getFirstQIndex(s), u0 = nq + mb.getFirstUIndex(s);
  const char* names[4] = {"rotation", "position", "angular velocity", "velocity"};
  const int first[4] = {q0, q0 + 3, u0, u0 + 3};
  for (int g = 0; g < 4; ++g) {
    double diff = 0.0, scale = 0.0;
    for (int i = first[g]; i < first[g] + 3; ++i) {
      diff = std::max(diff, std::abs(a[i] - b[i]));
      scale = std::max(scale, std::abs(b[i]));
    }
    std::printf("rack %-17s shooting vs discard: %.3e (scale %.3e, relative %.2e)\n", names[g], diff, scale,
                diff / scale);
    EXPECT_GT(scale, 0.0) << names[g];
    EXPECT_LE(diff, rel * scale) << names[g];
  }
}

}  // namespace

TEST(PeriodicSteadyState, EqualsTheStateAfterALongDiscard) {
  const Scenario sc = damped_driven();
  const PeriodicSteadyState ps = periodic_steady_state(sc);
  std::printf("%s\n", ps.summary().c_str());
  EXPECT_DOUBLE_EQ(ps.period, 10.0);
  EXPECT_TRUE(ps.converged);
  // 600 s from the equilibrium at rest = 60 whole periods: the transient is gone
  const OrbitalModel m(sc);
  const std::vector<double> y_discard = state_at(m, 600.0);
  ASSERT_EQ(y_discard.size(), ps.y.size());
  expect_groups_equal(m, ps.y, y_discard, 1e-6);
}

TEST(PeriodicSteadyState, ResidualIsReportedPerGroupAndSmall) {
  const PeriodicSteadyState ps = periodic_steady_state(damped_driven());
  ASSERT_EQ(ps.groups.size(), 4u);  // the rack's position, rotation, velocity, angular velocity
  EXPECT_GE(ps.iterations, 1);
  EXPECT_EQ(ps.unknowns, 12);
  for (const auto& g : ps.groups) {
    EXPECT_GT(g.scale, 0.0) << g.name;
    EXPECT_LT(g.relative, 1e-7) << g.name;
    EXPECT_NEAR(g.relative, g.absolute / g.scale, 1e-12 * g.relative + 1e-300) << g.name;
  }
  EXPECT_LT(ps.residual_relative, 1e-7);
  EXPECT_FALSE(ps.history.empty());
  EXPECT_GT(ps.history.front(), ps.residual_relative);  // the equilibrium start is far from the orbit
  EXPECT_NE(ps.json().find("\"groups\""), std::string::npos);
}

// Linear limit: every orbital term off, the umbilical at the rack CM with a
// diagonal stiffness and damping matrix, a rack with diagonal inertia, the
// station translating along x by y(t) = -a / w^2 sin(w t) (acceleration
// a sin(w t)): the rack's x obeys m x'' + c (x' - y') + k (x - y) = 0, whose
// steady state is x(t) = Im(X e^{jwt}) with X = (k + j c w) Y / (k - m w^2 + j c w),
// Y = -a / w^2: the driven damped oscillator with force F = (k + j c w) Y.
TEST(PeriodicSteadyState, LinearLimitIsTheDrivenDampedOscillator) {
  Scenario s = test::baseline_scenario();
  s.duration = 20.0;
  s.terms = TermSwitches{};
  for (bool* t : {&s.terms.tidal_gravity, &s.terms.centripetal, &s.terms.coriolis, &s.terms.tangential,
                  &s.terms.gravity_gradient_torque, &s.terms.gravity_gradient_force, &s.terms.rotational_coupling,
                  &s.terms.external_forces})
    *t = false;
  s.station.mode = StationMode::Prescribed;
  s.racks[0].inertia = test::baseline_inertia_si().diagonal().asDiagonal();
  const double m = s.racks[0].mass;
  UmbilicalSpec& u = s.umbilicals[0];
  u.point = Vec3::Zero();
  u.damping_ratio.reset();
  u.damping.setZero();
  const double k = u.stiffness(0, 0);
  for (int i = 0; i < 6; ++i) u.damping(i, i) = 2.0 * 0.05 * std::sqrt(u.stiffness(i, i) * (i < 3 ? m : s.racks[0].inertia(i - 3, i - 3)));
  const double c = u.damping(0, 0);
  const double f = 0.15, w = kTwoPi * f, a = 1e-6;  // 0.1 ug: 1.1e-6 m of station motion
  s.station_motion.sines.push_back(station_sine(a, f));
  s.integrator.accuracy = 1e-11;
  const PeriodicSteadyState ps = periodic_steady_state(s);
  std::printf("%s\n", ps.summary().c_str());
  const std::complex<double> j(0.0, 1.0);
  const std::complex<double> Y = -a / (w * w);
  const std::complex<double> X = (k + j * c * w) * Y / (k - m * w * w + j * c * w);
  const OrbitalModel model(s);
  const SimTK::State& st = model.initial_state();
  const auto& mb = model.bodies()[model.body_index("rack")].term.mobod;
  const int qx = mb.getFirstQIndex(st) + 3, ux = st.getNQ() + mb.getFirstUIndex(st) + 3;  // q = [angles; p]
  const double x0 = X.imag(), v0 = w * X.real();  // x(0) = Im X, x'(0) = Im(j w X)
  std::printf("x(0): shooting %.12e m, analytic %.12e m; x'(0): %.12e, %.12e m/s\n", ps.y[qx], x0, ps.y[ux], v0);
  EXPECT_NEAR(ps.y[qx], x0, 1e-6 * std::abs(X));
  EXPECT_NEAR(ps.y[ux], v0, 1e-6 * w * std::abs(X));
  // the other axes are not driven
  for (int i = 0; i < 6; ++i)
    if (i != 3) EXPECT_LT(std::abs(ps.y[mb.getFirstQIndex(st) + i]), 1e-9 * std::abs(X)) << "q " << i;
}

TEST(PeriodicSteadyState, RunsStartedThereArePeriodic) {
  // the full model (run --steady) and the thesis model: the recorded rack
  // specific force one period after the start equals the start's
  Scenario s = test::baseline();
  s.duration = 10.0;
  s.output.rate = 10.0;
  s.station_motion.sines.push_back(station_sine(1.0 * kMicroG, 0.1));
  s.integrator.accuracy = 1e-11;
  const std::string dir = testing::TempDir();
  for (const char* model : {"full", "thesis"}) {
    RunOptions ro;
    ro.output_path = dir + "/pss_" + model + ".h5";
    ro.steady = true;
    const RunResult r = std::string(model) == "full" ? run_to_file(s, ro) : run_thesis_to_file(s, ro);
    ASSERT_FALSE(r.notes.empty());
    EXPECT_NE(r.notes.front().find("periodic steady state"), std::string::npos) << r.notes.front();
    const Eigen::MatrixXd f = h5_read_matrix(ro.output_path, "/rack/specific_force_cm");
    const Eigen::MatrixXd t = h5_read_matrix(ro.output_path, "/time");
    ASSERT_EQ(f.rows(), 101);
    EXPECT_NEAR(t(100, 0), 10.0, 1e-12);
    // the vibratory part: the specific force minus its mean over the period
    const Eigen::RowVectorXd mean = f.topRows(100).colwise().mean();
    const double amp = (f.topRows(100).rowwise() - mean).cwiseAbs().maxCoeff();
    const double jump = (f.row(100) - f.row(0)).cwiseAbs().maxCoeff();
    std::printf("%s model: |f(T) - f(0)| = %.3e m/s^2, vibratory amplitude %.3e m/s^2\n", model, jump, amp);
    EXPECT_GT(amp, 0.1 * kMicroG);
    EXPECT_LT(jump, 1e-6 * amp) << model;
    const double res = h5_read_number_attribute(ro.output_path, "/", "steady_state_residual_relative").value_or(-1);
    EXPECT_GE(res, 0.0);
    EXPECT_LT(res, 1e-6) << model;
    EXPECT_DOUBLE_EQ(h5_read_number_attribute(ro.output_path, "/", "steady_state_period").value_or(0), 10.0);
    std::filesystem::remove(ro.output_path);
  }
}

TEST(PeriodicSteadyState, CommonPeriodOfTheForcingLines) {
  Scenario s = test::baseline();
  s.station_motion.sines = {station_sine(1e-6, 0.1), station_sine(1e-6, 0.25)};
  EXPECT_NEAR(forcing_period(s).period, 20.0, 1e-12);
  DisturberSpec d;
  d.body = "rack";
  d.speed = kTwoPi * 3.0;  // 180 rpm: 3 Hz
  d.imbalance_mass = 0.01;
  d.eccentricity = 0.01;
  d.model = DisturberModel::Force;
  s.disturbers.push_back(d);
  EXPECT_NEAR(forcing_period(s).period, 20.0, 1e-12);
  s.disturbers[0].speed = kTwoPi * 0.3;
  EXPECT_NEAR(forcing_period(s).period, 20.0, 1e-12);
  s.disturbers[0].speed = kTwoPi * 0.35;  // 0.1, 0.25, 0.35 Hz: 20 s (7 turns)
  EXPECT_NEAR(forcing_period(s).period, 20.0, 1e-12);
  Scenario c = test::baseline();
  EXPECT_TRUE(forcing_period(c).constant);
  // a harmonics force (lines at (k+1) f) has the period of its fundamental; its amplitude field is unused
  PointForceSpec h;
  h.shape = ForceShape::Harmonics;
  h.frequency = 0.4;
  h.harmonics = {{0.0, 0.0}, {3.0, 0.2}};
  c.forces.push_back(h);
  EXPECT_FALSE(forcing_period(c).constant);
  EXPECT_NEAR(forcing_period(c).period, 2.5, 1e-12);
}

TEST(PeriodicSteadyState, RefusesForcingThatIsNotPeriodic) {
  auto refused = [](const Scenario& s, const std::string& key) {
    try {
      forcing_period(s);
    } catch (const InputError& e) {
      EXPECT_EQ(e.key, key) << e.what();
      EXPECT_NE(std::string(e.what()).find("discard"), std::string::npos) << "says how to get a steady state: " << e.what();
      return true;
    }
    return false;
  };
  Scenario base = test::baseline();
  base.station_motion.sines.push_back(station_sine(1e-6, 0.1));
  {
    Scenario s = base;
    RandomSpec r;
    r.psd_frequency = {0.01, 10.0};
    r.psd_value = {1e-12, 1e-12};
    s.station_motion.random.push_back(r);
    EXPECT_TRUE(refused(s, "disturbances.station.random"));
  }
  {
    Scenario s = base;
    s.station_motion.csv = CsvSeriesSpec{};
    EXPECT_TRUE(refused(s, "disturbances.station.csv"));
  }
  {
    Scenario s = base;
    s.station_motion.sines[0].ramp = 5.0;  // not finished at t = 0
    EXPECT_TRUE(refused(s, "disturbances.station.sines[0]"));
  }
  {
    Scenario s = base;
    s.station_motion.sines.push_back(station_sine(1e-6, 0.1 * std::sqrt(2.0)));  // incommensurate
    EXPECT_TRUE(refused(s, "disturbances"));
  }
  {
    Scenario s = base;
    PointForceSpec f;
    f.shape = ForceShape::Impulse;
    f.amplitude = 1.0;
    f.start = 1.0;
    s.forces.push_back(f);
    EXPECT_TRUE(refused(s, "disturbances.forces[0]"));
  }
  {
    Scenario s = base;
    s.orbit.eccentricity = 0.001;
    EXPECT_TRUE(refused(s, "orbit.eccentricity"));
  }
  {
    // and a run asked to start there is refused before anything is written
    Scenario s = base;
    s.station_motion.sines[0].start = 2.0;
    RunOptions ro;
    ro.output_path = testing::TempDir() + "/pss_refused.h5";
    ro.steady = true;
    EXPECT_THROW(run_to_file(s, ro), InputError);
    EXPECT_FALSE(std::filesystem::exists(ro.output_path));
  }
}

namespace {
// A small flexible station: the baseline rack (umbilical damping 0.2) on a
// free station with two modes (0.5 Hz at 10 %, 1.3 Hz at 5 % damping: time
// constants 3.2 s and 2.4 s) at two nodes, the rack's umbilical at the first.
// Driven by a 0.5 Hz sine force of 0.5 N between the rack and the station's
// node under it (an actuator: the two forces are equal and opposite, so the
// composite CM, whose orbital modes are undamped, stays on its reference
// orbit).  The slowest transients are the station's attitude loop (about 20 s)
// and the rack's umbilical mode (16 s): a 600 s discard leaves exp(-30) of them.
Scenario flexible_station_case() {
  Scenario s = test::baseline();
  s.umbilicals[0].damping_ratio = 0.2;
  s.racks[0].attitude = Vec3::Zero();  // rack axes = station axes: the pair's directions are the same vector
  s.station.mode = StationMode::Flexible;
  s.station.mass = 4.0e5;
  s.station.attitude_kp = Vec3(1e6, 1e6, 1e6);
  s.station.attitude_kd = Vec3(1e7, 1e7, 1e7);
  auto& fl = s.station.flexible;
  fl.nodes.push_back({"rack_site", s.racks[0].position});
  fl.nodes.push_back({"far", Vec3(20.0, -5.0, 2.0)});
  const double mm = 1.0e4;
  StationModeSpec a, b;
  a.frequency = 0.5;
  a.damping_ratio = 0.1;
  a.shape = {(Vec6() << 0.2, 0.1, 1.0, 0.01, 0.02, 0.0).finished() / std::sqrt(mm),
             (Vec6() << 0.0, 0.5, -0.4, 0.0, 0.01, 0.03).finished() / std::sqrt(mm)};
  b.frequency = 1.3;
  b.damping_ratio = 0.05;
  b.shape = {(Vec6() << 0.8, -0.3, 0.1, 0.0, -0.02, 0.01).finished() / std::sqrt(mm),
             (Vec6() << 1.0, 0.0, 0.2, 0.02, 0.0, 0.0).finished() / std::sqrt(mm)};
  fl.modes = {a, b};
  PointForceSpec on_rack;
  on_rack.name = "actuator";
  on_rack.body = "rack";
  on_rack.direction = Vec3(0.3, 0.2, 1.0).normalized();
  on_rack.amplitude = 0.5;
  on_rack.frequency = 0.5;
  PointForceSpec on_node = on_rack;
  on_node.name = "actuator_reaction";
  on_node.body = "station";
  on_node.node = "rack_site";
  on_node.point = s.racks[0].position;
  on_node.direction = -on_rack.direction;
  s.forces = {on_rack, on_node};
  s.integrator.accuracy = 1e-11;
  return s;
}
}  // namespace

// The modal coordinates of a flexible station are unknowns of the shooting:
// the rack's motion relative to the station and the modes' [eta; eta'] at the
// periodic steady state equal those after a 600 s discard (300 whole
// periods).  The free station and the rack together also drift on the
// composite CM's slow orbital motion (Hill's equations: 1.6e-5 m in 600 s from
// this equilibrium start, undriven as well), which is not periodic and is the
// neutral direction the shooting leaves at the start; hence the comparison
// relative to the station.  The rack's rotation relative to the station keeps
// a constant difference of 1.2e-11 rad (3e-6 of its 3.7e-6 rad amplitude) that
// is the same after a 1200 s discard, so not a transient: the quasi-static
// response to that drift, which is not the same from the two starts; its
// bound is 1e-5, the other groups' 1e-6.
TEST(PeriodicSteadyState, FlexibleStationEqualsTheStateAfterALongDiscard) {
  const Scenario sc = flexible_station_case();
  const PeriodicSteadyState ps = periodic_steady_state(sc);
  std::printf("%s\n", ps.summary().c_str());
  EXPECT_DOUBLE_EQ(ps.period, 2.0);
  int modal_groups = 0;
  for (const auto& g : ps.groups) {
    const bool modal = g.name.rfind("station modes", 0) == 0;
    modal_groups += modal;
    if (modal || g.name.rfind("rack", 0) == 0) EXPECT_LT(g.relative, 1e-8) << g.name;
  }
  EXPECT_EQ(modal_groups, 2);
  const OrbitalModel m(sc);
  const std::vector<double> y_discard = state_at(m, 600.0);
  ASSERT_EQ(y_discard.size(), ps.y.size());
  const SimTK::State& s0 = m.initial_state();
  const int nq = s0.getNQ();
  const auto& rack = m.bodies()[m.body_index("rack")].term.mobod;
  const auto& station = m.bodies()[0].term.mobod;
  // rack minus station, per group of the Free mobilizers (q: angles, translation; u: likewise)
  auto relative = [&](const std::vector<double>& y, int i) {
    const bool u = i >= 6;
    const int k = i % 6, base = u ? nq : 0;
    const int r0 = u ? rack.getFirstUIndex(s0) : rack.getFirstQIndex(s0);
    const int s0i = u ? station.getFirstUIndex(s0) : station.getFirstQIndex(s0);
    return y[base + r0 + k] - y[base + s0i + k];
  };
  const char* names[4] = {"rotation", "position", "angular velocity", "velocity"};
  for (int g = 0; g < 4; ++g) {
    double diff = 0.0, scale = 0.0;
    for (int i = 3 * g; i < 3 * g + 3; ++i) {
      diff = std::max(diff, std::abs(relative(ps.y, i) - relative(y_discard, i)));
      scale = std::max(scale, std::abs(relative(y_discard, i)));
    }
    std::printf("rack - station %-17s shooting vs discard: %.3e (scale %.3e, relative %.2e)\n", names[g], diff, scale,
                diff / scale);
    EXPECT_GT(scale, 0.0) << names[g];
    EXPECT_LE(diff, (g == 0 ? 1e-5 : 1e-6) * scale) << names[g];
  }
  const StationModesForce* md = m.station_modes();
  ASSERT_NE(md, nullptr);
  const int z0 = md->y_start(s0), nm = md->modes();
  for (int g = 0; g < 2; ++g) {
    double diff = 0.0, scale = 0.0;
    for (int i = z0 + g * nm; i < z0 + (g + 1) * nm; ++i) {
      diff = std::max(diff, std::abs(ps.y[i] - y_discard[i]));
      scale = std::max(scale, std::abs(y_discard[i]));
    }
    std::printf("station modes %-8s shooting vs discard: %.3e (scale %.3e, relative %.2e)\n", g ? "eta_dot" : "eta",
                diff, scale, diff / scale);
    EXPECT_GT(scale, 0.0);
    EXPECT_LE(diff, 1e-6 * scale) << (g ? "eta_dot" : "eta");
  }
}

// The sine dwell started at the periodic steady state (analysis::
// use_periodic_steady_state: shooting, nothing settled, a fit over whole
// periods) equals the dwell after a 600 s settle (37 time constants of the
// slowest mode, 16 s) and a 40 s fit, within 1e-6 of |H|: the rack of
// damped_driven() with every orbital term on, station x -> rack x, at three
// frequencies.  The same short dwell from the linear steady start without the
// shooting is printed beside it: the size of what the shooting removes.
TEST(PeriodicSteadyState, SineDwellThereEqualsALongDiscardDwell) {
  Scenario sc = test::baseline();
  sc.umbilicals[0].damping_ratio = 0.2;
  sc.integrator.accuracy = 1e-11;
  const std::vector<double> f = {0.05, 0.3, 1.0};
  linear::SineOptions ref;
  ref.settle_time = 600.0;
  ref.min_fit_time = 40.0;
  linear::SineOptions steady;
  analysis::use_periodic_steady_state(steady);
  linear::SineOptions unshot = steady;
  unshot.shooting = false;
  const auto r_ref = analysis::sine_dwell(sc, 0, 0, f, {}, ref);
  const auto r_st = analysis::sine_dwell(sc, 0, 0, f, {}, steady);
  const auto r_un = analysis::sine_dwell(sc, 0, 0, f, {}, unshot);
  double worst_unshot = 0.0;
  for (size_t i = 0; i < f.size(); ++i) {
    const std::complex<double> h = r_ref.points[i].h;
    const double d_st = std::abs(r_st.points[i].h - h) / std::abs(h);
    const double d_un = std::abs(r_un.points[i].h - h) / std::abs(h);
    std::printf("%.3g Hz: |H| %.9e; steady dwell (%d period%s, %.4g s) vs 600 s settle: %.2e; without shooting: %.2e\n",
                f[i], std::abs(h), r_st.points[i].periods, r_st.points[i].periods == 1 ? "" : "s", r_st.points[i].fit_s,
                d_st, d_un);
    EXPECT_EQ(r_st.points[i].settle_s, 0.0);
    EXPECT_LE(d_st, 1e-6) << f[i] << " Hz";
    worst_unshot = std::max(worst_unshot, d_un);
  }
  EXPECT_GT(worst_unshot, 1e-6) << "the check resolves a start off the periodic steady state";
}
