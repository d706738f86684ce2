// Umbilical: a 6-DOF spring-damper between a frame F fixed on the station and
// a frame M fixed on a rack, with a full (coupled) 6x6 stiffness and damping.
//
// F and M coincide at equilibrium; F's axes are the rack's equilibrium axes,
// its origin the connection point.  The relative pose X_FM gives
//   x = [delta; theta],  delta = p_FM (M's origin from F's, F axes),
//                        theta = rotation vector of R_FM (F axes),
// and the element stores the potential V = 1/2 (x - x0)^T K (x - x0).  The
// wrench it applies to the rack at M's origin, in F axes, is the exact
// gradient of V (so that it conserves energy for finite motion):
//   f = -g_delta,   tau = -J(theta)^-T g_theta,   g = K (x - x0),
// J the left Jacobian of SO(3) (omega_FM = J theta').  Damping adds
// -C [delta'; omega_FM] (delta' the velocity of M's origin relative to the
// station point coincident with it, F axes).  The station receives the
// opposite wrench at the same point.
//
// Preload (the thesis's pre-stretched springs, Sec. 4.1): a wrench w0 on the
// rack at M's origin that balances the quasi-steady loads at equilibrium.
//   spring:  x0 = K^-1 w0 (the preload lives inside the spring; conservative)
//   station: w0 added as a constant wrench held in F (station) axes
//   rack:    w0 added as a constant wrench held in M (rack) axes
//   none:    no preload
#pragma once

#include <Simbody.h>

#include <optional>
#include <string>

#include "arisim/elements/amplitude_stiffness.hpp"
#include "arisim/elements/body_motion.hpp"
#include "arisim/elements/station_node.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

// PreloadMode (umbilicals[].preload) is a scenario enum (scenario/enums.hpp).

// Rotation vector of a rotation matrix (angle-axis, angle in [0, pi]).
Vec3 rotation_vector(const Mat3& R);
// Inverse of the left Jacobian of SO(3) at theta.
Mat3 so3_left_jacobian_inverse(const Vec3& theta);

struct UmbilicalParams {
  std::string name;
  Mat6 K = Mat6::Zero();
  Mat6 C = Mat6::Zero();
  PreloadMode preload = PreloadMode::Spring;
  Vec6 w0 = Vec6::Zero();   // preload wrench [force; torque] at M's origin, F axes
  Vec6 x0 = Vec6::Zero();   // spring rest offset (spring mode)
  // Softening stiffness on top of K, a potential in x about the equilibrium
  // (elements/amplitude_stiffness.hpp); unset: linear.
  std::optional<AmplitudeLaw> amplitude;
};

// Relative pose and wrench of an umbilical at a state.
struct UmbilicalReading {
  Vec6 x = Vec6::Zero();       // [delta; theta]
  Vec6 xdot = Vec6::Zero();    // [delta'; omega_FM]
  Vec6 wrench = Vec6::Zero();  // on the rack at M's origin, F axes [N; N m]
};

class UmbilicalForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  // station: the station side of F (the rigid station body, or a flexible
  // station's node: elements/station_node.hpp); X_SF in station axes either way.
  UmbilicalForceImpl(const StationSide& station, const SimTK::Transform& X_SF, const SimTK::MobilizedBody& rack,
                     const SimTK::Transform& X_RM, const UmbilicalParams* params);
  UmbilicalForceImpl(const SimTK::MobilizedBody& station, const SimTK::Transform& X_SF,
                     const SimTK::MobilizedBody& rack, const SimTK::Transform& X_RM, const UmbilicalParams* params)
      : UmbilicalForceImpl(StationSide(station), X_SF, rack, X_RM, params) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;
  UmbilicalReading read(const SimTK::State& s) const;
  // The same from the two bodies' motion (elements/body_motion.hpp): the element's law
  // is a function of the station's and the rack's pose and velocity only
  // (`station`: the station side's frame, StationSide::motion).
  UmbilicalReading read(const BodyMotion& station, const BodyMotion& rack) const;
  const SimTK::MobilizedBody& station() const { return side_.station(); }
  const StationSide& station_side() const { return side_; }
  const SimTK::MobilizedBody& rack() const { return rack_; }

 private:
  StationSide side_;
  SimTK::MobilizedBody rack_;
  SimTK::Transform X_SF_, X_RM_;
  const UmbilicalParams* p_;
};

}  // namespace arisim
