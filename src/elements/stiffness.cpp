#include "arisim/elements/stiffness.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace arisim {

Mat6 modal_damping(const Mat6& mass, const Mat6& stiffness, double zeta) {
  const Mat6 ks = 0.5 * (stiffness + stiffness.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> es(ks, mass);
  const Mat6 phi = es.eigenvectors();  // phi^T M phi = I
  Vec6 c_modal;
  for (int j = 0; j < 6; ++j) {
    const double w2 = es.eigenvalues()(j);
    c_modal(j) = w2 > 0.0 ? 2.0 * zeta * std::sqrt(w2) : 0.0;
  }
  Mat6 c = mass * phi * c_modal.asDiagonal() * phi.transpose() * mass;
  return 0.5 * (c + c.transpose());
}

}  // namespace arisim
