// Equilibrium (nothing moves without a disturbance) and the rotating imbalance
// force m_p e W^2 on a free rack.
#include <gtest/gtest.h>

#include <cmath>

#include "arisim/error.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"
#include "common/fixtures.hpp"

using namespace arisim;

TEST(Equilibrium, BaselineRestsForAThousandSeconds) {
  for (const char* mode : {"spring", "station", "rack"}) {
    Scenario s = test::baseline();
    s.umbilicals[0].preload = *enum_from_string<PreloadMode>(mode);
    s.duration = 1000.0;
    s.output.rate = 0.1;
    OrbitalModel m(s);
    EXPECT_LT(m.equilibrium().residual, 1e-15) << mode;
    // the preload is a few mN (thesis: tidal + centripetal ~0.39 ug/m radial)
    EXPECT_GT(m.equilibrium().preload[0].head<3>().norm(), 1e-4) << mode;
    Simulator sim(m);
    const int rack = m.body_index("rack");
    const TermSwitches on = specific_force_terms(s);
    Vec3 f0 = Vec3::Zero();
    double worst = 0.0;
    bool first = true;
    sim.run(s.duration, 1.0 / s.output.rate, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
      const Vec3 f = sample_body(m, rack, smp, m.orbit().at(st.getTime()), on).specific_force_cm;
      if (first) f0 = f, first = false;
      worst = std::max(worst, (f - f0).norm());
    });
    // 1e-6 micro-g
    EXPECT_LT(worst, 1e-6 * kMicroG) << mode << ": specific force moved by " << worst / kMicroG << " ug";
    EXPECT_GT(f0.norm(), 0.1 * kMicroG) << "a rack 3 m from the CM feels a quasi-steady specific force";
  }
}

TEST(Imbalance, FreeRackCmAccelerationIsMpEOmega2OverM) {
  Scenario s = test::baseline();
  s.umbilicals.clear();
  s.terms = TermSwitches{false, false, false, false, false, false, false, false};
  DisturberSpec d;
  d.name = "fan";
  d.body = "rack";
  d.position = Vec3::Zero();  // at the rack CM, so the rack's rotation cannot move the pin
  d.axis = Vec3(0.3, -0.2, 1.0).normalized();
  d.speed = 2 * M_PI * 10.0;
  d.rotor_mass = 2.0;
  d.imbalance_mass = 0.01;
  d.eccentricity = 5e-4;
  d.axial_inertia = 0.01;
  d.transverse_inertia = 0.005;
  s.disturbers.push_back(d);
  s.duration = 1.0;
  s.integrator.max_step = 1e-3;
  OrbitalModel m(s);
  Simulator sim(m);
  const int rack = m.body_index("rack");
  const double M = s.racks[0].mass + d.rotor_mass + d.imbalance_mass;
  const double expect = d.imbalance_mass * d.eccentricity * d.speed * d.speed / M;
  double lo = 1e300, hi = 0;
  sim.run(s.duration, 1e-3, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
    const double a = sample_body(m, rack, smp, m.orbit().at(st.getTime()), s.terms).specific_force_cm.norm();
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  });
  EXPECT_NEAR(lo / expect, 1.0, 1e-6);
  EXPECT_NEAR(hi / expect, 1.0, 1e-6);
}

TEST(Equilibrium, PreloadIgnoresTheDisturbancesActingAtTimeZero) {
  Scenario quiet = test::baseline();
  Scenario driven = quiet;
  SineSpec sine;
  sine.axis = Vec3::UnitX();
  sine.amplitude = 1e-6;
  sine.frequency = 0.1;
  sine.phase = M_PI / 2;  // the station starts displaced
  driven.station_motion.sines.push_back(sine);
  PointForceSpec f;
  f.shape = ForceShape::Step;
  f.amplitude = 0.02;
  driven.forces.push_back(f);
  const Vec6 a = OrbitalModel(quiet).equilibrium().preload[0];
  const Vec6 b = OrbitalModel(driven).equilibrium().preload[0];
  EXPECT_LT((a - b).norm(), 1e-12 * a.norm()) << a.transpose() << " vs " << b.transpose();
}

// A short impulse on a free rack (terms off): the momentum it gives is exactly
// its area, however long the integrator's steps are elsewhere.
TEST(Loads, ImpulseGivesItsMomentumExactly) {
  for (const char* method : {"dopri5", "cvode_adams"}) {
    Scenario s = test::baseline();
    s.umbilicals.clear();
    s.terms = TermSwitches{false, false, false, false, false, false, false, false};
    s.integrator.method = *enum_from_string<IntegratorMethod>(method);
    s.integrator.max_step = 2.0;
    PointForceSpec f;
    f.body = "rack";
    f.shape = ForceShape::Impulse;
    f.amplitude = 0.5;  // N s
    f.start = 3.3;
    f.duration = 1e-3;
    f.direction = Vec3::UnitY();
    s.forces.push_back(f);
    s.duration = 10.0;
    OrbitalModel m(s);
    Simulator sim(m);
    const auto& mb = m.bodies()[m.body_index("rack")].term.mobod;
    double v_end = 0.0;
    sim.run(s.duration, 1.0, [&](const Sample& smp) {
    const SimTK::State& st = smp.state(); v_end = mb.getBodyOriginVelocity(st)[1]; });
    const double expect = f.amplitude / s.racks[0].mass;  // the rack's y axis is LVLH y rotated by the TEA
    const SimTK::Vec3 v = mb.getBodyRotation(m.initial_state()) * SimTK::Vec3(0, expect, 0);
    EXPECT_NEAR(v_end, v[1], 1e-9 * expect) << method;
  }
}

// A NaN reaching the dynamics stops the run with the time and the body named.
TEST(Faults, NaNInTheDynamicsNamesTheBodyAndTime) {
  Scenario s = test::baseline();
  PointForceSpec f;
  f.body = "rack";
  f.shape = ForceShape::Step;
  f.start = 2.0;
  f.amplitude = std::nan("");  // the loader rejects this; built in code to reach the run
  s.forces.push_back(f);
  s.duration = 5.0;
  OrbitalModel m(s);
  Simulator sim(m);
  try {
    sim.run(s.duration, 0.1, [](const Sample&) {});
    FAIL() << "the run should have stopped";
  } catch (const RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("'rack'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t = 2.0"), std::string::npos) << msg;
  }
}
