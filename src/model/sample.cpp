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

namespace {
std::vector<BodyMotion> realized_motion(const OrbitalModel& m, const SimTK::State& s) {
  const SimTK::SimbodyMatterSubsystem& matter = m.matter();
  std::vector<BodyMotion> out(matter.getNumBodies());
  for (SimTK::MobilizedBodyIndex i(0); i < matter.getNumBodies(); ++i)
    out[i] = motion_with_acceleration_of(matter.getMobilizedBody(i), s);
  return out;
}
}  // namespace

// The state is realized through Acceleration: Sample never modifies it.
RealizedSample::RealizedSample(const OrbitalModel& m, const SimTK::State& s)
    : motion_(realized_motion(m, s)), sample_(m, const_cast<SimTK::State&>(s), motion_, true) {}

}  // namespace arisim
