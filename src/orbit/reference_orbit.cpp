#include "arisim/orbit/reference_orbit.hpp"

#include <cmath>
#include <stdexcept>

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

  // Numeric in-plane propagation of (r, r', h) with the external acceleration.
  const double ar = -a_ext.z(), at = a_ext.x();
  auto deriv = [&](const double* y, double* dy) {
    const double r = y[0], rd = y[1], h = y[2];
    dy[0] = rd;
    dy[1] = h * h / (r * r * r) - mu / (r * r) + ar;
    dy[2] = r * at;
  };
  const double r0 = p_ / (1.0 + e * std::cos(f0));
  double y[3] = {r0, (mu / h_) * e * std::sin(f0), h_};
  const long n = static_cast<long>(std::ceil((duration + 10.0) / dt_)) + 2;
  r_.reserve(n); rd_.reserve(n); h_s_.reserve(n);
  for (long k = 0; k < n; ++k) {
    r_.push_back(y[0]); rd_.push_back(y[1]); h_s_.push_back(y[2]);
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
  long k = static_cast<long>(s);
  if (k >= static_cast<long>(r_.size()) - 1) {
    throw std::runtime_error("reference orbit queried at t = " + std::to_string(t) +
                             " s, beyond the propagated span");
  }
  const double u = s - k, h = dt_;
  // cubic Hermite for r (using r'), and for h (using h' = r a_t)
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
  const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
  const double d00 = (6 * u * u - 6 * u) / h, d10 = 3 * u * u - 4 * u + 1;
  const double d01 = (-6 * u * u + 6 * u) / h, d11 = 3 * u * u - 2 * u;
  const double at = a_ext_.x();
  const double r = h00 * r_[k] + h10 * h * rd_[k] + h01 * r_[k + 1] + h11 * h * rd_[k + 1];
  const double rd = d00 * r_[k] + d10 * rd_[k] + d01 * r_[k + 1] + d11 * rd_[k + 1];
  const double hh = h00 * h_s_[k] + h10 * h * r_[k] * at + h01 * h_s_[k + 1] + h11 * h * r_[k + 1] * at;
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
