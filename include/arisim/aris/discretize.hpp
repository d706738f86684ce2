// The one exact discretisation of a continuous LTI system x' = A x + B u, used
// by the discrete ARIS controller (model/aris_force.hpp, aris::discrete_aris_loop)
// and the linear runs' exact stepping (sim/thesis_run.hpp).
//
// Zero-order hold (u constant over each step): the matrix exponential of the
// augmented matrix [[A, B], [0, 0]] dt,
//   exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]],  Ad = e^{A dt},
//   Bd = int_0^dt e^{A s} ds B,   x(t + dt) = Ad x(t) + Bd u.
// Exact (to roundoff) for an input that is constant over the step; for a
// smooth input sampled at the step's midpoint the error is second order in dt
// over a run (docs/linear-model.md, "Exact discretisation").
//
// The exponential is Eigen's scaling-and-squaring Pade (unsupported
// MatrixFunctions) applied to the diagonally balanced matrix (powers of 2,
// Parlett-Reinsch, aris::balance_scaling), with the input columns scaled to
// the balanced A's size: the ARIS controller's and closed loop's entries span
// ~1e-3..1e9 (its 25 Hz filter poles beside slow position states), and the
// balanced matrix has a norm smaller by orders of magnitude, so fewer
// squarings and less roundoff.
#pragma once

#include "arisim/aris/lti.hpp"

#include <Eigen/Dense>

#include <vector>

namespace arisim::aris {

// One step of a hold: x_{k+1} = Ad x_k + Bd u_k (+ Bd1 u_{k+1}: first-order hold).
struct HoldStep {
  Eigen::MatrixXd Ad, Bd;
  Eigen::MatrixXd Bd1;  // empty for the zero-order hold
  double dt = 0.0;
};

// Throws std::invalid_argument on inconsistent sizes or dt <= 0 / not finite.
HoldStep zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

// First-order hold (u linear between u_k and u_{k+1}), exact for a piecewise-
// linear input: exp([[A, B, 0], [0, 0, I], [0, 0, 0]] with the A and B blocks
// times dt) = [[Ad, G0, G1], ...], G0 = int_0^dt e^{A s} ds B, G1 = int_0^dt
// e^{A (dt - s)} B s/dt ds; x_{k+1} = Ad x_k + (G0 - G1) u_k + G1 u_{k+1}.
// Both holds are second order in dt for a smooth input (measured:
// docs/linear-model.md).
HoldStep foh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

// The phi functions of h A (exponential integrators, sim/stepper.hpp etdrk4):
// phi_0(Z) = e^Z, phi_k(Z) = sum_j Z^j / (j + k)!, so that
//   int_0^h e^{A (h - s)} s^(k-1) / (k-1)! ds = h^k phi_k(h A).
// phi[k] = phi_k(h A) for k = 0..kmax; half (when given) gets phi_k(h A / 2).
// Scaling and squaring of the balanced matrix (the balancing of zoh/foh): a
// Taylor series of degree 14 at h A / 2^s with |h A / 2^s|_1 <= 1/2, then s
// doublings phi_k(2Z) = 2^-k [e^Z phi_k(Z) + sum_{j=1..k} phi_j(Z) / (k-j)!]
// (Skaflestad & Wright 2009).  n x n products only: (18 + 4 s) of them for
// kmax = 3, where the augmented exponential of foh would be (4n)^3 sized.
// Throws std::invalid_argument for a non-square A, h <= 0 or kmax < 0.
void phi_functions(const Eigen::MatrixXd& A, double h, int kmax, std::vector<Eigen::MatrixXd>& phi,
                   std::vector<Eigen::MatrixXd>* half = nullptr);

// The block in discrete time at period T under a zero-order hold: x[k+1] =
// Ad x[k] + Bd u[k], y[k] = C x[k] + D u[k], returned as {Ad, Bd, C, D} with
// g's names (its poles() are then the z-plane poles).
Lti zoh(const Lti& g, double T);

}  // namespace arisim::aris
