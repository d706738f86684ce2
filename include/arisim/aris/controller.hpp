// The ARIS controller (seed thesis Sec. 8.3, Fig. 15, Appendices E-F; seed
// digest Sec. 6) as one linear MIMO state-space block, and the closed loop with
// the thesis's rigid-rack plant (Eq. 73).  docs/aris.md has every block, its
// source and the OCR caveats.
//
// Signal flow (negative feedback; u = actuator forces along rdnorm):
//   accel:  a6 -> Txtow -> Twtom -> elliptic approx (x8) -> 40 Hz filter (x8)
//           -> Tmtox -> ctm -> loop_gain -> accel compensator (x6) --+
//   pos:    z6 -> Txtop -> analog filter (x8) -> Tptox -> position filter (x6)
//           -> PID (x6) ---------------------------------------------+-> Sum3
//   Sum3 -> x M (6x6) -> ctmi -> (+ pk z) -> (-1) -> Tdelxtou -> actuator dyn (I8) -> u
//   wrench on the rack at the CM:  w = Tutox u
// Inputs: 0-5 rack CM specific force [a (m/s^2); angular accel (rad/s^2)] in
// rack axes; 6-11 rack-minus-interface displacement z at the CM [m; rad].
// Outputs: 0-7 actuator forces [N]; 8-13 wrench at the CM [N; N m].
#pragma once

#include "arisim/aris/geometry.hpp"
#include "arisim/aris/lti.hpp"

#include <string>
#include <utility>
#include <vector>

namespace arisim::aris {

// (s + a)(s + b)... helper: poly with roots -a, -b, ... scaled by k.
TransferFunction tf_zpk_real(const std::vector<double>& zeros_neg, const std::vector<double>& poles_neg,
                             double k, const std::string& name = "");

// Every block as data, defaults = the thesis baseline (production, robust) controller.
struct ArisControllerSpec {
  // Elliptic-filter approximation (x8) [read: 3840/(s^2+113.1 s+3840); the other
  // reading 3.84e5/(s^2+1131 s+3.84e5)].
  TransferFunction elliptic{{3840.0}, {1.0, 113.1, 3840.0}, "elliptic_approx"};
  // Adjustable second-order filter at 40 Hz (x8).  RME robust: 2524/(s^2+71 s+2524).
  TransferFunction accel_filter{{63167.0}, {1.0, 355.0, 63167.0}, "accel_filter_40hz"};
  // Acceleration compensator (x6) [read]: 20 (s+0.1)(s+0.4)/((s+0.04)^2 (s+0.628)).
  TransferFunction accel_comp = tf_zpk_real({0.1, 0.4}, {0.04, 0.04, 0.628}, 20.0, "accel_comp");
  double loop_gain = 1.0;  // 1 production/robust, 2 RME high gain (its lag filter is lost)
  // Position analog filters (x8) [lost]: unity.
  TransferFunction pos_analog{{1.0}, {1.0}, "pos_analog"};
  // Position filter (x6): 0.00394/(s+0.0628)^2 (DC gain 0.99903 as read).
  TransferFunction pos_filter = tf_zpk_real({}, {0.0628, 0.0628}, 0.00394, "pos_filter");
  // PID (x6) [read]: P + I/s + D s/(1 + s/deriv_pole).
  double kp = 0.038, ki = 0.018, kd = 6.0;
  double deriv_pole = 2.0 * 3.14159265358979323846 * 10.0;  // [rad/s] derivative filter (ours)
  // Actuator dynamics (x8): unity (the thesis's placeholder identity).
  TransferFunction actuator{{1.0}, {1.0}, "actuator"};
  // Stiffness compensation: pk = -K off the diagonal, pk_ii = w^2 M_ii - K_ii.
  double pk_omega = 1.4;              // [rad/s] [read]
  std::string pk_mass = "diagonal";   // "diagonal": M_ii (thesis code); "full": pk = w^2 M - K
  std::vector<std::pair<int, int>> pk_zero;  // entries forced to 0 (RME: (3,4),(3,5),(4,3),(4,5))
  bool stiffness_compensation = true;
  bool position_loop = true;
  bool accel_loop = true;
  // CG decoupling (ctm): CM minus rack-centre origin [m]; baseline 0.  RME:
  // (0.015, 0.02, -0.065) ft [read: sign of cgz].
  Vec3 cg = Vec3::Zero();
};

TransferFunction pid_tf(double kp, double ki, double kd, double deriv_pole);

struct ArisController {
  ArisControllerSpec spec;
  Mat6 pk = Mat6::Zero();
  Mat6 ctm = Mat6::Identity(), ctmi = Mat6::Identity();
  Lti ss;  // inputs [a6; z6], outputs [u8; w6]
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
  Mat6 M, K_umb, K, C;  // K = K_umb + K_act, C = modal_damping(M, K, zeta)
  ArisGeometry geometry;
  ArisController controller;
  Lti plant;   // rack_plant(M, K, C, r_p)
  Lti loop;    // inputs = plant inputs (15); outputs [plant outputs (12); u (8); w (6)]
};

ArisClosedLoop build_closed_loop(const Mat6& M, const Mat6& K_umb, double zeta, const Vec3& force_point,
                                 const ArisGeometrySpec& gspec = thesis_geometry_spec(),
                                 const ArisControllerSpec& cspec = {});

}  // namespace arisim::aris
