// The ARIS controller (thesis Sec. 8.3, Fig. 15, Appendices E-F;
// docs/thesis-numbers.md) as one linear MIMO state-space block, and the closed loop with
// the thesis's rigid-rack plant (Eq. 73).  docs/aris.md has every block, its
// source and the OCR caveats.
//
// Signal flow (negative feedback; u = actuator forces along rdnorm):
//   accel:  a6 -> Txtow -> Twtom -> elliptic approx (x8) -> 40 Hz filter (x8)
//           -> Tmtox -> ctm -> loop_gain -> accel compensator (x6) -> lag (x6) --+
//   pos:    z6 -> Txtop -> analog filter (x8) -> Tptox -> position filter (x6)
//           -> PID (x6) ---------------------------------------------+-> Sum3
//   Sum3 -> x M (6x6) -> ctmi -> (+ pk z) -> (-1) -> Tdelxtou -> actuator dyn (I8) -> u
//   wrench on the rack at the CM:  w = Tutox u
// Inputs: 0-5 rack CM specific force [a (m/s^2); angular accel (rad/s^2)] in
// rack axes; 6-11 rack-minus-interface displacement z at the CM [m; rad].
// Outputs: 0-7 actuator forces [N]; 8-13 wrench at the CM [N; N m].
#pragma once

#include "arisim/aris/geometry.hpp"
#include "arisim/aris/controller_spec.hpp"
#include "arisim/aris/lti.hpp"

#include <string>
#include <utility>
#include <vector>

namespace arisim::aris {

TransferFunction pid_tf(double kp, double ki, double kd, double deriv_pole);
// A block of the spec as a transfer function (the zero-pole-gain form kept as roots).
TransferFunction transfer_function(const TfSpec& t);

struct ArisController {
  ArisControllerSpec spec;
  Mat6 pk = Mat6::Zero();
  Mat6 ctm = Mat6::Identity(), ctmi = Mat6::Identity();
  Lti ss;       // inputs [a6; z6], outputs [u8; w6]
  // The same controller fed by the 8 sensing-axis readings instead of the CM
  // acceleration: inputs [w8; z6] (ss = ss_axes with w8 = Twtom Txtow a6).
  Lti ss_axes;
};

// M, K: mass and total stiffness (umbilicals + actuators) at the CM, SI.
ArisController build_controller(const ArisGeometry& g, const ArisControllerSpec& spec, const Mat6& M,
                                const Mat6& K);

// Thesis rigid-rack plant, Eq. 73 in z = x - y (no orbital terms):
//   M z'' + C z' + K z = -M y'' + [F; r_p x F] + w
// Inputs: 0-5 y'' (station motion at the rack CM: accel, angular accel);
// 6-8 onboard force F at force_point [N]; 9-14 actuator wrench w at the CM.
// Outputs: 0-5 x'' = z'' + y'' (rack CM accel, angaccel; = contact force / m);
// 6-11 z.  States [z; z'].
Lti rack_plant(const Mat6& M, const Mat6& K, const Mat6& C, const Vec3& force_point);

struct ArisClosedLoop {
  Mat6 M, K_umb, K, C;  // K = K_umb + K_act; C the plant damping (build_closed_loop: modal_damping(M, K_umb, zeta))
  ArisGeometry geometry;
  ArisController controller;
  Lti plant;   // rack_plant(M, K, C, r_p)
  Lti loop;    // inputs = plant inputs (15); outputs [plant outputs (12); u (8); w (6)]
};

// The one ARIS interconnection: a plant whose outputs 0-11 are the
// controller's inputs [a6; z6] (rack CM specific force and angular
// acceleration, rack-minus-interface pose at the CM) and whose LAST 6 inputs are
// the actuator wrench at the CM, closed by the controller (w added to those
// inputs).  External inputs: all the plant's inputs; outputs [plant outputs;
// u (8); w (6)]; states [plant; controller].
Lti connect_aris(const Lti& plant, const ArisController& controller);

// The loop of the rigid-rack plant (M, K total at the CM, C) and a controller:
// the pieces build_closed_loop makes, when the caller has them already.
ArisClosedLoop close_aris_loop(const Mat6& M, const Mat6& K_umb, const Mat6& K, const Mat6& C, const Vec3& force_point,
                               const ArisGeometry& geometry, const ArisController& controller);

// The same loop with the controller in discrete time at period T (its inputs
// sampled at t_k, its outputs held by a ZOH; the controller and the plant
// discretised with aris::zoh (aris/discretize.hpp), the plant's disturbance inputs held too, a small
// error for f << 1/T).  cl.plant: 12 outputs [a6; z6], the wrench as its last
// 6 inputs (rack_plant, or any plant of connect_aris's form).  States [plant;
// controller; wrench held from the previous sample (6)]; inputs the plant's
// disturbance inputs (all but the wrench: rack_plant's y'', F); outputs the 12
// plant outputs at t_k (before the update).
// x[k+1] = A x[k] + B d[k], y[k] = C x[k] + D d[k].
Lti discrete_aris_loop(const ArisClosedLoop& cl, double T);

// The loop of a rack with one umbilical K_umb at the CM damped by zeta (Appendix D
// on K_umb, as the full model damps it) and the actuators' K_act (undamped).
ArisClosedLoop build_closed_loop(const Mat6& M, const Mat6& K_umb, double zeta, const Vec3& force_point,
                                 const ArisGeometrySpec& gspec = thesis_geometry_spec(),
                                 const ArisControllerSpec& cspec = {});

}  // namespace arisim::aris
