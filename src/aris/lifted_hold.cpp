// K exact hold steps at once; see include/arisim/aris/lifted_hold.hpp.
#include "arisim/aris/lifted_hold.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace arisim::aris {

LiftedHold::LiftedHold(const HoldStep& d, const Eigen::MatrixXd& C, const Eigen::MatrixXd& D, int K) : K_(K) {
  const Eigen::Index n = d.Ad.rows();
  if (K < 1) throw std::invalid_argument("LiftedHold: K must be >= 1");
  if (d.Ad.cols() != n || d.Bd.rows() != n || (d.Bd1.size() && d.Bd1.rows() != n) || C.cols() != n ||
      D.rows() != C.rows() || D.cols() != d.Bd.cols())
    throw std::invalid_argument("LiftedHold: inconsistent sizes");
  const bool foh = d.Bd1.size() > 0;
  Eigen::MatrixXd G(n, foh ? 2 * d.Bd.cols() : d.Bd.cols());
  G.leftCols(d.Bd.cols()) = d.Bd;
  if (foh) G.rightCols(d.Bd.cols()) = d.Bd1;
  q_ = static_cast<int>(G.cols());
  p_ = static_cast<int>(C.rows());
  D_ = D;
  // P_l = Ad^l G and C P_l, l = 0..K-1
  std::vector<Eigen::MatrixXd> P(K), CP(K);
  P[0] = G;
  for (int l = 1; l < K; ++l) P[l].noalias() = d.Ad * P[l - 1];
  for (int l = 0; l < K; ++l) CP[l].noalias() = C * P[l];
  W_.resize(n, q_ * K);
  for (int i = 0; i < K; ++i) W_.middleCols(i * q_, q_) = P[K - 1 - i];
  M_.resize(p_ * K, n);
  Eigen::MatrixXd CA = C * d.Ad;
  for (int r = 0; r < K; ++r) {
    if (r > 0) CA = (CA * d.Ad).eval();
    M_.middleRows(r * p_, p_) = CA;
  }
  H_ = Eigen::MatrixXd::Zero(p_ * K, q_ * K);
  for (int r = 0; r < K; ++r)
    for (int i = 0; i <= r; ++i) H_.block(r * p_, i * q_, p_, q_) = CP[r - i];
  // Ad^K by squaring
  AK_ = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd sq = d.Ad;
  for (int k = K; k > 0; k >>= 1) {
    if (k & 1) AK_ = (AK_ * sq).eval();
    if (k > 1) sq = (sq * sq).eval();
  }
  x1_.resize(n);
  ys_.resize(p_ * K);
}

int LiftedHold::best_block(int n, int p, int q, long steps) {
  // per step: n^2 / K + K p q (the rest does not depend on K); once: the
  // log2 K squarings for Ad^K (2 n^3 each)
  auto cost = [&](int K) {
    return static_cast<double>(steps) * (double(n) * n / K + double(K) * p * q) + 2.0 * n * n * n * std::log2(K);
  };
  int K = 1;
  while (2 * K <= 16 && cost(2 * K) < cost(K)) K *= 2;
  return K;
}

void LiftedHold::advance(Eigen::VectorXd& x, const Eigen::VectorXd& v, const Eigen::MatrixXd& w, Eigen::MatrixXd& y) {
  x1_.noalias() = AK_ * x;
  x1_.noalias() += W_ * v;
  ys_.noalias() = M_ * x;
  ys_.noalias() += H_ * v;
  y.resize(p_, K_);
  y = Eigen::Map<const Eigen::MatrixXd>(ys_.data(), p_, K_);
  y.noalias() += D_ * w;
  x.swap(x1_);
}

}  // namespace arisim::aris
