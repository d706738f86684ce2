// The orbital force element: applies to every listed body, at its CM, the
// orbital terms of orbit/terms.hpp that are switched on (and each body's
// constant external force), evaluated at the reference orbit's FrameState at
// the state's time.  One thin Simbody force; the physics is in orbit/terms.
#pragma once

#include <Simbody.h>

#include <vector>

#include "arisim/orbit/reference_orbit.hpp"
#include "arisim/orbit/terms.hpp"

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
