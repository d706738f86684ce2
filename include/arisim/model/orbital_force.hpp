// The orbital force element: applies to every listed body, at its CM, the
// orbital terms of orbit/terms.hpp that are switched on (and each body's
// constant external force), evaluated at the reference orbit's FrameState at
// the state's time.  One thin Simbody force; the physics is in orbit/terms.
#pragma once

#include <Simbody.h>

#include <vector>

#include "arisim/model/sample.hpp"
#include "arisim/orbit/reference_orbit.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

struct TermBody {
  SimTK::MobilizedBody mobod;
  double mass = 0.0;
  Vec3 com_B = Vec3::Zero();        // CM in body frame
  Mat3 inertia_B = Mat3::Zero();    // about CM, body axes
  Vec3 external_force_L = Vec3::Zero();
};

// Force and torque (about the CM, LVLH axes) of the switched-on terms on one body.
struct TermWrench {
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
};
TermWrench orbital_wrench(const TermBody& b, const SimTK::State& s, const FrameState& fs, const TermSwitches& on);

// The term switches the specific force uses (output.specific_force):
// "consistent" = the model's own switches, "kinematic" = every term.
TermSwitches specific_force_terms(const Scenario& sc);

// What an accelerometer at a body's CM reads, and the body's angular
// acceleration, both in body axes, from the body's motion (model/sample.hpp;
// see sim/outputs.hpp for the definition and its modes):
//   f = a_rel - orbital_acceleration(p, v) - F_gg / m,
//   alpha = w_dot_rel (+ w_L' + w_L x w when rotational_coupling is on).
struct CmAcceleration {
  Vec3 specific_force_B = Vec3::Zero();
  Vec3 angular_acceleration_B = Vec3::Zero();
};
CmAcceleration cm_acceleration(const TermBody& b, const BodyMotion& m, const FrameState& fs, const TermSwitches& on);

// What an accelerometer at a point of a body reads (the point in body axes
// from the body origin; result in body axes), from the body's motion:
//   f_P = R_GB^T (a_P,rel - orbital_acceleration(p_P, v_P)).
Vec3 point_specific_force(const TermBody& b, const Vec3& point_B, const BodyMotion& m, const FrameState& fs,
                          const TermSwitches& on);

class OrbitalForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  OrbitalForceImpl(const ReferenceOrbit* orbit, const TermSwitches* terms, std::vector<TermBody> bodies)
      : orbit_(orbit), terms_(terms), bodies_(std::move(bodies)) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  const ReferenceOrbit* orbit_;
  const TermSwitches* terms_;
  std::vector<TermBody> bodies_;
};

}  // namespace arisim
