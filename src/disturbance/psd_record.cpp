#include "arisim/disturbance/psd_record.hpp"

#include "arisim/numeric/fft.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace arisim {
namespace {
using cd = std::complex<double>;
constexpr double kTwoPi = 6.283185307179586;

double interp_psd(const RandomSpec& r, double f) {
  const auto& fx = r.psd_frequency;
  const auto& fy = r.psd_value;
  if (fx.empty()) return 0.0;
  if (f <= fx.front()) return fy.front();
  if (f >= fx.back()) return fy.back();
  const auto it = std::upper_bound(fx.begin(), fx.end(), f);
  const size_t k = static_cast<size_t>(it - fx.begin());
  const double u = (f - fx[k - 1]) / (fx[k] - fx[k - 1]);
  return fy[k - 1] + u * (fy[k] - fy[k - 1]);
}

}  // namespace

PsdRecord::PsdRecord(const RandomSpec& r) {
  std::mt19937 gen(r.seed);
  std::uniform_real_distribution<double> draw(0.0, kTwoPi);
  const int n = std::max(1, r.components);
  const double df = (r.f_max - r.f_min) / n;
  for (int k = 0; k < n; ++k) {
    const double f = r.f_min + (k + 0.5) * df;
    amplitude_.push_back(std::sqrt(2.0 * interp_psd(r, f) * df));
    omega_.push_back(kTwoPi * f);
    phase_.push_back(draw(gen));
  }
  if (!(df > 0.0)) return;  // a degenerate band: direct_sum only (the loader refuses it)

  const int shift = 0;  // K: the carrier at the lowest line (see the header)
  const double dw = kTwoPi * df;
  omega_c_ = kTwoPi * (r.f_min + 0.5 * df) + shift * dw;
  period_ = 1.0 / df;
  const int highest = std::max(shift, n - 1 - shift);  // |k - K| <= highest
  m_ = 8;
  while (m_ < kPointsPerCycle * std::max(1, highest) || m_ <= n) m_ *= 2;
  h_ = period_ / m_;

  // Taylor coefficients about each cell centre tau_g = (g + 1/2) h:
  // c_d = h^d Q^(d)(tau_g) / d!, one inverse FFT per order d.
  table_.assign(static_cast<size_t>(kTerms) * m_, cd(0.0, 0.0));
  const numeric::FftPlan backward(m_, numeric::FftSign::Backward);
  std::vector<cd> buf(static_cast<size_t>(m_));
  double factorial = 1.0;
  for (int d = 0; d < kTerms; ++d) {
    if (d > 0) factorial *= d;
    std::fill(buf.begin(), buf.end(), cd(0.0, 0.0));
    for (int k = 0; k < n; ++k) {
      const int j = k - shift;
      const double wh = j * dw * h_;  // the line's phase advance over one cell
      const cd coeff = std::polar(-amplitude_[k] / (omega_[k] * omega_[k]), phase_[k] + 0.5 * wh);
      buf[static_cast<size_t>((j % m_ + m_) % m_)] = coeff * std::pow(cd(0.0, wh), d) / factorial;
    }
    backward.execute(buf);
    for (int g = 0; g < m_; ++g) table_[static_cast<size_t>(kTerms * g + d)] = buf[static_cast<size_t>(g)];
  }
}

ScalarKinematics PsdRecord::at(double t) const {
  if (m_ == 0) return direct_sum(t);
  double tau = std::fmod(t, period_);
  if (tau < 0.0) tau += period_;
  const double u = tau / h_;
  int g = static_cast<int>(u);
  if (g >= m_) g = m_ - 1;
  const double s = u - g - 0.5;  // in [-1/2, 1/2)
  const TaylorValue<cd> q = taylor_cell(&table_[static_cast<size_t>(kTerms * g)], kTerms, s);
  const cd q0 = q.p, q1 = q.p1 / h_, q2 = q.p2 / (h_ * h_);
  const cd e = std::polar(1.0, omega_c_ * t);
  const cd iw(0.0, omega_c_);
  ScalarKinematics out;
  out.x = (e * q0).imag();
  out.v = (e * (iw * q0 + q1)).imag();
  out.a = (e * (iw * iw * q0 + 2.0 * iw * q1 + q2)).imag();
  return out;
}

ScalarKinematics PsdRecord::direct_sum(double t) const {
  ScalarKinematics out;
  for (size_t k = 0; k < amplitude_.size(); ++k) {
    const double arg = omega_[k] * t + phase_[k], w = omega_[k];
    out.a += amplitude_[k] * std::sin(arg);
    out.v -= amplitude_[k] / w * std::cos(arg);
    out.x -= amplitude_[k] / (w * w) * std::sin(arg);
  }
  return out;
}

}  // namespace arisim
