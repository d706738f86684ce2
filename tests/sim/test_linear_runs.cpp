// `arisim run --model thesis | linearized` stepped exactly (ZOH at the output
// interval, sim/thesis_run.hpp) against the same models integrated with DOPRI5
// at a tight tolerance, and the linearised full model against the full
// nonlinear model.  Errors in micro-g of /rack/specific_force_cm.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "arisim/io/recorder.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/sim/thesis_run.hpp"

using namespace arisim;

namespace {
Scenario shipped(const std::string& name, std::vector<std::string> sets = {}) {
  return load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/" + name + ".yaml", sets);
}
Scenario terms_off(Scenario s) {
  for (const auto& t : kTermTable) s.terms.*(t.flag) = false;
  return s;
}
std::string tmp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

using Runner = RunResult (*)(const Scenario&, const RunOptions&, LinearStepping);

Eigen::MatrixXd run_f(Runner r, const Scenario& sc, LinearStepping st, const std::string& file) {
  RunOptions o;
  o.output_path = tmp(file);
  r(sc, o, st);
  return h5_read_matrix(o.output_path, "/rack/specific_force_cm");
}
Eigen::MatrixXd run_full_f(const Scenario& sc, const std::string& file) {
  RunOptions o;
  o.output_path = tmp(file);
  run_to_file(sc, o);
  return h5_read_matrix(o.output_path, "/rack/specific_force_cm");
}
// max |a - b| over the rows of b's grid (a every `stride` rows), micro-g
double diff_ug(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, int stride = 1) {
  double d = 0.0;
  for (Eigen::Index i = 0; i < b.rows() && i * stride < a.rows(); ++i)
    d = std::max(d, (a.row(i * stride) - b.row(i)).cwiseAbs().maxCoeff());
  return d / kMicroG;
}
double swing_ug(const Eigen::MatrixXd& a) {
  double d = 0.0;
  for (Eigen::Index i = 0; i < a.rows(); ++i) d = std::max(d, (a.row(i) - a.row(0)).cwiseAbs().maxCoeff());
  return d / kMicroG;
}

// baseline_passive plus a 1 N, 0.7 Hz sine force on the rack: smooth inputs
Scenario smooth_passive() {
  Scenario s = shipped("baseline_passive", {"duration=20 s"});
  PointForceSpec f;
  f.name = "shaker";
  f.point = Vec3(0.3, -0.2, 0.5);
  f.direction = Vec3(1, 1, 0).normalized();
  f.amplitude = 1.0;
  f.frequency = 0.7;
  s.forces.push_back(f);
  return s;
}
}  // namespace

// Smooth inputs on the passive thesis model (slow modes only): FOH and ZOH
// are both second order in the output interval.  Against DOPRI5 at 1e-12:
// below 1e-3 of the response at 100 Hz output, and halving the rate multiplies
// the error by ~4 (3-5).
TEST(ThesisRun, ExactSteppingAgreesWithIntegratedAndIsSecondOrder) {
  Scenario s = smooth_passive();
  s.integrator.accuracy = 1e-12;
  Scenario s50 = s;
  s50.output.rate = 50.0;
  const Eigen::MatrixXd ref = run_f(run_thesis_to_file, s, LinearStepping::Dopri5, "arisim_exact_ref.h5");
  for (LinearStepping st : {LinearStepping::Foh, LinearStepping::Zoh}) {
    const Eigen::MatrixXd z100 = run_f(run_thesis_to_file, s, st, "arisim_exact_100.h5");
    const Eigen::MatrixXd z50 = run_f(run_thesis_to_file, s50, st, "arisim_exact_50.h5");
    ASSERT_EQ(ref.rows(), z100.rows());
    const double e100 = diff_ug(ref, z100), e50 = diff_ug(ref, z50, 2), sw = swing_ug(ref);
    std::printf("thesis (passive), 1 N 0.7 Hz force + 0.1 Hz station sine, 20 s, %s: response %.4g ug; "
                "|%s - dopri5(1e-12)| %.3e ug at 100 Hz, %.3e ug at 50 Hz (ratio %.2f)\n",
                linear_stepping_name(st), sw, linear_stepping_name(st), e100, e50, e50 / e100);
    EXPECT_LT(e100, 1e-3 * sw);
    EXPECT_GT(e50 / e100, 3.0);
    EXPECT_LT(e50 / e100, 5.0);
  }
}

// A shipped scenario for 5 s without its station motion, driven by a 2 N step
// force along the rack's y at 1.2345 s (between two output times); dopri5
// references at `accuracy`.
namespace {
Scenario with_step_force(const char* name, double accuracy) {
  Scenario s = shipped(name, {"duration=5 s"});
  s.station_motion = StationMotionSpec{};
  PointForceSpec f;
  f.name = "step";
  f.shape = ForceShape::Step;
  f.start = 1.2345;
  f.amplitude = 2.0;
  f.direction = Vec3::UnitY();
  s.forces.push_back(f);
  s.integrator.accuracy = accuracy;
  return s;
}
}  // namespace

// A step force between two output times: the interval is split at the jump,
// so the exact stepping is exact; DOPRI5 at 1e-12 agrees to its tolerance.
TEST(ThesisRun, StepInsideAnIntervalIsExact) {
  const Scenario s = with_step_force("baseline_passive", 1e-12);
  const Eigen::MatrixXd ref = run_f(run_thesis_to_file, s, LinearStepping::Dopri5, "arisim_step_ref.h5");
  for (LinearStepping st : {LinearStepping::Foh, LinearStepping::Zoh}) {
    const Eigen::MatrixXd z = run_f(run_thesis_to_file, s, st, "arisim_step_exact.h5");
    const double e = diff_ug(ref, z), sw = swing_ug(ref);
    std::printf("thesis, 2 N step at 1.2345 s, %s: response %.4g ug, |exact - dopri5(1e-12)| %.3e ug\n",
                linear_stepping_name(st), sw, e);
    EXPECT_LT(e, 1e-7 * sw);
  }
}

// The same step on the ARIS loop (86 stiff states), whose runs advance several
// intervals at once (aris/lifted_hold.hpp): the interval with the jump is
// split there (one piece more than intervals), the others lifted; FOH and ZOH
// against DOPRI5 at 1e-11 to 1e-6 of the response (measured 9.5e-7 ug of 254 ug, both).
TEST(ThesisRun, ArisStepInsideAnIntervalIsExact) {
  const Scenario s = with_step_force("baseline_aris", 1e-11);
  const Eigen::MatrixXd ref = run_f(run_thesis_to_file, s, LinearStepping::Dopri5, "arisim_aris_step_ref.h5");
  for (LinearStepping st : {LinearStepping::Foh, LinearStepping::Zoh}) {
    RunOptions o;
    o.output_path = tmp("arisim_aris_step_exact.h5");
    const RunResult r = run_thesis_to_file(s, o, st);
    const Eigen::MatrixXd z = h5_read_matrix(o.output_path, "/rack/specific_force_cm");
    const double e = diff_ug(ref, z), sw = swing_ug(ref);
    std::printf("thesis + ARIS, 2 N step at 1.2345 s, %s: response %.4g ug, |exact - dopri5(1e-11)| %.3e ug, "
                "%ld pieces for %ld intervals\n",
                linear_stepping_name(st), sw, e, r.stats.steps, r.stats.samples - 1);
    EXPECT_EQ(r.stats.steps, r.stats.samples);  // 500 intervals, one of them in two pieces
    EXPECT_LT(e, 1e-6 * sw);
  }
}

// The thesis plant closed by the linear ARIS controller (86 stiff states):
// FOH against DOPRI5 at 1e-11, baseline_aris (0.1 ug station sine at 0.1 Hz).
TEST(ThesisRun, ArisExactAgreesWithIntegrated) {
  Scenario s = shipped("baseline_aris", {"duration=20 s"});
  s.integrator.accuracy = 1e-11;
  const Eigen::MatrixXd ref = run_f(run_thesis_to_file, s, LinearStepping::Dopri5, "arisim_aris_ref.h5");
  const Eigen::MatrixXd z = run_f(run_thesis_to_file, s, LinearStepping::Foh, "arisim_aris_foh.h5");
  const double e = diff_ug(ref, z), sw = swing_ug(ref);
  std::printf("thesis + ARIS, 20 s: response %.4g ug, |foh - dopri5(1e-11)| %.3e ug\n", sw, e);
  EXPECT_LT(e, 1e-5);
}

// --model linearized against the full nonlinear model: ARIS on, every orbital
// term off, small amplitude (a 0.05 N, 0.3 Hz sine force on the rack, the
// station quiet).  The linearised model (integrated with DOPRI5) matches the
// full model (the scenario's CVODE BDF at 1e-11, accelerations evaluated at
// every sample) to ~1e-6 ug (measured 1.2e-6); the FOH stepping at 100 Hz adds
// 1.3e-4 ug, ZOH 1.1e-3 ug (both second order: x4 at 50 Hz, printed).
TEST(LinearizedRun, MatchesFullModelWithTermsOff) {
  Scenario s = terms_off(shipped("baseline_aris", {"duration=20 s"}));
  s.station_motion = StationMotionSpec{};
  PointForceSpec f;
  f.name = "shaker";
  f.point = Vec3(0.3, -0.2, 0.5);
  f.direction = Vec3(1, 1, 0).normalized();
  f.amplitude = 0.05;
  f.frequency = 0.3;
  s.forces.push_back(f);
  s.integrator.accuracy = 1e-11;
  s.output.accelerations = AccelerationSource::Evaluated;  // the reference: the interpolant's u' would add ~1e-4 ug here
  Scenario s50 = s;
  s50.output.rate = 50.0;
  const Eigen::MatrixXd full = run_full_f(s, "arisim_lin_full.h5");
  const Eigen::MatrixXd lin_i = run_f(run_linearized_to_file, s, LinearStepping::Dopri5, "arisim_lin_dp.h5");
  const Eigen::MatrixXd foh = run_f(run_linearized_to_file, s, LinearStepping::Foh, "arisim_lin_foh.h5");
  const Eigen::MatrixXd zoh = run_f(run_linearized_to_file, s, LinearStepping::Zoh, "arisim_lin_zoh.h5");
  const Eigen::MatrixXd foh50 = run_f(run_linearized_to_file, s50, LinearStepping::Foh, "arisim_lin_foh50.h5");
  const Eigen::MatrixXd zoh50 = run_f(run_linearized_to_file, s50, LinearStepping::Zoh, "arisim_lin_zoh50.h5");
  ASSERT_EQ(full.rows(), foh.rows());
  const double sw = swing_ug(full), e_lin = diff_ug(full, lin_i), e_foh = diff_ug(full, foh);
  const double e_zoh = diff_ug(full, zoh), e_foh50 = diff_ug(full, foh50, 2), e_zoh50 = diff_ug(full, zoh50, 2);
  std::printf("baseline_aris, terms off, 0.05 N 0.3 Hz force, 20 s: response %.4g ug; |x - full(scenario integrator, 1e-11, evaluated)|:\n"
              "  linearized dopri5 %.3e ug; foh %.3e ug (50 Hz: %.3e, ratio %.2f); zoh %.3e ug (50 Hz: %.3e, "
              "ratio %.2f)\n",
              sw, e_lin, e_foh, e_foh50, e_foh50 / e_foh, e_zoh, e_zoh50, e_zoh50 / e_zoh);
  EXPECT_GT(sw, 0.1);
  EXPECT_LT(e_lin, 1e-5);
  EXPECT_LT(e_foh, 3e-4);
  EXPECT_GT(e_foh50 / e_foh, 3.0);
}

// The same with every orbital term on and the shipped station sine: the
// linearisation about the quiet equilibrium is the full model to first order in
// the 1e-4 m motions, and both start the controller on the same bias (the quiet
// equilibrium's specific force), so they agree to a small fraction of the
// response (measured 1.8e-6 of 0.023 ug: 8e-5 of it; asserted 1e-3).
TEST(LinearizedRun, WithEveryTermOn) {
  Scenario s = shipped("baseline_aris", {"duration=20 s"});
  const Eigen::MatrixXd full = run_full_f(s, "arisim_lin_full_on.h5");
  const Eigen::MatrixXd lin = run_f(run_linearized_to_file, s, LinearStepping::Foh, "arisim_lin_foh_on.h5");
  ASSERT_EQ(full.rows(), lin.rows());
  const double e = diff_ug(full, lin), sw = swing_ug(full);
  std::printf("baseline_aris, every term on, station sine, 20 s: response %.4g ug, |linearized - full| %.3e ug\n", sw, e);
  EXPECT_LT(e, 1e-3 * sw);
}

// A rack without umbilicals (free_drift: one orbit, initial velocity): no
// contact force, so the specific force is 0 in both models, and the
// linearised model starts from the scenario's initial velocity.
TEST(LinearizedRun, FreeRackMatchesFullModel) {
  const Scenario s = shipped("free_drift");
  const Eigen::MatrixXd full = run_full_f(s, "arisim_free_full.h5");
  const Eigen::MatrixXd lin = run_f(run_linearized_to_file, s, LinearStepping::Foh, "arisim_free_lin.h5");
  ASSERT_EQ(full.rows(), lin.rows());
  const double e = diff_ug(full, lin);
  std::printf("free_drift, one orbit: |linearized - full| %.3e ug\n", e);
  EXPECT_LT(e, 1e-6);
  RunOptions o;
  o.output_path = tmp("arisim_free_lin_pos.h5");
  run_linearized_to_file(s, o, LinearStepping::Foh);
  const Eigen::MatrixXd p = h5_read_matrix(o.output_path, "/rack/relative_position");
  // 1 mm/s along x for ~one orbit: the rack has moved (orbital dynamics bend the drift)
  EXPECT_GT(p.cwiseAbs().maxCoeff(), 0.1);
}

// The shipped flexible station: its exercise force and pump act on station
// nodes, the linearised model's station.node.NAME.force inputs.  The
// linearised run carries them: within 1e-3 of the response of the full model
// (every term on).  Without them it is 31 % off (measured: 0.47 of 1.5 ug).
TEST(LinearizedRun, CarriesTheForcesOnFlexibleStationNodes) {
  const Scenario s = shipped("flexible_station", {"duration=20 s"});
  RunOptions of, ol;
  of.output_path = tmp("arisim_flex_full.h5");
  ol.output_path = tmp("arisim_flex_lin.h5");
  run_to_file(s, of);
  const RunResult r = run_linearized_to_file(s, ol, LinearStepping::Foh);
  const Eigen::MatrixXd full = h5_read_matrix(of.output_path, "/rack_a/specific_force_cm");
  const Eigen::MatrixXd lin = h5_read_matrix(ol.output_path, "/rack_a/specific_force_cm");
  ASSERT_EQ(full.rows(), lin.rows());
  const double e = diff_ug(full, lin), sw = swing_ug(full);
  std::printf("flexible_station, 20 s: response %.4g ug, |linearized - full| %.3e ug\n", sw, e);
  EXPECT_GT(sw, 0.1);
  EXPECT_LT(e, 1e-3 * sw);
  // rack_b is not recorded by the linear run: the user is told
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("records rack 'rack_a' only"), std::string::npos) << r.notes[0];
}

// A disturber on the second rack is not an input of the linear runs: said, not dropped silently.
TEST(LinearizedRun, SaysWhatItDoesNotCarry) {
  const Scenario s = shipped("two_aris_racks", {"duration=0.1 s"});
  RunOptions o;
  o.output_path = tmp("arisim_two_lin.h5");
  const RunResult r = run_linearized_to_file(s, o, LinearStepping::Foh);
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("not carried here: disturber 'fan_b' (on rack_b)"), std::string::npos) << r.notes[0];
  const RunResult t = run_linearized_to_file(shipped("baseline_aris", {"duration=0.1 s"}), o, LinearStepping::Foh);
  EXPECT_TRUE(t.notes.empty());
}
