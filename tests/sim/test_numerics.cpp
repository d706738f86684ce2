// Numerical noise: on every shipped scenario, halving the integrator
// tolerance changes the rack's specific force (CM and science points) by less
// than 1e-4 micro-g.  And runs are deterministic: the same run twice gives
// bit-identical samples.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "arisim/model/orbital_model.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"

using namespace arisim;

namespace {
std::vector<Vec3> rack_specific_force(const Scenario& s, double duration, double dt) {
  OrbitalModel m(s);
  Simulator sim(m);
  const int rack = m.body_index(s.racks[0].name);
  const TermSwitches on = specific_force_terms(s);
  std::vector<Vec3> out;
  sim.run(duration, dt, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
    const FrameState fs = m.orbit().at(st.getTime());
    out.push_back(sample_body(m, rack, smp, fs, on).specific_force_cm);
    for (const auto& p : s.points) out.push_back(point_specific_force(m, m.body_index(p.body), p.position, smp, fs, on));
  });
  return out;
}
}  // namespace

class ShippedScenario : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(ShippedScenario, HalvingToleranceChangesSpecificForceBelow1e4MicroG) {
  const std::string path = std::string(ARISIM_SOURCE_DIR) + "/scenarios/" + GetParam().first + ".yaml";
  Scenario s = load_scenario(path);
  const double duration = std::min(s.duration, GetParam().second);
  const double dt = 1.0 / s.output.rate;
  const auto a = rack_specific_force(s, duration, dt);
  // halve the tolerance and the step bound (with max_step active, the
  // tolerance alone may not change a single step)
  s.integrator.accuracy *= 0.5;
  s.integrator.max_step *= 0.5;
  const auto b = rack_specific_force(s, duration, dt);
  ASSERT_EQ(a.size(), b.size());
  double worst = 0.0, peak = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    worst = std::max(worst, (a[i] - b[i]).norm());
    peak = std::max(peak, a[i].norm());
  }
  std::printf("%s: %.0f s, |f| up to %.4g ug, halving tolerance and max step changes it by %.3e ug\n", GetParam().first,
              duration, peak / kMicroG, worst / kMicroG);
  EXPECT_LT(worst / kMicroG, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenario,
                         ::testing::Values(std::make_pair("baseline_passive", 100.0),
                                           std::make_pair("rotating_disturber", 20.0),
                                           std::make_pair("station_disturber", 20.0),
                                           std::make_pair("free_drift", 5554.0)),
                         [](const auto& info) { return std::string(info.param.first); });

TEST(Determinism, SameScenarioSameSamples) {
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/rotating_disturber.yaml");
  const auto a = rack_specific_force(s, 5.0, 0.01);
  const auto b = rack_specific_force(s, 5.0, 0.01);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(a[i] == b[i]) << "sample " << i;
}

// output.accelerations = interpolated (udot from the integrator's interpolant,
// the state realized through Velocity only) on baseline_aris with its own
// integrator (CVODE BDF): against a tight evaluated reference it stays below
// 1e-4 ug at the rack CM and the science point, as the evaluated run does;
// and it is a different computation (the samples are not identical).
TEST(OutputAccelerations, InterpolatedStaysWithinTheTargetOnBaselineAris) {
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml");
  const double duration = 20.0, dt = 1.0 / s.output.rate;
  Scenario ref = s;
  ref.output.accelerations = AccelerationSource::Evaluated;
  ref.integrator.accuracy = 1e-11;
  Scenario ev = s, ip = s;
  ev.output.accelerations = AccelerationSource::Evaluated;
  ip.output.accelerations = AccelerationSource::Interpolated;
  const auto r = rack_specific_force(ref, duration, dt);
  const auto a = rack_specific_force(ev, duration, dt);
  const auto b = rack_specific_force(ip, duration, dt);
  ASSERT_EQ(r.size(), b.size());
  double e_ev = 0.0, e_ip = 0.0, d = 0.0;
  for (size_t i = 0; i < r.size(); ++i) {
    e_ev = std::max(e_ev, (a[i] - r[i]).norm());
    e_ip = std::max(e_ip, (b[i] - r[i]).norm());
    d = std::max(d, (a[i] - b[i]).norm());
  }
  std::printf("baseline_aris %.0f s at %g: error evaluated %.3e ug, interpolated %.3e ug (reference: evaluated, 1e-11)\n",
              duration, s.integrator.accuracy, e_ev / kMicroG, e_ip / kMicroG);
  EXPECT_LT(e_ip / kMicroG, 1e-4);
  EXPECT_LT(e_ev / kMicroG, 1e-4);
  EXPECT_GT(d, 0.0);
}

// A sampled controller restarts the integrator at every sample instant, where
// an interpolant's slope is low order: output.accelerations = interpolated
// then evaluates the dynamics, so the two settings give the same samples.
TEST(OutputAccelerations, SampledControllerEvaluates) {
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml",
                             {"aris.controller.sample_rate=1000 Hz", "integrator.method=dopri5"});
  Scenario ev = s, ip = s;
  ev.output.accelerations = AccelerationSource::Evaluated;
  ip.output.accelerations = AccelerationSource::Interpolated;
  const auto a = rack_specific_force(ev, 0.3, 0.01), b = rack_specific_force(ip, 0.3, 0.01);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(a[i] == b[i]) << "sample " << i;
}
