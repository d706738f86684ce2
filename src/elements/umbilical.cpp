#include "arisim/elements/umbilical.hpp"

#include <cmath>
#include <stdexcept>

#include "arisim/elements/stiffness.hpp"
#include "arisim/elements/convert.hpp"

namespace arisim {

Vec3 rotation_vector(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Mat3 so3_left_jacobian_inverse(const Vec3& th) {
  const double a = th.norm();
  const Mat3 S = skew(th);
  double c;  // coefficient of S^2: 1/a^2 - (1 + cos a)/(2 a sin a)
  if (a < 1e-4) {
    c = 1.0 / 12.0 + a * a / 720.0;
  } else {
    c = 1.0 / (a * a) - (1.0 + std::cos(a)) / (2.0 * a * std::sin(a));
  }
  return Mat3::Identity() - 0.5 * S + c * S * S;
}

UmbilicalForceImpl::UmbilicalForceImpl(const StationSide& station, const SimTK::Transform& X_SF,
                                       const SimTK::MobilizedBody& rack, const SimTK::Transform& X_RM,
                                       const UmbilicalParams* params)
    : side_(station), rack_(rack), X_SF_(X_SF), X_RM_(X_RM), p_(params) {}

UmbilicalReading UmbilicalForceImpl::read(const SimTK::State& s) const {
  return read(side_.motion(s), motion_of(rack_, s));
}

UmbilicalReading UmbilicalForceImpl::read(const BodyMotion& st, const BodyMotion& rk) const {
  const SimTK::Transform X_GF = st.X_GB * X_SF_;
  const SimTK::Transform X_GM = rk.X_GB * X_RM_;
  const SimTK::Transform X_FM = ~X_GF * X_GM;
  const Mat3 R_FG = to_eigen(~X_GF.R());
  UmbilicalReading r;
  r.x.head<3>() = to_eigen(X_FM.p());
  r.x.tail<3>() = rotation_vector(to_eigen(X_FM.R()));
  // velocity of M's origin relative to the station point coincident with it
  const SimTK::Vec3 p_SM = st.station_at_ground_point(X_GM.p());
  const SimTK::Vec3 v_rel = rk.station_velocity(X_RM_.p()) - st.station_velocity(p_SM);
  const SimTK::Vec3 w_rel = rk.w() - st.w();
  r.xdot.head<3>() = R_FG * to_eigen(v_rel);
  r.xdot.tail<3>() = R_FG * to_eigen(w_rel);

  Vec6 g = p_->K * (r.x - p_->x0);
  if (p_->amplitude) g += p_->amplitude->gradient(r.x);
  Vec6 w;
  w.head<3>() = -g.head<3>();
  w.tail<3>() = -so3_left_jacobian_inverse(r.x.tail<3>()).transpose() * g.tail<3>();
  w -= p_->C * r.xdot;
  if (p_->preload == PreloadMode::Station) {
    w += p_->w0;
  } else if (p_->preload == PreloadMode::Rack) {
    const Mat3 R_FM = to_eigen(X_FM.R());
    w.head<3>() += R_FM * p_->w0.head<3>();
    w.tail<3>() += R_FM * p_->w0.tail<3>();
  }
  r.wrench = w;
  return r;
}

void UmbilicalForceImpl::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                   SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const BodyMotion st = side_.motion(s);
  const UmbilicalReading r = read(st, motion_of(rack_, s));
  const SimTK::Rotation R_GF = (st.X_GB * X_SF_).R();
  const SimTK::Vec3 f_G = R_GF * to_simtk(Vec3(r.wrench.head<3>()));
  const SimTK::Vec3 t_G = R_GF * to_simtk(Vec3(r.wrench.tail<3>()));
  const SimTK::Vec3 p_GM = (rack_.getBodyTransform(s) * X_RM_).p();
  rack_.applyForceToBodyPoint(s, X_RM_.p(), f_G, bodyForces);
  rack_.applyBodyTorque(s, t_G, bodyForces);
  side_.apply(s, p_GM, -f_G, -t_G, bodyForces);  // the station side: the same point, the opposite wrench
}

SimTK::Real UmbilicalForceImpl::calcPotentialEnergy(const SimTK::State& s) const {
  const SimTK::Transform X_FM = ~(side_.motion(s).X_GB * X_SF_) * (rack_.getBodyTransform(s) * X_RM_);
  Vec6 x;
  x.head<3>() = to_eigen(X_FM.p());
  x.tail<3>() = rotation_vector(to_eigen(X_FM.R()));
  const Vec6 d = x - p_->x0;
  double v = 0.5 * d.dot(p_->K * d);
  if (p_->amplitude) v += p_->amplitude->potential(x);
  if (p_->preload == PreloadMode::Station) v -= p_->w0.head<3>().dot(x.head<3>());  // translational part only
  return v;
}

}  // namespace arisim
