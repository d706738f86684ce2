// What switching a term off changes, against closed forms: the Coriolis term
// on a rack moving at a known velocity, and the tangential term in a circular
// orbit (identically zero).
#include <gtest/gtest.h>

#include <cmath>

#include "arisim/analysis/term_study.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/sim/outputs.hpp"
#include "common/fixtures.hpp"

using namespace arisim;

TEST(TermDifference, CoriolisOffChangesSpecificForceByTwoOmegaCrossV) {
  Scenario s = test::baseline();
  s.umbilicals.clear();
  s.output.specific_force = SpecificForceMode::Kinematic;  // f = a_inertial - g with every term, whatever the model integrates
  s.racks[0].initial_velocity = Vec3(2e-3, -1e-3, 3e-3);
  Scenario off = s;
  off.terms.coriolis = false;
  OrbitalModel a(s), b(off);
  SimTK::State sa = a.initial_state(), sb = b.initial_state();
  a.realize_acceleration(sa);
  b.realize_acceleration(sb);
  const int r = a.body_index("rack");
  const FrameState fs = a.orbit().at(0.0);
  const BodySample ba = sample_body(a, r, RealizedSample(a, sa), fs, TermSwitches{}),
                   bb = sample_body(b, r, RealizedSample(b, sb), fs, TermSwitches{});
  const Vec3 v_L = ba.velocity;
  const double expect = 2.0 * fs.omega.cross(v_L).norm();
  const double got = (ba.specific_force_cm - bb.specific_force_cm).norm();
  std::printf("Coriolis off: |delta f| = %.6e m/s^2, 2|w x v| = %.6e m/s^2\n", got, expect);
  EXPECT_NEAR(got / expect, 1.0, 1e-9);
}

TEST(TermDifference, TangentialTermIsExactlyZeroInACircularOrbit) {
  Scenario s = test::baseline();
  s.duration = 20.0;
  SineSpec sine;
  sine.amplitude = 1e-6;
  sine.frequency = 0.1;
  s.station_motion.sines.push_back(sine);
  analysis::TermStudyOptions opt;
  opt.jobs = 2;
  const analysis::TermStudy st = analysis::run_term_study(s, opt);
  bool seen = false;
  for (const auto& r : st.rows) {
    if (r.name == "tangential") {
      seen = true;
      EXPECT_EQ(r.peak_ug, 0.0) << r.signal;
    }
    if (r.name == "coriolis") {
      EXPECT_GT(r.peak_ug, 0.0) << "the rack moves, so Coriolis must show";
    }
  }
  EXPECT_TRUE(seen);
  // eccentric orbit: the tangential term is no longer zero
  s.orbit.eccentricity = 0.001;
  const analysis::TermStudy ecc = analysis::run_term_study(s, opt);
  for (const auto& r : ecc.rows)
    if (r.name == "tangential") {
      EXPECT_GT(r.peak_ug, 0.0) << r.signal;
    }
}
