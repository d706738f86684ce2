#include "arisim/model/station_motion_load.hpp"

#include "arisim/elements/convert.hpp"

namespace arisim {

void StationMotionLoad::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bf,
                                  SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (clock_->quiet() || motion_->empty()) return;  // off while the equilibrium is solved
  const double t = clock_->load_time(s.getTime());
  const SimTK::Rotation& R_GS = station_.getBodyRotation(s);
  const Vec3 a = motion_->translation(t).a;
  const Vec3 al = motion_->rotation(t).a;
  station_.applyForceToBodyPoint(s, SimTK::Vec3(0), R_GS * to_simtk(Vec3(mass_ * a)), bf);
  station_.applyBodyTorque(s, R_GS * to_simtk(Vec3(inertia_S_ * al)), bf);
}

}  // namespace arisim
