#include "arisim/analysis/spectrum.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

#include "arisim/numeric/fft.hpp"

namespace arisim::analysis {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

Eigen::VectorXd hann_window(int L) {
  Eigen::VectorXd w(L);
  for (int i = 0; i < L; ++i) w[i] = 0.5 - 0.5 * std::cos(2.0 * kPi * i / L);
  return w;
}

namespace {

// The segmentation both the Welch average and the spectrogram use.
struct Segmentation {
  int L = 0, step = 0, K = 0;
};

Segmentation segmentation(int N, double fs, const WelchOptions& opt) {
  if (!(fs > 0) || !std::isfinite(fs)) throw std::invalid_argument("welch_psd: sample rate must be > 0");
  if (!(opt.overlap >= 0.0 && opt.overlap < 1.0))
    throw std::invalid_argument("welch_psd: overlap must be in [0, 1)");
  Segmentation g;
  g.L = opt.segment_samples;
  if (g.L <= 0 || g.L > N) g.L = N;
  if (g.L < 8) throw std::invalid_argument("welch_psd: need at least 8 samples per segment (have " +
                                           std::to_string(g.L) + ")");
  g.step = std::max(g.L - static_cast<int>(std::lround(opt.overlap * g.L)), 1);
  g.K = (N - g.L) / g.step + 1;
  return g;
}

// Adds the one-sided periodogram c_k |X_k|^2 / (fs sum w^2) of column c of the
// segment starting at `start` to out[0..nf).
class Periodogram {
 public:
  Periodogram(int L, double fs)
      : L_(L), nf_(L / 2 + 1), w_(hann_window(L)), scale_(1.0 / (fs * w_.squaredNorm())), plan_(L),
        buf_(static_cast<size_t>(L)) {}
  int bins() const { return nf_; }
  template <class Out>
  void add(const Eigen::MatrixXd& x, Eigen::Index c, int start, Out&& out) {
    // x_0 + mean(x - x_0): exact for a constant segment, and no cancellation
    // when a large quasi-steady offset carries a small vibration
    const double x0 = x(start, c);
    double acc = 0.0;
    for (int i = 0; i < L_; ++i) acc += x(start + i, c) - x0;
    const double mean = x0 + acc / L_;
    for (int i = 0; i < L_; ++i) buf_[i] = std::complex<double>((x(start + i, c) - mean) * w_[i], 0.0);
    plan_.execute(buf_);
    // one-sided: double everything but DC and (L even) Nyquist
    const int last_doubled = (L_ % 2 == 0) ? nf_ - 2 : nf_ - 1;
    for (int k = 0; k < nf_; ++k) out(k) += (k >= 1 && k <= last_doubled ? 2.0 : 1.0) * scale_ * std::norm(buf_[k]);
  }

 private:
  int L_, nf_;
  Eigen::VectorXd w_;
  double scale_;
  numeric::FftPlan plan_;
  std::vector<std::complex<double>> buf_;
};

}  // namespace

Psd welch_psd(const Eigen::MatrixXd& x, double fs, const WelchOptions& opt) {
  const Segmentation g = segmentation(static_cast<int>(x.rows()), fs, opt);
  Psd p;
  p.fs = fs;
  p.segment_samples = g.L;
  p.step = g.step;
  p.segments = g.K;
  p.overlap = 1.0 - static_cast<double>(g.step) / g.L;
  p.df = fs / g.L;
  Periodogram pg(g.L, fs);
  const int nf = pg.bins();
  p.frequency.resize(nf);
  for (int k = 0; k < nf; ++k) p.frequency[k] = k * p.df;
  p.density = Eigen::MatrixXd::Zero(nf, x.cols());
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    auto col = p.density.col(c);
    for (int s = 0; s < g.K; ++s) pg.add(x, c, s * g.step, col);
  }
  p.density /= static_cast<double>(g.K);
  return p;
}

Spectrogram welch_spectrogram(const Eigen::MatrixXd& x, double fs, const WelchOptions& opt) {
  const Segmentation g = segmentation(static_cast<int>(x.rows()), fs, opt);
  Spectrogram s;
  s.fs = fs;
  s.df = fs / g.L;
  s.segment_samples = g.L;
  s.step = g.step;
  Periodogram pg(g.L, fs);
  const int nf = pg.bins();
  s.frequency.resize(nf);
  for (int k = 0; k < nf; ++k) s.frequency[k] = k * s.df;
  s.start_s.resize(g.K);
  s.density = Eigen::MatrixXd::Zero(g.K, nf);
  for (int seg = 0; seg < g.K; ++seg) {
    s.start_s[seg] = static_cast<double>(seg) * g.step / fs;
    auto row = s.density.row(seg);
    for (Eigen::Index c = 0; c < x.cols(); ++c) pg.add(x, c, seg * g.step, row);
  }
  return s;
}

Eigen::MatrixXd cumulative_rms(const Psd& p) {
  const Eigen::Index nf = p.density.rows(), nc = p.density.cols();
  Eigen::MatrixXd out(nf, nc + 1);
  Eigen::VectorXd acc = Eigen::VectorXd::Zero(nc);
  for (Eigen::Index k = 0; k < nf; ++k) {
    acc += p.density.row(k).transpose() * p.df;
    for (Eigen::Index c = 0; c < nc; ++c) out(k, c) = std::sqrt(acc[c]);
    out(k, nc) = std::sqrt(acc.sum());
  }
  return out;
}

double integrate_psd(const Psd& p, int col, double lo, double hi) {
  if (!(hi > lo)) return 0.0;
  const int nf = static_cast<int>(p.frequency.size());
  const double df = p.df;
  int k0 = std::max(0, static_cast<int>(std::floor(lo / df - 0.5)));
  int k1 = std::min(nf - 1, static_cast<int>(std::ceil(hi / df + 0.5)));
  double sum = 0.0;
  for (int k = k0; k <= k1; ++k) {
    const double a = std::max(lo, (k - 0.5) * df), b = std::min(hi, (k + 0.5) * df);
    if (b > a) sum += p.density(k, col) * (b - a);
  }
  return sum;
}

Band pims_band(int n) {
  Band b;
  b.index = n;
  b.center = std::pow(10.0, n / 10.0);
  b.lower = b.center * std::pow(10.0, -1.0 / 20.0);
  b.upper = b.center * std::pow(10.0, 1.0 / 20.0);
  return b;
}

std::vector<Band> requirement_bands() {
  std::vector<Band> v;
  for (int n = kFirstRequirementBand; n <= kLastRequirementBand; ++n) v.push_back(pims_band(n));
  return v;
}

bool band_resolved(const Band& b, double df, double nyquist, double min_bins) {
  // tiny relative slack so that a band edge equal to df or fs/2 up to rounding counts
  constexpr double eps = 1e-12;
  return b.lower >= min_bins * df * (1.0 - eps) && b.upper <= nyquist * (1.0 + eps);
}

BandRms third_octave_band_rms(const Psd& p, const std::vector<Band>& candidates, double min_bins) {
  BandRms r;
  for (const Band& b : candidates)
    if (band_resolved(b, p.df, p.nyquist(), min_bins)) r.bands.push_back(b);
  const int nb = static_cast<int>(r.bands.size());
  const int nc = static_cast<int>(p.density.cols());
  r.axes.resize(nb, nc);
  r.magnitude.resize(nb);
  for (int i = 0; i < nb; ++i) {
    double ms = 0.0;
    for (int c = 0; c < nc; ++c) {
      const double m = integrate_psd(p, c, r.bands[i].lower, r.bands[i].upper);
      r.axes(i, c) = std::sqrt(m);
      ms += m;
    }
    r.magnitude[i] = std::sqrt(ms);
  }
  return r;
}

BandRms third_octave_band_rms(const Psd& p, double min_bins) {
  return third_octave_band_rms(p, requirement_bands(), min_bins);
}

const std::vector<std::string>& requirement_names() {
  static const std::vector<std::string> names{"iss", "thesis"};
  return names;
}

double requirement_ug(const std::string& curve, double f) {
  double floor_ug = 0, slope_ug = 0;
  if (curve == "iss") {
    floor_ug = 1.8;
    slope_ug = 18.0;
  } else if (curve == "thesis") {
    floor_ug = 1.0;
    slope_ug = 10.0;
  } else {
    throw std::invalid_argument("unknown requirement curve '" + curve + "' (use iss or thesis)");
  }
  if (!(f > 0) || f > 300.0) return std::numeric_limits<double>::quiet_NaN();
  if (f <= 0.1) return floor_ug;
  if (f <= 100.0) return slope_ug * f;
  return slope_ug * 100.0;
}

Eigen::VectorXd column_means(const Eigen::MatrixXd& x) {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(x.cols());
  if (x.rows() == 0) return m;
  for (Eigen::Index c = 0; c < x.cols(); ++c) {
    const double x0 = x(0, c);
    double s = 0.0;
    for (Eigen::Index i = 0; i < x.rows(); ++i) s += x(i, c) - x0;
    m[c] = x0 + s / static_cast<double>(x.rows());
  }
  return m;
}

}  // namespace arisim::analysis
