#include "arisim/elements/station_attitude_control.hpp"

#include "arisim/elements/convert.hpp"
#include "arisim/elements/umbilical.hpp"

namespace arisim {

Vec3 StationAttitudeControl::torque_S(const SimTK::State& s) const {
  const SimTK::MobilizedBody& mb = station_;
  const SimTK::Rotation& R_GS = mb.getBodyRotation(s);
  const SimTK::Rotation R_FS = ~mb.getInboardFrame(s).R() * R_GS;
  const Vec3 err_S = rotation_vector(to_eigen(R_FS.asMat33()));  // F and S axes agree to first order
  const Vec3 w_S = to_eigen(~R_GS * mb.getBodyAngularVelocity(s));
  return -kp_.cwiseProduct(err_S) - kd_.cwiseProduct(w_S) + ff_;
}

void StationAttitudeControl::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bf,
                                       SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const Vec3 tau_S = torque_S(s);
  station_.applyBodyTorque(s, station_.getBodyRotation(s) * to_simtk(tau_S), bf);
}

}  // namespace arisim
