// The station interface motion (disturbances.station) on a free station, as
// one Simbody force element: the station body is pushed with the force and
// torque that give it that motion's accelerations when alone,
//   F = m_S a(t)  at its CM,   tau = I_S alpha(t),   station axes,
// a and alpha from StationMotion (disturbance/station_motion.hpp).  (A
// prescribed station follows the motion exactly instead: its mobilizer's
// Motion.)  Evaluated at the LoadClock's load time; off while the clock is
// quiet (the equilibrium solve).
#pragma once

#include <Simbody.h>

#include "arisim/disturbance/station_motion.hpp"
#include "arisim/model/load_clock.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

class StationMotionLoad : public SimTK::Force::Custom::Implementation {
 public:
  // `motion` and `clock` outlive the element; mass [kg], inertia about the CM, station axes [kg m^2].
  StationMotionLoad(const SimTK::MobilizedBody& station, double mass, const Mat3& inertia_S, const StationMotion* motion,
                    const LoadClock* clock)
      : station_(station), mass_(mass), inertia_S_(inertia_S), motion_(motion), clock_(clock) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  SimTK::MobilizedBody station_;
  double mass_;
  Mat3 inertia_S_;
  const StationMotion* motion_;
  const LoadClock* clock_;
};

}  // namespace arisim
