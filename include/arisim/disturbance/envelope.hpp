// Smooth starts of the scenario's excitations (disturbers, station sines,
// point forces): an envelope E(t) that is 0 before `start`, rises over `ramp`
// seconds along the quintic "smootherstep"
//   E = 10 s^3 - 15 s^4 + 6 s^5,   s = (t - start) / ramp in [0, 1],
// and is 1 after.  E, E' and E'' are continuous (C2: E' = E'' = 0 at both ends
// of the ramp), so an excitation's acceleration starts without a jump.  With
// ramp = 0 the envelope is a step at `start` (an abrupt start).
//
// A disturber's speed is Omega(t) = Omega E(t); its rotor angle is
//   theta(t) = phase + Omega I(t),   I(t) = integral of E from 0 to t:
//   I = 0 before start, ramp (5/2 s^4 - 3 s^5 + s^6) during the ramp and
//   t - start - ramp/2 after it; its angular acceleration is Omega E'(t).
#pragma once

#include <Eigen/Dense>

#include "arisim/disturbance/sine_sum.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

struct Envelope {
  double start = 0.0;  // [s] time the excitation begins
  double ramp = 0.0;   // [s] length of the smooth rise (0: a step at start)

  // True when the envelope is 1 from t = 0 on (no start, no ramp).
  bool always_on() const { return start <= 0.0 && ramp <= 0.0; }
  double value(double t) const;       // E(t) [-]
  double rate(double t) const;        // E'(t) [1/s]
  double curvature(double t) const;   // E''(t) [1/s^2]
  double integral(double t) const;    // integral of E from 0 to t [s]
};

// A rotor's angle [rad], speed [rad/s] and angular acceleration [rad/s^2] at t.
struct Spin {
  double angle = 0.0, rate = 0.0, acceleration = 0.0;
};
Spin disturber_spin(const DisturberSpec& d, double t);

// The force the imbalance mass m_p at radius e exerts on the body that carries
// the rotor, in that body's axes (the negative of m_p times the mass's
// acceleration relative to the body):
//   F = m_p e (Omega^2 r - alpha t),
// r = cos(theta) u1 + sin(theta) u2 the radial unit vector of the mass,
// t = axis x r its direction of motion, (u1, u2, axis) the rotor frame.
// At constant speed this is the classic m_p e Omega^2 rotating force.
Vec3 imbalance_force(const DisturberSpec& d, double t);
// The rotor frame's first two axes, perpendicular to the spin axis:
// the imbalance mass sits along u1 at rotor angle 0.
void rotor_axes(const Vec3& axis, Vec3& u1, Vec3& u2);

// The signed magnitude of a point force at t [N] (impulse: its rectangle,
// amplitude / duration), with its envelope for a sine, a step or harmonics
// (sum over k of amplitude_k sin(2 pi (k+1) frequency t + phase_k)).
double point_force_magnitude(const PointForceSpec& f, double t);

// The same magnitude, prepared once for a run: a harmonics force's sum of
// harmonics is a SineSum (disturbance/sine_sum.hpp), line by line (the same
// values as point_force_magnitude, bit for bit) below SineSum::kTableFrom
// harmonics and read from its table in O(1) from there on.  Keeps its table's
// cache: not to be shared between threads.
class PointForceMagnitude {
 public:
  explicit PointForceMagnitude(const PointForceSpec& f);
  double at(double t) const;

 private:
  PointForceSpec spec_;
  SineSum harmonics_;  // shape harmonics: its lines (else none)
};

}  // namespace arisim
