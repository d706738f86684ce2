// The free station's attitude control as one Simbody force element: a PD law
// about the station's torque equilibrium attitude (TEA, the Free mobilizer's
// inboard frame F) plus the feed-forward torque that holds the station there
// against the quasi-steady torques (found by the equilibrium solve),
//   tau_S = -kp .* theta - kd .* w + tau_ff,   station axes,
// theta the rotation vector of R_FS (F and station axes agree to first order),
// w the station's angular velocity, .* per axis (station.attitude_control).
#pragma once

#include <Simbody.h>

#include "arisim/scenario/scenario.hpp"

namespace arisim {

class StationAttitudeControl : public SimTK::Force::Custom::Implementation {
 public:
  // kp [N m/rad], kd [N m s/rad] per station axis.
  StationAttitudeControl(const SimTK::MobilizedBody& station, const Vec3& kp, const Vec3& kd)
      : station_(station), kp_(kp), kd_(kd) {}
  // The feed-forward torque [N m], station axes.
  void set_feed_forward(const Vec3& tau_S) { ff_ = tau_S; }
  const Vec3& feed_forward() const { return ff_; }
  // The control torque [N m], station axes, at s (realized through Velocity).
  Vec3 torque_S(const SimTK::State& s) const;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  SimTK::MobilizedBody station_;
  Vec3 kp_, kd_;
  Vec3 ff_ = Vec3::Zero();
};

}  // namespace arisim
