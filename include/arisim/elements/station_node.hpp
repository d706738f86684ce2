// How a force element sees the station at one attachment: the rigid station
// body, or a node of a flexible station (station.mode: flexible).
//
// A flexible station is the rigid station body S plus N modal coordinates
// eta (kg^1/2 m) with rates, held by a modal element (model/station_modes.hpp,
// which implements ModalCoordinates).  Node n (position r_n from the station
// CM, station axes) moves with
//   position  p_S + R_S (r_n + u),          u     = Phi_n eta  (Phi_n [kg^-1/2])
//   rotation  R_S Exp(theta),               theta = Psi_n eta  (Psi_n [rad kg^-1/2 m^-1])
// and its angular velocity is w_S + R_S J(theta) theta', J the left Jacobian
// of SO(3): the exact time derivative.  An attachment on node n sees the
// "moved station frame" B_n, the frame rigidly attached to the node that
// coincides with the station frame when eta = 0:
//   X_G,Bn = X_GS (Exp(theta), r_n + u - Exp(theta) r_n),
// so an element keeps its station-frame geometry (X_SF, points in station
// axes) and reads B_n's motion (BodyMotion) in place of the station body's.
//
// A force f (at Ground point p) and torque t applied through a side go to the
// rigid station body at p, and, when the side drives the modes, to the modes
// as the generalised forces of the exact partial velocities of B_n:
//   Q = Phi_n^T R_S^T f + Psi_n^T J^T R_S^T (t + (p - p_n) x f),
// so that the power the attachment receives is exactly what the station body
// and the modes together give up.
#pragma once

#include <Simbody.h>

#include <Eigen/Dense>
#include <string>

#include "arisim/elements/body_motion.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

// One node's mass-normalised shapes, station axes.
struct StationNodeShape {
  std::string name;
  Vec3 r = Vec3::Zero();                       // from the station CM [m]
  Eigen::Matrix<double, 3, Eigen::Dynamic> phi;  // translation per mode [kg^-1/2]
  Eigen::Matrix<double, 3, Eigen::Dynamic> psi;  // rotation per mode [rad kg^-1/2 m^-1]
};

// Where the modal coordinates live in a state and how forces reach them.
class ModalCoordinates {
 public:
  virtual ~ModalCoordinates() = default;
  virtual int modes() const = 0;
  // First index of eta in Y = [q; u; z]; eta' follows at y_start + modes().
  virtual int y_start(const SimTK::State& s) const = 0;
  // Adds Q (modes() values) to the modes' generalised force at s (called
  // while the forces are computed, the Dynamics stage).
  virtual void add_generalized_force(const SimTK::State& s, const Eigen::VectorXd& Q) const = 0;
};

// The modal part of a node's motion: u, theta and their first two derivatives
// (station axes), from eta and its derivatives.
struct NodeDeflection {
  Vec3 u = Vec3::Zero(), u_dot = Vec3::Zero(), u_ddot = Vec3::Zero();
  Vec3 theta = Vec3::Zero(), theta_dot = Vec3::Zero(), theta_ddot = Vec3::Zero();
};

// Left Jacobian of SO(3): the angular velocity of Exp(theta) in its parent is J(theta) theta'.
Mat3 so3_left_jacobian(const Vec3& theta);

// The moved station frame B_n from the station body's motion and the node's
// deflection (its acceleration exact but for a term of order |theta|^2 |theta'|^2
// in J' theta', below 1e-12 of the modal acceleration at micro-radian node rotations).
BodyMotion moved_station_frame(const BodyMotion& station, const StationNodeShape& node, const NodeDeflection& d);

class StationSide {
 public:
  StationSide() = default;
  // The rigid station body (no node).
  explicit StationSide(const SimTK::MobilizedBody& station) : station_(station) {}
  // Node `node` of a flexible station; drives_modes: its forces enter the modal equations.
  StationSide(const SimTK::MobilizedBody& station, const StationNodeShape* node, const ModalCoordinates* modes,
              bool drives_modes)
      : station_(station), node_(node), modes_(modes), drives_(drives_modes) {}
  const SimTK::MobilizedBody& station() const { return station_; }
  bool on_node() const { return node_ != nullptr; }
  const StationNodeShape* node() const { return node_; }
  // The node's deflection from Y (and Y' when given; else zero accelerations).
  NodeDeflection deflection(const SimTK::State& s, const double* ydot = nullptr) const;
  // The moved station frame from the station's motion (a Sample's, or
  // motion_of) and the state's modal coordinates (and Y' when given).
  BodyMotion motion(const BodyMotion& station, const SimTK::State& s, const double* ydot = nullptr) const;
  // ... from a state realized through Velocity (A_GB zero).
  BodyMotion motion(const SimTK::State& s) const { return motion(motion_of(station_, s), s); }
  // Force f_G at the Ground point p_G and torque t_G, applied to the station
  // side of the attachment (and to the modes when it drives them).
  void apply(const SimTK::State& s, const SimTK::Vec3& p_G, const SimTK::Vec3& f_G, const SimTK::Vec3& t_G,
             SimTK::Vector_<SimTK::SpatialVec>& bodyForces) const;
  // The modal part of apply: the generalised forces Q (one per mode) that f_G
  // at p_G and t_G give the modes; empty when the side does not drive them.
  // (The linearisation's node-force inputs, linear/linearize_full.hpp.)
  Eigen::VectorXd modal_force(const SimTK::State& s, const SimTK::Vec3& p_G, const SimTK::Vec3& f_G,
                              const SimTK::Vec3& t_G) const;

 private:
  SimTK::MobilizedBody station_;
  const StationNodeShape* node_ = nullptr;
  const ModalCoordinates* modes_ = nullptr;
  bool drives_ = false;
};

}  // namespace arisim
