// The tabulated inputs' shared pieces (disturbance/psd_record.hpp,
// disturbance/sine_sum.hpp): a scalar signal's position, velocity and
// acceleration, and one cell of a table that holds, per cell of width h, the
// Taylor coefficients c_d = h^d y^(d)(centre) / d! of a function y.
#pragma once

namespace arisim {

struct ScalarKinematics {
  double x = 0.0, v = 0.0, a = 0.0;
};

// P(s) = sum_d c_d s^d and its first two derivatives in s (Horner), for
// s = (t - centre) / h.  Then y = P, y' = P' / h and y'' = P'' / h^2: the
// three come from one polynomial, so inside a cell y'' is exactly d(y')/dt.
template <class T>
struct TaylorValue {
  T p, p1, p2;
};

template <class T>
TaylorValue<T> taylor_cell(const T* c, int terms, double s) {
  T p = c[terms - 1], p1 = T(0.0), p2 = T(0.0);
  for (int d = terms - 2; d >= 0; --d) {
    p2 = p2 * s + 2.0 * p1;
    p1 = p1 * s + p;
    p = p * s + c[d];
  }
  return {p, p1, p2};
}

}  // namespace arisim
