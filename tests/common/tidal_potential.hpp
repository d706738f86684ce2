// The tidal potential the Jacobi-integral tests sum (circular-orbit LVLH).
#pragma once

#include "arisim/orbit/reference_orbit.hpp"

namespace arisim::test {

// (1+e)^(-1/2) - 1 + e/2, by its series (e ~ 1e-6 here): no cancellation.
inline double inv_sqrt_remainder(double e) {
  return e * e * (3.0 / 8 + e * (-5.0 / 16 + e * (35.0 / 128 + e * (-63.0 / 256 + e * 231.0 / 1024))));
}

// Tidal potential of a point mass m at p in the circular-orbit LVLH frame:
// V = -mu m [1/|R0+p| - 1/R0 + R0.p/R0^3], evaluated to second order exactly.
inline double tidal_potential(double m, const Vec3& p, const FrameState& fs) {
  const double R = fs.r;
  const double eps = (2.0 * fs.R0.dot(p) + p.squaredNorm()) / (R * R);
  return -fs.mu * m / R * (inv_sqrt_remainder(eps) - p.squaredNorm() / (2.0 * R * R));
}

}  // namespace arisim::test
