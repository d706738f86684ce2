// The ARIS controller in the nonlinear model (docs/aris.md Sec. 5): the 74-state
// linear controller of aris::build_controller as a Simbody force element that
// owns its continuous states (Simbody z, allocated in the force subsystem).
//
//   controller states xc (z of the force subsystem), inputs
//     a6   = rack CM specific force [m/s^2; rad/s^2] in rack axes, minus its
//            value at the equilibrium (the quasi-steady part: the preload
//            carries it and the controller starts at zero; the ARIS's
//            accelerometer DC input is not modelled, as in the linear loop)
//     zrel = rack pose relative to the station at the CM [m; rad]
//            (F = the rack's equilibrium frame on the station, UmbilicalForceImpl::read)
//   actuator forces u = C_u xc + D_uz zrel          (D_ua = 0: checked)
//   xc'             = A xc + B [a6; zrel]
// The forces are evaluated in calcForce (Dynamics stage) from states only, and
// xc' in realizeAcceleration, where the rack's accelerations are known: no
// algebraic loop.  Actuator j pushes with u_j along rdnorm_j at ract_j (rack
// axes, moving with the rack); the station gets the opposite force at the same
// spatial point.
#pragma once

#include <Simbody.h>

#include <memory>
#include <vector>

#include "arisim/aris/controller.hpp"
#include "arisim/aris/geometry.hpp"
#include "arisim/elements/umbilical.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

class OrbitalModel;

struct ArisSetup {
  aris::ArisGeometry geometry;
  aris::ArisController controller;
  Mat6 M = Mat6::Zero();      // rack mass matrix at the CM
  Mat6 K_umb = Mat6::Zero();  // the rack's umbilicals at the CM
  Mat6 K = Mat6::Zero();      // K_umb + K_act (the controller's plant stiffness)
};

// Geometry and controller of a scenario's aris: section (M, K from its rack and umbilicals).
ArisSetup build_aris_setup(const Scenario& sc);

class ArisForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  ArisForceImpl(const OrbitalModel* model, int rack_body, SimTK::SubsystemIndex forces,
                const SimTK::MobilizedBody& station, const SimTK::Transform& X_SF, const SimTK::MobilizedBody& rack,
                ArisSetup setup);
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

  int num_states() const { return static_cast<int>(setup_.controller.ss.A.rows()); }
  // Index of the first controller state in the system's Y = [q; u; z].
  int y_start(const SimTK::State& s) const;
  Eigen::VectorXd states(const SimTK::State& s) const;
  void set_states(SimTK::State& s, const Eigen::VectorXd& xc) const;
  Eigen::Matrix<double, 8, 1> actuator_forces(const SimTK::State& s) const;
  Vec6 relative_pose(const SimTK::State& s) const;        // zrel
  Vec6 raw_specific_force(const SimTK::State& s) const;   // a6 before the bias (needs Acceleration)
  void set_bias(const Vec6& b) { bias_ = b; }
  const Vec6& bias() const { return bias_; }
  // Absolute tolerances of the states: accuracy * 1 N / g_i, g_i the largest
  // actuator-force gain |C_u (jwI - A)^-1 e_i| [N per unit of state i] over 0.01-100 Hz.
  std::vector<double> state_atol(double accuracy) const;
  const ArisSetup& setup() const { return setup_; }

 private:
  const OrbitalModel* model_;
  int rack_body_;
  SimTK::SubsystemIndex sub_;
  SimTK::MobilizedBody station_, rack_;
  ArisSetup setup_;
  UmbilicalParams reader_params_;              // K = 0: pose reading only
  std::unique_ptr<UmbilicalForceImpl> reader_;
  Eigen::MatrixXd Cu_, Duz_;                   // u = Cu xc + Duz zrel
  TermSwitches f_terms_;
  Vec6 bias_ = Vec6::Zero();
  mutable SimTK::ZIndex z0_;
};

}  // namespace arisim
