#include "arisim/numeric/fft.hpp"

#include <fftw3.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace arisim::numeric {
namespace {
using cd = std::complex<double>;
std::mutex& planner_lock() {
  static std::mutex m;
  return m;
}
fftw_complex* as_fftw(cd* p) { return reinterpret_cast<fftw_complex*>(p); }
}  // namespace

FftPlan::FftPlan(int n, FftSign sign) : n_(n) {
  if (n < 1) throw std::invalid_argument("FftPlan: length must be >= 1");
  // FFTW_ESTIMATE leaves the arrays alone, so a scratch buffer serves for planning.
  std::vector<cd> scratch(static_cast<size_t>(n));
  fftw_plan p;
  {
    std::lock_guard<std::mutex> g(planner_lock());
    p = fftw_plan_dft_1d(n, as_fftw(scratch.data()), as_fftw(scratch.data()), sign == FftSign::Forward ? FFTW_FORWARD : FFTW_BACKWARD,
                         FFTW_ESTIMATE | FFTW_UNALIGNED);
  }
  if (!p) throw std::runtime_error("FftPlan: FFTW could not plan a transform of length " + std::to_string(n));
  plan_ = std::shared_ptr<void>(p, [](void* q) {
    std::lock_guard<std::mutex> g(planner_lock());
    fftw_destroy_plan(static_cast<fftw_plan>(q));
  });
}

void FftPlan::execute(std::vector<cd>& data) const {
  if (static_cast<int>(data.size()) != n_) throw std::invalid_argument("FftPlan::execute: wrong length");
  fftw_execute_dft(static_cast<fftw_plan>(plan_.get()), as_fftw(data.data()), as_fftw(data.data()));
}

std::vector<cd> fft(std::vector<cd> x) {
  if (x.empty()) return x;
  FftPlan p(static_cast<int>(x.size()));
  p.execute(x);
  return x;
}

}  // namespace arisim::numeric
