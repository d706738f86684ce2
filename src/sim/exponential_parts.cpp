#include "arisim/sim/exponential_parts.hpp"

#include <algorithm>
#include <cmath>

namespace arisim {

Eigen::MatrixXd state_jacobian(const std::function<void(double, const Eigen::VectorXd&, Eigen::VectorXd&)>& rhs,
                               double t, const std::vector<double>& y0, const std::vector<double>& atol, double rtol) {
  const int n = static_cast<int>(y0.size());
  Eigen::MatrixXd J(n, n);
  Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(y0.data(), n), fp(n), fm(n);
  for (int j = 0; j < n; ++j) {
    const double scale = rtol > 0.0 ? atol[j] / rtol : atol[j];
    double d = std::max(1e-4 * scale, 1e-8 * std::abs(y[j]));
    if (!(d > 0.0)) d = 1e-8;  // a state without a tolerance scale, at zero
    const double yj = y[j];
    y[j] = yj + d;
    rhs(t, y, fp);
    y[j] = yj - d;
    rhs(t, y, fm);
    y[j] = yj;
    J.col(j) = (fp - fm) / (2.0 * d);
  }
  return J;
}

double canonical_step_length(double h) {
  int e = 0;
  const double f = std::frexp(h, &e);
  return std::ldexp(std::round(std::ldexp(f, 40)), e - 40);
}

}  // namespace arisim
