// One sample of the full model's motion: a state realized through Velocity
// (positions, velocities, forces not needed) together with every mobilized
// body's spatial acceleration in Ground.  The accelerations come either from
// Simbody's own forward dynamics (a state realized through Acceleration,
// from_realized) or from the integrator's dense output of udot
// (Simulator::run), so that an output sample need not evaluate the forces
// and solve the dynamics again.  Everything recorded is a function of the
// sample: specific force, angular acceleration, positions, element forces.
#pragma once

#include <Simbody.h>

namespace arisim {

struct Sample {
  const SimTK::State& state;                      // realized through Velocity (at least)
  const SimTK::Vector_<SimTK::SpatialVec>& A_GB;  // per MobilizedBodyIndex: [angular; linear of the body origin], G
  double time() const { return state.getTime(); }
  const SimTK::SpatialVec& acceleration(const SimTK::MobilizedBody& mb) const {
    return A_GB[mb.getMobilizedBodyIndex()];
  }
};

// Spatial accelerations from a known udot (the state realized through Velocity):
// A = J udot + the velocity-product terms.
inline void body_accelerations(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                               const SimTK::Vector& udot, SimTK::Vector_<SimTK::SpatialVec>& A_GB) {
  matter.calcBodyAccelerationFromUDot(s, udot, A_GB);
}

// A state realized through Acceleration, seen as a Sample (Simbody's own udot).
class RealizedSample {
 public:
  RealizedSample(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s)
      : A_(accelerations(matter, s)), sample_{s, A_} {}
  RealizedSample(const RealizedSample&) = delete;
  RealizedSample& operator=(const RealizedSample&) = delete;
  const Sample& sample() const { return sample_; }
  operator const Sample&() const { return sample_; }

 private:
  static SimTK::Vector_<SimTK::SpatialVec> accelerations(const SimTK::SimbodyMatterSubsystem& matter,
                                                         const SimTK::State& s) {
    SimTK::Vector_<SimTK::SpatialVec> A;
    body_accelerations(matter, s, s.getUDot(), A);
    return A;
  }
  SimTK::Vector_<SimTK::SpatialVec> A_;
  Sample sample_;
};

}  // namespace arisim
