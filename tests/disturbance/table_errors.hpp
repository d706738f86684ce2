// The largest differences of a tabulated input (PSD record, sum of sines) from
// its direct sum, in position, velocity and acceleration, beside the direct
// sum's own largest values (for relative errors).
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "arisim/disturbance/taylor_cell.hpp"

namespace arisim {

struct TableErrors {
  double x = 0, v = 0, a = 0;     // largest |table - direct|
  double x0 = 0, v0 = 0, a0 = 0;  // largest |direct|
  void add(const ScalarKinematics& direct, const ScalarKinematics& table) {
    x = std::max(x, std::abs(table.x - direct.x));
    v = std::max(v, std::abs(table.v - direct.v));
    a = std::max(a, std::abs(table.a - direct.a));
    x0 = std::max(x0, std::abs(direct.x));
    v0 = std::max(v0, std::abs(direct.v));
    a0 = std::max(a0, std::abs(direct.a));
  }
  double worst() const { return std::max({x / x0, v / v0, a / a0}); }
};

// How far v and a are from the derivatives of x and v: the largest
// |central difference (step h) - derivative| over the times, relative to the
// largest |v| and |a| there.
struct DerivativeErrors {
  double v = 0, a = 0;
};

template <class Signal>
DerivativeErrors derivative_errors(const Signal& s, std::initializer_list<double> times, double h) {
  double worst_v = 0, worst_a = 0, v0 = 0, a0 = 0;
  for (double t : times) {
    const ScalarKinematics m = s.at(t - h), c = s.at(t), q = s.at(t + h);
    worst_v = std::max(worst_v, std::abs((q.x - m.x) / (2 * h) - c.v));
    worst_a = std::max(worst_a, std::abs((q.v - m.v) / (2 * h) - c.a));
    v0 = std::max(v0, std::abs(c.v));
    a0 = std::max(a0, std::abs(c.a));
  }
  return {worst_v / v0, worst_a / a0};
}

}  // namespace arisim
