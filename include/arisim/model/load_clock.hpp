// The clock the time-dependent loads read (point forces, prescribed imbalance
// forces, the station's interface motion): one small object the model owns and
// hands by pointer to each element and motion that needs it.
//
//  * The load window: an integrator works on [lo, hi] between two load
//    breakpoints (OrbitalModel::load_breakpoints); a load is evaluated at
//    load_time(t), t held inside the window (the one-sided limit at its ends),
//    so that a jump at an end belongs to the interval on its far side.  Outside
//    a run the window is open (every load at its own time).
//  * Probe: offsets of the known inputs (OrbitalModel::input_channels, the
//    encke integrator's), added by each load to its own channels' values
//    while set, so that the model's response to them can be differenced.
//  * Quiet: while the equilibrium is solved (and the ARIS readings at it are
//    taken) the time-dependent loads are off and the prescribed station rests
//    at its TEA.
#pragma once

#include <algorithm>
#include <cmath>

namespace arisim {

class LoadClock {
 public:
  static constexpr double kOpen = 1e300;  // the bound of an open window [s]

  // Loads are evaluated inside [lo, hi] [s].
  void set_window(double lo, double hi) {
    lo_ = lo;
    hi_ = hi;
  }
  double window_lo() const { return lo_; }
  double window_hi() const { return hi_; }
  // The time [s] a load is evaluated at for the state time t: t moved 1e-9 (relative)
  // inside the window when it lies at or beyond an end.
  double load_time(double t) const {
    const double eps = 1e-9 * std::max(1.0, std::abs(t));
    return std::min(std::max(t, lo_ + eps), hi_ - eps);
  }

  // v (3 values) with the probe's offsets of channels first .. first + 2
  // added (first < 0: a load without channels, v as it is).
  template <class V3>
  V3 probed(int first, V3 v) const {
    if (probe_ && first >= 0)
      for (int j = 0; j < 3; ++j) v[j] += probe_[first + j];
    return v;
  }
  void set_probe(const double* dw) { probe_ = dw; }

  // True while the equilibrium is solved: time-dependent loads off, station at its TEA.
  bool quiet() const { return quiet_; }
  // Quiet for the lifetime of the guard (also when an exception leaves the scope).
  class QuietScope {
   public:
    explicit QuietScope(LoadClock& c) : c_(c) { c_.quiet_ = true; }
    ~QuietScope() { c_.quiet_ = false; }
    QuietScope(const QuietScope&) = delete;
    QuietScope& operator=(const QuietScope&) = delete;

   private:
    LoadClock& c_;
  };

 private:
  double lo_ = -kOpen, hi_ = kOpen;
  bool quiet_ = false;
  const double* probe_ = nullptr;
};

}  // namespace arisim
