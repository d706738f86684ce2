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
  sim.run(duration, dt, [&](const SimTK::State& st) {
    const FrameState fs = m.orbit().at(st.getTime());
    out.push_back(sample_body(m, rack, st, fs, on).specific_force_cm);
    for (const auto& p : s.points) out.push_back(point_specific_force(m, m.body_index(p.body), p.position, st, fs, on));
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
