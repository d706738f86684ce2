// A self-contained complex FFT of any length (iterative radix-2 for powers of
// two, Bluestein's chirp-z for the rest), so the analysis module needs no FFT
// library.  Forward transform, no scaling: X_k = sum_n x_n exp(-2 pi i k n / N).
#pragma once

#include <complex>
#include <vector>

namespace arisim::analysis {

class FftPlan {
 public:
  explicit FftPlan(int n);  // n >= 1; precomputes twiddles / the Bluestein chirp
  int size() const { return n_; }
  // In place: `data` must have size() elements.
  void forward(std::vector<std::complex<double>>& data) const;

 private:
  int n_;
  int m_;  // radix-2 length used (n_ itself, or the Bluestein convolution length)
  bool bluestein_;
  std::vector<std::complex<double>> twiddle_;  // exp(-2 pi i k / m), k < m/2
  std::vector<std::complex<double>> chirp_;    // exp(-i pi k^2 / n), k < n
  std::vector<std::complex<double>> chirp_fft_;  // FFT_m of the conjugate chirp, padded
  void radix2(std::vector<std::complex<double>>& a, bool inverse) const;
};

// Convenience: forward FFT of a sequence of any length.
std::vector<std::complex<double>> fft(std::vector<std::complex<double>> x);

}  // namespace arisim::analysis
