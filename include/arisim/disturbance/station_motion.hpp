// Station interface motion: the prescribed rigid motion of the station about
// its equilibrium pose, from the scenario's sines, PSD noise and measured
// acceleration history.  Translation is of the station CM in station axes;
// rotation is the small rotation vector of the station body in station axes.
//
// Each source is an acceleration a(t); position and velocity are its exact
// integrals:
//   sine  a = A sin(2 pi f t + phi)  ->  v = -A/w cos(.),  x = -A/w^2 sin(.)
//         (the periodic solution: no drift; the station starts with v(0) = -A/w cos(phi)).
//         With a start or ramp (disturbance/envelope.hpp) the position is
//         E(t) x_p(t), x_p the periodic one, and v, a its exact derivatives:
//         v = E' x_p + E v_p,  a = E'' x_p + 2 E' v_p + E a_p; the station rests
//         until start and moves as the periodic solution after the ramp.
//         The sines are summed per (translation or rotation, station axis,
//         envelope): each such group is one SineSum (disturbance/sine_sum.hpp),
//         line by line below SineSum::kTableFrom lines and from a table in O(1)
//         from there on; the group's envelope multiplies its sum.
//   PSD   sum of N sines at f_k spread over [f_min, f_max] with amplitude
//         sqrt(2 S(f_k) df_k) and phases drawn from std::mt19937(seed),
//         evaluated in O(1) from a table (disturbance/psd_record.hpp)
//   CSV   acceleration linear between samples (zero before the first and held
//         after the last), integrated exactly from rest at t = 0.  The cell
//         holding t comes, for a uniformly sampled record, from index
//         arithmetic (O(1) for any t); otherwise the search starts from the
//         last cell (O(1) for an integrator's nearby times).  Either way a
//         short walk confirms t_i <= t < t_{i+1}, so the cell, and the value,
//         do not depend on how it was found.
#pragma once

#include <vector>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/disturbance/psd_record.hpp"
#include "arisim/disturbance/sine_sum.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

struct Kinematics3 {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), a = Vec3::Zero();
};

// One evaluation sums the sine groups (each from its table from
// SineSum::kTableFrom lines on) and reads each PSD record's table, and
// Simbody asks for the motion several times per state (q, q', q''): the last
// time's result is kept (and the CSV's last cell and the sine tables' recent
// blocks), so an object must not be shared between threads.
class StationMotion {
 public:
  explicit StationMotion(const StationMotionSpec& spec);
  Kinematics3 translation(double t) const;
  Kinematics3 rotation(double t) const;
  bool empty() const { return sines_.empty() && records_.empty() && csv_t_.empty(); }

  // The motion as one vector of known inputs (the encke integrator's, sim/
  // stepper.hpp): w = [rotation x, v, a (when a source rotates the station);
  // translation x, v, a (when one translates it)], 9 values each, station
  // axes; rad, rad/s, rad/s^2, m, m/s, m/s^2.  The kinds without a source are
  // zero at all times and have no inputs.
  int input_count() const { return (rotation_first_ >= 0 ? 9 : 0) + (translation_first_ >= 0 ? 9 : 0); }
  void inputs(double t, double* w) const;
  // A probe: dw (input_count() values, the order of inputs(); null: none) is
  // added to every value translation() and rotation() return until it is
  // cleared, so that the model's response to the motion can be differenced.
  void set_probe(const double* dw) const { probe_ = dw; }

 private:
  // The sines of one (kind, station axis, envelope), weighted by their axes' component.
  struct SineGroup {
    bool rotation;
    int component;  // 0, 1, 2: the station axis
    Envelope envelope;
    SineSum sum;
  };
  std::vector<SineGroup> sines_;
  struct Record {
    bool rotation;
    Vec3 axis;
    PsdRecord record;
  };
  std::vector<Record> records_;
  std::vector<double> csv_t_;
  std::vector<Vec3> csv_a_, csv_v_, csv_x_;
  void add_csv(const CsvSeriesSpec& csv);
  Kinematics3 csv_at(double t) const;
  size_t csv_cell(double t) const;
  double csv_step_ = 0.0;  // > 0: the samples are uniform, t_i = t_0 + i csv_step_ to within 1e-6 of a step
  mutable size_t csv_last_ = 0;
  void evaluate(double t) const;  // fills the cache at t
  mutable double cached_t_ = 0.0;
  mutable bool cached_ = false;
  mutable Kinematics3 cached_translation_, cached_rotation_;
  mutable const double* probe_ = nullptr;
  int rotation_first_ = -1, translation_first_ = -1;  // their blocks in inputs() (-1: no source)
  Kinematics3 probed(const Kinematics3& k, int first) const;
};

}  // namespace arisim
