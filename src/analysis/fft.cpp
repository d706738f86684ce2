#include "arisim/analysis/fft.hpp"

#include <cmath>
#include <stdexcept>

namespace arisim::analysis {
namespace {
using cd = std::complex<double>;
constexpr double kPi = 3.14159265358979323846;

int next_pow2(int n) {
  int m = 1;
  while (m < n) m <<= 1;
  return m;
}
bool is_pow2(int n) { return n > 0 && (n & (n - 1)) == 0; }
}  // namespace

FftPlan::FftPlan(int n) : n_(n), m_(n), bluestein_(false) {
  if (n < 1) throw std::invalid_argument("FftPlan: length must be >= 1");
  if (!is_pow2(n)) {
    bluestein_ = true;
    m_ = next_pow2(2 * n - 1);
  }
  twiddle_.resize(static_cast<size_t>(m_ / 2));
  for (int k = 0; k < m_ / 2; ++k) twiddle_[k] = std::polar(1.0, -2.0 * kPi * k / m_);
  if (bluestein_) {
    chirp_.resize(static_cast<size_t>(n));
    const long long two_n = 2LL * n;
    for (int k = 0; k < n; ++k) {
      // k^2 mod 2n keeps the angle small and exact for large k
      const long long k2 = (static_cast<long long>(k) * k) % two_n;
      chirp_[k] = std::polar(1.0, -kPi * static_cast<double>(k2) / n);
    }
    chirp_fft_.assign(static_cast<size_t>(m_), cd(0, 0));
    chirp_fft_[0] = std::conj(chirp_[0]);
    for (int k = 1; k < n; ++k) chirp_fft_[k] = chirp_fft_[m_ - k] = std::conj(chirp_[k]);
    radix2(chirp_fft_, false);
  }
}

void FftPlan::radix2(std::vector<cd>& a, bool inverse) const {
  const int m = static_cast<int>(a.size());
  // bit reversal
  for (int i = 1, j = 0; i < m; ++i) {
    int bit = m >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  for (int len = 2; len <= m; len <<= 1) {
    const int half = len / 2, stride = m / len;
    for (int i = 0; i < m; i += len)
      for (int k = 0; k < half; ++k) {
        cd w = twiddle_[static_cast<size_t>(k * stride)];
        if (inverse) w = std::conj(w);
        const cd u = a[i + k], v = a[i + k + half] * w;
        a[i + k] = u + v;
        a[i + k + half] = u - v;
      }
  }
}

void FftPlan::forward(std::vector<cd>& data) const {
  if (static_cast<int>(data.size()) != n_) throw std::invalid_argument("FftPlan::forward: wrong length");
  if (!bluestein_) {
    radix2(data, false);
    return;
  }
  std::vector<cd> a(static_cast<size_t>(m_), cd(0, 0));
  for (int k = 0; k < n_; ++k) a[k] = data[k] * chirp_[k];
  radix2(a, false);
  for (int k = 0; k < m_; ++k) a[k] *= chirp_fft_[k];
  radix2(a, true);
  const double scale = 1.0 / m_;
  for (int k = 0; k < n_; ++k) data[k] = a[k] * scale * chirp_[k];
}

std::vector<cd> fft(std::vector<cd> x) {
  if (x.empty()) return x;
  FftPlan p(static_cast<int>(x.size()));
  p.forward(x);
  return x;
}

}  // namespace arisim::analysis
