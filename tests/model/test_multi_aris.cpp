// Several ARIS racks in one scenario (scenarios/two_aris_racks.yaml): the two
// YAML forms of a rack's ARIS, one controller element per rack in the model,
// every loop in the stability check and in the full linearisation, and the
// physics of two racks that share a station: through a prescribed station they
// do not couple at all, through a free 4e5 kg station only weakly.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/aris_stability.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"

using namespace arisim;

namespace {

const std::string kDir = std::string(ARISIM_SOURCE_DIR) + "/scenarios/";

Scenario two_racks(const std::vector<std::string>& sets = {}) { return load_scenario(kDir + "two_aris_racks.yaml", sets); }

// The scenario with only rack `keep` and what belongs to it (its umbilicals,
// disturbers, points, forces, ARIS): the single-rack system to compare with.
Scenario only_rack(Scenario s, const std::string& keep) {
  auto drop = [&](auto& v, auto other) { v.erase(std::remove_if(v.begin(), v.end(), other), v.end()); };
  drop(s.racks, [&](const RackSpec& r) { return r.name != keep; });
  drop(s.umbilicals, [&](const UmbilicalSpec& u) { return u.rack != keep; });
  drop(s.disturbers, [&](const DisturberSpec& d) { return d.body != keep && d.body != "station"; });
  drop(s.points, [&](const PointSpec& p) { return p.body != keep && p.body != "station"; });
  drop(s.forces, [&](const PointForceSpec& f) { return f.body != keep && f.body != "station"; });
  drop(s.aris, [&](const ArisSpec& a) { return a.rack != keep; });
  return s;
}

// A prescribed station shaken by a 1 ug sine along x at 0.3 Hz, no fans: a
// rigid translation of the station, which both racks see alike.
Scenario shaken_prescribed(Scenario s) {
  s.station.mode = StationMode::Prescribed;
  s.disturbers.clear();
  SineSpec sn;
  sn.axis = Vec3::UnitX();
  sn.amplitude = 1.0 * kMicroG;
  sn.frequency = 0.3;
  s.station_motion.sines.push_back(sn);
  return s;
}

std::string run_file(const Scenario& sc, const std::string& tag) {
  RunOptions o;
  o.output_path = std::string(ARISIM_BINARY_DIR) + "/test_multi_aris_" + tag + ".h5";
  const RunResult r = run_to_file(sc, o);
  EXPECT_TRUE(r.complete) << r.status;
  return o.output_path;
}

// Eigenvalues of A without the station-input integrators [y; y'] (rows and
// columns; A is block triangular in them, so the rest keeps its eigenvalues).
Eigen::VectorXcd mechanical_and_controller_poles(const linear::FullLinearModel& m) {
  std::vector<int> keep;
  const int n = static_cast<int>(m.ss.A.rows());
  for (int i = 0; i < n; ++i)
    if (!(m.station_states && i >= 2 * m.n_mech && i < 2 * m.n_mech + 12)) keep.push_back(i);
  Eigen::MatrixXd A(keep.size(), keep.size());
  for (size_t i = 0; i < keep.size(); ++i)
    for (size_t j = 0; j < keep.size(); ++j) A(i, j) = m.ss.A(keep[i], keep[j]);
  return Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
}

// Largest distance of a pole of `want` from its nearest unused pole of `have`,
// relative to max(1 rad/s, |pole|).
double worst_match(const Eigen::VectorXcd& want, const Eigen::VectorXcd& have) {
  std::vector<bool> used(have.size(), false);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < want.size(); ++i) {
    Eigen::Index best = -1;
    double d = INFINITY;
    for (Eigen::Index j = 0; j < have.size(); ++j)
      if (!used[j] && std::abs(want[i] - have[j]) < d) d = std::abs(want[i] - have[j]), best = j;
    if (best < 0) return INFINITY;
    used[best] = true;
    worst = std::max(worst, d / std::max(1.0, std::abs(want[i])));
  }
  return worst;
}

}  // namespace

// ---- the two YAML forms ----------------------------------------------------

TEST(MultiArisLoader, PerRackFormGivesOneArisPerRackInRackOrder) {
  const Scenario s = two_racks();
  ASSERT_EQ(s.aris.size(), 2u);
  EXPECT_EQ(s.aris[0].rack, "rack_a");
  EXPECT_EQ(s.aris[1].rack, "rack_b");
  const std::vector<const ArisSpec*> on = enabled_aris(s);
  ASSERT_EQ(on.size(), 2u);
  EXPECT_EQ(find_aris(s, "rack_b"), &s.aris[1]);
  EXPECT_EQ(find_aris(s, "station"), nullptr);
}

TEST(MultiArisLoader, TopLevelFormAndPerRackFormAreTheSameSpec) {
  // baseline_aris.yaml's top-level aris: (with rack:) moved into racks[0].aris
  const Scenario top = load_scenario(kDir + "baseline_aris.yaml", {"aris.loop_gain=2", "aris.failed_actuators=[8]"});
  std::string text = top.source_text;
  const size_t at = text.find("\naris:");
  ASSERT_NE(at, std::string::npos);
  text = text.substr(0, at + 1);  // the aris: block is the file's last section
  text.replace(text.find("    position: [0 m, 3.0 m, 1.5 m]"), std::string("    position: [0 m, 3.0 m, 1.5 m]").size(),
               "    position: [0 m, 3.0 m, 1.5 m]\n    aris: {enabled: true, passive_stiffness: true, "
               "target_frequency: 1.4 rad/s}");
  const Scenario per = load_scenario_text(text, "per_rack.yaml", {"racks[0].aris.loop_gain=2",
                                                                  "racks[0].aris.failed_actuators=[8]"});
  ASSERT_EQ(top.aris.size(), 1u);
  ASSERT_EQ(per.aris.size(), 1u);
  const ArisSpec &a = top.aris[0], &b = per.aris[0];
  EXPECT_EQ(b.rack, "rack");
  EXPECT_EQ(a.enabled, b.enabled);
  EXPECT_EQ(b.controller.loop_gain, 2.0);
  EXPECT_EQ(a.controller.loop_gain, b.controller.loop_gain);
  EXPECT_EQ(a.controller.pk_omega, b.controller.pk_omega);
  EXPECT_EQ(a.failed_actuators, b.failed_actuators);
  EXPECT_EQ(a.passive_stiffness, b.passive_stiffness);
  // one ARIS: the resolved JSON keeps today's object, whichever form gave it
  const std::string ja = scenario_to_json(top), jb = scenario_to_json(per);
  EXPECT_NE(ja.find("\"aris\": {"), std::string::npos);
  EXPECT_NE(jb.find("\"aris\": {"), std::string::npos);
}

TEST(MultiArisLoader, BothFormsForOneRackAreRefusedWithTheLine) {
  const Scenario base = load_scenario(kDir + "baseline_aris.yaml");
  std::string text = base.source_text;
  const std::string pos = "    position: [0 m, 3.0 m, 1.5 m]";
  text.replace(text.find(pos), pos.size(), pos + "\n    aris: {enabled: true}");
  try {
    load_scenario_text(text, "both.yaml");
    FAIL() << "accepted two ARIS blocks for one rack";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key, "racks[0].aris");
    EXPECT_GT(e.line, 0);
    EXPECT_NE(e.reason.find("has an ARIS already, from the top-level aris:"), std::string::npos) << e.what();
  }
  // the same through --set: a whole racks[0].aris block next to the top-level one
  try {
    load_scenario(kDir + "baseline_aris.yaml", {"racks[0].aris={enabled: true}"});
    FAIL() << "accepted two ARIS blocks for one rack";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("racks[0].aris"), std::string::npos) << e.what();
  }
}

TEST(MultiArisLoader, SetPathsOfBothForms) {
  // per-rack form: racks[i].aris.KEY
  const Scenario s = two_racks({"racks[1].aris.loop_gain=1.5"});
  EXPECT_EQ(s.aris[0].controller.loop_gain, 1.0);
  EXPECT_EQ(s.aris[1].controller.loop_gain, 1.5);
  // aris.KEY is ambiguous with two per-rack blocks: refused, naming them
  try {
    two_racks({"aris.loop_gain=2"});
    FAIL() << "aris.loop_gain accepted with two ARIS racks";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("racks[0].aris, racks[1].aris"), std::string::npos) << e.what();
  }
  // top-level form: racks[0].aris.KEY reaches the top-level block that isolates racks[0]
  const Scenario t = load_scenario(kDir + "baseline_aris.yaml", {"racks[0].aris.loop_gain=2"});
  ASSERT_EQ(t.aris.size(), 1u);
  EXPECT_EQ(t.aris[0].controller.loop_gain, 2.0);
  // with one per-rack block, aris.KEY reaches it
  std::string text = two_racks().source_text;
  const size_t b0 = text.find("    aris:", text.find("  - name: rack_b")), b1 = text.find("\numbilicals:");
  ASSERT_LT(b0, b1);
  text.erase(b0, b1 + 1 - b0);
  const Scenario u = load_scenario_text(text, "one_rack_aris.yaml", {"aris.loop_gain=3"});
  ASSERT_EQ(u.aris.size(), 1u);
  EXPECT_EQ(u.aris[0].rack, "rack_a");
  EXPECT_EQ(u.aris[0].controller.loop_gain, 3.0);
}

TEST(MultiArisLoader, JsonListsEveryRacksAris) {
  const std::string j = scenario_to_json(two_racks());
  const size_t at = j.find("\"aris\": [");
  ASSERT_NE(at, std::string::npos) << "several ARIS: a list";
  const size_t a = j.find("\"rack\": \"rack_a\"", at), b = j.find("\"rack\": \"rack_b\"", at);
  EXPECT_NE(a, std::string::npos);
  EXPECT_NE(b, std::string::npos);
  EXPECT_LT(a, b);
  const std::string sum = scenario_summary(two_racks());
  EXPECT_NE(sum.find("aris enabled, rack 'rack_a'"), std::string::npos) << sum;
  EXPECT_NE(sum.find("aris enabled, rack 'rack_b'"), std::string::npos) << sum;
}

// ---- model -----------------------------------------------------------------

TEST(MultiArisModel, OneControllerElementPerRack) {
  const OrbitalModel m(two_racks());
  ASSERT_EQ(m.aris_elements().size(), 2u);
  const ArisForceImpl* a = m.aris("rack_a");
  const ArisForceImpl* b = m.aris("rack_b");
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(a->rack_body(), m.body_index("rack_a"));
  EXPECT_EQ(b->rack_body(), m.body_index("rack_b"));
  EXPECT_EQ(a->num_states(), 74);
  EXPECT_EQ(b->num_states(), 74);
  // their z blocks do not overlap
  const int za = a->y_start(m.initial_state()), zb = b->y_start(m.initial_state());
  EXPECT_GE(std::abs(za - zb), 74);
  // the quasi-steady bias of each is its own rack's reading at the equilibrium:
  // the racks sit at +-3 m along the station's y, so the tidal force (-n^2 y per
  // unit mass along LVLH y) differs between them
  EXPECT_GT((a->bias() - b->bias()).cwiseAbs().maxCoeff(), 0.0);
}

TEST(MultiArisModel, SymmetricRacksOnAPrescribedStationRespondAlike) {
  // Two identical racks, identical umbilicals and controllers, at +-3 m on a
  // station shaken rigidly along x: each sees the same station motion at its
  // interface (a translation has no lever arm), and a prescribed station
  // carries no force from one rack to the other.  The orbital terms differ
  // between the two positions only in their quasi-steady parts (the tidal and
  // centripetal gradients are uniform in position to first order), which the
  // preload and the captured bias carry, so the responses about t = 0 agree up
  // to the integrator's error (accuracy 1e-8 relative on a ~1 ug response).
  Scenario s = shaken_prescribed(two_racks({"duration=20 s"}));
  const std::string f = run_file(s, "symmetric");
  const Eigen::MatrixXd fa = h5_read_matrix(f, "/rack_a/specific_force_cm");
  const Eigen::MatrixXd fb = h5_read_matrix(f, "/rack_b/specific_force_cm");
  const Eigen::MatrixXd ua = h5_read_matrix(f, "/aris/rack_a/actuator_force");
  const Eigen::MatrixXd ub = h5_read_matrix(f, "/aris/rack_b/actuator_force");
  ASSERT_EQ(fa.rows(), fb.rows());
  const Eigen::MatrixXd da = fa.rowwise() - fa.row(0), db = fb.rowwise() - fb.row(0);
  const double amp = da.cwiseAbs().maxCoeff(), diff = (da - db).cwiseAbs().maxCoeff();
  const double uamp = ua.cwiseAbs().maxCoeff(), udiff = (ua - ub).cwiseAbs().maxCoeff();
  std::printf("symmetric racks: response %.4g ug, difference %.3g ug (%.2g); actuators %.4g N, difference %.3g N\n",
              amp / kMicroG, diff / kMicroG, diff / amp, uamp, udiff);
  EXPECT_GT(amp, 0.01 * kMicroG);  // the racks do respond (the 1 ug input isolated by ~23 dB at 0.3 Hz)
  EXPECT_LT(diff, 1e-5 * amp);
  EXPECT_LT(udiff, 1e-5 * uamp);
  std::remove(f.c_str());
}

TEST(MultiArisModel, FreeStationCouplesTheRacksOnlyThroughItsMotion) {
  // Each rack with its own fan, on the free station: against each rack's
  // single-rack run (the same station, the other rack and its fan removed) a
  // rack differs only by what the other rack does to the station.  That rack
  // pushes the station with its umbilical and actuator forces, which carry its
  // fan's force (0.044 N at 15 Hz on rack_b, 0.02 N at 10 Hz on rack_a), so the
  // station moves by at most F / M_s + (F r / I_s) r ~ 1.2e-7 m/s^2 at a rack
  // (M_s = 4e5 kg, r ~ 3.4 m, I_s ~ 0.9e8 kg m^2) -- 0.012 ug, to be compared
  // with the own fan's 5-11 ug at the rack CM; the rack's closed loop passes
  // only 4e-4..1e-3 of a station motion at 10-15 Hz, so the measured
  // difference is ~1e-5 ug, far inside the bound asserted.  Removing a rack also moves the
  // composite CM by m_r r / M ~ 7 mm, which changes the quasi-steady tidal
  // force at the other rack by ~3 n^2 * 7 mm ~ 3e-8 m/s^2; the comparison is
  // made about t = 0 values, which removes it.
  const Scenario two = two_racks({"duration=10 s"});
  const std::string f2 = run_file(two, "free_two");
  for (const char* rack : {"rack_a", "rack_b"}) {
    const std::string f1 = run_file(only_rack(two, rack), std::string("free_") + rack);
    const std::string ds = std::string("/") + rack + "/specific_force_cm";
    const Eigen::MatrixXd a2 = h5_read_matrix(f2, ds), a1 = h5_read_matrix(f1, ds);
    ASSERT_EQ(a1.rows(), a2.rows());
    const Eigen::MatrixXd d2 = a2.rowwise() - a2.row(0), d1 = a1.rowwise() - a1.row(0);
    const double own = d1.cwiseAbs().maxCoeff(), diff = (d2 - d1).cwiseAbs().maxCoeff();
    std::printf("%s: own response %.4g ug, two-rack minus single-rack %.3g ug\n", rack, own / kMicroG,
                diff / kMicroG);
    EXPECT_GT(own, 1.0 * kMicroG);
    EXPECT_LT(diff, 1.2e-7);  // the station-motion bound above [m/s^2]
    EXPECT_LT(diff, 0.01 * own);
    // the single-rack output keeps today's layout
    EXPECT_TRUE(h5_exists(f1, "/aris/actuator_force"));
    std::remove(f1.c_str());
  }
  EXPECT_TRUE(h5_exists(f2, "/aris/rack_a/actuator_force"));
  EXPECT_TRUE(h5_exists(f2, "/aris/rack_b/actuator_force"));
  EXPECT_FALSE(h5_exists(f2, "/aris/actuator_force"));
  std::remove(f2.c_str());
}

// ---- stability and linearisation ----------------------------------------------

TEST(MultiArisStability, ShippedScenarioPassesEveryLoop) {
  const Scenario s = two_racks();
  const LoopStability st = aris_loop_stability(s);
  EXPECT_TRUE(st.stable) << st.message;
  EXPECT_NE(st.message.find("rack 'rack_a'"), std::string::npos) << st.message;
  EXPECT_NE(st.message.find("rack 'rack_b'"), std::string::npos) << st.message;
  // an unstable loop on one rack fails the whole scenario, named
  const LoopStability bad = aris_loop_stability(two_racks({"racks[1].aris.loop_gain=-1"}));
  EXPECT_FALSE(bad.stable);
  EXPECT_EQ(bad.message.find("rack 'rack_b'"), 0u) << bad.message;
}

TEST(MultiArisLinear, EveryControllerInTheLinearisedModel) {
  linear::FullLinearOptions o;
  o.rack_index = 1;
  const linear::FullLinearModel m = linear::linearize_full(two_racks(), o);
  ASSERT_EQ(m.controllers.size(), 2u);
  EXPECT_EQ(m.controllers[0].rack, "rack_a");
  EXPECT_EQ(m.controllers[1].rack, "rack_b");
  EXPECT_EQ(m.controller_states, 148);
  EXPECT_EQ(m.controllers[1].start, m.controllers[0].start + 74);
  EXPECT_EQ(m.rack, "rack_b");
  EXPECT_EQ(m.ss.state_names[m.controllers[1].start], "aris.rack_b.xc.0");
}

TEST(MultiArisLinear, PrescribedStationPolesAreTheSingleRackLoopsPoles) {
  // Through a prescribed station the racks do not couple: A is block diagonal
  // in (rack_a, its controller) and (rack_b, its controller), so its poles are
  // the union of each single-rack closed loop's.  What differs between the
  // systems is the composite CM (7 mm) and so each rack's equilibrium in LVLH,
  // which changes the orbital stiffness only at second order (n^2 * 7 mm / R0
  // ~ 1e-15 s^-2).  What is left is the numerical noise of the poles: central
  // differences (~1e-11 relative in A) through the conditioning of the
  // controller's repeated poles (8 identical branches); the bound is 10 times
  // that noise, measured as the change of one rack's poles when every step of
  // the linearisation is doubled.
  const Scenario two = shaken_prescribed(two_racks());
  const Eigen::VectorXcd p2 = mechanical_and_controller_poles(linear::linearize_full(two));
  const Eigen::VectorXcd pa = mechanical_and_controller_poles(linear::linearize_full(only_rack(two, "rack_a")));
  const Eigen::VectorXcd pb = mechanical_and_controller_poles(linear::linearize_full(only_rack(two, "rack_b")));
  ASSERT_EQ(p2.size(), pa.size() + pb.size());
  Eigen::VectorXcd both(pa.size() + pb.size());
  both << pa, pb;
  const double w = worst_match(both, p2);
  linear::FullLinearOptions o2;
  o2.step_scale = 2.0;
  const double noise =
      worst_match(pa, mechanical_and_controller_poles(linear::linearize_full(only_rack(two, "rack_a"), o2)));
  std::printf("two-rack poles vs single-rack poles: worst relative distance %.3g (step-doubling noise %.3g)\n", w,
              noise);
  EXPECT_LT(w, 10.0 * std::max(noise, 1e-9));
  EXPECT_LT(w, 1e-4);
  for (Eigen::Index i = 0; i < p2.size(); ++i) EXPECT_LT(p2[i].real(), 1e-9 * std::max(1.0, std::abs(p2[i])));
}

TEST(MultiArisLinear, FreeStationCoupledSystemIsStable) {
  // The whole coupled system on the free station (every loop closed, the
  // station a body with its attitude hold): every pole with a negative real
  // part, but the composite CM's orbital motion (Hill's equations: a double
  // pole at 0 for the along-track drift, +-j n), whose finite-difference poles
  // scatter around it (full_loop_stability's bound, 0.01 n).
  linear::FullLinearOptions o;
  o.prescribe_free_station = false;
  const linear::FullLinearModel m = linear::linearize_full(two_racks(), o);
  const linear::FullStability st = linear::full_loop_stability(m);
  std::printf("%s\n", st.message.c_str());
  EXPECT_TRUE(st.stable) << st.message;
  EXPECT_EQ(st.states, static_cast<int>(m.ss.A.rows()));
}

TEST(MultiArisLinear, RackOptionAnswersForTheNamedRackWithTheOtherLoopClosed) {
  // freqresp --model full --rack rack_b on the shipped scenario: the station is
  // prescribed for the analysis (the default), so rack_a's closed loop cannot
  // reach rack_b; the two-rack model's rack_b response is then rack_b's
  // single-rack closed-loop response, to the linearisation's accuracy.  And it
  // is the closed loop: far below the passive rack's at the umbilical modes.
  const Scenario two = two_racks();
  linear::FullLinearOptions o;
  o.rack_index = 1;
  const linear::FullLinearModel m2 = linear::linearize_full(two, o);
  ASSERT_EQ(m2.rack, "rack_b");
  o.rack_index = 0;
  const linear::FullLinearModel m1 = linear::linearize_full(only_rack(two, "rack_b"), o);
  Scenario open = only_rack(two, "rack_b");
  open.aris.clear();
  const linear::FullLinearModel m0 = linear::linearize_full(open, o);
  const std::vector<double> f = linear::logspace_hz(0.01, 5.0, 25);
  double worst = 0.0, passive_over_closed = 0.0;
  for (const char* out : {"rack.accel.x", "rack.accel.y", "rack.accel.z"}) {
    const int i = linear::parse_input_name(std::string("station.accel.") + out[11]);
    const int j = linear::parse_output_name(out);
    const linear::FreqResp r2 = linear::freqresp(m2.ss, i, j, f), r1 = linear::freqresp(m1.ss, i, j, f);
    const linear::FreqResp r0 = linear::freqresp(m0.ss, i, j, f);
    for (size_t k = 0; k < f.size(); ++k) {
      worst = std::max(worst, std::abs(r2.magnitude_db[k] - r1.magnitude_db[k]));
      passive_over_closed = std::max(passive_over_closed, r0.magnitude_db[k] - r2.magnitude_db[k]);
    }
  }
  std::printf("rack_b in the two-rack model vs alone: worst %.3g dB; passive above closed loop by up to %.1f dB\n",
              worst, passive_over_closed);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(passive_over_closed, 10.0);
}
