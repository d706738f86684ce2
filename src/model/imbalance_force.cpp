#include "arisim/model/imbalance_force.hpp"

#include "arisim/disturbance/envelope.hpp"
#include "arisim/elements/convert.hpp"

namespace arisim {

Vec3 ImbalanceForce::force_B(size_t i, double t) const { return imbalance_force(imbalances_[i].spec, t); }

void ImbalanceForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bf,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (clock_->quiet()) return;  // no time-dependent loads while the equilibrium is solved
  const double t = clock_->load_time(s.getTime());
  for (size_t i = 0; i < imbalances_.size(); ++i) {
    const SimTK::MobilizedBody& mb = imbalances_[i].host;
    const Vec3 F_B = clock_->probed(first_input_ < 0 ? -1 : first_input_ + 3 * static_cast<int>(i), force_B(i, t));
    if (const StationSide& side = imbalances_[i].side; side.on_node()) {
      const BodyMotion m = side.motion(s);
      side.apply(s, m.station_location(to_simtk(imbalances_[i].spec.position)), m.R() * to_simtk(F_B),
                 SimTK::Vec3(0), bf);
      continue;
    }
    mb.applyForceToBodyPoint(s, to_simtk(imbalances_[i].spec.position), mb.getBodyRotation(s) * to_simtk(F_B), bf);
  }
}

}  // namespace arisim
