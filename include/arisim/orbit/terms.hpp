// The orbital terms, as pure functions of one body's state relative to the
// LVLH frame L and of the frame's own motion (FrameState).  All vectors in L
// axes; p the body CM position and v its velocity relative to L; I the
// inertia about the CM in L axes; w the body's angular velocity relative to L.
//
// In L the translational equation of a body of mass m is
//   m a_rel = F_contact + F_ext + m[g(R0+p) - g(R0)] - m a_ext
//             - m w_L x (w_L x p) - 2 m w_L x v - m w_L' x p
// and the rotational one, with W = w_L + w the inertial angular velocity,
//   I w' + w x I w = tau - I w_L' - I(w_L x w) - w_L x (I w) - w x (I w_L) - w_L x (I w_L).
// Each function returns one of these contributions; the thesis letter of the
// term where Sec. 7 drops it is in docs/model.md.
#pragma once

#include <array>
#include <string>

#include "arisim/orbit/reference_orbit.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

// Point-mass gravity g(r) = -mu r / |r|^3.
Vec3 gravity(const Vec3& r, double mu);

// m [g(R0 + p) - g(R0)], without subtracting two near-equal vectors (Battin's
// f(q) form): g(R0+p) - g(R0) = -(mu/|r|^3) [p + F(q)/(1+q)^(3/2) R0],
// r = R0 + p, q = p.(p - 2r)/|r|^2, F(q) = q(3 + 3q + q^2)/(1 + (1+q)^(3/2)).
Vec3 tidal_force(double m, const Vec3& p, const FrameState& fs);
Vec3 centripetal_force(double m, const Vec3& p, const FrameState& fs);   // -m w x (w x p)
Vec3 coriolis_force(double m, const Vec3& v, const FrameState& fs);      // -2 m w x v
Vec3 tangential_force(double m, const Vec3& p, const FrameState& fs);    // -m w' x p
Vec3 frame_acceleration_force(double m, const FrameState& fs);           // -m a_ext
// 3 mu / R^5 (R x I R), R = R0 + p.
Vec3 gravity_gradient_torque(const Mat3& I, const Vec3& p, const FrameState& fs);
// Force of the extended body's second-order potential
// V2 = -(mu / 2R^3)(tr I - 3 Rhat.I Rhat):  F = -(3 mu / 2R^5)[(tr I - 5 Rhat.I Rhat) R + 2 I R].
Vec3 gravity_gradient_force(const Mat3& I, const Vec3& p, const FrameState& fs);
// -I w_L' - I(w_L x w) - w_L x (I w) - w x (I w_L) - w_L x (I w_L).
Vec3 rotational_coupling_torque(const Mat3& I, const Vec3& w, const FrameState& fs);

// Sum of the translational terms per unit mass at a point p moving at v
// relative to L (tidal, centripetal, Coriolis, tangential, frame acceleration),
// each included when its switch is on.  A body's specific force is its
// relative acceleration minus this (see sim/outputs).
Vec3 orbital_acceleration(const Vec3& p, const Vec3& v, const FrameState& fs, const TermSwitches& on);

// The table of switchable terms: YAML name -> member.  The scenario parser,
// the term study and the docs read this one table.
struct TermInfo {
  const char* name;
  bool TermSwitches::*flag;
  const char* equation;
  const char* thesis;  // where Sec. 7 drops or keeps it
};
extern const std::array<TermInfo, 8> kTermTable;

}  // namespace arisim
