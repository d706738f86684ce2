// The scenario's point forces (disturbances.forces) as one Simbody force
// element: each force F(t) = magnitude(t) * direction (body axes, normalised)
// at its point of its body, the magnitude from PointForceMagnitude
// (disturbance/envelope.hpp: sine, step, impulse or harmonics, with the envelope's
// start and ramp).  Evaluated at the LoadClock's load time; off while the
// clock is quiet (the equilibrium solve).
#pragma once

#include <Simbody.h>

#include <vector>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/elements/station_node.hpp"
#include "arisim/model/load_clock.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

// One point force and the body it acts on.
struct PointLoad {
  PointForceSpec spec;
  SimTK::MobilizedBody body;
  // On a flexible station's node (forces[i].node, disturbers[i].node): that node's
  // side (elements/station_node.hpp); the point and direction move with the node.
  StationSide side = StationSide();
};

class PointLoadForce : public SimTK::Force::Custom::Implementation {
 public:
  // first_input: the input channel of load 0's force x (loads i: 3 i on, x y z in
  // body axes, LoadClock::probed); -1: none
  PointLoadForce(std::vector<PointLoad> loads, const LoadClock* clock, int first_input = -1);
  // Load i's force at the load time t [N], its body's axes; throws RunError when not finite.
  Vec3 force_B(size_t i, double t) const;
  const std::vector<PointLoad>& loads() const { return loads_; }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  std::vector<PointLoad> loads_;
  std::vector<PointForceMagnitude> magnitudes_;  // one per load
  const LoadClock* clock_;
  int first_input_;
};

}  // namespace arisim
