// Exact ZOH / FOH discretisation; see include/arisim/aris/discretize.hpp.
#include "arisim/aris/discretize.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

namespace arisim::aris {

namespace {
// exp of the augmented matrix for a hold of order `order` (0 or 1), balanced
HoldStep hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, int order) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n) throw std::invalid_argument("zoh/foh: A must be n x n and B n x m");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("zoh/foh: the step must be finite and > 0");
  HoldStep out;
  out.dt = dt;
  if (n == 0) {  // a static block: nothing to advance
    out.Ad = Eigen::MatrixXd::Zero(0, 0);
    out.Bd = Eigen::MatrixXd::Zero(0, m);
    if (order == 1) out.Bd1 = Eigen::MatrixXd::Zero(0, m);
    return out;
  }
  // balance A; scale the input columns to the balanced A's size
  const Eigen::VectorXd d = balance_scaling(A);
  const Eigen::MatrixXd Ab = d.cwiseInverse().asDiagonal() * A * d.asDiagonal();
  Eigen::MatrixXd Bb = d.cwiseInverse().asDiagonal() * B;
  Eigen::VectorXd s = Eigen::VectorXd::Ones(m);
  const double na = std::max(Ab.cwiseAbs().maxCoeff(), 1e-300);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double nb = Bb.col(j).cwiseAbs().maxCoeff();
    if (nb > 0.0) s(j) = std::exp2(std::round(std::log2(na / nb)));
  }
  Bb = Bb * s.asDiagonal();
  const Eigen::Index N = n + m * (order + 1);
  Eigen::MatrixXd aug = Eigen::MatrixXd::Zero(N, N);
  aug.topLeftCorner(n, n) = Ab * dt;
  aug.block(0, n, n, m) = Bb * dt;
  if (order == 1) aug.block(n, n + m, m, m).setIdentity();
  const Eigen::MatrixXd E = aug.exp();
  const auto D = d.asDiagonal();
  const auto Si = s.cwiseInverse().asDiagonal();
  out.Ad = D * E.topLeftCorner(n, n) * d.cwiseInverse().asDiagonal();
  out.Bd = D * E.block(0, n, n, m) * Si;
  if (order == 1) {
    out.Bd1 = D * E.block(0, n + m, n, m) * Si;
    out.Bd -= out.Bd1;
  }
  return out;
}
}  // namespace

HoldStep zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) { return hold(A, B, dt, 0); }
HoldStep foh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) { return hold(A, B, dt, 1); }

Lti zoh(const Lti& g, double T) {
  g.check();
  const HoldStep h = zoh(g.A, g.B, T);
  Lti d = g;
  d.A = h.Ad;
  d.B = h.Bd;
  return d;
}

}  // namespace arisim::aris
