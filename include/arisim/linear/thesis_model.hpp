// The thesis's linear 6-DOF rack model (Sec. 7.3, Eq. 73) as an LTI state-space
// system, with switchable linearised versions of the orbital terms the thesis
// drops (Sec. 7.1-7.2).  Full derivations: docs/linear-model.md.
//
// Coordinates and frames
//   x = [dr; dth]: translation of the rack CM and small rotation vector of the
//   rack, relative to its equilibrium frame REF (fixed in LVLH), components in
//   rack axes R (at equilibrium R = REF).  The rack attitude is
//   R_LR = R_LR0 (I + [dth x]) with R_LR0 = R_LS R_SR (station.attitude L->S,
//   racks[i].attitude S->R, both body-fixed 1-2-3: R_PC = Rx(a1) Ry(a2) Rz(a3),
//   v_P = R_PC v_C).
//   y = [dR; dth_s]: the station's rigid motion expressed at the rack CM (Eqs.
//   65-70): translation of the station-fixed point that coincides with the rack
//   CM at equilibrium, and the station rotation; rack axes.  For an element at
//   P = CM + d the station-side point moves by T(d) y, T(d) = [I, -[d x]; 0, I],
//   so sum_N T^T K_N T y = K y: the aggregate form below is exact for a rigid
//   station.
//
// Thesis (all ThesisTerms off), Eq. 73 in aggregate form:
//   M x'' + C x' + K x = C y' + K y + [F; r x F]
//   M = blkdiag(m I3, I_R) (about the CM, rack axes),
//   K = sum_N T(d_N)^T K_N T(d_N)   (elements/stiffness.hpp transfer_to_origin),
//   C = sum_N C_N at the CM, by the one damping rule of model/rack_at_cm.hpp
//   (a damping matrix moved to the CM, or Appendix D on the element's own K at
//   the CM for a damping_ratio), as the full model has it; with one umbilical
//   per rack this is the thesis's Appendix D exactly.
//
// Relative coordinates z = x - y (rack motion relative to the interface) let the
// station acceleration enter directly:
//   M z'' + (C + G) z' + (K + Kx) z = -M y'' - G y' - Kx y + [F; r x F]
// where G and Kx collect the optional orbital terms (zero for the thesis):
//
//   Omega: orbit rate vector in rack axes, Omega = R_LR0^T (0, -n, 0)_L,
//   n = sqrt(mu / a^3) (circular orbit at orbit.semi_major_axis), or
//   ThesisTerms::omega_override (Sec. 8.4 uses (1.1e-3, 1.1e-3, 1.1e-3) rad/s).
//   e: unit radial vector in rack axes, e = R_LR0^T (0, 0, -1)_L (z_L is nadir).
//
//   coriolis:               G_tr  += 2 m [Omega x]
//       from m (dr'' + 2 Omega x dr' + ...) in the rotating LVLH frame.
//       (coriolis_relative: G_rel_tr = 2 m [Omega x] acting on z' instead, i.e.
//       added to the aggregate damping matrix C of Eq. 73.)
//   centripetal_perturbed:  Kx_tr += m [Omega x][Omega x] = m (Omega Omega^T - |Omega|^2 I)
//       from m Omega x (Omega x dr) moved to the left side; negative
//       semi-definite (centrifugal, destabilising).  NB a form often written,
//       "-m [Omega x]^2"; that sign would be a restoring force and is wrong.
//   gravity_gradient:       Kx_tr += m n^2 R_LR0^T diag(1, 1, -2) R_LR0
//       tidal force m n^2 (3 (e.dr) e - dr) = m n^2 diag(-1,-1,2)_L dr moved to
//       the left side.  With centripetal it gives Hill/Clohessy-Wiltshire:
//       total m n^2 diag(0, 1, -3) in LVLH.
//   gravity_gradient_torque: Kx_rot += -3 n^2 ([e x] I_R - [(I_R e) x]) [e x]
//       linearisation of tau = 3 n^2 e_B x (I_R e_B), e_B = (I - [dth x]) e.
//       Diagonal I_R, e = z: diag(3n^2 (B - C), 3n^2 (A - C), 0) (A, B, C = Ixx,
//       Iyy, Izz).  Not symmetric when the equilibrium attitude carries a
//       gravity-gradient torque (then held by the preload; the preload's own
//       geometric stiffness is not in this model).
//   rotational_coupling:    body rate w = Omega + Omega x dth + dth'; Euler
//       I w' + w x I w linearised:
//       G_rot  += I_R [Omega x] + [Omega x] I_R - [(I_R Omega) x]   (skew: gyroscopic)
//       Kx_rot += ([Omega x] I_R - [(I_R Omega) x]) [Omega x]
//       (nadir-pointing diagonal case: roll n^2 (B - C), yaw n^2 (B - A) and the
//       classical gyroscopic pair n (B - A - C) psi', n (A + C - B) phi'; with the
//       gravity-gradient torque: roll 4 n^2 (B - C), pitch 3 n^2 (A - C).)
//       The constant part Omega x I Omega is balanced at equilibrium and dropped.
//
// The station motion is prescribed, so y and y' are states of the input
// (y'' integrated twice) only when G, Kx or the kinematic output need them.
//
// State-space (SI):  states s = [z; z'] (12), plus [y; y'] (12) when augmented.
//   inputs  u: station.accel.x|y|z    interface translational acceleration at the
//                                     rack CM point, station axes [m/s^2]
//              station.angaccel.x|y|z station angular acceleration about the
//                                     umbilical centroid (Fig. 13), station axes
//                                     [rad/s^2]; the interface point then also
//                                     accelerates by alpha x (CM - centroid)
//              rack.force.x|y|z       onboard force at `force_point`, rack axes [N];
//                                     the torque r x F is included
//   y'' = Ty u,  Ty = [R_RS, [c x] R_RS, 0; 0, R_RS, 0]  (c: centroid from CM)
//   F_w = Tf u,  Tf = [0, 0, I; 0, 0, [r x]]
//   outputs rack.accel.x|y|z     specific force at the rack CM, rack axes [m/s^2]
//           rack.angaccel.x|y|z  rack angular acceleration [rad/s^2]
//           rack.pos.x|y|z       z_tr: CM displacement relative to the interface [m]
//           rack.rot.x|y|z       z_rot: rotation relative to the station [rad]
//   a6 = x'' + Gout x' + Kout x with
//     x'' = M^-1 (-(K + Kx) z - (C + G) z' - Kx y - G y' + F_w)
//   specific_force consistent (default): rack.accel = contact force / m
//     (Gout_tr = G_tr/m, Kout_tr = Kx_tr/m: a term that is off is off in f too;
//     thesis: f = x'', Eq. 80), rack.angaccel = x_rot'' (+ Omega x dth' when
//     rotational_coupling is on: the inertial body angular acceleration).
//   specific_force kinematic: f = x'' + 2 Omega x dr' + [Omega x]^2 dr
//     + n^2 R^T diag(1,1,-2) R dr and angaccel = dth'' + Omega x dth' whatever the
//     switches.
//   Quasi-steady constants (Eqs. 74-79) are not in a linear perturbation model.
#pragma once

#include "arisim/aris/lti.hpp"
#include "arisim/scenario/scenario.hpp"

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace arisim::linear {

// Switches for the linearised terms the thesis drops; all off = Eq. 73.
struct ThesisTerms {
  bool coriolis = false;
  bool centripetal_perturbed = false;
  bool gravity_gradient = false;         // tidal translational stiffness
  bool gravity_gradient_torque = false;  // rotational GG stiffness
  bool rotational_coupling = false;      // gyroscopic damping + Omega^2 I stiffness
  // Coriolis variant.  false (physics): 2 m Omega x x', x' the rack velocity
  // relative to LVLH.  true: the coefficients are added to the aggregate damping
  // matrix (Sec. 7.1 (c): "added directly to the off-diagonal elements of the
  // aggregate damping matrix"), which in Eq. 73 multiplies x' - y' = z': the
  // term then acts on the velocity relative to the station and is lumped with
  // the umbilical damping in the output.  Our reading of how Sec. 8.4 was run.
  bool coriolis_relative = false;
  // Orbit-rate vector in rack axes [rad/s] for coriolis, centripetal_perturbed,
  // rotational_coupling and the kinematic output.  Unset: R_LR0^T (0,-n,0).
  // The gravity-gradient terms always use n and the nadir from the scenario.
  std::optional<Vec3> omega_override;
  bool any() const {
    return coriolis || centripetal_perturbed || gravity_gradient || gravity_gradient_torque ||
           rotational_coupling;
  }
};

struct ThesisOptions {
  ThesisTerms terms;
  // Point of the rack.force input, rack axes from the CM [m].  Unset: the first
  // disturber on this rack, else the thesis's r_p = [1.75, 1.59, 3.17] ft.
  std::optional<Vec3> force_point;
  // Centre of the station.angaccel input, rack axes from the CM [m].  Unset:
  // mean of this rack's umbilical points (the thesis's centroid d).
  std::optional<Vec3> angaccel_center;
  SpecificForceMode specific_force = SpecificForceMode::Consistent;  // as output.specific_force
};

struct ThesisModel {
  std::string rack;          // rack name
  double mass = 0.0;         // [kg]
  Mat3 inertia;              // about CM, rack axes [kg m^2]
  Mat6 M;                    // blkdiag(m I3, I_R)
  Mat6 K_umb, C_umb;         // aggregate umbilical stiffness / damping at the CM
  Mat6 K_act = Mat6::Zero(); // ARIS actuators' passive stiffness at the CM, undamped (set by the closed loop)
  Mat6 G = Mat6::Zero();     // optional orbital damping-like terms on x' (Coriolis, gyroscopic)
  Mat6 G_rel = Mat6::Zero(); // Coriolis lumped into the damping (coriolis_relative), on z'
  Mat6 Kx = Mat6::Zero();    // optional orbital stiffness terms on x
  Mat6 K() const { return K_umb + K_act + Kx; }  // total stiffness on z
  Mat6 C() const { return C_umb + G_rel + G; }   // total damping on z
  Mat6 Gout = Mat6::Zero();  // output terms on x' (see header comment)
  Mat6 Kout = Mat6::Zero();  // output terms on x
  Mat3 R_LR0 = Mat3::Identity();  // rack axes -> LVLH at equilibrium
  Mat3 R_SR = Mat3::Identity();   // rack axes -> station axes
  Vec3 omega = Vec3::Zero();      // orbit-rate vector used, rack axes [rad/s]
  double orbit_rate = 0.0;        // n [rad/s] (0 if the scenario has no orbit)
  Vec3 force_point = Vec3::Zero();     // rack.force application point [m]
  Vec3 angaccel_center = Vec3::Zero(); // station.angaccel centre [m]
  ThesisOptions options;
  bool augmented = false;    // state-space carries [y; y'] (12 extra states)
  aris::Lti ss;              // named inputs, outputs and states
};

// Body-fixed 1-2-3 rotation R_PC = Rx(a1) Ry(a2) Rz(a3) (Simbody's
// BodyRotationSequence X, Y, Z): v_P = R_PC v_C.
Mat3 body123(const Vec3& angles);

// Build the model of racks[rack_index].  Throws InputError on a bad index
// or terms that need an orbit rate the scenario lacks.
ThesisModel build_thesis_model(const Scenario& s, int rack_index = 0,
                               const ThesisOptions& options = {});

// (Re)build the state-space of a model (after editing M, K_umb, C_umb, G, Kx...).
aris::Lti make_state_space(const ThesisModel& m);

// Names in the order of the state-space's inputs / outputs.
const std::vector<std::string>& input_names();
const std::vector<std::string>& output_names();

// Index of a name; throws InputError("", 0, key, "unknown input 'NAME'; valid: ..."),
// and for a flexible station's node channel (station.node.*) says that only the
// full model has it (linear/linearize_full.hpp full_input_index).
int parse_input_name(const std::string& name, const std::string& key = "input");
int parse_output_name(const std::string& name, const std::string& key = "output");

}  // namespace arisim::linear
