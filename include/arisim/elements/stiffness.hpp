// Rigid transfer of 6x6 stiffness and damping matrices between points, and the
// thesis's element form (Sec. 7.3, Appendix B).
//
// Convention: a wrench w = [force; torque about point P] and a small motion
// x = [translation of P; rotation].  If the element acts at point P = O + d
// (d from the rack CM O, rack axes), then x_P = T x_O with
//   T = [I, -[d x]; 0, I]
// and the stiffness seen at the CM is K_O = T^T K_P T.  With K_P =
// blkdiag(K_tr, K_tor) this is exactly the thesis's aggregate block
//   [K_tr, K_tr D'; D K_tr, D' K_tr D + K_tor],  D = [d x], D' = D^T.
#pragma once

#include "arisim/scenario/scenario.hpp"

namespace arisim {

inline Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return m;
}

// T such that [translation of P; rotation] = T [translation of O; rotation], P = O + d.
inline Mat6 point_transfer(const Vec3& d) {
  Mat6 t = Mat6::Identity();
  t.block<3, 3>(0, 3) = -skew(d);
  return t;
}

// Stiffness (or damping) of an element acting at P = O + d, seen at O.
inline Mat6 transfer_to_origin(const Mat6& k_at_p, const Vec3& d) {
  const Mat6 t = point_transfer(d);
  return t.transpose() * k_at_p * t;
}

// Inverse: a matrix known at O expressed at P = O + d.
inline Mat6 transfer_from_origin(const Mat6& k_at_o, const Vec3& d) {
  const Mat6 tinv = point_transfer(-d);
  return tinv.transpose() * k_at_o * tinv;
}

inline Mat6 rigid_body_mass_matrix(double mass, const Mat3& inertia) {
  Mat6 m = Mat6::Zero();
  m.block<3, 3>(0, 0) = mass * Mat3::Identity();
  m.block<3, 3>(3, 3) = inertia;
  return m;
}

// Appendix D: damping with one modal ratio zeta on every mode of M^-1 K.
// phi mass-normalised eigenvectors (phi^T M phi = I, phi^T K phi = diag(w^2)),
// C = phi^-T diag(2 zeta w_j) phi^-1 = M phi diag(2 zeta w_j) phi^T M.
// Zero-frequency (rigid) modes get no damping.
Mat6 modal_damping(const Mat6& mass, const Mat6& stiffness, double zeta);

}  // namespace arisim
