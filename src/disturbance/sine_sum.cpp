#include "arisim/disturbance/sine_sum.hpp"

#include <algorithm>
#include <cmath>

namespace arisim {
namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr int kEven = (SineSum::kTerms + 1) / 2, kOdd = SineSum::kTerms / 2;
constexpr long kChunk = 256;  // lines per matrix product (bounds the phasor scratch)

long long floor_div(long long n, long long d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
}  // namespace

const std::size_t SineSum::kTableFrom = 8;

SineSum::SineSum(std::vector<Line> lines, Mode mode) : lines_(std::move(lines)) {
  const bool table = !lines_.empty() && (mode == Mode::Table || (mode == Mode::Automatic && lines_.size() >= kTableFrom));
  if (!table) return;
  double omega_max = 0.0;
  for (const Line& l : lines_) omega_max = std::max(omega_max, l.omega);
  if (!(omega_max > 0.0) || !std::isfinite(omega_max)) return;  // the direct sum then shows what is wrong
  h_ = kTwoPi / omega_max;
  const long n = static_cast<long>(lines_.size());
  even_.resize(kEven, n);
  odd_.resize(kOdd, n);
  rot_cos_.resize(n);
  rot_sin_.resize(n);
  for (long k = 0; k < n; ++k) {
    const Line& l = lines_[k];
    const double b = -l.weight * l.amplitude / (l.omega * l.omega), wh = l.omega * h_;
    double r = b;  // b (omega h)^d / d!
    for (int d = 0; d < kTerms; ++d) {
      if (d > 0) r *= wh / d;
      const double sign = (d / 2) % 2 == 0 ? 1.0 : -1.0;
      if (d % 2 == 0)
        even_(d / 2, k) = sign * r;
      else
        odd_(d / 2, k) = sign * r;
    }
    rot_cos_[k] = std::cos(wh);
    rot_sin_[k] = std::sin(wh);
  }
}

ScalarKinematics SineSum::direct_sum(double t) const {
  ScalarKinematics out;
  for (const Line& l : lines_) {
    const double arg = l.omega * t + l.phase;
    const double a = l.amplitude * std::sin(arg), v = -l.amplitude / l.omega * std::cos(arg),
                 x = -l.amplitude / (l.omega * l.omega) * std::sin(arg);
    out.a += l.weight * a;
    out.v += l.weight * v;
    out.x += l.weight * x;
  }
  return out;
}

void SineSum::fill(Block& blk, long long b) const {
  const long n = static_cast<long>(lines_.size());
  Eigen::MatrixXd even = Eigen::MatrixXd::Zero(kEven, kCellsPerBlock), odd = Eigen::MatrixXd::Zero(kOdd, kCellsPerBlock);
  Eigen::MatrixXd sn(kChunk, kCellsPerBlock), cs(kChunk, kCellsPerBlock);
  const double tau0 = (static_cast<double>(b) * kCellsPerBlock + 0.5) * h_;  // the first cell's centre
  for (long k0 = 0; k0 < n; k0 += kChunk) {
    const long m = std::min(kChunk, n - k0);
    for (long j = 0; j < m; ++j) {
      const Line& l = lines_[k0 + j];
      const double arg = l.omega * tau0 + l.phase;
      sn(j, 0) = std::sin(arg);
      cs(j, 0) = std::cos(arg);
    }
    // cell by cell, every line at once (contiguous columns: the loop vectorises)
    const double* rc = &rot_cos_[k0];
    const double* rs = &rot_sin_[k0];
    for (int g = 1; g < kCellsPerBlock; ++g) {
      const double* s0 = &sn(0, g - 1);
      const double* c0 = &cs(0, g - 1);
      double* s1 = &sn(0, g);
      double* c1 = &cs(0, g);
      for (long j = 0; j < m; ++j) {
        s1[j] = s0[j] * rc[j] + c0[j] * rs[j];
        c1[j] = c0[j] * rc[j] - s0[j] * rs[j];
      }
    }
    even.noalias() += even_.middleCols(k0, m) * sn.topRows(m);
    odd.noalias() += odd_.middleCols(k0, m) * cs.topRows(m);
  }
  blk.coef.resize(static_cast<size_t>(kCellsPerBlock) * kTerms);
  for (int g = 0; g < kCellsPerBlock; ++g)
    for (int d = 0; d < kTerms; ++d)
      blk.coef[static_cast<size_t>(g) * kTerms + d] = d % 2 == 0 ? even(d / 2, g) : odd(d / 2, g);
  blk.index = b;
  blk.filled = true;
  ++computed_;
}

const SineSum::Block& SineSum::block(long long b) const {
  ++clock_;
  if (Block& c = cache_[last_]; c.filled && c.index == b) {
    c.used = clock_;
    return c;
  }
  int slot = 0;
  for (int i = 0; i < kCachedBlocks; ++i) {
    Block& c = cache_[i];
    if (c.filled && c.index == b) {
      last_ = i;
      c.used = clock_;
      return c;
    }
    if (!c.filled || (cache_[slot].filled && c.used < cache_[slot].used)) slot = i;
  }
  fill(cache_[slot], b);
  cache_[slot].used = clock_;
  last_ = slot;
  return cache_[slot];
}

ScalarKinematics SineSum::at(double t) const {
  if (!tabulated()) return direct_sum(t);
  const double u = t / h_;
  const double cell = std::floor(u);
  const double s = u - cell - 0.5;  // in [-1/2, 1/2)
  const long long n = static_cast<long long>(cell);
  const long long b = floor_div(n, kCellsPerBlock);
  const Block& blk = block(b);
  const TaylorValue<double> p =
      taylor_cell(&blk.coef[static_cast<size_t>(n - b * kCellsPerBlock) * kTerms], kTerms, s);
  return {p.p, p.p1 / h_, p.p2 / (h_ * h_)};
}

}  // namespace arisim
