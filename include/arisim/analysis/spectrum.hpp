// Spectral analysis of acceleration records (docs/analysis.md):
//   - Welch power spectral density (Hann window, one-sided, density scaling:
//     the integral of the PSD over frequency equals the variance of the
//     mean-removed signal);
//   - 1/3-octave band RMS on the PIMS band scheme (centres 10^(n/10) Hz, edges
//     centre * 10^(+-1/20)), by integrating the PSD over each band;
//   - vibratory requirement curves ("iss": ISS Microgravity Control Plan as PIMS
//     tabulates it; "thesis": the thesis's Fig. 2 curve);
//   - quasi-steady (mean) level.
// Everything here works in whatever unit the input has (the file-level
// analysis in analyze.hpp converts m/s^2 to micro-g and g^2/Hz).
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace arisim::analysis {

// ---------------------------------------------------------------- Welch PSD
struct WelchOptions {
  int segment_samples = 0;  // samples per segment; <= 0 or > N: the whole record
  double overlap = 0.5;     // fraction of a segment shared with the next, [0, 1)
};

struct Psd {
  Eigen::VectorXd frequency;  // nf = L/2 + 1 bins, k * fs / L [Hz]
  Eigen::MatrixXd density;    // nf x columns, one-sided, [unit^2 / Hz]
  double fs = 0;              // sample rate [Hz]
  double df = 0;              // bin spacing fs / L [Hz]
  int segment_samples = 0;    // L
  int step = 0;               // samples between segment starts
  int segments = 0;           // K segments averaged (trailing samples that do not fill one are unused)
  double overlap = 0;         // as used: 1 - step / L
  double segment_seconds() const { return segment_samples / fs; }
  double nyquist() const { return 0.5 * fs; }
};

// Periodic Hann window w_i = 0.5 - 0.5 cos(2 pi i / L), i < L (as scipy.signal.welch).
Eigen::VectorXd hann_window(int L);

// Welch PSD of each column of `x` (rows are samples at rate fs).  Each segment has
// its own mean removed, is multiplied by the Hann window and transformed; the
// estimate is P_k = c_k * mean_seg |X_k|^2 / (fs * sum w^2), with c_k = 2 except
// at k = 0 and (L even) k = L/2, so that sum_k P_k * df = mean_seg sum (w x)^2 / sum w^2,
// the window-weighted variance.  Throws std::invalid_argument on fs <= 0,
// overlap outside [0, 1), or fewer than 8 samples per segment.
Psd welch_psd(const Eigen::MatrixXd& x, double fs, const WelchOptions& opt = {});

// Spectrogram (PSD over time): the one-sided periodogram of every Welch
// segment of welch_psd (same segments, window, mean removal and scaling), not
// averaged, summed over the columns (axes).  Row s is the segment starting at
// sample s * step; the mean of the rows is the column sum of welch_psd's density.
struct Spectrogram {
  Eigen::VectorXd frequency;  // nf bins, k * fs / L [Hz]
  Eigen::VectorXd start_s;    // K: segment start, seconds after the first sample
  Eigen::MatrixXd density;    // K x nf, [unit^2 / Hz], sum over columns
  double fs = 0, df = 0;
  int segment_samples = 0, step = 0;
  double segment_seconds() const { return segment_samples / fs; }
};
Spectrogram welch_spectrogram(const Eigen::MatrixXd& x, double fs, const WelchOptions& opt = {});

// Cumulative RMS over frequency: nf x (columns + 1).  Entry (k, c) is
// sqrt(sum_{j <= k} P_j(c) df), the RMS of column c's content from 0 Hz up to
// the upper edge f_k + df/2 of bin k; the last column is the vector magnitude
// (the columns' mean squares summed).  The last row is the total RMS (Parseval:
// the square root of the window-weighted variance, see welch_psd).
Eigen::MatrixXd cumulative_rms(const Psd& p);

// Integral of column `col` of the PSD over [lo, hi] Hz.  The PSD is taken as
// constant over each bin k, which covers [(k - 1/2) df, (k + 1/2) df]; a bin
// partly inside the band contributes in proportion to the overlap (linear
// apportionment).  Returns unit^2.
double integrate_psd(const Psd& p, int col, double lo, double hi);

// ------------------------------------------------------- 1/3-octave bands (PIMS)
struct Band {
  int index = 0;      // n
  double center = 0;  // 10^(n/10) Hz
  double lower = 0;   // center * 10^(-1/20)
  double upper = 0;   // center * 10^(+1/20)
};
Band pims_band(int n);
// The 45 bands of the vibratory requirement, n = -20 (0.01 Hz) .. 24 (251 Hz;
// upper edge 282 Hz): the frequency span 0.01-300 Hz of the thesis's Sec. 2.2.
constexpr int kFirstRequirementBand = -20;
constexpr int kLastRequirementBand = 24;
std::vector<Band> requirement_bands();

// Resolution rule: a band is reported when its lower edge is at least
// `min_bins` bins above DC (lower >= min_bins * df, df = 1 / segment duration;
// default 1) and its upper edge is at most the Nyquist frequency (upper <= fs/2).
// A band is 0.23 * centre wide, i.e. 0.26 * lower / df bins: with the default a
// band may be narrower than the Hann main lobe (4 bins), and a tone in it is
// partly counted in its neighbours (docs/analysis.md "Resolution").
bool band_resolved(const Band& b, double df, double nyquist, double min_bins = 1.0);
// Lower edge (in bins) at which a band is `bins` bins wide: lower * (10^0.1 - 1) = bins * df.
inline double lower_edge_bins_for_width(double bins) { return bins / 0.2589254117941673; }

struct BandRms {
  std::vector<Band> bands;     // resolved bands only, ascending
  Eigen::MatrixXd axes;        // bands x columns: sqrt(integral of the column's PSD over the band)
  Eigen::VectorXd magnitude;   // sqrt(sum over columns of the band mean squares)
};
// Band RMS of every band in `candidates` (default: requirement_bands()) that
// band_resolved(b, p.df, p.nyquist(), min_bins) accepts.
BandRms third_octave_band_rms(const Psd& p, const std::vector<Band>& candidates, double min_bins = 1.0);
BandRms third_octave_band_rms(const Psd& p, double min_bins = 1.0);

// ----------------------------------------------------------- requirement curves
// Limit on the 1/3-octave band RMS [micro-g] at frequency f [Hz] (evaluated at
// band centres).  "iss": 1.8 for f <= 0.1, 18 * f for 0.1 < f <= 100, 1800 for
// 100 < f <= 300.  "thesis" (Fig. 2): 1 for f <= 0.1, 10 * f for 0.1 < f <= 100,
// 1000 for 100 < f <= 300.  NaN for f <= 0 or f > 300 Hz (not defined there).
// Throws std::invalid_argument for another name.
double requirement_ug(const std::string& curve, double f_hz);
const std::vector<std::string>& requirement_names();  // {"iss", "thesis"}

// ------------------------------------------------------------------ quasi-steady
// Mean of each column, computed as x_0 + mean(x - x_0) so that a constant
// column gives its value exactly.
Eigen::VectorXd column_means(const Eigen::MatrixXd& x);

}  // namespace arisim::analysis
