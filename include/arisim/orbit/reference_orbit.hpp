// The reference orbit: motion of the LVLH frame L (Simbody's Ground), whose
// origin is the composite centre of mass.
//
// Axes of L: z toward nadir (z = -R0/|R0|), y = -h/|h| (minus the orbit normal),
// x = y cross z (along-track for a circular orbit).  So R0_L = (0, 0, -r) and
// the frame's angular velocity is omega_L = (0, -h/r^2, r a_y / h), where a_y
// is the cross-track component of the non-gravitational acceleration of the
// origin (zero without external forces).
//
// Without external forces the orbit is Keplerian and propagated analytically
// (Kepler's equation).  With a constant external acceleration a_ext (LVLH
// components: the composite's drag divided by its mass) the in-plane polar
// equations  r'' = r f'^2 - mu/r^2 + a_r,  h' = r a_t  (a_r = -a_z, a_t = a_x)
// are integrated with RK4 at 0.25 s and interpolated with cubic Hermite
// polynomials, so drag produces no spurious drift in L.  The propagation is
// kept in blocks of kBlock steps: the state at every block start is stored
// (24 bytes per 1024 s), the samples of only a few recently used blocks
// (a fixed cache), and an evicted block is recomputed from its start state,
// bit for bit the same.  So memory does not grow with the run's duration and
// any time t >= 0 can be queried.  Not thread-safe (the cache is mutable):
// one ReferenceOrbit per model, never shared between threads.
#pragma once

#include <array>
#include <vector>

#include "arisim/scenario/scenario.hpp"

namespace arisim {

// Everything the orbital terms need about the frame at one instant (LVLH axes).
struct FrameState {
  double t = 0.0;
  double r = 0.0;                     // |R0| [m]
  Vec3 R0 = Vec3::Zero();             // Earth centre -> frame origin [m]
  Vec3 omega = Vec3::Zero();          // angular velocity of L w.r.t. inertial [rad/s]
  Vec3 omega_dot = Vec3::Zero();      // its derivative [rad/s^2]
  Vec3 a_ext = Vec3::Zero();          // non-gravitational acceleration of the origin [m/s^2]
  double mu = kMuEarth;
};

class ReferenceOrbit {
 public:
  // a_ext: constant non-gravitational acceleration of the origin, LVLH [m/s^2];
  // duration: how long the numerically propagated case must cover [s].
  ReferenceOrbit(const OrbitSpec& spec, const Vec3& a_ext, double duration);
  FrameState at(double t) const;
  double mean_motion() const { return n_; }
  double period() const;
  bool keplerian() const { return keplerian_; }

 private:
  FrameState kepler(double t) const;
  FrameState numeric(double t) const;
  OrbitSpec spec_;
  Vec3 a_ext_;
  double n_ = 0.0, h_ = 0.0, p_ = 0.0, M0_ = 0.0;
  bool keplerian_ = true;
  // numeric propagation: RK4 at dt_, in blocks of kBlock steps
 public:
  static constexpr long kBlock = 4096;  // steps per block (1024 s)
  static constexpr int kCachedBlocks = 4;
  // Samples held at present (for the memory test): at most kCachedBlocks (kBlock + 1).
  long cached_samples() const;

 private:
  struct Block {
    long index = -1;
    long last_use = 0;
    std::vector<double> r, rd, h;  // kBlock + 1 samples: t = (index kBlock + j) dt_
  };
  const Block& block(long b) const;
  void step(double* y) const;  // one RK4 step of (r, r', h)
  double dt_ = 0.25;
  mutable std::vector<std::array<double, 3>> starts_;  // state at each block start computed so far
  mutable std::array<Block, kCachedBlocks> cache_;
  mutable long uses_ = 0;
};

}  // namespace arisim
