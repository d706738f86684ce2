// Exact discretisation of a continuous LTI system x' = A x + B u under a
// zero-order hold (u constant over each step): the matrix exponential of the
// augmented matrix [[A, B], [0, 0]] dt,
//   exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]],  Ad = e^{A dt},
//   Bd = int_0^dt e^{A s} ds B,   x(t + dt) = Ad x(t) + Bd u.
// Exact (to roundoff) for an input that is constant over the step; for a
// smooth input sampled at the step's midpoint the error is second order in dt
// over a run (docs/linear-model.md, "Exact discretisation").
//
// The exponential is Eigen's scaling-and-squaring Pade (unsupported
// MatrixFunctions) applied to the diagonally balanced matrix (powers of 2,
// Parlett-Reinsch), with the input columns scaled to unit norm: the ARIS
// closed loop's entries span ~1e-3..1e9 and the balanced matrix has a norm
// smaller by orders of magnitude, so fewer squarings and less roundoff.
#pragma once

#include <Eigen/Dense>

namespace arisim::linear {

struct DiscreteLti {
  Eigen::MatrixXd Ad, Bd;  // x_{k+1} = Ad x_k + Bd u_k (+ Bd1 u_{k+1}: first-order hold)
  Eigen::MatrixXd Bd1;     // empty for the zero-order hold
  double dt = 0.0;
};

// Throws std::invalid_argument on inconsistent sizes or dt <= 0 / not finite.
DiscreteLti zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

// First-order hold (u linear between u_k and u_{k+1}), exact for a piecewise-
// linear input: exp([[A, B, 0], [0, 0, I], [0, 0, 0]] with the A and B blocks
// times dt) = [[Ad, G0, G1], ...], G0 = int_0^dt e^{A s} ds B, G1 = int_0^dt
// e^{A (dt - s)} B s/dt ds; x_{k+1} = Ad x_k + (G0 - G1) u_k + G1 u_{k+1}.
// Both holds are second order in dt for a smooth input (measured:
// docs/linear-model.md).
DiscreteLti foh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt);

// e^{M}, balanced as above (M square).
Eigen::MatrixXd expm_balanced(const Eigen::MatrixXd& M);

// Diagonal similarity scaling d (powers of 2) such that diag(d)^-1 M diag(d)
// has equalised row and column norms (Parlett-Reinsch).
Eigen::VectorXd balance_scaling(const Eigen::MatrixXd& M);

}  // namespace arisim::linear
