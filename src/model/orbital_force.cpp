#include "arisim/model/orbital_force.hpp"

#include "arisim/elements/convert.hpp"

namespace arisim {

TermWrench orbital_wrench(const TermBody& b, const SimTK::State& s, const FrameState& fs, const TermSwitches& on) {
  const SimTK::Transform& X_GB = b.mobod.getBodyTransform(s);
  const Mat3 R = to_eigen(X_GB.R().asMat33());
  const Vec3 p = to_eigen(X_GB * to_simtk(b.com_B));
  const Vec3 v = to_eigen(b.mobod.findStationVelocityInGround(s, to_simtk(b.com_B)));
  const Vec3 w = to_eigen(b.mobod.getBodyAngularVelocity(s));
  const Mat3 I = R * b.inertia_B * R.transpose();
  TermWrench tw;
  const double m = b.mass;
  if (on.tidal_gravity) tw.force += tidal_force(m, p, fs);
  if (on.centripetal) tw.force += centripetal_force(m, p, fs);
  if (on.coriolis) tw.force += coriolis_force(m, v, fs);
  if (on.tangential) tw.force += tangential_force(m, p, fs);
  if (on.external_forces) tw.force += frame_acceleration_force(m, fs) + b.external_force_L;
  if (on.gravity_gradient_force) tw.force += gravity_gradient_force(I, p, fs);
  if (on.gravity_gradient_torque) tw.torque += gravity_gradient_torque(I, p, fs);
  if (on.rotational_coupling) tw.torque += rotational_coupling_torque(I, w, fs);
  return tw;
}

TermSwitches specific_force_terms(const Scenario& sc) {
  if (sc.output.specific_force == SpecificForceMode::Kinematic) return TermSwitches{};
  return sc.terms;
}

CmAcceleration cm_acceleration(const TermBody& b, const BodyMotion& m, const FrameState& fs, const TermSwitches& on) {
  const SimTK::Vec3 com(to_simtk(b.com_B));
  const Mat3 R_GB = to_eigen(m.R().asMat33());
  const Vec3 p = to_eigen(m.station_location(com));
  const Vec3 v = to_eigen(m.station_velocity(com));
  const Vec3 a_rel = to_eigen(m.station_acceleration(com));
  Vec3 f = a_rel - orbital_acceleration(p, v, fs, on);
  if (on.gravity_gradient_force) f -= gravity_gradient_force(R_GB * b.inertia_B * R_GB.transpose(), p, fs) / b.mass;
  Vec3 alpha = to_eigen(m.A_GB[0]);
  if (on.rotational_coupling) alpha += fs.omega_dot + fs.omega.cross(to_eigen(m.w()));
  return {R_GB.transpose() * f, R_GB.transpose() * alpha};
}

Vec3 point_specific_force(const TermBody& b, const Vec3& point_B, const BodyMotion& m, const FrameState& fs,
                          const TermSwitches& on) {
  const SimTK::Vec3 pt = to_simtk(point_B);
  const Vec3 p = to_eigen(m.station_location(pt));
  const Vec3 v = to_eigen(m.station_velocity(pt));
  const Vec3 a = to_eigen(m.station_acceleration(pt));
  return to_eigen(m.R().asMat33()).transpose() * (a - orbital_acceleration(p, v, fs, on));
}

void OrbitalForceImpl::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const FrameState fs = orbit_->at(s.getTime());
  for (const auto& b : bodies_) {
    const TermWrench tw = orbital_wrench(b, s, fs, *terms_);
    b.mobod.applyForceToBodyPoint(s, to_simtk(b.com_B), to_simtk(tw.force), bodyForces);
    b.mobod.applyBodyTorque(s, to_simtk(tw.torque), bodyForces);
  }
}

}  // namespace arisim
