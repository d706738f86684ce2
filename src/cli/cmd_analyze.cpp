// arisim analyze: Welch PSD, 1/3-octave band RMS against a requirement curve and
// the quasi-steady mean of specific-force records (docs/analysis.md).
#include <iostream>
#include <memory>

#include "arisim/analysis/analyze.hpp"
#include "arisim/error.hpp"
#include "command.hpp"
#include "quantity_option.hpp"

namespace arisim::cli {
namespace {

struct AnalyzeArgs {
  std::string file;
  std::vector<std::string> signals;
  std::string requirement = "iss";
  double segment = 0.0;
  double overlap = 0.5;
  double min_bins = 1.0;
  bool json = false;
  bool no_write = false;
};

Registrar analyze_cmd("analyze", 30, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<AnalyzeArgs>();
  app.description(
      "Spectral analysis of a run's specific force: Welch PSD (Hann), 1/3-octave band RMS on the PIMS bands\n"
      "(centres 10^(n/10) Hz) against a requirement curve, and the quasi-steady mean.  Results are written\n"
      "into RESULT.h5 under /analysis/<signal path with / as _>/ (see docs/analysis.md).\n"
      "Default signals: every /BODY/specific_force_cm and every /points/*/specific_force.");
  app.add_option("result", a->file, "HDF5 file written by `arisim run`")->required();
  app.add_option("--signal", a->signals, "dataset to analyse (N x 3, m/s^2), e.g. /rack/specific_force_cm; repeatable")
      ->take_all();
  app.add_option("--requirement", a->requirement,
                 "requirement curve: iss (ISS Microgravity Control Plan, default) or thesis (thesis Fig. 2)")
      ->check(CLI::IsMember({"iss", "thesis"}));
  add_quantity_option(app, "--segment", a->segment, units::kTime,
                      "Welch segment length (default: min(100 s, record)); sets the lowest band reported")
      ->check(CLI::PositiveNumber);
  app.add_option("--overlap", a->overlap, "fraction of a segment shared with the next, [0, 1) (default 0.5)")
      ->check(CLI::Range(0.0, 0.999999));
  app.add_option("--min-bins", a->min_bins,
                 "report bands whose lower edge is at least this many PSD bins (1/segment) above 0 Hz (default 1)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--json", a->json, "print the results as JSON on stdout");
  app.add_flag("--no-write", a->no_write, "do not write /analysis into the file");
  return [a]() {
    analysis::AnalysisOptions opt;
    opt.requirement = a->requirement;
    opt.segment_seconds = a->segment;
    opt.overlap = a->overlap;
    opt.min_bins = a->min_bins;
    const analysis::FileReport r = analysis::analyze_file(a->file, a->signals, opt, !a->no_write);
    for (const auto& w : r.warnings) std::cerr << "arisim: warning: " << w << "\n";
    if (a->json)
      std::cout << analysis::report_json(r);
    else
      std::cout << analysis::report_table(r);
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
