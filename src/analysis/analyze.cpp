#include "arisim/analysis/analyze.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "arisim/error.hpp"
#include "arisim/json/json.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim::analysis {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

bool exceeds_at(const SignalAnalysis& s, Eigen::Index i) {
  return i >= 0 && static_cast<size_t>(i) < s.band_exceeds.size() && s.band_exceeds[static_cast<size_t>(i)];
}

std::string norm_signal(std::string p) {
  if (p.empty() || p[0] != '/') p = "/" + p;
  while (p.size() > 1 && p.back() == '/') p.pop_back();
  return p;
}

}  // namespace

bool units_are_mps2(const std::string& u) {
  return u == "m/s^2" || u == "m/s2" || u == "m s-2" || u == "m.s-2" || u == "m/s**2";
}

namespace {

// Rows [first, first + n) of the record that lie in the window.
struct Window {
  long first = 0, n = 0;
};

Window select_window(const Eigen::VectorXd& t, const AnalysisOptions& opt, std::vector<std::string>* warnings,
                     const std::string& file, const std::string& key) {
  const Eigen::Index N = t.size();
  const double t0 = t[0], t1 = t[N - 1];
  const double dt = (t1 - t0) / static_cast<double>(N - 1);
  const double tol = 1e-6 * dt;
  double from = t0, to = t1;
  if (opt.from_s) {
    if (!std::isfinite(*opt.from_s)) throw InputError(file, 0, "--from", "must be a finite time");
    if (*opt.from_s > t1 + tol)
      throw InputError(file, 0, "--from",
                       fmt("%g", *opt.from_s) + " s is after the end of the record (" + fmt("%g", t1) + " s)");
    if (*opt.from_s < t0 - tol && warnings)
      warnings->push_back(key + ": --from " + fmt("%g", *opt.from_s) + " s is before the first sample (" +
                          fmt("%g", t0) + " s): the window starts there");
    from = std::max(*opt.from_s, t0);
  }
  if (opt.to_s) {
    if (!std::isfinite(*opt.to_s)) throw InputError(file, 0, "--to", "must be a finite time");
    if (*opt.to_s < t0 - tol)
      throw InputError(file, 0, "--to",
                       fmt("%g", *opt.to_s) + " s is before the start of the record (" + fmt("%g", t0) + " s)");
    if (*opt.to_s > t1 + tol && warnings)
      warnings->push_back(key + ": --to " + fmt("%g", *opt.to_s) + " s is after the last sample (" + fmt("%g", t1) +
                          " s): the window ends there");
    to = std::min(*opt.to_s, t1);
  }
  if (!(to > from))
    throw InputError(file, 0, opt.from_s ? "--from" : "--to",
                     "the window is empty (from " + fmt("%g", from) + " s to " + fmt("%g", to) + " s)");
  Window w;
  while (w.first < N && t[w.first] < from - tol) ++w.first;
  long last = static_cast<long>(N) - 1;
  while (last >= w.first && t[last] > to + tol) --last;
  w.n = last - w.first + 1;
  if (w.n < 16)
    throw InputError(file, 0, opt.from_s ? "--from" : "--to",
                     "the window " + fmt("%g", from) + " s to " + fmt("%g", to) + " s holds " + std::to_string(w.n) +
                         " samples (need at least 16)");
  return w;
}

}  // namespace

int SignalAnalysis::exceedances() const {
  int n = mean_exceeds ? 1 : 0;
  for (bool b : band_exceeds) n += b ? 1 : 0;
  return n;
}

int FileReport::exceedances() const {
  int n = 0;
  for (const auto& s : signals) n += s.exceedances();
  return n;
}

SignalAnalysis analyze_signal(const Eigen::VectorXd& t, const Eigen::MatrixXd& f, const AnalysisOptions& opt,
                              std::vector<std::string>* warnings, const std::string& file,
                              const std::string& name) {
  Requirement req;
  try {
    req = load_requirement(opt.requirement);
  } catch (const InputError& e) {
    if (e.file.empty()) throw InputError(file, 0, e.key, e.reason);
    throw;
  }
  return analyze_signal(t, f, opt, req, warnings, file, name);
}

SignalAnalysis analyze_signal(const Eigen::VectorXd& t_all, const Eigen::MatrixXd& f_all, const AnalysisOptions& opt,
                              const Requirement& req, std::vector<std::string>* warnings, const std::string& file,
                              const std::string& name) {
  const std::string key = name.empty() ? "signal" : name;
  if (f_all.rows() != t_all.size())
    throw InputError(file, 0, key,
                     std::to_string(f_all.rows()) + " rows but /time has " + std::to_string(t_all.size()) +
                         " samples");
  if (t_all.size() < 16)
    throw InputError(file, 0, "/time", "only " + std::to_string(t_all.size()) + " samples (need at least 16)");
  if (f_all.cols() < 1) throw InputError(file, 0, key, "dataset has no columns");
  {
    const double dt = (t_all[t_all.size() - 1] - t_all[0]) / static_cast<double>(t_all.size() - 1);
    if (!(dt > 0) || !std::isfinite(dt)) throw InputError(file, 0, "/time", "time does not increase");
  }
  const Window win = select_window(t_all, opt, warnings, file, key);
  const Eigen::VectorXd t = t_all.segment(win.first, win.n);
  const Eigen::MatrixXd f = f_all.middleRows(win.first, win.n);
  const Eigen::Index N = t.size();
  const double dt = (t[N - 1] - t[0]) / static_cast<double>(N - 1);
  for (Eigen::Index i = 1; i < N; ++i) {
    const double d = t[i] - t[i - 1];
    if (!(std::abs(d - dt) <= 1e-3 * dt))
      throw InputError(file, 0, "/time",
                       "samples are not evenly spaced (step " + fmt("%.9g", d) + " s at row " +
                           std::to_string(win.first + i) + ", mean step " + fmt("%.9g", dt) +
                           " s); the analysis needs a fixed sample rate");
  }
  for (Eigen::Index i = 0; i < N; ++i)
    for (Eigen::Index c = 0; c < f.cols(); ++c)
      if (!std::isfinite(f(i, c)))
        throw InputError(file, 0, key, "non-finite value at row " + std::to_string(win.first + i) + ", column " +
                                           std::to_string(c));
  if (!(opt.min_bins >= 0.0) || !std::isfinite(opt.min_bins))
    throw InputError(file, 0, "--min-bins", "must be >= 0, got " + fmt("%g", opt.min_bins));
  if (!(opt.overlap >= 0.0 && opt.overlap < 1.0))
    throw InputError(file, 0, "--overlap", "overlap must be in [0, 1), got " + fmt("%g", opt.overlap));

  SignalAnalysis s;
  s.name = name;
  s.group = name.empty() ? "" : analysis_group(name);
  const double fs = 1.0 / dt;
  s.duration_s = static_cast<double>(N) * dt;
  s.window_from_s = t[0];
  s.window_to_s = t[N - 1];
  s.window_first_row = win.first;
  s.window_samples = win.n;
  s.requested_from_s = opt.from_s;
  s.requested_to_s = opt.to_s;
  const bool whole = win.n == t_all.size();
  const std::string span = whole ? std::string("record") : std::string("window");
  double seg = opt.segment_seconds > 0 ? opt.segment_seconds : std::min(kDefaultSegmentSeconds, s.duration_s);
  long L = std::lround(seg * fs);
  if (L > N) {
    if (warnings)
      warnings->push_back(key + ": segment " + fmt("%g", seg) + " s is longer than the " + span + " (" +
                          fmt("%g", s.duration_s) + " s): using the whole " + span + " as one segment");
    L = N;
  }
  if (L < 16)
    throw InputError(file, 0, "--segment",
                     "segment of " + fmt("%g", seg) + " s is " + std::to_string(L) + " samples (need at least 16)");
  WelchOptions w;
  w.segment_samples = static_cast<int>(L);
  w.overlap = opt.overlap;
  s.psd = welch_psd(f, fs, w);
  s.bands = third_octave_band_rms(s.psd, opt.min_bins);
  s.cumulative_rms_ug = cumulative_rms(s.psd) / kMicroG;
  s.spectrogram = welch_spectrogram(f, fs, w);

  const int nb = static_cast<int>(s.bands.bands.size());
  s.band_center_hz.resize(nb);
  s.requirement_ug.resize(nb);
  s.ratio.resize(nb);
  s.band_exceeds.assign(static_cast<size_t>(nb), false);
  s.band_rms_ug = s.bands.magnitude / kMicroG;
  s.band_rms_axes_ug = s.bands.axes / kMicroG;
  double worst = -1;
  for (int i = 0; i < nb; ++i) {
    s.band_center_hz[i] = s.bands.bands[i].center;
    s.requirement_ug[i] = req.limit_at(s.band_center_hz[i]);
    s.ratio[i] = s.band_rms_ug[i] / s.requirement_ug[i];
    s.band_exceeds[i] = s.ratio[i] > 1.0;  // false for NaN (no limit there)
    if (s.ratio[i] > worst) {
      worst = s.ratio[i];
      s.worst = i;
    }
  }
  if (nb == 0 && warnings)
    warnings->push_back(key + ": no 1/3-octave band is resolved (df = " + fmt("%g", s.psd.df) + " Hz, Nyquist " +
                        fmt("%g", s.psd.nyquist()) + " Hz): use a longer --segment or a longer " + span);
  s.mean_ug = column_means(f) / kMicroG;
  s.quasi_steady_limit_ug = req.quasi_steady_ug;
  s.mean_exceeds = s.mean_ug.norm() > s.quasi_steady_limit_ug;
  return s;
}

std::string analysis_group(const std::string& signal_path) {
  std::string p = norm_signal(signal_path).substr(1);
  std::replace(p.begin(), p.end(), '/', '_');
  return "/analysis/" + p;
}

std::vector<std::string> default_signals(const std::string& file) {
  if (!std::filesystem::exists(file)) throw InputError(file, 0, "", "no such file");
  std::vector<std::string> out;
  for (const std::string& g : h5_list_group(file, "/")) {
    if (g == "analysis" || g == "points" || g == "elements" || g == "time") continue;
    const std::string p = "/" + g + "/specific_force_cm";
    if (h5_exists(file, p)) out.push_back(p);
  }
  if (h5_exists(file, "/points"))
    for (const std::string& pt : h5_list_group(file, "/points")) {
      const std::string p = "/points/" + pt + "/specific_force";
      if (h5_exists(file, p)) out.push_back(p);
    }
  if (out.empty())
    throw InputError(file, 0, "", "no specific-force datasets (/BODY/specific_force_cm, /points/*/specific_force)");
  return out;
}

FileReport analyze_file(const std::string& file, const std::vector<std::string>& signals,
                        const AnalysisOptions& opt, bool write) {
  FileReport r;
  r.file = file;
  r.requirement = opt.requirement;
  if (!std::filesystem::exists(file)) throw InputError(file, 0, "", "no such file");
  r.curve = load_requirement(opt.requirement);
  const std::optional<double> complete = h5_read_number_attribute(file, "/", "complete");
  r.complete = complete && *complete == 1.0;
  if (!r.complete) {
    const std::string status = h5_read_string_attribute(file, "/", "status");
    r.warnings.push_back(file + ": file is marked incomplete (complete = " +
                         (complete ? fmt("%g", *complete) : std::string("missing")) +
                         (status.empty() ? std::string() : ", status: " + status) +
                         "): analysing the samples it holds");
  }
  std::vector<std::string> names;
  for (const auto& s : signals) names.push_back(norm_signal(s));
  if (names.empty()) names = default_signals(file);

  const Eigen::MatrixXd tm = h5_read_matrix(file, "/time");
  if (tm.cols() != 1) throw InputError(file, 0, "/time", "expected a 1-D dataset");
  const Eigen::VectorXd t = tm.col(0);
  for (const std::string& name : names) {
    const Eigen::MatrixXd f = h5_read_matrix(file, name);  // InputError(file, name) when missing
    const std::string units = h5_read_string_attribute(file, name, "units");
    if (units.empty())
      r.warnings.push_back(file + ": " + name + ": no units attribute; assuming m/s^2");
    else if (!units_are_mps2(units))
      throw InputError(file, 0, name, "units are '" + units + "', expected m/s^2 (a specific force)");
    SignalAnalysis s = analyze_signal(t, f, opt, r.curve, &r.warnings, file, name);
    s.frame = h5_read_string_attribute(file, name, "frame");
    r.signals.push_back(std::move(s));
  }
  if (write)
    for (const auto& s : r.signals) write_analysis(file, s, r.curve);
  return r;
}

void write_analysis(const std::string& file, const SignalAnalysis& s, const Requirement& req) {
  const std::string g = s.group;
  const std::string& requirement = req.name;
  const std::string src = "signal=" + s.name + "; requirement=" + requirement + "; window=" +
                          fmt("%.9g", s.window_from_s) + " s to " + fmt("%.9g", s.window_to_s) + " s; ";
  const std::string gdef = "g = g0 = 9.80665 m/s^2; ug = micro-g0 = 9.80665e-6 m/s^2 (not microgram)";
  auto vec = [](const Eigen::VectorXd& v) { return Eigen::MatrixXd(v); };
  h5_write_matrix(file, g + "/frequency_hz", vec(s.psd.frequency), "Hz", "",
                  src + "Welch PSD bin frequencies k*fs/L");
  h5_write_matrix(file, g + "/psd_m2s4_per_hz", s.psd.density, "m^2/s^4/Hz", s.frame,
                  src + "one-sided Welch PSD per axis (Hann, density scaling, segment mean removed)");
  h5_write_matrix(file, g + "/psd_g2_per_hz", s.psd.density / (kG0 * kG0), "g^2/Hz", s.frame,
                  src + "one-sided Welch PSD per axis; " + gdef);
  const int nb = static_cast<int>(s.bands.bands.size());
  Eigen::VectorXd lo(nb), hi(nb), idx(nb), exc(nb);
  for (int i = 0; i < nb; ++i) {
    lo[i] = s.bands.bands[i].lower;
    hi[i] = s.bands.bands[i].upper;
    idx[i] = s.bands.bands[i].index;
    exc[i] = exceeds_at(s, i) ? 1.0 : 0.0;
  }
  h5_write_matrix(file, g + "/band_center_hz", vec(s.band_center_hz), "Hz", "",
                  src + "1/3-octave band centres 10^(n/10) Hz (resolved bands only)");
  h5_write_matrix(file, g + "/band_lower_hz", vec(lo), "Hz", "", src + "band lower edges centre*10^(-1/20)");
  h5_write_matrix(file, g + "/band_upper_hz", vec(hi), "Hz", "", src + "band upper edges centre*10^(+1/20)");
  h5_write_matrix(file, g + "/band_index", vec(idx), "1", "", src + "band number n (centre 10^(n/10) Hz)");
  h5_write_matrix(file, g + "/band_rms_ug", vec(s.band_rms_ug), "ug", "",
                  src + "band RMS of the vector magnitude, sqrt(sum of per-axis band mean squares); " + gdef);
  h5_write_matrix(file, g + "/band_rms_axes_ug", s.band_rms_axes_ug, "ug", s.frame,
                  src + "band RMS per axis (bands x axes); " + gdef);
  h5_write_matrix(file, g + "/requirement_ug", vec(s.requirement_ug), "ug", "",
                  src + "requirement curve '" + requirement + "' at the band centres (NaN: no limit there); " + gdef);
  h5_write_matrix(file, g + "/ratio", vec(s.ratio), "1", "", src + "band_rms_ug / requirement_ug");
  h5_write_matrix(file, g + "/band_exceeds", vec(exc), "1", "",
                  src + "1 where the band exceeds its limit (ratio > 1), else 0");
  h5_write_matrix(file, g + "/mean_ug", vec(s.mean_ug), "ug", s.frame,
                  src + "quasi-steady level: mean of each axis over the window; " + gdef);
  Eigen::MatrixXd par(1, 6);
  par << s.psd.fs, s.psd.segment_seconds(), s.psd.overlap, s.psd.segments, s.psd.df, s.duration_s;
  h5_write_matrix(file, g + "/welch_parameters", par, "Hz,s,1,1,Hz,s", "",
                  src + "[sample rate, segment length, overlap, segments averaged, bin spacing, window duration]");
  h5_write_matrix(file, g + "/cumulative_rms_ug", s.cumulative_rms_ug, "ug", s.frame,
                  src + "cumulative RMS over frequency: row k = sqrt(sum of PSD bins 0..k times df), the RMS from "
                        "0 Hz to frequency_hz[k] + df/2; columns: the axes, then the vector magnitude; " + gdef);
  const Spectrogram& sg = s.spectrogram;
  Eigen::VectorXd centre(sg.start_s.size());
  for (Eigen::Index k = 0; k < centre.size(); ++k) centre[k] = s.window_from_s + sg.start_s[k] + 0.5 * sg.segment_seconds();
  h5_write_matrix(file, g + "/spectrogram_time_s", vec(centre), "s", "",
                  src + "centre time of each Welch segment (start + segment/2) on /time");
  h5_write_matrix(file, g + "/spectrogram_g2_per_hz", sg.density / (kG0 * kG0), "g^2/Hz", "",
                  src + "spectrogram: one-sided PSD of each Welch segment (segments x frequency_hz bins), summed "
                        "over the axes, not averaged; " + gdef);
  // the window and the requirement's provenance, on the group
  h5_write_number_attribute(file, g, "window_from_s", s.window_from_s);
  h5_write_number_attribute(file, g, "window_to_s", s.window_to_s);
  h5_write_number_attribute(file, g, "window_samples", static_cast<double>(s.window_samples));
  h5_write_string_attribute(file, g, "window",
                            fmt("%.9g", s.window_from_s) + " s to " + fmt("%.9g", s.window_to_s) + " s (" +
                                std::to_string(s.window_samples) + " samples; times of the first and last sample)");
  h5_write_string_attribute(file, g, "requirement", requirement);
  h5_write_string_attribute(file, g, "requirement_kind", req.kind_name());
  h5_write_string_attribute(file, g, "requirement_path", req.path);
  h5_write_string_attribute(file, g, "requirement_description", req.description);
  h5_write_number_attribute(file, g, "quasi_steady_limit_ug", s.quasi_steady_limit_ug);
  h5_write_number_attribute(file, g, "exceedances", s.exceedances());
}

namespace {

json::Json spectrogram_json(const SignalAnalysis& s) {
  const Spectrogram& sg = s.spectrogram;
  json::Json time = json::Json::array(), peak_f = json::Json::array(), peak_p = json::Json::array(),
             rms = json::Json::array();
  for (Eigen::Index k = 0; k < sg.density.rows(); ++k) {
    Eigen::Index imax = 0;
    sg.density.row(k).maxCoeff(&imax);
    time.push_back(s.window_from_s + sg.start_s[k] + 0.5 * sg.segment_seconds());
    peak_f.push_back(sg.frequency[imax]);
    peak_p.push_back(sg.density(k, imax) / (kG0 * kG0));
    rms.push_back(std::sqrt(sg.density.row(k).sum() * sg.df) / kMicroG);
  }
  json::Json j;
  j["segment_s"] = sg.segment_seconds();
  j["time_s"] = std::move(time);
  j["peak_frequency_hz"] = std::move(peak_f);
  j["peak_psd_g2_per_hz"] = std::move(peak_p);
  j["rms_ug"] = std::move(rms);
  return j;
}

// Cumulative RMS at the upper edge of every reported band, and in total.
json::Json cumulative_json(const SignalAnalysis& s) {
  json::Json f = json::Json::array(), mag = json::Json::array();
  const int nc = static_cast<int>(s.psd.density.cols());
  for (const Band& b : s.bands.bands) {
    double ms = 0;
    for (int c = 0; c < nc; ++c) ms += integrate_psd(s.psd, c, -0.5 * s.psd.df, b.upper);
    f.push_back(b.upper);
    mag.push_back(std::sqrt(ms) / kMicroG);
  }
  json::Json j;
  j["frequency_hz"] = std::move(f);
  j["magnitude_ug"] = std::move(mag);
  const Eigen::Index last = s.cumulative_rms_ug.rows() - 1;
  j["total_ug"] = last >= 0 ? json::Json(s.cumulative_rms_ug(last, nc)) : json::Json(nullptr);
  j["total_to_hz"] = last >= 0 ? json::Json(s.psd.frequency[last] + 0.5 * s.psd.df) : json::Json(nullptr);
  return j;
}

json::Json requirement_json(const Requirement& q) {
  json::Json j;
  j["name"] = q.name;
  j["kind"] = q.kind_name();
  j["path"] = q.path.empty() ? json::Json(nullptr) : json::Json(q.path);
  j["description"] = q.description;
  j["quasi_steady_ug"] = q.quasi_steady_ug;
  return j;
}

std::string band_list(const SignalAnalysis& s) {
  std::string out;
  for (size_t i = 0; i < s.band_exceeds.size() && i < static_cast<size_t>(s.band_center_hz.size()); ++i)
    if (s.band_exceeds[i])
      out += (out.empty() ? "" : ", ") + fmt("%.4g", s.band_center_hz[static_cast<Eigen::Index>(i)]) + " Hz (x" +
             fmt("%.3g", s.ratio[static_cast<Eigen::Index>(i)]) + ")";
  return out;
}

}  // namespace

std::string report_json(const FileReport& r) {
  json::Json signals = json::Json::array();
  for (const SignalAnalysis& s : r.signals) {
    json::Json j;
    j["name"] = s.name;
    j["group"] = s.group;
    j["frame"] = s.frame;
    j["sample_rate_hz"] = s.psd.fs;
    j["duration_s"] = s.duration_s;
    j["segment_s"] = s.psd.segment_seconds();
    j["overlap"] = s.psd.overlap;
    j["segments"] = s.psd.segments;
    j["df_hz"] = s.psd.df;
    j["band_center_hz"] = json::array(s.band_center_hz);
    j["band_rms_ug"] = json::array(s.band_rms_ug);
    j["requirement_ug"] = json::array(s.requirement_ug);
    j["ratio"] = json::array(s.ratio);
    j["mean_ug"] = json::array(s.mean_ug);
    j["band_rms_axes_ug"] = json::Json::array();  // one list per axis (column), over the bands
    for (Eigen::Index c = 0; c < s.band_rms_axes_ug.cols(); ++c)
      j["band_rms_axes_ug"].push_back(json::array(Eigen::VectorXd(s.band_rms_axes_ug.col(c))));
    j["worst_band_hz"] = s.worst >= 0 ? json::Json(s.band_center_hz[s.worst]) : json::Json(nullptr);
    j["worst_ratio"] = s.worst >= 0 ? json::Json(s.ratio[s.worst]) : json::Json(nullptr);
    json::Json win;
    win["from_s"] = s.window_from_s;
    win["to_s"] = s.window_to_s;
    win["samples"] = s.window_samples;
    win["requested_from_s"] = s.requested_from_s ? json::Json(*s.requested_from_s) : json::Json(nullptr);
    win["requested_to_s"] = s.requested_to_s ? json::Json(*s.requested_to_s) : json::Json(nullptr);
    j["window"] = std::move(win);
    json::Json bands = json::Json::array();
    for (Eigen::Index i = 0; i < s.band_center_hz.size(); ++i) {
      json::Json b;
      b["center_hz"] = s.band_center_hz[i];
      b["rms_ug"] = s.band_rms_ug[i];
      b["limit_ug"] = s.requirement_ug[i];
      b["ratio"] = s.ratio[i];
      b["exceeds"] = exceeds_at(s, i);
      bands.push_back(std::move(b));
    }
    j["bands"] = std::move(bands);
    json::Json qs;
    qs["mean_ug"] = json::array(s.mean_ug);
    qs["magnitude_ug"] = s.mean_ug.norm();
    qs["limit_ug"] = s.quasi_steady_limit_ug;
    qs["exceeds"] = s.mean_exceeds;
    j["quasi_steady"] = std::move(qs);
    j["exceedances"] = s.exceedances();
    j["exceeds"] = s.exceedances() > 0;
    j["cumulative_rms_ug"] = cumulative_json(s);
    j["spectrogram"] = spectrogram_json(s);
    signals.push_back(std::move(j));
  }
  json::Json o;
  o["file"] = r.file;
  o["requirement"] = r.requirement;
  o["complete"] = r.complete;
  o["requirement_source"] = requirement_json(r.curve);
  o["exceedances"] = r.exceedances();
  o["exceeds"] = r.exceedances() > 0;
  o["signals"] = std::move(signals);
  return json::pretty(o) + "\n";
}

std::string report_table(const FileReport& r) {
  std::ostringstream o;
  o << r.file << ": 1/3-octave band RMS against the '" << r.requirement << "' requirement"
    << (r.complete ? "" : " (file marked INCOMPLETE)") << "\n";
  o << "  requirement: " << r.curve.description
    << (r.curve.path.empty() ? std::string() : " [" + std::string(r.curve.kind_name()) + ", " + r.curve.path + "]")
    << "\n";
  for (const SignalAnalysis& s : r.signals) {
    o << "\n" << s.name << "  [frame " << (s.frame.empty() ? "?" : s.frame) << "] -> " << s.group << "\n";
    o << "  window " << fmt("%.6g", s.window_from_s) << " s to " << fmt("%.6g", s.window_to_s) << " s ("
      << s.window_samples << " samples" << (s.requested_from_s || s.requested_to_s ? ", --from/--to" : ", whole record")
      << ")\n";
    o << "  " << fmt("%.6g", s.duration_s) << " s at " << fmt("%.6g", s.psd.fs) << " Hz; Welch: "
      << s.psd.segments << " Hann segment(s) of " << fmt("%.6g", s.psd.segment_seconds()) << " s, overlap "
      << fmt("%.3g", s.psd.overlap) << ", df " << fmt("%.4g", s.psd.df) << " Hz\n";
    {
      const double f4 = lower_edge_bins_for_width(4.0) * s.psd.df * std::pow(10.0, 1.0 / 20.0);
      o << "  bands with centres below " << fmt("%.3g", f4)
        << " Hz are narrower than the Hann main lobe (4 bins): a tone there is partly counted in its neighbours\n";
    }
    o << "  quasi-steady mean [ug]:";
    for (Eigen::Index c = 0; c < s.mean_ug.size(); ++c) o << " " << fmt("%.6g", s.mean_ug[c]);
    o << "   |mean| " << fmt("%.6g", s.mean_ug.norm()) << " ug (quasi-steady requirement "
      << fmt("%g", s.quasi_steady_limit_ug) << " ug)" << (s.mean_exceeds ? " EXCEEDS" : "") << "\n";
    const Eigen::Index nc = s.psd.density.cols();
    if (s.cumulative_rms_ug.rows() > 0)
      o << "  total RMS (cumulative to " << fmt("%.4g", s.psd.frequency[s.psd.frequency.size() - 1] + 0.5 * s.psd.df)
        << " Hz, mean removed per segment) " << fmt("%.4g", s.cumulative_rms_ug(s.cumulative_rms_ug.rows() - 1, nc))
        << " ug\n";
    if (s.spectrogram.density.rows() > 0) {
      Eigen::VectorXd seg_rms(s.spectrogram.density.rows());
      for (Eigen::Index k = 0; k < seg_rms.size(); ++k)
        seg_rms[k] = std::sqrt(s.spectrogram.density.row(k).sum() * s.spectrogram.df) / kMicroG;
      o << "  spectrogram: " << seg_rms.size() << " segment(s) of " << fmt("%.6g", s.spectrogram.segment_seconds())
        << " s; RMS per segment " << fmt("%.4g", seg_rms.minCoeff()) << " .. " << fmt("%.4g", seg_rms.maxCoeff())
        << " ug\n";
    }
    if (s.band_center_hz.size() == 0) {
      o << "  no band resolved\n";
      continue;
    }
    const Eigen::Index na = s.band_rms_axes_ug.cols();
    auto col = [](const std::string& h) { return std::string(h.size() < 9 ? 9 - h.size() : 0, ' ') + h; };
    o << "  " << col("centre_Hz");
    const char* ax[] = {"x_ug", "y_ug", "z_ug"};
    for (Eigen::Index c = 0; c < na; ++c)
      o << " " << col(c < 3 ? std::string(ax[c]) : "c" + std::to_string(c) + "_ug");
    o << " " << col("|a|_ug") << " " << col("limit_ug") << " " << col("ratio").substr(1) << "\n";
    for (Eigen::Index i = 0; i < s.band_center_hz.size(); ++i) {
      o << "  " << fmt("%9.4g", s.band_center_hz[i]);
      for (Eigen::Index c = 0; c < na; ++c) o << " " << fmt("%9.3g", s.band_rms_axes_ug(i, c));
      const bool lim = std::isfinite(s.requirement_ug[i]);
      o << " " << fmt("%9.3g", s.band_rms_ug[i]) << " " << (lim ? fmt("%9.4g", s.requirement_ug[i]) : col("-"))
        << " " << (lim ? fmt("%8.3g", s.ratio[i]) : col("-").substr(1))
        << (exceeds_at(s, i) ? " EXCEEDS" : "") << "\n";
    }
    if (s.worst >= 0)
      o << "  worst band " << fmt("%.4g", s.band_center_hz[s.worst]) << " Hz: ratio "
        << fmt("%.4g", s.ratio[s.worst])
        << (s.ratio[s.worst] > 1 ? " (requirement exceeded)" : " (within the requirement)") << "\n";
    else
      o << "  no reported band has a limit in this requirement\n";
  }
  const int n = r.exceedances();
  o << "\n";
  if (n == 0) {
    o << "no exceedance: every band within its limit, every quasi-steady mean within "
      << fmt("%g", r.curve.quasi_steady_ug) << " ug\n";
  } else {
    o << n << " exceedance(s):\n";
    for (const SignalAnalysis& s : r.signals) {
      if (s.mean_exceeds)
        o << "  " << s.name << ": quasi-steady |mean| " << fmt("%.4g", s.mean_ug.norm()) << " ug > "
          << fmt("%g", s.quasi_steady_limit_ug) << " ug\n";
      const std::string b = band_list(s);
      if (!b.empty()) o << "  " << s.name << ": bands " << b << "\n";
    }
  }
  return o.str();
}

}  // namespace arisim::analysis
