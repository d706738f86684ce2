// The ARIS controller in the nonlinear model (docs/aris.md Sec. 5): the 74-state
// linear controller of aris::build_controller as a Simbody force element that
// owns its continuous states (Simbody z, allocated in the force subsystem).
//
//   controller states xc (z of the force subsystem), inputs
//     w8   = specific force along the 8 sensing axes (at the heads, or from
//            the CM via Txtow), plus the sensor errors, minus its value at the
//            equilibrium (the quasi-steady part: the preload carries it and
//            the controller starts at zero; the ARIS's accelerometer DC input
//            is not modelled, as in the linear loop)
//     zrel = rack pose relative to the station at the CM [m; rad] (the 8
//            pushrod position sensors are Txtop zrel inside the controller)
//            (F = the rack's equilibrium frame on the station, UmbilicalForceImpl::read)
//   actuator commands u = C_u xc + D_uz zrel        (D_uw = 0: checked)
//   xc'               = A xc + B [w8; zrel]
//   forces            = clamp(u, -force_limit, force_limit)
// Discrete mode (sample_rate): xc and the held command u change only at the
// sample instants (sample_update, called by the Simulator, which stops there).
// The forces are evaluated in calcForce (Dynamics stage) from states only, and
// xc' in realizeAcceleration, where the rack's accelerations are known: no
// algebraic loop.  Actuator j pushes with u_j along rdnorm_j at ract_j (rack
// axes, moving with the rack); the station gets the opposite force at the same
// spatial point.
#pragma once

#include <Simbody.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "arisim/aris/controller.hpp"
#include "arisim/aris/geometry.hpp"
#include "arisim/elements/umbilical.hpp"
#include "arisim/model/orbital_force.hpp"
#include "arisim/model/sample.hpp"
#include "arisim/orbit/reference_orbit.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

struct ArisSetup {
  aris::ArisGeometry geometry;
  aris::ArisController controller;
  Mat6 M = Mat6::Zero();      // rack mass matrix at the CM
  Mat6 K_umb = Mat6::Zero();  // the rack's umbilicals at the CM
  Mat6 K = Mat6::Zero();      // K_umb + K_act (K_act when passive_stiffness) : the controller's plant stiffness
  Mat6 C_umb = Mat6::Zero();  // the umbilicals' damping at the CM, as the full model has it (none on K_act)
  std::vector<double> force_limit;  // per actuator [N], empty = none
};

// Geometry and controller of one of a scenario's ARIS sections, `a` (M, K from
// its rack a.rack and that rack's umbilicals in sc).
ArisSetup build_aris_setup(const Scenario& sc, const ArisSpec& a);

using Vec8 = Eigen::Matrix<double, 8, 1>;

// Deterministic N(0, 1) value for (seed, sample k, channel i): a counter-based
// generator (splitmix64 + Box-Muller), so a noise sequence depends on the
// sample index only, never on how the integrator stepped.
double aris_gaussian(unsigned long seed, long k, int channel);

// What an ARIS element pushes on and reads, handed to it by the model builder.
struct ArisPlacement {
  SimTK::MobilizedBody station;           // the station body: the actuators' reaction, the pose reference
  SimTK::Transform X_SF;                  // rack CM at equilibrium, rack axes, in the station frame
  TermBody rack;                          // the isolated rack: mobilized body, mass, CM, inertia
  int rack_body = -1;                     // its index in OrbitalModel::bodies()
  const ReferenceOrbit* orbit = nullptr;  // the reference orbit the accelerometers read in (outlives the element)
  TermSwitches sensor_terms;              // the terms in the specific force they read (specific_force_terms)
  std::string source_file;                // the scenario file, for error messages
  // The station side of the pose reading and of each actuator's lower end
  // (elements/station_node.hpp): the rigid station body, or a flexible
  // station's nodes (aris.actuator_nodes, the rack's node).
  StationSide pose_side;
  std::array<StationSide, 8> actuator_sides;
};

class ArisForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  ArisForceImpl(const ArisSpec& spec, ArisPlacement placement, SimTK::SubsystemIndex forces, ArisSetup setup);
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                 SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
  void realizeTopology(SimTK::State& s) const override;
  void realizeAcceleration(const SimTK::State& s) const override;

  // z layout: [xc (controller_states()); (sampled only) held commands u (8); held noise (8)]
  int num_states() const { return n_ + (sampled() ? 16 : 0); }
  int controller_states() const { return n_; }
  // Discrete controller (aris.controller.sample_rate > 0).
  bool discrete() const { return sample_period_ > 0.0; }
  // Anything updated at sample instants (a discrete controller, or accelerometer noise).
  bool sampled() const { return discrete() || noise_sigma_ > 0.0; }
  double sample_period() const { return discrete() ? sample_period_ : noise_period_; }
  // Index of the first z state in the system's Y = [q; u; z].
  int y_start(const SimTK::State& s) const;
  Eigen::VectorXd states(const SimTK::State& s) const;                 // all num_states()
  void set_states(SimTK::State& s, const Eigen::VectorXd& xc) const;   // xc: controller_states() or all
  Vec8 actuator_commands(const SimTK::State& s) const;  // before the force limit
  Vec8 actuator_forces(const SimTK::State& s) const;    // what the actuators push (limited)
  int saturated_actuators(const SimTK::State& s) const; // commands beyond their limit
  Vec6 relative_pose(const SimTK::State& s) const;      // zrel
  // The same from a Sample (its z and the two bodies' motion; no realization).
  Vec6 relative_pose(const Sample& smp) const;
  Vec8 actuator_commands(const Sample& smp) const;
  // The force limit applied to commands (a failed actuator: 0), and how many
  // working actuators' commands exceed their limit.
  Vec8 limit(const Vec8& commands) const;
  int count_saturated(const Vec8& commands) const;
  // True specific force along the 8 sensing axes (no sensor errors), at the
  // heads or via Txtow from the CM (aris.sensors.accelerometers.location).
  // Needs Acceleration.
  Vec8 axis_readings(const SimTK::State& s) const;
  // What the controller reads: quantize(axis_readings + bias + noise) - equilibrium readings.
  Vec8 sensed_axes(const SimTK::State& s, const Vec8& noise) const;
  void set_bias(const Vec8& b) { bias_ = b; }
  const Vec8& bias() const { return bias_; }
  // Sample instants in [0, t_end) (empty unless sampled()).
  std::vector<double> sample_times(double t_end) const;
  // The z values after the sample at s.getTime() (s realized through
  // Acceleration with the values before it): noise latched, and in discrete
  // mode u = C xc + D e, xc <- Ad xc + Bd e with e the sensed inputs.
  Eigen::VectorXd sample_update(const SimTK::State& s) const;
  // Absolute tolerances of the states: accuracy * 1 N / g_i, g_i the largest
  // actuator-force gain |C_u (jwI - A)^-1 e_i| [N per unit of state i] over
  // 0.01-100 Hz (held values: accuracy; they are not integrated).
  std::vector<double> state_atol(double accuracy) const;
  const ArisSetup& setup() const { return setup_; }
  const std::string& rack() const { return rack_name_; }  // the isolated rack's name
  int rack_body() const { return at_.rack_body; }        // its index in OrbitalModel::bodies()
  bool record_states() const { return record_states_; }   // aris.record_states

 private:
  Vec8 noise(long k) const;
  Vec8 commands(const SimTK::State& s, const Vec6& zrel) const;  // z from s (no stage needed)
  ArisPlacement at_;
  std::string rack_name_;
  bool record_states_ = false;
  SimTK::SubsystemIndex sub_;
  SimTK::MobilizedBody station_, rack_;
  ArisSetup setup_;
  UmbilicalParams reader_params_;              // K = 0: pose reading only
  std::unique_ptr<UmbilicalForceImpl> reader_;
  int n_ = 0;                                  // controller states
  Eigen::MatrixXd A_, B_, Cu_, Du_;            // ss_axes, inputs [w8; zrel], outputs u8
  Eigen::MatrixXd Ad_, Bd_;                    // its ZOH discretisation (discrete mode)
  Eigen::Matrix<double, 8, 9> Twtom_;
  Eigen::Matrix<double, 9, 6> Txtow_;
  bool heads_ = false;
  double sample_period_ = 0.0, noise_period_ = 0.0, noise_sigma_ = 0.0;
  ArisSpec::Accelerometers acc_;
  Vec8 bias_ = Vec8::Zero();
  mutable SimTK::ZIndex z0_;
};

// The sample instants of a model's sampled ARIS elements, merged (the
// Simulator stops at each): at an instant the elements due there are updated
// together, each from the same state before any update.
class ArisSampleSchedule {
 public:
  ArisSampleSchedule(const std::vector<ArisForceImpl*>& elements, double t_end);
  // Every element's instants in [0, t_end), sorted, coincident ones once.
  const std::vector<double>& times() const { return times_; }
  // Marks the instants before t0 as done (a resumed run: their results are in its state).
  void skip_before(double t0);
  // Whether an element samples at t (its next instant not yet done).
  bool due(double t) const;
  // The sample at t: s realized through Acceleration at t from Y = y; writes the
  // z values of the elements due into y and marks their instant done.
  void update(double t, const SimTK::State& s, double* y);

 private:
  struct Entry {
    const ArisForceImpl* element;
    std::vector<double> t;
    size_t next = 0;
    bool at(double time) const { return next < t.size() && std::abs(t[next] - time) <= 1e-9 * std::max(1.0, time); }
  };
  std::vector<Entry> entries_;
  std::vector<double> times_;
};

}  // namespace arisim
