// arisim analyze: Welch PSD, 1/3-octave band RMS against a requirement curve and
// the quasi-steady mean of specific-force records (docs/analysis.md).
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>

#include "arisim/analysis/analyze.hpp"
#include "arisim/error.hpp"
#include "arisim/units/units.hpp"
#include "command.hpp"
#include "quantity_option.hpp"

namespace arisim::cli {
namespace {

struct AnalyzeArgs {
  std::string file;
  std::vector<std::string> signals;
  std::string requirement = "iss";
  double segment = std::numeric_limits<double>::quiet_NaN();  // NaN: not given
  double overlap = 0.5;
  double min_bins = 1.0;
  bool json = false;
  bool no_write = false;
  bool check = false;
  std::string from, to;
};

// "50 s", "2 min", or bare seconds.
std::optional<double> time_option(const std::string& text, const char* option) {
  if (text.empty()) return std::nullopt;
  try {
    return units::to_si(text, units::kTime);
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, option, e.what());
  }
}

Registrar analyze_cmd("analyze", 30, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<AnalyzeArgs>();
  app.description(
      "Spectral analysis of a run's specific force: Welch PSD (Hann), 1/3-octave band RMS on the PIMS bands\n"
      "(centres 10^(n/10) Hz) against a requirement curve, and the quasi-steady mean.  Results are written\n"
      "into RESULT.h5 under /analysis/<signal path with / as _>/ (see docs/analysis.md), with the cumulative\n"
      "RMS over frequency, a spectrogram (the PSD of every Welch segment), the window and the requirement.\n"
      "Every band above its limit and every quasi-steady mean above 1 ug is marked EXCEEDS (JSON \"exceeds\": true).\n"
      "Default signals: every /BODY/specific_force_cm and every /points/*/specific_force.\n"
      "Exit status: 0; 1 with --check when anything exceeds; 2 for bad input.");
  app.add_option("result", a->file, "HDF5 file written by `arisim run`")->required();
  app.add_option("--signal", a->signals, "dataset to analyse (N x 3, m/s^2), e.g. /rack/specific_force_cm; repeatable")
      ->take_all();
  app.add_option("--requirement", a->requirement,
                 "requirement curve: iss (ISS Microgravity Control Plan, default), thesis (thesis Fig. 2), or FILE:\n"
                 "a CSV with header 'band_center [Hz], limit [ug]' (one limit per 1/3-octave band) or\n"
                 "'frequency [Hz], limit [ug]' (breakpoints, straight lines in log-log); docs/analysis.md");
  app.add_option("--from", a->from,
                 "start of the analysis window on /time, with a unit (\"50 s\", \"2 min\"; bare numbers are seconds);\n"
                 "default: the first sample");
  app.add_option("--to", a->to, "end of the analysis window (as --from); default: the last sample");
  add_quantity_option(app, "--segment", a->segment, units::kTime,
                      "Welch segment length (default: min(100 s, record)); sets the lowest band reported");
  app.add_option("--overlap", a->overlap, "fraction of a segment shared with the next, [0, 1) (default 0.5)")
      ->check(CLI::Range(0.0, 0.999999));
  app.add_option("--min-bins", a->min_bins,
                 "report bands whose lower edge is at least this many PSD bins (1/segment) above 0 Hz (default 1)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--json", a->json, "print the results as JSON on stdout");
  app.add_flag("--no-write", a->no_write, "do not write /analysis into the file");
  app.add_flag("--check", a->check,
               "exit with status 1 when any band or quasi-steady mean exceeds the requirement (0 otherwise)");
  return [a]() {
    analysis::AnalysisOptions opt;
    opt.requirement = a->requirement;
    if (!std::isnan(a->segment) && !(a->segment > 0.0))
      throw InputError("", 0, "--segment", "must be a positive time, got " + std::to_string(a->segment) + " s");
    opt.segment_seconds = std::isnan(a->segment) ? 0.0 : a->segment;
    opt.overlap = a->overlap;
    opt.min_bins = a->min_bins;
    opt.from_s = time_option(a->from, "--from");
    opt.to_s = time_option(a->to, "--to");
    const analysis::FileReport r = analysis::analyze_file(a->file, a->signals, opt, !a->no_write);
    for (const auto& w : r.warnings) std::cerr << "arisim: warning: " << w << "\n";
    if (a->json)
      std::cout << analysis::report_json(r);
    else
      std::cout << analysis::report_table(r);
    if (a->check && r.exceedances() > 0) {
      std::cerr << "arisim: analyze --check: " << r.exceedances() << " exceedance(s) of the '" << r.requirement
                << "' requirement\n";
      return 1;
    }
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
