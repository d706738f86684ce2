// Exact ZOH discretisation; see include/arisim/linear/discretize.hpp.
#include "arisim/linear/discretize.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <stdexcept>

namespace arisim::linear {

Eigen::VectorXd balance_scaling(const Eigen::MatrixXd& M) {
  Eigen::MatrixXd a = M;
  const Eigen::Index n = a.rows();
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  bool done = false;
  for (int it = 0; it < 200 && !done; ++it) {
    done = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double c = a.col(i).cwiseAbs().sum() - std::abs(a(i, i));
      const double r = a.row(i).cwiseAbs().sum() - std::abs(a(i, i));
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0, cc = c;
      while (cc < r / 2.0) f *= 2.0, cc *= 4.0;
      while (cc > r * 2.0) f /= 2.0, cc /= 4.0;
      if ((cc + r) / f < 0.95 * (c + r)) {
        done = false;
        a.row(i) /= f;
        a.col(i) *= f;
        d(i) *= f;
      }
    }
  }
  return d;
}

Eigen::MatrixXd expm_balanced(const Eigen::MatrixXd& M) {
  if (M.rows() != M.cols()) throw std::invalid_argument("expm_balanced: matrix not square");
  const Eigen::VectorXd d = balance_scaling(M);
  const Eigen::MatrixXd Mb = d.cwiseInverse().asDiagonal() * M * d.asDiagonal();
  const Eigen::MatrixXd Eb = Mb.exp();
  return d.asDiagonal() * Eb * d.cwiseInverse().asDiagonal();
}

namespace {
// exp of the augmented matrix for a hold of order `order` (0 or 1), balanced
DiscreteLti hold(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt, int order) {
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n) throw std::invalid_argument("zoh/foh: A must be n x n and B n x m");
  if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("zoh/foh: the step must be finite and > 0");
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
  DiscreteLti out;
  out.dt = dt;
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

DiscreteLti zoh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) { return hold(A, B, dt, 0); }
DiscreteLti foh(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt) { return hold(A, B, dt, 1); }

}  // namespace arisim::linear
