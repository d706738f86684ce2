// The largest differences of a tabulated input (PSD record, sum of sines) from
// its direct sum, in position, velocity and acceleration, beside the direct
// sum's own largest values (for relative errors).
#pragma once

#include <algorithm>
#include <cmath>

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

}  // namespace arisim
