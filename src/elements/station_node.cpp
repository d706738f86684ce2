#include "arisim/elements/station_node.hpp"

#include <cmath>

#include "arisim/elements/convert.hpp"
#include "arisim/elements/stiffness.hpp"

namespace arisim {

Mat3 so3_left_jacobian(const Vec3& th) {
  const double a = th.norm();
  const Mat3 S = skew(th);
  double c1, c2;  // (1 - cos a)/a^2, (a - sin a)/a^3
  if (a < 1e-4) {
    c1 = 0.5 - a * a / 24.0;
    c2 = 1.0 / 6.0 - a * a / 120.0;
  } else {
    c1 = (1.0 - std::cos(a)) / (a * a);
    c2 = (a - std::sin(a)) / (a * a * a);
  }
  return Mat3::Identity() + c1 * S + c2 * S * S;
}

namespace {
Mat3 so3_exp(const Vec3& th) {
  const double a = th.norm();
  if (a == 0.0) return Mat3::Identity();
  return Eigen::AngleAxisd(a, th / a).toRotationMatrix();
}
}  // namespace

BodyMotion moved_station_frame(const BodyMotion& st, const StationNodeShape& n, const NodeDeflection& d) {
  const Mat3 R_S = to_eigen(st.R().asMat33());
  const Vec3 p_S = to_eigen(st.X_GB.p()), w_S = to_eigen(st.V_GB[0]), v_S = to_eigen(st.V_GB[1]);
  const Vec3 al_S = to_eigen(st.A_GB[0]), a_S = to_eigen(st.A_GB[1]);
  const Mat3 J = so3_left_jacobian(d.theta);
  const Vec3 w_rel = J * d.theta_dot;  // station axes
  const Vec3 al_rel = J * d.theta_ddot + d.theta_dot.cross(d.theta.cross(d.theta_dot)) / 6.0;
  const Vec3 rho = R_S * (n.r + d.u);  // node from the station CM, Ground axes
  const Vec3 p_n = p_S + rho;
  const Vec3 v_n = v_S + w_S.cross(rho) + R_S * d.u_dot;
  const Vec3 a_n = a_S + al_S.cross(rho) + w_S.cross(w_S.cross(rho)) + 2.0 * w_S.cross(R_S * d.u_dot) + R_S * d.u_ddot;
  const Vec3 w = w_S + R_S * w_rel;
  const Vec3 al = al_S + w_S.cross(R_S * w_rel) + R_S * al_rel;
  const Mat3 R = R_S * so3_exp(d.theta);
  const Vec3 rr = R * n.r;  // the node from B_n's origin, Ground axes
  BodyMotion m;
  m.X_GB = SimTK::Transform(SimTK::Rotation(to_simtk(R), true), to_simtk(Vec3(p_n - rr)));  // R is orthonormal
  m.V_GB = SimTK::SpatialVec(to_simtk(w), to_simtk(Vec3(v_n - w.cross(rr))));
  m.A_GB = SimTK::SpatialVec(to_simtk(al), to_simtk(Vec3(a_n - al.cross(rr) - w.cross(w.cross(rr)))));
  return m;
}

NodeDeflection StationSide::deflection(const SimTK::State& s, const double* ydot) const {
  NodeDeflection d;
  if (!node_) return d;
  const int n = modes_->modes(), y0 = modes_->y_start(s);
  const SimTK::Vector& Y = s.getY();
  const Eigen::Map<const Eigen::VectorXd> eta(&Y[y0], n), eta_dot(&Y[y0 + n], n);
  d.u = node_->phi * eta;
  d.theta = node_->psi * eta;
  d.u_dot = node_->phi * eta_dot;
  d.theta_dot = node_->psi * eta_dot;
  if (ydot) {
    const Eigen::Map<const Eigen::VectorXd> eta_ddot(ydot + y0 + n, n);
    d.u_ddot = node_->phi * eta_ddot;
    d.theta_ddot = node_->psi * eta_ddot;
  }
  return d;
}

BodyMotion StationSide::motion(const BodyMotion& station, const SimTK::State& s, const double* ydot) const {
  if (!node_) return station;
  return moved_station_frame(station, *node_, deflection(s, ydot));
}

void StationSide::apply(const SimTK::State& s, const SimTK::Vec3& p_G, const SimTK::Vec3& f_G, const SimTK::Vec3& t_G,
                        SimTK::Vector_<SimTK::SpatialVec>& bf) const {
  station_.applyForceToBodyPoint(s, station_.findStationAtGroundPoint(s, p_G), f_G, bf);
  station_.applyBodyTorque(s, t_G, bf);
  if (!node_ || !drives_) return;
  modes_->add_generalized_force(s, modal_force(s, p_G, f_G, t_G));
}

Eigen::VectorXd StationSide::modal_force(const SimTK::State& s, const SimTK::Vec3& p_G, const SimTK::Vec3& f_G,
                                         const SimTK::Vec3& t_G) const {
  if (!node_ || !drives_) return Eigen::VectorXd();
  const NodeDeflection d = deflection(s);
  const Mat3 R_S = to_eigen(station_.getBodyRotation(s).asMat33());
  const Vec3 p_n = to_eigen(station_.getBodyOriginLocation(s)) + R_S * (node_->r + d.u);
  const Vec3 f = to_eigen(f_G);
  const Vec3 T = to_eigen(t_G) + (to_eigen(p_G) - p_n).cross(f);
  const Vec3 f_S = R_S.transpose() * f;
  const Vec3 T_S = so3_left_jacobian(d.theta).transpose() * (R_S.transpose() * T);
  return node_->phi.transpose() * f_S + node_->psi.transpose() * T_S;
}

}  // namespace arisim
