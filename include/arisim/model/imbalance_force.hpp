// The rotating imbalances of the disturbers with model "force" as one Simbody
// force element: each applies, at its rotor position on its host body, the
// prescribed force of its imbalance mass m_p at radius e,
//   F = m_p e (Omega(t)^2 r - alpha(t) t),   (disturbance/envelope.hpp: imbalance_force)
// Omega(t) = Omega E(t) with the spin-up envelope E (start, ramp); at constant
// speed the classic m_p e Omega^2 force rotating at Omega about the spin axis.
// Evaluated at the LoadClock's load time; off while the clock is quiet (the
// equilibrium is that of the quasi-steady loads: a rotating force of zero mean).
#pragma once

#include <Simbody.h>

#include <vector>

#include "arisim/elements/station_node.hpp"
#include "arisim/model/load_clock.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

// One force-model disturber and its host body.
struct Imbalance {
  DisturberSpec spec;
  SimTK::MobilizedBody host;
  // On a flexible station's node (forces[i].node, disturbers[i].node): that node's
  // side (elements/station_node.hpp); the point and direction move with the node.
  StationSide side = StationSide();
};

class ImbalanceForce : public SimTK::Force::Custom::Implementation {
 public:
  // first_input: the input channel of imbalance 0's force x (imbalance i: 3 i
  // on, x y z in host axes, LoadClock::probed); -1: none
  ImbalanceForce(std::vector<Imbalance> imbalances, const LoadClock* clock, int first_input = -1)
      : imbalances_(std::move(imbalances)), clock_(clock), first_input_(first_input) {}
  // Imbalance i's force at the load time t [N], its host's axes.
  Vec3 force_B(size_t i, double t) const;
  const std::vector<Imbalance>& imbalances() const { return imbalances_; }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

 private:
  std::vector<Imbalance> imbalances_;
  const LoadClock* clock_;
  int first_input_;
};

}  // namespace arisim
