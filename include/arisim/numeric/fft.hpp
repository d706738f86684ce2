// Complex FFT of any length, on FFTW3 (Debian's libfftw3-dev), unscaled:
//   forward   X_k = sum_n x_n exp(-2 pi i k n / N)
//   backward  x_n = sum_k X_k exp(+2 pi i k n / N)  (no 1/N)
//
// A plan is made once per length (FFTW_ESTIMATE: no timing runs, so the same
// input gives the same output on every run) and executed on any array of that
// length (FFTW's new-array execute, unaligned), so one plan serves every
// segment of a Welch PSD and may be shared by threads.  FFTW's planner is not
// thread-safe: plan creation and destruction take one process-wide lock.
#pragma once

#include <complex>
#include <memory>
#include <vector>

namespace arisim::numeric {

enum class FftSign { Forward, Backward };

class FftPlan {
 public:
  explicit FftPlan(int n, FftSign sign = FftSign::Forward);  // n >= 1
  int size() const { return n_; }
  // In place: `data` must have size() elements.
  void execute(std::vector<std::complex<double>>& data) const;

 private:
  int n_;
  std::shared_ptr<void> plan_;  // fftw_plan, destroyed under the planner lock
};

// Convenience: forward FFT of a sequence of any length.
std::vector<std::complex<double>> fft(std::vector<std::complex<double>> x);

}  // namespace arisim::numeric
