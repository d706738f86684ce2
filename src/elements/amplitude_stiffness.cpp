#include "arisim/elements/amplitude_stiffness.hpp"

#include <cmath>

namespace arisim {

double softening_force(double dk, double x0, double x) {
  const double u = x / x0;
  return dk * x * std::exp(-0.5 * u * u);
}

double softening_potential(double dk, double x0, double x) {
  const double u = x / x0;
  return dk * x0 * x0 * -std::expm1(-0.5 * u * u);
}

double softening_tangent(double dk, double x0, double x) {
  const double u = x / x0;
  return dk * (1.0 - u * u) * std::exp(-0.5 * u * u);
}

double softening_describing(double dk, double x0, double amplitude) {
  const double b = amplitude * amplitude / (4.0 * x0 * x0);
  if (b < 500.0) return dk * std::exp(-b) * (std::cyl_bessel_i(0.0, b) - std::cyl_bessel_i(1.0, b));
  // asymptotic: exp(-b) (I0 - I1) = (1/sqrt(2 pi b)) (1/(2b) + 3/(16 b^2) + 45/(256 b^3) + O(b^-4));
  // the next term is 4e-9 of the value at b = 500
  return dk / std::sqrt(2.0 * M_PI * b) * (0.5 / b + 3.0 / (16.0 * b * b) + 45.0 / (256.0 * b * b * b));
}

Vec6 AmplitudeLaw::gradient(const Vec6& x) const {
  Vec6 g;
  for (int i = 0; i < 6; ++i) g[i] = dk[i] == 0.0 ? 0.0 : softening_force(dk[i], x0[i], x[i]);
  return g;
}

double AmplitudeLaw::potential(const Vec6& x) const {
  double v = 0.0;
  for (int i = 0; i < 6; ++i)
    if (dk[i] != 0.0) v += softening_potential(dk[i], x0[i], x[i]);
  return v;
}

Mat6 AmplitudeLaw::tangent(const Vec6& x) const {
  Vec6 k;
  for (int i = 0; i < 6; ++i) k[i] = dk[i] == 0.0 ? 0.0 : softening_tangent(dk[i], x0[i], x[i]);
  return k.asDiagonal();
}

Mat6 AmplitudeLaw::effective_stiffness(const Mat6& K, const Vec6& amplitude) const {
  Mat6 out = K;
  for (int i = 0; i < 6; ++i)
    if (dk[i] != 0.0) out(i, i) += softening_describing(dk[i], x0[i], amplitude[i]);
  return out;
}

AmplitudeLaw make_amplitude_law(const Mat6& K, const AmplitudeDependenceSpec& s) {
  AmplitudeLaw law;
  for (int i = 0; i < 6; ++i) {
    const double x0 = i < 3 ? s.transition : s.rotation_transition;
    if (x0 > 0.0) {
      law.dk[i] = (s.small_motion_factor - 1.0) * K(i, i);
      law.x0[i] = x0;
    }
  }
  return law;
}

}  // namespace arisim
