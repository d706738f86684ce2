// A sum of N sines at any frequencies, evaluated in O(1) per call.
//
// The signal is an acceleration and its periodic integrals,
//   a(t) = sum_k w_k A_k sin(omega_k t + phi_k),
//   v(t) = -sum_k w_k A_k / omega_k cos(omega_k t + phi_k),
//   x(t) = -sum_k w_k A_k / omega_k^2 sin(omega_k t + phi_k),
// w_k a weight (an axis component) and A_k the line's amplitude.  direct_sum
// computes exactly that, line by line, in O(N).
//
// From kTableFrom lines on, at() reads a table instead.  Time is cut into
// cells of width h = 1 / f_max (one period of the highest line), and each cell
// holds the kTerms Taylor coefficients of x about its centre tau,
//   c_d = h^d x^(d)(tau) / d! = sum_k b_k (omega_k h)^d / d! * {sin, cos, -sin, -cos}[d mod 4](theta_k),
//   b_k = -w_k A_k / omega_k^2,  theta_k = omega_k tau + phi_k,
// each order computed from the lines directly (one matrix product per block of
// cells: disturbance/psd_record.hpp says why derivatives must not come from
// differencing values).  x, v and a are that polynomial and its first two
// derivatives (disturbance/taylor_cell.hpp), so inside a cell v = dx/dt and
// a = dv/dt exactly; at a cell boundary the neighbours agree to the truncation,
// (pi)^(kTerms-2) / (kTerms-2)! of a line's acceleration (2e-14 for 28 terms).
//
// The cells are grouped in blocks of kCellsPerBlock, block b covering
// [b L, (b+1) L), L = kCellsPerBlock h, from t = 0 (any t, negative too).  A
// block is computed when first asked for: its first cell's phases theta_k
// directly from omega_k tau + phi_k (the direct sum's own expression, so the
// table has no phase drift over any run length), the next cells' by rotating
// the phasors by omega_k h (rounding grows over one block only: 64 rotations).
// Only kCachedBlocks blocks are kept (the least recently used one is replaced),
// so memory does not grow with the run's length, and a block recomputed after
// its eviction is the same bit for bit: a value depends on t alone, not on the
// order of the calls.  The cache is mutable: an object must not be shared
// between threads (each copy has its own).
//
// Cost: a call is one Horner evaluation of kTerms terms; a block costs about
// 2 kTerms N kCellsPerBlock flops, i.e. 2 kTerms N f_max flops per simulated
// second, against 2 sin/cos per line per call for the direct sum.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <vector>

#include "arisim/disturbance/taylor_cell.hpp"

namespace arisim {

class SineSum {
 public:
  struct Line {
    double weight;     // w_k (e.g. the line's axis component) [-]
    double amplitude;  // A_k, the acceleration amplitude [unit/s^2]
    double omega;      // [rad/s], > 0
    double phase;      // [rad]
  };
  static constexpr int kTerms = 28;           // Taylor terms per cell (degree 27)
  static constexpr int kCellsPerBlock = 64;
  static constexpr int kCachedBlocks = 4;
  // Lines from which at() uses the table (benchmarks/bench_kernels.cpp,
  // BM_SineSum*: the measured crossover, docs/performance.md).
  static const std::size_t kTableFrom;

  enum class Mode { Automatic, Table, Direct };
  explicit SineSum(std::vector<Line> lines, Mode mode = Mode::Automatic);

  // x, v, a at t [s]: the table from kTableFrom lines on (Mode::Automatic), else the direct sum.
  ScalarKinematics at(double t) const;
  // The sum line by line, O(N): the reference of the tests.
  ScalarKinematics direct_sum(double t) const;

  std::size_t lines() const { return lines_.size(); }
  bool tabulated() const { return h_ > 0.0; }
  double cell_width() const { return h_; }       // h [s] (0: not tabulated)
  int blocks_computed() const { return computed_; }  // blocks computed so far (evictions recompute)

 private:
  std::vector<Line> lines_;
  // The table (h_ > 0): the even- and odd-order coefficient weights per line,
  // even_(i, k) = (-1)^i b_k (omega_k h)^(2i) / (2i)!, odd_(i, k) likewise at
  // order 2i + 1, and the per-cell phasor rotation of each line.
  double h_ = 0.0;
  Eigen::MatrixXd even_, odd_;
  std::vector<double> rot_cos_, rot_sin_;
  struct Block {
    long long index = 0;
    bool filled = false;
    unsigned long long used = 0;  // last use, for the replacement
    std::vector<double> coef;     // [cell][order]: kCellsPerBlock * kTerms
  };
  mutable std::array<Block, kCachedBlocks> cache_;
  mutable unsigned long long clock_ = 0;
  mutable int last_ = 0;  // the block the last call used
  mutable int computed_ = 0;
  const Block& block(long long b) const;
  void fill(Block& blk, long long b) const;
};

}  // namespace arisim
