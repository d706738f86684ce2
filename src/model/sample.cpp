#include "arisim/model/sample.hpp"

#include "arisim/model/orbital_model.hpp"

namespace arisim {

const SimTK::State& Sample::state() const {
  if (!realized_) {
    m_->realize_velocity(*s_);
    realized_ = true;
  }
  return *s_;
}

void simbody_motions(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const SimTK::Vector* udot,
                     std::vector<BodyMotion>& out) {
  out.resize(matter.getNumBodies());
  SimTK::Vector_<SimTK::SpatialVec> A;
  if (udot) body_accelerations(matter, s, *udot, A);
  for (SimTK::MobilizedBodyIndex i(0); i < matter.getNumBodies(); ++i) {
    const SimTK::MobilizedBody& mb = matter.getMobilizedBody(i);
    if (udot) {
      out[i] = motion_of(mb, s);
      out[i].A_GB = A[i];
    } else {
      out[i] = motion_with_acceleration_of(mb, s);
    }
  }
}

// The state is realized through Acceleration: Sample never modifies it.
RealizedSample::RealizedSample(const OrbitalModel& m, const SimTK::State& s)
    : motion_(), sample_(m, const_cast<SimTK::State&>(s), motion_, true) {
  simbody_motions(m.matter(), s, nullptr, motion_);
}

}  // namespace arisim
