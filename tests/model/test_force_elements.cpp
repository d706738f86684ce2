// The load and station-control force elements, each alone on one free body
// in a bare Simbody system, checked against their laws:
//  * ImbalanceForce: |F| = m_p e Omega^2, perpendicular to the spin axis,
//    rotating at Omega; zero before the spin-up starts;
//  * PointLoadForce: a step is its amplitude after its start and 0 before,
//    a jump at a load-window end belongs to the far side, nothing while the
//    clock is quiet; the moment is p x F;
//  * StationAttitudeControl: tau = -kp theta - kd w + tau_ff for a small
//    attitude error theta and rate w.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <cmath>
#include <vector>

#include "arisim/elements/convert.hpp"
#include "arisim/elements/station_attitude_control.hpp"
#include "arisim/model/imbalance_force.hpp"
#include "arisim/model/load_clock.hpp"
#include "arisim/model/point_load_force.hpp"

using namespace arisim;

namespace {

// One Free body (inboard frame X_GF on Ground) and the elements a test adds.
struct OneBody {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::MobilizedBody::Free body;
  explicit OneBody(const SimTK::Transform& X_GF = SimTK::Transform())
      : body(matter.updGround(), X_GF,
             SimTK::Body::Rigid(SimTK::MassProperties(100.0, SimTK::Vec3(0), SimTK::Inertia(10.0, 20.0, 30.0))),
             SimTK::Transform()) {}
  // The state at t (default pose and rest unless set), realized through Dynamics.
  SimTK::State state(double t, const SimTK::Vec3& angles = SimTK::Vec3(0), const SimTK::Vec3& w = SimTK::Vec3(0)) {
    system.realizeTopology();
    SimTK::State s = system.getDefaultState();
    matter.setUseEulerAngles(s, true);
    system.realizeModel(s);
    for (int j = 0; j < 3; ++j) body.setOneQ(s, j, angles[j]);
    for (int j = 0; j < 3; ++j) body.setOneU(s, j, w[j]);
    s.setTime(t);
    system.realize(s, SimTK::Stage::Dynamics);
    return s;
  }
  // The force and moment (about the body origin) in Ground that the elements apply.
  SimTK::SpatialVec applied(const SimTK::State& s) const {
    return system.getRigidBodyForces(s, SimTK::Stage::Dynamics)[body.getMobilizedBodyIndex()];
  }
};

}  // namespace

TEST(ImbalanceForce, IsMpEOmega2RotatingAtOmega) {
  OneBody b;
  LoadClock clock;
  DisturberSpec d;
  d.model = DisturberModel::Force;
  d.position = Vec3(0.2, -0.1, 0.3);
  d.axis = Vec3(0.0, 0.0, 1.0);
  d.speed = 2 * M_PI * 10.0;  // 10 Hz [rad/s]
  d.imbalance_mass = 0.01;    // [kg]
  d.eccentricity = 5e-4;      // [m]
  d.start = 1.0;              // [s]
  d.ramp = 2.0;               // [s]
  auto* e = new ImbalanceForce({{d, b.body}}, &clock);
  SimTK::Force::Custom(b.forces, e);
  const double expected = d.imbalance_mass * d.eccentricity * d.speed * d.speed;  // m_p e W^2 = 0.0197 N
  EXPECT_EQ(e->force_B(0, 0.5).norm(), 0.0) << "at rest before the spin-up";
  double previous = 0.0;
  for (int k = 0; k < 8; ++k) {
    const double t = 5.0 + 0.01 * k;  // after the ramp: constant speed
    const SimTK::State s = b.state(t);
    const SimTK::SpatialVec F = b.applied(s);
    const Vec3 f = to_eigen(F[1]);
    EXPECT_NEAR(f.norm(), expected, 1e-12 * expected) << "t = " << t;
    EXPECT_NEAR(f.dot(d.axis), 0.0, 1e-15) << "perpendicular to the spin axis";
    EXPECT_NEAR((to_eigen(F[0]) - d.position.cross(f)).norm(), 0.0, 1e-15) << "applied at the rotor position";
    // the angle about the axis advances by Omega dt per step (unwrapped)
    const double angle = std::atan2(f.y(), f.x());
    if (k > 0) {
      double step = angle - previous;
      while (step < -M_PI) step += 2 * M_PI;
      while (step > M_PI) step -= 2 * M_PI;
      EXPECT_NEAR(step, d.speed * 0.01 - 2 * M_PI * std::round(d.speed * 0.01 / (2 * M_PI)), 1e-9) << "t = " << t;
    }
    previous = angle;
  }
  // during the ramp the radial part is m_p e (W E(t))^2 < m_p e W^2
  EXPECT_LT(e->force_B(0, 2.0).norm(), expected);
  EXPECT_GT(e->force_B(0, 2.0).norm(), 0.0);
}

TEST(PointLoadForce, StepIsItsAmplitudeAfterStartAndZeroBefore) {
  OneBody b;
  LoadClock clock;
  PointForceSpec f;
  f.shape = ForceShape::Step;
  f.amplitude = 0.7;                   // [N]
  f.direction = Vec3(3.0, 0.0, 4.0);   // normalised by the element: (0.6, 0, 0.8)
  f.point = Vec3(0.5, 0.0, 0.0);       // [m]
  f.start = 2.0;                       // [s]
  SimTK::Force::Custom(b.forces, new PointLoadForce({{f, b.body}}, &clock));
  const Vec3 F_expected(0.42, 0.0, 0.56);  // 0.7 N * (0.6, 0, 0.8)

  const SimTK::SpatialVec before = b.applied(b.state(1.9));
  EXPECT_EQ(to_eigen(before[1]).norm(), 0.0);
  EXPECT_EQ(to_eigen(before[0]).norm(), 0.0);
  const SimTK::SpatialVec after = b.applied(b.state(2.1));
  EXPECT_NEAR((to_eigen(after[1]) - F_expected).norm(), 0.0, 1e-15);
  EXPECT_NEAR((to_eigen(after[0]) - f.point.cross(F_expected)).norm(), 0.0, 1e-15) << "moment p x F";

  // at the jump itself the window decides: the side the integrator works on
  clock.set_window(2.0, 3.0);
  EXPECT_NEAR((to_eigen(b.applied(b.state(2.0))[1]) - F_expected).norm(), 0.0, 1e-15) << "window after the jump";
  clock.set_window(1.0, 2.0);
  EXPECT_EQ(to_eigen(b.applied(b.state(2.0))[1]).norm(), 0.0) << "window before the jump";
  clock.set_window(-LoadClock::kOpen, LoadClock::kOpen);

  // the body's rotation carries the body-axes force into Ground
  const SimTK::State turned = b.state(2.5, SimTK::Vec3(0.0, 0.0, M_PI / 2));
  EXPECT_NEAR((to_eigen(b.applied(turned)[1]) - Vec3(0.0, 0.42, 0.56)).norm(), 0.0, 1e-15);

  // quiet (the equilibrium solve): no load
  {
    LoadClock::QuietScope quiet(clock);
    EXPECT_EQ(to_eigen(b.applied(b.state(2.5))[1]).norm(), 0.0);
  }
  EXPECT_FALSE(clock.quiet());
}

TEST(StationAttitudeControl, TorqueIsMinusKpAngleMinusKdRatePlusFeedForward) {
  // the TEA (inboard frame) turned away from Ground, as on a station
  const SimTK::Transform X_GF(rotation_123(Vec3(-0.035, -0.052, 0.017)), SimTK::Vec3(0.0, 0.0, 0.0));
  OneBody b(X_GF);
  const Vec3 kp(1e4, 2e4, 3e4);        // [N m/rad]
  const Vec3 kd(1.4e6, 1.5e6, 1.6e6);  // [N m s/rad]
  const Vec3 ff(0.3, -0.2, 0.1);       // [N m]
  auto* c = new StationAttitudeControl(b.body, kp, kd);
  c->set_feed_forward(ff);
  SimTK::Force::Custom(b.forces, c);

  // one axis: the rotation vector is the angle, the rate the angular velocity, exactly
  {
    const double theta = 1e-4, w = -2e-5;  // [rad], [rad/s]
    const SimTK::State s = b.state(0.0, SimTK::Vec3(0.0, theta, 0.0), SimTK::Vec3(0.0, w, 0.0));
    const Vec3 tau = c->torque_S(s);
    const Vec3 expected(ff.x(), -kp.y() * theta - kd.y() * w + ff.y(), ff.z());
    EXPECT_NEAR((tau - expected).norm(), 0.0, 1e-12 * expected.norm());
  }
  // three axes, small: to first order in the angles (the 1-2-3 angles are the
  // rotation vector, and the mobilizer's rate in F the rate in station axes,
  // to O(theta): the error is O(theta) relative)
  const Vec3 theta(2e-4, -1e-4, 3e-4), w(1e-5, 2e-5, -3e-5);
  const SimTK::State s = b.state(0.0, to_simtk(theta), to_simtk(w));
  const Vec3 expected = -kp.cwiseProduct(theta) - kd.cwiseProduct(w) + ff;
  const Vec3 tau = c->torque_S(s);
  const double tol = 2.0 * theta.norm() * (kp.cwiseProduct(theta).norm() + kd.cwiseProduct(w).norm());  // ~0.05 N m of ~50
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], expected[i], tol) << "axis " << i;
  // and a sign error or a missing term would miss by far more than tol
  EXPECT_GT((expected - ff).cwiseAbs().minCoeff(), 20 * tol);
  // the element applies it as a pure torque, in Ground axes
  const SimTK::SpatialVec F = b.applied(s);
  EXPECT_EQ(to_eigen(F[1]).norm(), 0.0);
  const Vec3 tau_G = to_eigen(b.body.getBodyRotation(s).asMat33()) * tau;
  EXPECT_NEAR((to_eigen(F[0]) - tau_G).norm(), 0.0, 1e-12 * tau.norm());
}
