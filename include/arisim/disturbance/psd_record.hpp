// A band-limited random record from a one-sided PSD, evaluated in O(1).
//
// The record is N sines at the equally spaced frequencies
//   f_k = f_min + (k + 1/2) df,   df = (f_max - f_min) / N,  k = 0..N-1,
// with amplitudes A_k = sqrt(2 S(f_k) df) (S linear between the PSD points)
// and phases phi_k drawn from std::mt19937(seed): a(t) = sum A_k sin(w_k t + phi_k).
// Position and velocity are the periodic integrals (x_k = -a_k / w_k^2).
//
// Because the frequencies are equally spaced, the record is a carrier times
// one trigonometric polynomial of period T = 1/df:
//   x(t) = Im( exp(i w_c t) Q(t) ),  Q(tau) = sum_k d_k exp(i (k - K) dw tau),
//   d_k = -A_k exp(i phi_k) / w_k^2,  w_c = w_0 + K dw,  K = 0: the carrier at
// the lowest line.  (A carrier at the band centre, K = N/2, would halve Q's
// highest frequency, but a then comes from -w_c^2 Q + 2 i w_c Q' + Q'', large
// terms that cancel for the low lines, which dominate x: measured 1.5e-8 of
// the peak acceleration on a PSD falling 40 dB over 0.01-30 Hz, 3.3e-13 with K = 0.)
// Q is tabulated once, by inverse FFTs (numeric/fft.hpp), as its Taylor
// polynomial of degree kTerms - 1 about the centre of each cell of a uniform
// grid over one period: c_d = h^d Q^(d)(tau_g) / d!.  A trigonometric
// polynomial's Taylor series converges everywhere, so no cell needs its
// neighbours: the polynomial and its derivatives are taken from their own
// coefficients, each computed from the lines directly (a Hermite interpolant
// of Q's values would differentiate them twice: x is dominated by the lowest
// lines, a by the highest, and the values' rounding divided by h^2 was
// measured at 3e-6 of the peak acceleration).  Then
//   v = Im( e^{i w_c t} (i w_c Q + Q') ),  a = Im( e^{i w_c t} (-w_c^2 Q + 2 i w_c Q' + Q'') ):
// inside a cell v is exactly dx/dt and a exactly dv/dt; at a cell boundary
// the two polynomials agree to the truncation error.  With kPointsPerCycle
// cells per period of Q's highest line the truncation is (pi/16)^kTerms / kTerms!
// (about 1e-14 of x); the test (tests/disturbance/test_psd_record.cpp)
// measures the difference from the direct sum.
#pragma once

#include <complex>
#include <vector>

#include "arisim/disturbance/taylor_cell.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

class PsdRecord {
 public:
  static constexpr int kPointsPerCycle = 16;
  static constexpr int kTerms = 10;

  explicit PsdRecord(const RandomSpec& spec);
  // The tabulated record at time t [s] (any t; the table is periodic).
  ScalarKinematics at(double t) const;
  // The same record summed sine by sine, O(N): the reference of the tests.
  ScalarKinematics direct_sum(double t) const;

  int components() const { return static_cast<int>(amplitude_.size()); }
  int grid_points() const { return m_; }
  double period() const { return period_; }  // T = 1/df [s]

 private:
  // the sines
  std::vector<double> amplitude_, omega_, phase_;
  // the table: kTerms Taylor coefficients of Q per cell of width h_
  double omega_c_ = 0.0, period_ = 0.0, h_ = 0.0;
  int m_ = 0;  // cells per period
  std::vector<std::complex<double>> table_;
};

}  // namespace arisim
