#include "arisim/integrate/dopri5.hpp"

#include <algorithm>
#include <cmath>

#include "arisim/error.hpp"

namespace arisim {
namespace {
// Dormand-Prince 5(4) tableau
constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
constexpr double a21 = 1.0 / 5;
constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                 a65 = -5103.0 / 18656;
constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784, a76 = 11.0 / 84;
constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                 e6 = 22.0 / 525, e7 = -1.0 / 40;
constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                 d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                 d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
}  // namespace

Dopri5::Dopri5(Rhs rhs, std::vector<double> atol, double rtol, double max_step)
    : rhs_(std::move(rhs)), atol_(std::move(atol)), rtol_(rtol), hmax_(max_step) {
  const size_t n = atol_.size();
  for (auto* v : {&y_, &k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &ytmp_, &ynew_, &r1_, &r2_, &r3_, &r4_, &r5_})
    v->assign(n, 0.0);
}

void Dopri5::reset(double t0, const std::vector<double>& y0) {
  t_ = t_prev_ = t0;
  y_ = y0;
  rhs_(t_, y_, k1_);
  ++evals_;
  h_ = initial_step();
  r1_ = y_;
  std::fill(r2_.begin(), r2_.end(), 0.0);
  std::fill(r3_.begin(), r3_.end(), 0.0);
  std::fill(r4_.begin(), r4_.end(), 0.0);
  std::fill(r5_.begin(), r5_.end(), 0.0);
}

double Dopri5::initial_step() {
  // Hairer's heuristic: h ~ 0.01 |y|/|f| in the weighted norm
  double d0 = 0, d1n = 0;
  const size_t n = y_.size();
  for (size_t i = 0; i < n; ++i) {
    const double sc = atol_[i] + rtol_ * std::abs(y_[i]);
    d0 += (y_[i] / sc) * (y_[i] / sc);
    d1n += (k1_[i] / sc) * (k1_[i] / sc);
  }
  d0 = std::sqrt(d0 / n);
  d1n = std::sqrt(d1n / n);
  double h = (d0 < 1e-5 || d1n < 1e-5) ? 1e-6 : 0.01 * d0 / d1n;
  return std::min(h, hmax_);
}

void Dopri5::step() {
  const size_t n = y_.size();
  for (int attempt = 0; attempt < 200; ++attempt) {
    double h = std::min(h_, hmax_);
    bool last = false;
    if (t_ + h >= t_limit_) {
      h = t_limit_ - t_;
      last = true;
    }
    if (h <= 1e-14 * std::max(1.0, std::abs(t_)))
      throw RunError("integrator step size underflow at t = " + std::to_string(t_) + " s");
    auto stage = [&](std::vector<double>& out, double tc, auto coef) {
      for (size_t i = 0; i < n; ++i) ytmp_[i] = y_[i] + h * coef(i);
      rhs_(t_ + tc * h, ytmp_, out);
      ++evals_;
    };
    stage(k2_, c2, [&](size_t i) { return a21 * k1_[i]; });
    stage(k3_, c3, [&](size_t i) { return a31 * k1_[i] + a32 * k2_[i]; });
    stage(k4_, c4, [&](size_t i) { return a41 * k1_[i] + a42 * k2_[i] + a43 * k3_[i]; });
    stage(k5_, c5, [&](size_t i) { return a51 * k1_[i] + a52 * k2_[i] + a53 * k3_[i] + a54 * k4_[i]; });
    stage(k6_, 1.0,
          [&](size_t i) { return a61 * k1_[i] + a62 * k2_[i] + a63 * k3_[i] + a64 * k4_[i] + a65 * k5_[i]; });
    for (size_t i = 0; i < n; ++i)
      ynew_[i] = y_[i] + h * (a71 * k1_[i] + a73 * k3_[i] + a74 * k4_[i] + a75 * k5_[i] + a76 * k6_[i]);
    rhs_(t_ + h, ynew_, k7_);
    ++evals_;
    double err = 0.0;
    bool finite = true;
    for (size_t i = 0; i < n; ++i) {
      const double ei = h * (e1 * k1_[i] + e3 * k3_[i] + e4 * k4_[i] + e5 * k5_[i] + e6 * k6_[i] + e7 * k7_[i]);
      const double sc = atol_[i] + rtol_ * std::max(std::abs(y_[i]), std::abs(ynew_[i]));
      err += (ei / sc) * (ei / sc);
      if (!std::isfinite(ynew_[i])) finite = false;
    }
    err = std::sqrt(err / n);
    if (!finite || !std::isfinite(err)) {
      h_ = 0.25 * h;
      ++rejected_;
      if (attempt > 30) throw RunError("non-finite state (NaN or Inf) near t = " + std::to_string(t_) + " s");
      continue;
    }
    const double fac = std::clamp(0.9 * std::pow(std::max(err, 1e-10), -0.2), 0.2, 5.0);
    if (err <= 1.0) {
      for (size_t i = 0; i < n; ++i) {
        const double dy = ynew_[i] - y_[i];
        const double bspl = h * k1_[i] - dy;
        r1_[i] = y_[i];
        r2_[i] = dy;
        r3_[i] = bspl;
        r4_[i] = dy - h * k7_[i] - bspl;
        r5_[i] = h * (d1 * k1_[i] + d3 * k3_[i] + d4 * k4_[i] + d5 * k5_[i] + d6 * k6_[i] + d7 * k7_[i]);
      }
      t_prev_ = t_;
      t_ = last ? t_limit_ : t_ + h;
      std::swap(y_, ynew_);
      std::swap(k1_, k7_);
      ++accepted_;
      // after a step clipped to the limit, keep the unclipped proposal
      h_ = last ? std::max(h_, h * fac) : h * fac;
      return;
    }
    ++rejected_;
    h_ = h * std::min(1.0, fac);
  }
  throw RunError("integrator could not meet its tolerance at t = " + std::to_string(t_) + " s (200 rejected steps)");
}

void Dopri5::interpolate(double t, std::vector<double>& y) const {
  const double h = t_ - t_prev_;
  const size_t n = y_.size();
  y.resize(n);
  if (h <= 0) {
    y = y_;
    return;
  }
  const double th = (t - t_prev_) / h, th1 = 1.0 - th;
  for (size_t i = 0; i < n; ++i) y[i] = r1_[i] + th * (r2_[i] + th1 * (r3_[i] + th * (r4_[i] + th1 * r5_[i])));
}

void Dopri5::interpolate_derivative(double t, std::vector<double>& dy) const {
  const double h = t_ - t_prev_;
  const size_t n = y_.size();
  dy.resize(n);
  if (h <= 0) {
    dy = k1_;  // no step yet: the derivative at t_ (FSAL: k1 is f(t_, y_))
    return;
  }
  // y(th) = r1 + th C,  C = r2 + (1-th) B,  B = r3 + th A,  A = r4 + (1-th) r5
  const double th = (t - t_prev_) / h, th1 = 1.0 - th;
  for (size_t i = 0; i < n; ++i) {
    const double A = r4_[i] + th1 * r5_[i], dA = -r5_[i];
    const double B = r3_[i] + th * A, dB = A + th * dA;
    const double C = r2_[i] + th1 * B, dC = -B + th1 * dB;
    dy[i] = (C + th * dC) / h;
  }
}

}  // namespace arisim
