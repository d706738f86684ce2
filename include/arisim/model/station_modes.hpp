// The structural modes of a flexible station (station.mode: flexible) as one
// Simbody force element that owns their states (Simbody z of the force
// subsystem, as the ARIS element owns its controller's): eta (N values,
// kg^1/2 m) and eta' (N values), with
//   eta'' = Q - 2 zeta w eta' - w^2 eta,
// Q the generalised forces the station-side attachments add while the forces
// are computed (elements/station_node.hpp: StationSide::apply, through a
// per-state cache that this element, the first force of the model, zeroes).
// The modes' own inertia is that of the station alone at rest: the modal
// mass's orbital terms, its coupling to the station's rotation and
// centrifugal stiffening are neglected (docs/model.md Sec. 4.4).
#pragma once

#include <Simbody.h>

#include <memory>
#include <vector>

#include "arisim/elements/station_node.hpp"
#include "arisim/model/sample.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

class StationModesForce : public SimTK::Force::Custom::Implementation, public ModalCoordinates {
 public:
  // `modal` as the loader left it (shapes mass-normalised); station: the rigid station body.
  StationModesForce(const StationModalSpec& modal, const SimTK::MobilizedBody& station, SimTK::SubsystemIndex forces);
  // ModalCoordinates
  int modes() const override { return static_cast<int>(w_.size()); }
  int y_start(const SimTK::State& s) const override;
  void add_generalized_force(const SimTK::State& s, const Eigen::VectorXd& Q) const override;
  // Simbody
  void realizeTopology(SimTK::State& s) const override;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  void realizeAcceleration(const SimTK::State& s) const override;
  // Modal strain energy 1/2 sum w^2 eta^2 [J].
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
  // Modal kinetic energy 1/2 sum eta'^2 [J] (not in Simbody's kinetic energy).
  double kinetic_energy(const SimTK::State& s) const;

  int node_index(const std::string& name) const;  // -1 when absent
  const std::vector<StationNodeShape>& nodes() const { return nodes_; }
  // The side of node i (drives: its forces enter the modal equations).
  StationSide side(int node, bool drives) const { return StationSide(station_, &nodes_[node], this, drives); }
  const Eigen::VectorXd& angular_frequency() const { return w_; }  // [rad/s]
  const Eigen::VectorXd& damping_ratio() const { return zeta_; }
  Eigen::VectorXd eta(const SimTK::State& s) const;
  Eigen::VectorXd eta_dot(const SimTK::State& s) const;
  void set_eta(SimTK::State& s, const Eigen::VectorXd& eta) const;
  // The largest translation shape over the nodes, per mode [kg^-1/2] (integrator scales).
  Eigen::VectorXd shape_scale() const;

 private:
  Eigen::VectorXd w_, zeta_;
  std::vector<StationNodeShape> nodes_;
  SimTK::MobilizedBody station_;
  SimTK::SubsystemIndex sub_;
  mutable SimTK::ZIndex z0_;
  mutable SimTK::CacheEntryIndex q_cache_;
};

// A station side's moved frame at a Sample (its station motion, modal states
// and, for the accelerations, Y').
BodyMotion side_motion(const StationSide& side, const Sample& smp);

}  // namespace arisim
