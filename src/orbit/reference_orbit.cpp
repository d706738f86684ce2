#include "arisim/orbit/reference_orbit.hpp"

#include <cmath>

namespace arisim {
namespace {
constexpr double kTwoPi = 6.283185307179586;

double wrap_pi(double a) { return std::remainder(a, kTwoPi); }

// Eccentric anomaly from mean anomaly (Newton; converges for e < 1).
double solve_kepler(double M, double e) {
  double E = e < 0.8 ? M : M_PI;
  for (int i = 0; i < 50; ++i) {
    const double f = E - e * std::sin(E) - M;
    const double dE = -f / (1.0 - e * std::cos(E));
    E += dE;
    if (std::abs(dE) < 1e-15) break;
  }
  return E;
}
}  // namespace

ReferenceOrbit::ReferenceOrbit(const OrbitSpec& spec, const Vec3& a_ext, double duration)
    : spec_(spec), a_ext_(a_ext) {
  const double a = spec.semi_major_axis, e = spec.eccentricity, mu = spec.mu;
  n_ = std::sqrt(mu / (a * a * a));
  p_ = a * (1.0 - e * e);
  h_ = std::sqrt(mu * p_);
  // mean anomaly at t = 0 from the true anomaly
  const double f0 = spec.true_anomaly;
  const double E0 = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(f0 / 2), std::sqrt(1.0 + e) * std::cos(f0 / 2));
  M0_ = E0 - e * std::sin(E0);
  keplerian_ = a_ext.squaredNorm() == 0.0;
  if (keplerian_) return;

  const double r0 = p_ / (1.0 + e * std::cos(f0));
  starts_.push_back({r0, (mu / h_) * e * std::sin(f0), h_});
  (void)duration;  // any t >= 0 can be queried (blocks are propagated on demand)
}

// Numeric in-plane propagation of (r, r', h) with the external acceleration.
void ReferenceOrbit::step(double* y) const {
  const double mu = spec_.mu, ar = -a_ext_.z(), at = a_ext_.x();
  auto deriv = [&](const double* x, double* dx) {
    const double r = x[0], rd = x[1], h = x[2];
    dx[0] = rd;
    dx[1] = h * h / (r * r * r) - mu / (r * r) + ar;
    dx[2] = r * at;
  };
  double k1[3], k2[3], k3[3], k4[3], yt[3];
  deriv(y, k1);
  for (int i = 0; i < 3; ++i) yt[i] = y[i] + 0.5 * dt_ * k1[i];
  deriv(yt, k2);
  for (int i = 0; i < 3; ++i) yt[i] = y[i] + 0.5 * dt_ * k2[i];
  deriv(yt, k3);
  for (int i = 0; i < 3; ++i) yt[i] = y[i] + dt_ * k3[i];
  deriv(yt, k4);
  for (int i = 0; i < 3; ++i) y[i] += dt_ / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

const ReferenceOrbit::Block& ReferenceOrbit::block(long b) const {
  ++uses_;
  for (auto& c : cache_)
    if (c.index == b) {
      c.last_use = uses_;
      return c;
    }
  // The start states up to block b (each found once, in order).
  while (static_cast<long>(starts_.size()) <= b) {
    std::array<double, 3> y = starts_.back();
    for (long j = 0; j < kBlock; ++j) step(y.data());
    starts_.push_back(y);
  }
  Block* slot = &cache_[0];
  for (auto& c : cache_)
    if (c.last_use < slot->last_use) slot = &c;
  slot->index = b;
  slot->last_use = uses_;
  slot->r.resize(kBlock + 1);
  slot->rd.resize(kBlock + 1);
  slot->h.resize(kBlock + 1);
  std::array<double, 3> y = starts_[b];
  for (long j = 0; j <= kBlock; ++j) {
    slot->r[j] = y[0];
    slot->rd[j] = y[1];
    slot->h[j] = y[2];
    if (j < kBlock) step(y.data());
  }
  if (static_cast<long>(starts_.size()) == b + 1) starts_.push_back(y);  // the next block's start, found on the way
  return *slot;
}

long ReferenceOrbit::cached_samples() const {
  long n = 0;
  for (const auto& c : cache_) n += static_cast<long>(c.r.size());
  return n;
}

double ReferenceOrbit::period() const { return kTwoPi / n_; }

FrameState ReferenceOrbit::at(double t) const { return keplerian_ ? kepler(t) : numeric(t); }

FrameState ReferenceOrbit::kepler(double t) const {
  const double e = spec_.eccentricity, mu = spec_.mu;
  const double M = wrap_pi(M0_ + n_ * t);
  const double E = solve_kepler(M, e);
  const double f = 2.0 * std::atan2(std::sqrt(1.0 + e) * std::sin(E / 2), std::sqrt(1.0 - e) * std::cos(E / 2));
  const double r = p_ / (1.0 + e * std::cos(f));
  const double fd = h_ / (r * r);
  const double rd = (mu / h_) * e * std::sin(f);
  const double fdd = -2.0 * h_ * rd / (r * r * r);
  FrameState fs;
  fs.t = t; fs.r = r; fs.mu = mu;
  fs.R0 = Vec3(0, 0, -r);
  fs.omega = Vec3(0, -fd, 0);
  fs.omega_dot = Vec3(0, -fdd, 0);
  return fs;
}

FrameState ReferenceOrbit::numeric(double t) const {
  if (t < 0) t = 0;
  const double s = t / dt_;
  const long k = static_cast<long>(s);
  const Block& blk = block(k / kBlock);
  const long j = k - blk.index * kBlock;  // 0 <= j < kBlock: samples j and j + 1 are in the block
  const std::vector<double>&r_ = blk.r, &rd_ = blk.rd, &h_s_ = blk.h;
  const double u = s - k, h = dt_;
  // cubic Hermite for r (using r'), and for h (using h' = r a_t)
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  const double d00 = (6 * u * u - 6 * u) / h, d10 = 3 * u * u - 4 * u + 1;
  const double d01 = (-6 * u * u + 6 * u) / h, d11 = 3 * u * u - 2 * u;
  const double at = a_ext_.x();
  const double r = h00 * r_[j] + h10 * h * rd_[j] + h01 * r_[j + 1] + h11 * h * rd_[j + 1];
  const double rd = d00 * r_[j] + d10 * rd_[j] + d01 * r_[j + 1] + d11 * rd_[j + 1];
  const double hh = h00 * h_s_[j] + h10 * h * r_[j] * at + h01 * h_s_[j + 1] + h11 * h * r_[j + 1] * at;
  const double hd = r * at;
  const double fd = hh / (r * r);
  const double fdd = hd / (r * r) - 2.0 * hh * rd / (r * r * r);
  const double ay = a_ext_.y();
  FrameState fs;
  fs.t = t; fs.r = r; fs.mu = spec_.mu;
  fs.R0 = Vec3(0, 0, -r);
  fs.omega = Vec3(0, -fd, r * ay / hh);
  fs.omega_dot = Vec3(0, -fdd, ay * (rd / hh - r * hd / (hh * hh)));
  fs.a_ext = a_ext_;
  return fs;
}

}  // namespace arisim
