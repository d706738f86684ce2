// File-level analysis of an `arisim run` output (what `arisim analyze` does):
// reads /time and specific-force datasets [m/s^2], computes the Welch PSD,
// 1/3-octave band RMS against a requirement curve and the quasi-steady mean
// (spectrum.hpp), and writes the results under /analysis/<NAME>/ where NAME is
// the signal path without its leading '/' and with '/' replaced by '_'
// (/rack/specific_force_cm -> /analysis/rack_specific_force_cm).  See
// docs/analysis.md for the definitions, the layout and the JSON schema.
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

#include "arisim/analysis/requirement.hpp"
#include "arisim/analysis/spectrum.hpp"

namespace arisim::analysis {

constexpr double kDefaultSegmentSeconds = 100.0;  // the thesis's vibration window (Sec. 6)

struct AnalysisOptions {
  std::string requirement = "iss";  // "iss", "thesis" or a requirement file (load_requirement)
  double segment_seconds = 0.0;     // <= 0: min(kDefaultSegmentSeconds, window duration)
  double overlap = 0.5;             // [0, 1)
  double min_bins = 1.0;            // resolution rule: band lower edge >= min_bins / segment (band_resolved)
  // Analysis window [s, on the record's /time]: samples with from <= t <= to.
  // Unset: the first / last sample.
  std::optional<double> from_s, to_s;
};

struct SignalAnalysis {
  std::string name;   // source dataset path, e.g. "/rack/specific_force_cm"
  std::string group;  // where the results go, e.g. "/analysis/rack_specific_force_cm"
  std::string frame;  // the source's frame attribute
  double duration_s = 0;  // N / fs
  Psd psd;                // density in (m/s^2)^2/Hz
  BandRms bands;          // in m/s^2
  // The reported quantities (micro-g = kMicroG m/s^2):
  Eigen::VectorXd band_center_hz;    // nb
  Eigen::VectorXd band_rms_ug;       // nb, vector magnitude
  Eigen::MatrixXd band_rms_axes_ug;  // nb x columns
  Eigen::VectorXd requirement_ug;    // nb
  Eigen::VectorXd ratio;             // nb, band_rms_ug / requirement_ug
  Eigen::VectorXd mean_ug;           // columns, quasi-steady level
  int worst = -1;                    // index of the largest ratio, -1 when no band is resolved
  // The window analysed: times of its first and last sample [s], rows of the record.
  double window_from_s = 0, window_to_s = 0;
  long window_first_row = 0, window_samples = 0;
  std::optional<double> requested_from_s, requested_to_s;  // as asked (--from / --to)
  // Verdicts: a band exceeds when ratio > 1 (a band without a limit never does);
  // the quasi-steady mean exceeds when |mean_ug| > quasi_steady_limit_ug.
  std::vector<bool> band_exceeds;    // nb
  double quasi_steady_limit_ug = kQuasiSteadyLimitUg;
  bool mean_exceeds = false;
  Eigen::MatrixXd cumulative_rms_ug;  // nf x (columns + 1), cumulative_rms(psd) in ug (last column: magnitude)
  Spectrogram spectrogram;            // density in (m/s^2)^2/Hz, start_s from the window's first sample
  int exceedances() const;            // bands that exceed + (mean_exceeds ? 1 : 0)
};

// Analyses one record: `time_s` (N, evenly spaced), `f_mps2` (N x columns),
// over the window opt.from_s .. opt.to_s, against `req`.
// Appends notes (segment clamped to the window, no band resolved, window
// clamped to the record) to `warnings`.  Throws InputError (file and key as
// given by `file`/`name`, or --from/--to) on uneven or too short time bases,
// row-count mismatch, non-finite samples, or a window outside the record.
SignalAnalysis analyze_signal(const Eigen::VectorXd& time_s, const Eigen::MatrixXd& f_mps2,
                              const AnalysisOptions& opt, const Requirement& req,
                              std::vector<std::string>* warnings = nullptr, const std::string& file = "",
                              const std::string& name = "");
// The same against load_requirement(opt.requirement).
SignalAnalysis analyze_signal(const Eigen::VectorXd& time_s, const Eigen::MatrixXd& f_mps2,
                              const AnalysisOptions& opt, std::vector<std::string>* warnings = nullptr,
                              const std::string& file = "", const std::string& name = "");

struct FileReport {
  std::string file;
  std::string requirement;
  bool complete = true;  // root attribute complete == 1
  std::vector<SignalAnalysis> signals;
  std::vector<std::string> warnings;  // for stderr
  Requirement curve;                  // the requirement, with its provenance
  int exceedances() const;            // over all signals
};

// Default signals: /BODY/specific_force_cm for every root group BODY that has
// one (racks and the station), then /points/P/specific_force for every point.
// Throws InputError when the file cannot be opened or holds none.
std::vector<std::string> default_signals(const std::string& file);

// Whether a units attribute spells m/s^2 (the unit a specific-force record must carry).
bool units_are_mps2(const std::string& units);

// "/rack/specific_force_cm" -> "/analysis/rack_specific_force_cm".
std::string analysis_group(const std::string& signal_path);

// Analyses `signals` (empty: default_signals) of `file`.  A file whose
// "complete" flag is not 1 is analysed and a warning recorded.  Throws
// InputError naming the file and the dataset for a missing file or dataset, a
// dataset whose units are not m/s^2, or an unknown requirement curve.  When
// `write` is true the results are written into the file (write_analysis).
FileReport analyze_file(const std::string& file, const std::vector<std::string>& signals,
                        const AnalysisOptions& opt, bool write = true);

// Writes one signal's results under s.group (replacing earlier results): the
// datasets of docs/analysis.md and, on the group, the window (window_from_s,
// window_to_s, window_samples: numbers in s and samples) and the requirement's
// provenance (requirement, requirement_path, requirement_description).
void write_analysis(const std::string& file, const SignalAnalysis& s, const Requirement& requirement);

// {"file":..., "requirement":..., "complete":..., "exceeds":..., "signals":[{...}]} (docs/analysis.md).
std::string report_json(const FileReport& r);
// A readable table per signal.
std::string report_table(const FileReport& r);

}  // namespace arisim::analysis
