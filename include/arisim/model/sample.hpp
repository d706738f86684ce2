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

#include "arisim/elements/body_motion.hpp"

namespace arisim {

class OrbitalModel;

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
  // `ydot`: Y' at the sample (the integrator's interpolant), or null: then
  // the state's own when it is realized through Acceleration.
  Sample(const OrbitalModel& m, SimTK::State& s, const std::vector<BodyMotion>& motion, bool realized,
         const double* ydot = nullptr)
      : m_(&m), s_(&s), motion_(&motion), realized_(realized), ydot_(ydot) {}
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;
  double time() const { return s_->getTime(); }
  const BodyMotion& motion(const SimTK::MobilizedBody& mb) const { return (*motion_)[mb.getMobilizedBodyIndex()]; }
  // The state realized through Velocity (realizes it on first use).
  const SimTK::State& state() const;
  // The state's time, q, u and z without any realization (auxiliary states).
  const SimTK::State& raw_state() const { return *s_; }
  // Y' at the sample (the flexible station's modal accelerations), or null
  // when neither the integrator nor the state has it.
  const double* ydot() const {
    if (ydot_) return ydot_;
    if (s_->getSystemStage() >= SimTK::Stage::Acceleration && s_->getNY() > 0) return &s_->getYDot()[0];
    return nullptr;
  }

 private:
  const OrbitalModel* m_;
  SimTK::State* s_;
  const std::vector<BodyMotion>* motion_;
  mutable bool realized_;
  const double* ydot_ = nullptr;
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
