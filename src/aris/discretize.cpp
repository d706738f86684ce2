// Exact ZOH / FOH discretisation; see include/arisim/aris/discretize.hpp.
#include "arisim/aris/discretize.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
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

void phi_functions(const Eigen::MatrixXd& A, double h, int kmax, std::vector<Eigen::MatrixXd>& phi,
                   std::vector<Eigen::MatrixXd>* half) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n) throw std::invalid_argument("phi_functions: A must be square");
  if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("phi_functions: the step must be finite and > 0");
  if (kmax < 0) throw std::invalid_argument("phi_functions: kmax must be >= 0");
  const Eigen::VectorXd d = n > 0 ? balance_scaling(A) : Eigen::VectorXd();
  Eigen::MatrixXd Z = d.cwiseInverse().asDiagonal() * A * d.asDiagonal() * h;
  const double norm = n > 0 ? Z.cwiseAbs().colwise().sum().maxCoeff() : 0.0;
  // at least one doubling, so that the half step comes out of the last one
  const int s = std::max(1, norm > 0.5 ? static_cast<int>(std::ceil(std::log2(norm / 0.5))) : 0);
  Z /= std::exp2(s);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  auto factorial = [](int k) {
    double f = 1.0;
    for (int i = 2; i <= k; ++i) f *= i;
    return f;
  };
  // phi_kmax by Horner on its series, then phi_k = I / k! + Z phi_{k+1}
  constexpr int kDegree = 14;
  // (the products into preallocated matrices: no allocation per product,
  // the same arithmetic)
  std::vector<Eigen::MatrixXd> p(kmax + 1, Eigen::MatrixXd(n, n)), q(kmax + 1, Eigen::MatrixXd(n, n));
  Eigen::MatrixXd acc = I / factorial(kDegree + kmax), next(n, n);
  for (int j = kDegree - 1; j >= 0; --j) {
    next.noalias() = Z * acc;
    next += I / factorial(j + kmax);
    acc.swap(next);
  }
  p[kmax] = acc;
  for (int k = kmax - 1; k >= 0; --k) {
    p[k].noalias() = Z * p[k + 1];
    p[k] += I / factorial(k);
  }
  for (int i = 0; i < s; ++i) {
    if (i == s - 1 && half) *half = p;
    q[0].noalias() = p[0] * p[0];
    for (int k = 1; k <= kmax; ++k) {
      q[k].noalias() = p[0] * p[k];
      for (int j = 1; j <= k; ++j) q[k] += p[j] / factorial(k - j);
      q[k] /= std::exp2(k);
    }
    p.swap(q);
  }
  const auto D = d.asDiagonal();
  const auto Di = d.cwiseInverse().asDiagonal();
  phi.resize(kmax + 1);
  for (int k = 0; k <= kmax; ++k) phi[k] = D * p[k] * Di;
  if (half)
    for (auto& m : *half) m = D * m * Di;
}

Lti zoh(const Lti& g, double T) {
  g.check();
  const HoldStep h = zoh(g.A, g.B, T);
  Lti d = g;
  d.A = h.Ad;
  d.B = h.Bd;
  return d;
}

}  // namespace arisim::aris
