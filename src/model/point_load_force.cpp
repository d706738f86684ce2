#include "arisim/model/point_load_force.hpp"

#include <cmath>
#include <string>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/error.hpp"

namespace arisim {

PointLoadForce::PointLoadForce(std::vector<PointLoad> loads, const LoadClock* clock, int first_input)
    : loads_(std::move(loads)), clock_(clock), first_input_(first_input) {
  for (const PointLoad& l : loads_) magnitudes_.emplace_back(l.spec);
}

Vec3 PointLoadForce::force_B(size_t i, double t) const {
  const PointForceSpec& f = loads_[i].spec;
  const double mag = magnitudes_[i].at(t);
  if (!std::isfinite(mag))
    throw RunError("NaN or Inf in load '" + f.name + "' on body '" + f.body + "' at t = " + std::to_string(t) + " s");
  return Vec3(mag * f.direction.normalized());
}

void PointLoadForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bf,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (clock_->quiet()) return;  // no time-dependent loads while the equilibrium is solved
  const double t = clock_->load_time(s.getTime());
  for (size_t i = 0; i < loads_.size(); ++i) {
    const SimTK::MobilizedBody& mb = loads_[i].body;
    const Vec3 F_B = clock_->probed(first_input_ < 0 ? -1 : first_input_ + 3 * static_cast<int>(i), force_B(i, t));
    if (const StationSide& side = loads_[i].side; side.on_node()) {
      const BodyMotion m = side.motion(s);
      side.apply(s, m.station_location(to_simtk(loads_[i].spec.point)), m.R() * to_simtk(F_B), SimTK::Vec3(0), bf);
      continue;
    }
    const SimTK::Vec3 F_G = mb.getBodyRotation(s) * to_simtk(F_B);
    mb.applyForceToBodyPoint(s, to_simtk(loads_[i].spec.point), F_G, bf);
  }
}

}  // namespace arisim
