// Smooth starts (disturbance/envelope.hpp): the envelope against its closed
// forms, the imbalance force of a spinning-up rotor, the station motion with
// an envelope (x, v, a exact derivatives of one another).
#include <gtest/gtest.h>

#include <cmath>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/disturbance/station_motion.hpp"

using namespace arisim;

namespace {
// Simpson's rule of f over [a, b] with n (even) intervals.
template <class F>
double simpson(F f, double a, double b, int n = 2000) {
  const double h = (b - a) / n;
  double s = f(a) + f(b);
  for (int k = 1; k < n; ++k) s += (k % 2 ? 4.0 : 2.0) * f(a + k * h);
  return s * h / 3.0;
}

DisturberSpec fan() {
  DisturberSpec d;
  d.name = "fan";
  d.axis = Vec3(0.3, -0.2, 1.0).normalized();
  d.speed = 2 * M_PI * 10.0;  // 10 rev/s
  d.imbalance_mass = 0.01;
  d.eccentricity = 5e-4;
  d.phase = 0.4;
  d.start = 5.0;
  d.ramp = 10.0;
  return d;
}
}  // namespace

TEST(Envelope, ValueRateCurvatureAndIntegralAreConsistent) {
  const Envelope e{5.0, 10.0};
  EXPECT_EQ(e.value(0.0), 0.0);
  EXPECT_EQ(e.value(4.999), 0.0);
  EXPECT_EQ(e.value(15.0), 1.0);
  EXPECT_EQ(e.value(100.0), 1.0);
  EXPECT_DOUBLE_EQ(e.value(10.0), 0.5);  // symmetric about the ramp's middle
  // C2 at both ends of the ramp: E' and E'' vanish there
  for (double t : {5.0, 5.0 + 1e-9, 15.0 - 1e-9, 15.0}) {
    EXPECT_NEAR(e.rate(t), 0.0, 1e-15) << t;
    EXPECT_NEAR(e.curvature(t), 0.0, 1e-8) << t;
  }
  // derivatives by central differences
  const double h = 1e-5;
  for (double t : {5.7, 8.0, 10.0, 12.3, 14.6}) {
    EXPECT_NEAR(e.rate(t), (e.value(t + h) - e.value(t - h)) / (2 * h), 1e-9) << t;
    EXPECT_NEAR(e.curvature(t), (e.rate(t + h) - e.rate(t - h)) / (2 * h), 1e-8) << t;
  }
  // the integral against Simpson's rule, before, during and after the ramp
  for (double t : {3.0, 7.5, 10.0, 15.0, 40.0})
    EXPECT_NEAR(e.integral(t), simpson([&](double x) { return e.value(x); }, 0.0, t), 1e-10) << t;
  EXPECT_DOUBLE_EQ(e.integral(40.0), 40.0 - 5.0 - 5.0);  // t - start - ramp/2
  // ramp 0: a step at start
  const Envelope step{2.0, 0.0};
  EXPECT_EQ(step.value(1.999), 0.0);
  EXPECT_EQ(step.value(2.0), 1.0);
  EXPECT_DOUBLE_EQ(step.integral(5.0), 3.0);
}

TEST(Envelope, ImbalanceForceBeforeDuringAndAfterTheSpinUp) {
  const DisturberSpec d = fan();
  const double me = d.imbalance_mass * d.eccentricity, W = d.speed;
  // before start: no force, rotor at its phase
  for (double t : {0.0, 2.0, 4.999}) {
    EXPECT_EQ(imbalance_force(d, t).norm(), 0.0) << t;
    EXPECT_EQ(disturber_spin(d, t).angle, d.phase) << t;
  }
  // after the ramp: m e W^2, rotating at W, angle phase + W (t - start - ramp/2)
  for (double t : {15.0, 15.37, 60.0}) {
    EXPECT_NEAR(imbalance_force(d, t).norm(), me * W * W, 1e-9 * me * W * W) << t;
    EXPECT_NEAR(disturber_spin(d, t).angle, d.phase + W * (t - d.start - 0.5 * d.ramp), 1e-12 * W * t) << t;
    EXPECT_NEAR(imbalance_force(d, t).dot(d.axis), 0.0, 1e-15) << "the force is perpendicular to the axis";
  }
  // during the ramp: the angle is phase + W times the integral of the quintic
  // profile, |F| = m e sqrt(w^4 + alpha^2) with w = W E, alpha = W E'
  for (double t : {6.0, 9.0, 10.0, 13.5}) {
    const double s = (t - d.start) / d.ramp;
    const double integral = d.ramp * (2.5 * std::pow(s, 4) - 3 * std::pow(s, 5) + std::pow(s, 6));
    const Spin sp = disturber_spin(d, t);
    EXPECT_NEAR(sp.angle, d.phase + W * integral, 1e-12 * W * d.ramp) << t;
    const double w = W * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5));
    const double al = W * 30 * s * s * (1 - s) * (1 - s) / d.ramp;
    EXPECT_NEAR(sp.rate, w, 1e-12 * W) << t;
    EXPECT_NEAR(sp.acceleration, al, 1e-12 * W) << t;
    EXPECT_NEAR(imbalance_force(d, t).norm(), me * std::sqrt(w * w * w * w + al * al), 1e-12 * me * W * W) << t;
    // the tangential part opposes the mass's direction of motion (the mass is being sped up)
    Vec3 u1, u2;
    rotor_axes(d.axis, u1, u2);
    const Vec3 t_hat = -std::sin(sp.angle) * u1 + std::cos(sp.angle) * u2;
    EXPECT_NEAR(imbalance_force(d, t).dot(t_hat), -me * al, 1e-12 * me * W * W) << t;
  }
}

TEST(Envelope, ConstantSpeedDisturberIsTheClassicRotatingForce) {
  DisturberSpec d = fan();
  d.start = d.ramp = 0.0;
  Vec3 u1, u2;
  rotor_axes(d.axis, u1, u2);
  for (double t : {0.0, 0.013, 1.7}) {
    const double a = d.speed * t + d.phase;
    const Vec3 want = d.imbalance_mass * d.eccentricity * d.speed * d.speed * (std::cos(a) * u1 + std::sin(a) * u2);
    EXPECT_LT((imbalance_force(d, t) - want).norm(), 1e-15) << t;
  }
}

TEST(Envelope, PointForceSineAndStepRampUp) {
  PointForceSpec f;
  f.shape = ForceShape::Sine;
  f.amplitude = 2.0;
  f.frequency = 3.0;
  f.phase = 0.2;
  f.start = 1.0;
  f.ramp = 4.0;
  EXPECT_EQ(point_force_magnitude(f, 0.99), 0.0);
  const double t = 7.3;
  EXPECT_DOUBLE_EQ(point_force_magnitude(f, t), 2.0 * std::sin(2 * M_PI * 3.0 * t + 0.2));
  EXPECT_DOUBLE_EQ(point_force_magnitude(f, 3.0), 0.5 * 2.0 * std::sin(2 * M_PI * 3.0 * 3.0 + 0.2));
  f.shape = ForceShape::Step;
  EXPECT_EQ(point_force_magnitude(f, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(point_force_magnitude(f, 3.0), 1.0);
  EXPECT_EQ(point_force_magnitude(f, 5.0), 2.0);
  f.ramp = 0.0;  // abrupt: the step of old
  EXPECT_EQ(point_force_magnitude(f, 0.999), 0.0);
  EXPECT_EQ(point_force_magnitude(f, 1.0), 2.0);
}

TEST(Envelope, StationSineWithEnvelopeHasExactDerivatives) {
  StationMotionSpec spec;
  SineSpec s;
  s.axis = Vec3(1, 2, -1).normalized();
  s.amplitude = 1e-4;
  s.frequency = 0.7;
  s.phase = 0.3;
  s.start = 2.0;
  s.ramp = 6.0;
  spec.sines.push_back(s);
  SineSpec r = s;
  r.kind = MotionKind::Rotation;
  r.amplitude = 1e-6;
  spec.sines.push_back(r);
  const StationMotion m(spec);
  // at rest before start
  for (double t : {0.0, 1.0, 1.999}) {
    const Kinematics3 k = m.translation(t);
    EXPECT_EQ(k.x.norm() + k.v.norm() + k.a.norm(), 0.0) << t;
  }
  // v = x', a = v' (central differences, step h: error ~ h^2 x''')
  const double h = 1e-4;
  for (double t : {2.5, 4.0, 5.0, 7.9, 8.0, 8.1, 12.0}) {
    for (bool rot : {false, true}) {
      auto at = [&](double tt) { return rot ? m.rotation(tt) : m.translation(tt); };
      const Kinematics3 k = at(t), kp = at(t + h), km = at(t - h);
      const double A = rot ? r.amplitude : s.amplitude;
      EXPECT_LT((k.v - (kp.x - km.x) / (2 * h)).norm(), 1e-7 * A) << t;
      EXPECT_LT((k.a - (kp.v - km.v) / (2 * h)).norm(), 1e-6 * A) << t;
    }
  }
  // after the ramp: the periodic solution, a = A sin(w t + phi)
  const double w = 2 * M_PI * s.frequency;
  for (double t : {8.0, 9.3, 20.0}) {
    const Kinematics3 k = m.translation(t);
    EXPECT_LT((k.a - s.axis * s.amplitude * std::sin(w * t + s.phase)).norm(), 1e-15) << t;
    EXPECT_LT((k.x - s.axis * (-s.amplitude / (w * w)) * std::sin(w * t + s.phase)).norm(), 1e-15) << t;
  }
}
