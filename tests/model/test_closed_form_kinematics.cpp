// The closed-form kinematics of output samples (OrbitalModel::body_motions,
// model/sample.hpp) against Simbody's own: for the Free rack (Euler angles)
// and the prescribed Bushing station, at a state off the equilibrium (offset,
// rotated, moving) and at a time when the station translates and rotates,
// the pose, velocity and acceleration of every body match Simbody's
// realization and calcBodyAccelerationFromUDot to rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "arisim/model/orbital_model.hpp"
#include "arisim/scenario/loader.hpp"

using namespace arisim;

TEST(ClosedFormKinematics, MatchesSimbodyForFreeRackAndPrescribedBushingStation) {
  Scenario sc = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml");
  SineSpec rot;  // a station rotation too, so the Bushing's Euler-angle rates matter
  rot.kind = MotionKind::Rotation;
  rot.axis = Vec3(0.3, -0.5, 0.8).normalized();
  rot.amplitude = 2e-3;
  rot.frequency = 0.7;
  rot.phase = 0.4;
  sc.station_motion.sines.push_back(rot);
  sc.racks[0].initial_offset = Vec3(2e-3, -1e-3, 3e-3);
  sc.racks[0].initial_rotation = Vec3(0.05, -0.08, 0.12);  // not small: the Euler sequence matters
  sc.racks[0].initial_velocity = Vec3(1e-3, 2e-3, -1e-3);
  sc.racks[0].initial_angular_velocity = Vec3(-2e-3, 1e-3, 3e-3);
  const OrbitalModel m(sc);
  ASSERT_TRUE(m.closed_form_kinematics());
  SimTK::State s = m.initial_state();
  s.setTime(3.7);
  const int ny = s.getNY(), nq = s.getNQ(), nu = s.getNU();
  std::vector<double> y(ny), yd(ny, 0.0);
  for (int i = 0; i < ny; ++i) y[i] = s.getY()[i];
  SimTK::Vector udot(nu);
  for (int i = 0; i < nu; ++i) udot[i] = yd[nq + i] = 1e-3 * std::sin(1.0 + 2.3 * i);  // any udot
  m.realize_velocity(s);
  m.set_prescribed_udot(s, udot);  // Simbody needs the station's prescribed udot, arisim computes its own
  SimTK::Vector_<SimTK::SpatialVec> A;
  body_accelerations(m.matter(), s, udot, A);
  std::vector<BodyMotion> mine;
  m.body_motions(s.getTime(), y.data(), yd.data(), mine);
  for (const auto& b : m.bodies()) {
    const SimTK::MobilizedBody& mb = b.term.mobod;
    const BodyMotion& o = mine[mb.getMobilizedBodyIndex()];
    const SimTK::Transform& X = mb.getBodyTransform(s);
    const SimTK::SpatialVec& V = mb.getBodyVelocity(s);
    const SimTK::SpatialVec& Ai = A[mb.getMobilizedBodyIndex()];
    EXPECT_LT((o.X_GB.R().asMat33() - X.R().asMat33()).norm(), 1e-15) << b.name;
    EXPECT_LT((o.X_GB.p() - X.p()).norm(), 1e-15 * (1.0 + X.p().norm())) << b.name;
    for (int k = 0; k < 2; ++k) {
      EXPECT_LT((o.V_GB[k] - V[k]).norm(), 1e-15 + 1e-13 * V[k].norm()) << b.name << " velocity " << k;
      EXPECT_LT((o.A_GB[k] - Ai[k]).norm(), 1e-18 + 1e-12 * Ai[k].norm()) << b.name << " acceleration " << k;
    }
    EXPECT_GT(V[0].norm() + V[1].norm(), 0.0) << b.name << ": the check needs a moving body";
  }
}

// A rotor on a rack has no closed form: the model says so (samples then come
// from Simbody's realization).
TEST(ClosedFormKinematics, NotOfferedWithARotorBody) {
  const OrbitalModel m(load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/rotating_disturber.yaml"));
  EXPECT_FALSE(m.closed_form_kinematics());
}
