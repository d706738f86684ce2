// api::terms (`arisim terms`, analysis/term_study.hpp) and api::analyze
// (`arisim analyze`, analysis/analyze.hpp).
#include <algorithm>
#include <thread>

#include "arisim/analysis/analyze.hpp"
#include "arisim/analysis/term_study.hpp"
#include "arisim/sim/run_scenario.hpp"
#include "internal.hpp"

namespace arisim::api {
namespace {

analysis::AnalysisOptions analysis_options(const AnalyzeOptions& o) {
  analysis::AnalysisOptions a;
  a.requirement = o.requirement;
  a.segment_seconds = o.segment_s;
  a.overlap = o.overlap;
  a.min_bins = o.min_bins;
  a.from_s = o.from_s;
  a.to_s = o.to_s;
  return a;
}

SignalAnalysis convert(const analysis::SignalAnalysis& s) {
  SignalAnalysis r;
  r.name = s.name;
  r.frame = s.frame;
  r.sample_rate_hz = s.psd.fs;
  r.duration_s = s.duration_s;
  r.segment_s = s.psd.segment_seconds();
  r.overlap = s.psd.overlap;
  r.df_hz = s.psd.df;
  r.segments = s.psd.segments;
  r.psd_frequency_hz = s.psd.frequency;
  r.psd_m2s4_per_hz = s.psd.density;
  r.band_center_hz = s.band_center_hz;
  r.band_rms_ug = s.band_rms_ug;
  r.requirement_ug = s.requirement_ug;
  r.ratio = s.ratio;
  r.mean_ug = s.mean_ug;
  r.band_rms_axes_ug = s.band_rms_axes_ug;
  r.worst = s.worst;
  r.window_from_s = s.window_from_s;
  r.window_to_s = s.window_to_s;
  r.window_samples = s.window_samples;
  r.band_exceeds = s.band_exceeds;
  r.quasi_steady_limit_ug = s.quasi_steady_limit_ug;
  r.mean_exceeds = s.mean_exceeds;
  r.cumulative_rms_ug = s.cumulative_rms_ug;
  r.spectrogram_time_s = s.spectrogram.start_s.array() + s.window_from_s + 0.5 * s.spectrogram.segment_seconds();
  r.spectrogram_m2s4_per_hz = s.spectrogram.density;
  r.exceedances = s.exceedances();
  return r;
}

Analysis convert(const analysis::FileReport& f) {
  Analysis a;
  a.file = f.file;
  a.requirement = f.requirement;
  a.complete = f.complete;
  a.warnings = f.warnings;
  for (const auto& s : f.signals) a.signals.push_back(convert(s));
  a.requirement_description = f.curve.description;
  a.requirement_path = f.curve.path;
  a.exceedances = f.exceedances();
  a.json = analysis::report_json(f);
  return a;
}

// The signals `arisim analyze` picks without --signal (analysis::default_signals):
// /BODY/specific_force_cm of every root group, then /points/P/specific_force.
std::vector<std::string> default_signals(const Result& r) {
  std::vector<std::string> bodies, points;
  for (const auto& kv : r.datasets) {
    const std::string& p = kv.first;
    const size_t slash = p.find('/');
    if (slash == std::string::npos) continue;
    const std::string group = p.substr(0, slash), rest = p.substr(slash + 1);
    if (group == "points") {
      const size_t s2 = rest.find('/');
      if (s2 != std::string::npos && rest.substr(s2 + 1) == "specific_force") points.push_back("/" + p);
    } else if (group != "analysis" && group != "elements" && rest == "specific_force_cm") {
      bodies.push_back("/" + p);
    }
  }
  bodies.insert(bodies.end(), points.begin(), points.end());
  return bodies;
}

}  // namespace

TermTable terms(const Scenario& scenario, const TermsOptions& o) {
  return guarded([&] {
    std::vector<std::string> extra;
    if (o.duration) extra.push_back(duration_override(*o.duration));
    const arisim::Scenario sc = with_overrides(scenario.impl().sc, extra);
    analysis::TermStudyOptions to;
    to.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    to.discard = o.discard_s;
    to.requirement = o.requirement;
    const StopBridge bridge(o.stop);
    const analysis::TermStudy st = analysis::run_term_study(sc, to);
    TermTable t;
    t.cases = st.cases;
    t.discard_s = st.discard;
    t.requirement = st.requirement;
    t.to_s = st.to_s;
    t.rule = analysis::term_study_rule();
    t.json = analysis::term_study_json(st);
    for (const auto& r : st.rows) {
      TermRow row;
      row.name = r.name;
      row.signal = r.signal;
      row.peak_ug = r.peak_ug;
      row.rms_ug = r.rms_ug;
      row.quasi_steady_ug = r.quasi_steady_ug;
      row.vibratory_peak_ug = r.vibratory_peak_ug;
      row.vibratory_rms_ug = r.vibratory_rms_ug;
      row.worst_band_hz = r.worst_band_hz;
      row.worst_band_ratio = r.worst_band_ratio;
      row.band_center_hz = vec(r.band_center_hz);
      row.band_ratio = vec(r.band_ratio);
      row.thesis_estimate = r.thesis_estimate;
      row.thesis_estimate_ug = r.thesis_estimate_ug;
      row.verdict = r.verdict;
      row.quasi_steady_verdict = r.quasi_steady_verdict;
      row.quasi_steady_ratio = r.quasi_steady_ratio;
      row.thesis_ratio = r.thesis_ratio;
      row.peak_axes_ug = r.peak_axes_ug;
      row.rms_axes_ug = r.rms_axes_ug;
      row.quasi_steady_axes_ug = r.quasi_steady_axes_ug;
      row.vibratory_peak_axes_ug = r.vibratory_peak_axes_ug;
      row.vibratory_rms_axes_ug = r.vibratory_rms_axes_ug;
      t.rows.push_back(std::move(row));
    }
    return t;
  });
}

Analysis analyze(const std::string& result_file, const AnalyzeOptions& o) {
  return guarded([&] { return convert(analysis::analyze_file(result_file, o.signals, analysis_options(o), o.write)); });
}

// The rules of analysis::analyze_file, on the arrays of a Result.
Analysis analyze(const Result& result, const AnalyzeOptions& o) {
  return guarded([&] {
    const std::string name = result.file.empty() ? std::string("<in memory>") : result.file;
    const analysis::AnalysisOptions ao = analysis_options(o);
    analysis::FileReport a;
    a.curve = analysis::load_requirement(ao.requirement);
    a.file = result.file;
    a.requirement = ao.requirement;
    a.complete = result.complete;
    if (!a.complete)
      a.warnings.push_back(name + ": result is marked incomplete" +
                           (result.status.empty() ? std::string() : " (status: " + result.status + ")") +
                           ": analysing the samples it holds");
    std::vector<std::string> names;
    for (std::string s : o.signals) {
      if (s.empty() || s[0] != '/') s = "/" + s;
      while (s.size() > 1 && s.back() == '/') s.pop_back();
      names.push_back(s);
    }
    if (names.empty()) names = default_signals(result);
    if (names.empty())
      throw InputError(name, 0, "", "no specific-force datasets (/BODY/specific_force_cm, /points/*/specific_force)");
    const Eigen::VectorXd t = result.time();
    for (const std::string& n : names) {
      const Dataset& d = result.dataset(n);
      if (d.units.empty()) a.warnings.push_back(name + ": " + n + ": no units attribute; assuming m/s^2");
      else if (!analysis::units_are_mps2(d.units)) throw InputError(name, 0, n, "units are '" + d.units + "', expected m/s^2 (a specific force)");
      analysis::SignalAnalysis s = analysis::analyze_signal(t, d.data, ao, a.curve, &a.warnings, name, n);
      s.frame = d.frame;
      a.signals.push_back(std::move(s));
    }
    return convert(a);
  });
}

}  // namespace arisim::api
