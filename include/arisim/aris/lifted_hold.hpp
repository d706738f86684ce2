// K steps of an exact hold (aris::zoh / aris::foh, discretize.hpp) at once,
// with the outputs at every step: the same recursion
//   x_{i+1} = Ad x_i + G v_i,   y_{i+1} = C x_{i+1} + D w_{i+1}
// (zoh: G = Bd, v_i = u_i; foh: G = [Bd Bd1], v_i = [u_i; u_{i+1}], the input
// at the interval's start and end; w the input at the output time), summed in
// another order ("lifting", as for multirate sampled-data systems):
//   x_K = Ad^K x_0 + sum_i Ad^(K-1-i) G v_i
//   y_j = C Ad^j x_0 + sum_{i<j} C Ad^(j-1-i) G v_i + D w_j,  j = 1..K,
// with the matrices Ad^K, [Ad^(K-1) G ... G], [C Ad; ...; C Ad^K] and the block
// lower-triangular [C Ad^(j-1-i) G] formed once.  A block of K steps then costs
// n^2 + K n q + K p n + K^2 p q multiply-adds (q = columns of G, p = outputs)
// instead of K (n^2 + n q + p n): for the linear runs' n = 100..200 states,
// p = 12 recorded outputs and K = 8, 0.3-0.4 of the multiply-adds (measured:
// about half the time, the larger matrices leaving the cache).  Only roundoff
// differs from the step-by-step recursion (tests/aris/test_lifted_hold.cpp).
#pragma once

#include "arisim/aris/discretize.hpp"

#include <Eigen/Dense>

namespace arisim::aris {

class LiftedHold {
 public:
  // d: one step's hold (Bd1 empty: zoh); C, D: the outputs y = C x + D w;
  // K >= 1 steps per block.  Throws std::invalid_argument on sizes or K < 1.
  LiftedHold(const HoldStep& d, const Eigen::MatrixXd& C, const Eigen::MatrixXd& D, int K);
  // The block length K (a power of two, 1..16) that minimises the cost of
  // `steps` steps: steps (n^2 / K + K p q) + 2 n^3 log2 K (forming Ad^K).
  static int best_block(int n, int p, int q, long steps);
  int block() const { return K_; }
  int inputs_per_step() const { return q_; }  // q: rows of each v_i
  // x: the state at the block's start, replaced by the state K steps later;
  // v: the K v_i stacked (q K); w: the K w_j as columns (m x K); y: the K y_j
  // as columns (p x K, resized).
  void advance(Eigen::VectorXd& x, const Eigen::VectorXd& v, const Eigen::MatrixXd& w, Eigen::MatrixXd& y);

 private:
  int K_ = 1, q_ = 0, p_ = 0;
  Eigen::MatrixXd AK_;   // Ad^K
  Eigen::MatrixXd W_;    // [Ad^(K-1) G, ..., Ad G, G]   (n x qK)
  Eigen::MatrixXd M_;    // [C Ad; C Ad^2; ...; C Ad^K]  (pK x n)
  Eigen::MatrixXd H_;    // block (j, i) = C Ad^(j-i) G for i <= j, else 0  (pK x qK)
  Eigen::MatrixXd D_;
  Eigen::VectorXd x1_, ys_;
};

}  // namespace arisim::aris
