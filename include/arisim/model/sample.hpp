// One sample of the full model's motion: every mobilized body's pose,
// velocity and acceleration in Ground (BodyMotion), and the state they came
// from.  Everything a run records is a function of a Sample: specific force,
// angular acceleration, positions, element forces, controller states.
//
// Where the motion comes from (Simulator::run):
//  * Simbody: the state realized through Velocity (or Acceleration) and the
//    accelerations from udot (Simbody's own, or the integrator's
//    interpolant of u', output.accelerations = interpolated);
//  * arisim's own kinematics (OrbitalModel::body_motions): when every body is
//    a Free (Euler angles) or Bushing child of Ground, as in the ARIS
//    scenarios, the interpolated q, u, u' map to the motion in closed form
//    and the state is not realized at all.  state() realizes it (through
//    Velocity) on first use, for callers that read Simbody directly.
#pragma once

#include <Simbody.h>

#include <vector>

namespace arisim {

class OrbitalModel;

// A body's motion in Ground: X_GB, V_GB = [w; v of the body origin],
// A_GB = [alpha; a of the body origin].
struct BodyMotion {
  SimTK::Transform X_GB;
  SimTK::SpatialVec V_GB{SimTK::Vec3(0), SimTK::Vec3(0)};
  SimTK::SpatialVec A_GB{SimTK::Vec3(0), SimTK::Vec3(0)};
  const SimTK::Rotation& R() const { return X_GB.R(); }
  const SimTK::Vec3& w() const { return V_GB[0]; }
  // a body-frame point: its location, velocity and acceleration in Ground
  SimTK::Vec3 station_location(const SimTK::Vec3& p_B) const { return X_GB * p_B; }
  SimTK::Vec3 station_velocity(const SimTK::Vec3& p_B) const { return V_GB[1] + V_GB[0] % (X_GB.R() * p_B); }
  SimTK::Vec3 station_acceleration(const SimTK::Vec3& p_B) const {
    const SimTK::Vec3 r = X_GB.R() * p_B;
    return A_GB[1] + A_GB[0] % r + V_GB[0] % (V_GB[0] % r);
  }
  // the body-frame point at a Ground location
  SimTK::Vec3 station_at_ground_point(const SimTK::Vec3& p_G) const { return ~X_GB * p_G; }
};

// From a state realized through Velocity; A_GB zero (set it when known).
inline BodyMotion motion_of(const SimTK::MobilizedBody& mb, const SimTK::State& s) {
  BodyMotion m;
  m.X_GB = mb.getBodyTransform(s);
  m.V_GB = mb.getBodyVelocity(s);
  return m;
}
// ... through Acceleration: Simbody's own acceleration too.
inline BodyMotion motion_with_acceleration_of(const SimTK::MobilizedBody& mb, const SimTK::State& s) {
  BodyMotion m = motion_of(mb, s);
  m.A_GB = mb.getBodyAcceleration(s);
  return m;
}

// Spatial accelerations from a known udot (the state realized through
// Velocity): A = J udot + the velocity-product terms.
inline void body_accelerations(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s,
                               const SimTK::Vector& udot, SimTK::Vector_<SimTK::SpatialVec>& A_GB) {
  matter.calcBodyAccelerationFromUDot(s, udot, A_GB);
}

// Every mobilized body's motion (per MobilizedBodyIndex) from a state realized
// through Velocity, the accelerations from udot; without udot, Simbody's own
// (the state realized through Acceleration).
void simbody_motions(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& s, const SimTK::Vector* udot,
                     std::vector<BodyMotion>& out);

// Valid only while the callback that receives it runs: it refers to the
// simulator's working state and motion, which the next sample overwrites.
class Sample {
 public:
  // `motion` per MobilizedBodyIndex (Ground first).  `s` holds the sample's
  // time and y; `realized`: s is realized through Velocity at least.
  Sample(const OrbitalModel& m, SimTK::State& s, const std::vector<BodyMotion>& motion, bool realized)
      : m_(&m), s_(&s), motion_(&motion), realized_(realized) {}
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  double time() const { return s_->getTime(); }
  const BodyMotion& motion(const SimTK::MobilizedBody& mb) const { return (*motion_)[mb.getMobilizedBodyIndex()]; }
  // The state realized through Velocity (realizes it on first use).
  const SimTK::State& state() const;
  // The state's time, q, u and z without any realization (auxiliary states).
  const SimTK::State& raw_state() const { return *s_; }

 private:
  const OrbitalModel* m_;
  SimTK::State* s_;
  const std::vector<BodyMotion>* motion_;
  mutable bool realized_;
};

// A state realized through Acceleration, seen as a Sample (Simbody's own
// motion and accelerations).  Refers to s, which must outlive it.
class RealizedSample {
 public:
  RealizedSample(const OrbitalModel& m, const SimTK::State& s);
  RealizedSample(const RealizedSample&) = delete;
  RealizedSample& operator=(const RealizedSample&) = delete;
  const Sample& sample() const { return sample_; }
  operator const Sample&() const { return sample_; }

 private:
  std::vector<BodyMotion> motion_;
  Sample sample_;
};

}  // namespace arisim
