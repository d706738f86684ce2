#include "arisim/analysis/term_study.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "arisim/analysis/parallel.hpp"
#include "arisim/analysis/requirement.hpp"
#include "arisim/analysis/spectrum.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/json/json.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/sim/thesis_run.hpp"

namespace arisim::analysis {
namespace {

struct Estimate {
  const char* text;
  double ug;  // -1: no number
};

// The thesis's own estimate of each dropped term (Sec. 7.1-7.2; docs/thesis-numbers.md).
Estimate thesis_estimate(const std::string& name) {
  if (name == "tangential") return {"7.1(b): ~1e-9 g0 at 40 ft for e ~ 0.001 (1e-3 ug)", 1e-3};
  if (name == "centripetal") return {"7.1(c): perturbed part <= 3-4e-9 g0 (4e-3 ug) [OCR read]", 4e-3};
  if (name == "coriolis") return {"7.1(c): dropped; coefficients exceed the off-diagonal damping; negligible at the ug level", -1};
  if (name == "tidal_gravity") return {"7.1(p),(q): perturbed part dropped; DC kept, 1.2e-7 g0 per m", -1};
  if (name == "gravity_gradient_torque") return {"not in the thesis (point-mass gravity)", -1};
  if (name == "rotational_coupling") return {"7.2(a): ~10x below the smallest damping eigenvalue; dropped", -1};
  if (name == "disturber_coupling") return {"7.1(d)-(h): disturber mass ~0.5% of the rotor; dropped", -1};
  if (name == "thesis_linear") return {"Sec. 10: coupling terms negligible at the micro-g level", -1};
  if (name == "station_feedback")
    return {"7.1(a): the station's local motion at the connection points is unaffected by the rack; no number", -1};
  if (name == "station_local_rigidity")
    return {"7.1(b): the station is locally rigid (one rotation about every connection point); no number", -1};
  return {"", -1};
}

// 3 significant digits, whole numbers from 100 up (no exponent): 3.93, 25, 1250
std::string sig3(double v) {
  char b[48];
  std::snprintf(b, sizeof b, std::abs(v) >= 100.0 ? "%.0f" : "%.3g", v);
  return b;
}

std::string pct(double fraction) { return sig3(100.0 * fraction) + "%"; }

std::string num(const char* f, double v) {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::vector<std::string> signals_of(const Scenario& s) {
  std::vector<std::string> sig;
  for (const auto& r : s.racks) sig.push_back("/" + r.name + "/specific_force_cm");
  for (const auto& p : s.points)
    if (p.body != "station") sig.push_back("/points/" + p.name + "/specific_force");
  return sig;
}

}  // namespace

std::string term_study_rule() {
  return "verdicts: vibratory (verdict): 'negligible' when the band RMS of the difference (mean removed) stays "
         "below " + pct(kNegligibleFraction) + " of the requirement in every 1/3-octave band, else 'not negligible' "
         "with the worst band; 'but above the thesis estimate xN' where the thesis gives a number for the term "
         "(thesis_ug) and the vibratory peak is more than " + num("%g", kThesisFactor) + " times it (N = peak / "
         "estimate).  quasi-steady (quasi-steady verdict): 'negligible' when |mean of the difference| is below " +
         pct(kNegligibleFraction) + " of the " + num("%g", kQuasiSteadyLimitUg) +
         " ug quasi-steady requirement, else 'not negligible' with its share of it.";
}

std::string vibratory_verdict(const TermRow& r) {
  std::string v = r.worst_band_ratio < kNegligibleFraction
                      ? std::string("negligible")
                      : "not negligible (" + pct(r.worst_band_ratio) + " of the requirement at " +
                            num("%.4g", r.worst_band_hz) + " Hz)";
  if (r.thesis_estimate_ug > 0 && r.vibratory_peak_ug > kThesisFactor * r.thesis_estimate_ug)
    v += std::string(r.worst_band_ratio < kNegligibleFraction ? " but" : ", and") + " above the thesis estimate x" +
         sig3(r.vibratory_peak_ug / r.thesis_estimate_ug);
  return v;
}

std::string quasi_steady_verdict(const TermRow& r) {
  const double q = r.quasi_steady_ug / r.quasi_steady_limit_ug;
  if (q < kNegligibleFraction) return "negligible";
  return "not negligible (" + pct(q) + " of the " + num("%g", r.quasi_steady_limit_ug) +
         " ug quasi-steady requirement)";
}

const std::vector<std::string>& term_case_names() {
  static const std::vector<std::string> names = {"tidal_gravity", "centripetal", "coriolis", "tangential",
                                                 "gravity_gradient_torque", "rotational_coupling",
                                                 "disturber_coupling", "thesis_linear"};
  return names;
}

Scenario term_case_scenario(const Scenario& base, const std::string& name) {
  Scenario s = base;
  if (name == "disturber_coupling") {
    for (auto& d : s.disturbers) {
      // a rotor body on a flexible station's node is not modelled: it stays the prescribed force
      if (!d.node.empty()) continue;
      d.model = d.model == DisturberModel::Body ? DisturberModel::Force : DisturberModel::Body;
    }
    return s;
  }
  for (const auto& t : kTermTable)
    if (name == t.name) s.terms.*(t.flag) = false;
  return s;
}

const std::vector<std::string>& station_term_names() {
  static const std::vector<std::string> names = {"station_feedback", "station_local_rigidity"};
  return names;
}

TermStudyPlan term_study_plan(const Scenario& base) {
  TermStudyPlan p;
  p.runs.push_back({"all_terms", base, false});
  for (const auto& n : term_case_names()) {
    p.runs.push_back({n, n == "thesis_linear" ? base : term_case_scenario(base, n), n == "thesis_linear"});
    p.rows.push_back({n, p.runs.size() - 1, 0});
  }
  if (base.station.mode != StationMode::Flexible) return p;
  // the run of `base` with one station switch set: the given scenario when it has that value already
  auto variant = [&](const std::string& name, auto field, auto value, const std::string& label) -> size_t {
    if (base.station.flexible.*field == value) return 0;
    Scenario s = base;
    s.station.flexible.*field = value;
    p.runs.push_back({name + "." + label, std::move(s), false});
    return p.runs.size() - 1;
  };
  const size_t two = variant("station_feedback", &StationModalSpec::coupling, StationCoupling::TwoWay, "two_way");
  const size_t one = variant("station_feedback", &StationModalSpec::coupling, StationCoupling::OneWay, "one_way");
  p.rows.push_back({"station_feedback", two, one});
  const size_t per = variant("station_local_rigidity", &StationModalSpec::interface, StationInterface::PerNode, "per_node");
  const size_t patch =
      variant("station_local_rigidity", &StationModalSpec::interface, StationInterface::RigidPatch, "rigid_patch");
  p.rows.push_back({"station_local_rigidity", per, patch});
  return p;
}

void run_term_case(const Scenario& base, const std::string& name, const RunOptions& ro) {
  if (name == "thesis_linear") run_thesis_to_file(base, ro);
  else run_to_file(term_case_scenario(base, name), ro);
}

TermRow compare_term_case(const std::string& name, const std::string& signal, const Eigen::MatrixXd& ref,
                          const Eigen::MatrixXd& other, double fs, long first, const std::string& requirement) {
  TermRow r;
  r.name = name;
  r.signal = signal;
  const long n = ref.rows() - first;
  const Eigen::MatrixXd d = (other.bottomRows(n) - ref.bottomRows(n)) / kMicroG;
  const Eigen::RowVector3d mean = d.colwise().mean();
  const Eigen::MatrixXd v = d.rowwise() - mean;
  r.peak_ug = d.rowwise().norm().maxCoeff();
  r.rms_ug = std::sqrt(d.rowwise().squaredNorm().mean());
  r.quasi_steady_ug = mean.norm();
  r.vibratory_peak_ug = v.rowwise().norm().maxCoeff();
  r.vibratory_rms_ug = std::sqrt(v.rowwise().squaredNorm().mean());
  for (int c = 0; c < 3 && c < d.cols(); ++c) {
    r.peak_axes_ug[c] = d.col(c).cwiseAbs().maxCoeff();
    r.rms_axes_ug[c] = std::sqrt(d.col(c).squaredNorm() / static_cast<double>(n));
    r.quasi_steady_axes_ug[c] = mean[c];
    r.vibratory_peak_axes_ug[c] = v.col(c).cwiseAbs().maxCoeff();
    r.vibratory_rms_axes_ug[c] = std::sqrt(v.col(c).squaredNorm() / static_cast<double>(n));
  }
  const Psd p = welch_psd(v, fs, WelchOptions{static_cast<int>(n), 0.0});
  const BandRms b = third_octave_band_rms(p);
  for (size_t k = 0; k < b.bands.size(); ++k) {
    const double lim = requirement_ug(requirement, b.bands[k].center);
    const double ratio = b.magnitude[k] / lim;
    r.band_center_hz.push_back(b.bands[k].center);
    r.band_ratio.push_back(ratio);
    if (ratio > r.worst_band_ratio) {
      r.worst_band_ratio = ratio;
      r.worst_band_hz = b.bands[k].center;
    }
  }
  const Estimate e = thesis_estimate(name);
  r.thesis_estimate = e.text;
  r.thesis_estimate_ug = e.ug;
  r.thesis_ratio = e.ug > 0 ? r.vibratory_peak_ug / e.ug : -1.0;
  r.quasi_steady_limit_ug = kQuasiSteadyLimitUg;
  r.quasi_steady_ratio = r.quasi_steady_ug / r.quasi_steady_limit_ug;
  r.verdict = vibratory_verdict(r);
  r.quasi_steady_verdict = quasi_steady_verdict(r);
  return r;
}

TermStudy run_term_study(const Scenario& base, const TermStudyOptions& opt) {
  namespace fs = std::filesystem;
  if (opt.discard < 0 || opt.discard >= base.duration)
    throw InputError("", 0, "--discard", "must lie in [0, duration = " + std::to_string(base.duration) + " s)");
  const bool own_dir = opt.work_dir.empty();
  const fs::path dir = own_dir ? fs::temp_directory_path() / ("arisim_terms_" + std::to_string(::getpid()))
                               : fs::path(opt.work_dir);
  fs::create_directories(dir);
  const TermStudyPlan plan = term_study_plan(base);
  std::vector<std::string> names;
  for (const auto& r : plan.runs) names.push_back(r.name);
  std::vector<std::string> errors(names.size());
  std::vector<std::string> files(names.size());
  for (size_t i = 0; i < names.size(); ++i) files[i] = (dir / (names[i] + ".h5")).string();
  // each case is an independent run; a thread takes the next case until none is left
  std::vector<size_t> all(names.size());
  for (size_t i = 0; i < all.size(); ++i) all[i] = i;
  TaskQueue queue(all);
  std::mutex progress_mutex;
  int done = 0;
  run_in_threads(opt.jobs, queue, [&](size_t i) {
    try {
      RunOptions ro;
      ro.output_path = files[i];
      ro.steady = opt.steady;
      const TermRun& run = plan.runs[i];
      if (run.thesis_linear) run_thesis_to_file(run.scenario, ro);
      else run_to_file(run.scenario, ro);
    } catch (const std::exception& e) {
      errors[i] = e.what();
    }
    if (opt.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      opt.progress(++done, static_cast<int>(names.size()), names[i]);
    }
  });
  for (size_t i = 0; i < names.size(); ++i)
    if (!errors[i].empty()) throw RunError("term study case '" + names[i] + "' failed: " + errors[i]);

  TermStudy st;
  st.cases = names;
  st.discard = opt.discard;
  st.to_s = base.duration;
  st.requirement = opt.requirement;
  st.steady = opt.steady;
  if (opt.steady)
    for (const auto& f : files) {
      st.steady_residual.push_back(h5_read_number_attribute(f, "/", "steady_state_residual_relative").value_or(-1.0));
      st.steady_period.push_back(h5_read_number_attribute(f, "/", "steady_state_period").value_or(0.0));
    }
  const double fs_hz = base.output.rate;
  const long first = static_cast<long>(std::ceil(opt.discard * fs_hz - 1e-9));
  for (const auto& sig : signals_of(base)) {
    std::vector<Eigen::MatrixXd> rec(names.size());
    auto record = [&](size_t i) -> const Eigen::MatrixXd& {
      if (rec[i].size() == 0) rec[i] = h5_read_matrix(files[i], sig);
      return rec[i];
    };
    for (const TermComparison& c : plan.rows) {
      // the thesis model covers one rack: thesis_linear has no row for the others
      if (!h5_exists(files[c.subtrahend], sig) || !h5_exists(files[c.minuend], sig)) continue;
      st.rows.push_back(compare_term_case(c.name, sig, record(c.subtrahend), record(c.minuend), fs_hz, first,
                                          opt.requirement));
    }
  }
  if (own_dir) fs::remove_all(dir);
  return st;
}

std::string term_study_json(const TermStudy& st) {
  json::Json terms = json::Json::array();
  for (const auto& r : st.rows) {
    json::Json j;
    j["name"] = r.name;
    j["signal"] = r.signal;
    j["peak_ug"] = r.peak_ug;
    j["rms_ug"] = r.rms_ug;
    j["quasi_steady_ug"] = r.quasi_steady_ug;
    j["vibratory_peak_ug"] = r.vibratory_peak_ug;
    j["vibratory_rms_ug"] = r.vibratory_rms_ug;
    j["worst_band_hz"] = r.worst_band_hz;
    j["worst_band_ratio"] = r.worst_band_ratio;
    j["thesis_estimate"] = r.thesis_estimate;
    j["verdict"] = r.verdict;
    j["band_center_hz"] = json::array(r.band_center_hz);
    j["band_ratio"] = json::array(r.band_ratio);
    j["thesis_estimate_ug"] = r.thesis_estimate_ug > 0 ? json::Json(r.thesis_estimate_ug) : json::Json(nullptr);
    j["thesis_ratio"] = r.thesis_ratio >= 0 ? json::Json(r.thesis_ratio) : json::Json(nullptr);
    j["quasi_steady_limit_ug"] = r.quasi_steady_limit_ug;
    j["quasi_steady_ratio"] = r.quasi_steady_ratio;
    j["quasi_steady_verdict"] = r.quasi_steady_verdict;
    j["peak_axes_ug"] = json::array(Eigen::VectorXd(r.peak_axes_ug));
    j["rms_axes_ug"] = json::array(Eigen::VectorXd(r.rms_axes_ug));
    j["quasi_steady_axes_ug"] = json::array(Eigen::VectorXd(r.quasi_steady_axes_ug));
    j["vibratory_peak_axes_ug"] = json::array(Eigen::VectorXd(r.vibratory_peak_axes_ug));
    j["vibratory_rms_axes_ug"] = json::array(Eigen::VectorXd(r.vibratory_rms_axes_ug));
    terms.push_back(std::move(j));
  }
  json::Json o;
  o["discard_s"] = st.discard;
  o["requirement"] = st.requirement;
  json::Json win;
  win["from_s"] = st.discard;
  win["to_s"] = st.to_s;
  o["window"] = std::move(win);
  o["start"] = st.steady ? "periodic steady state" : "equilibrium";
  if (st.steady) {
    json::Json sr;
    for (size_t i = 0; i < st.cases.size() && i < st.steady_residual.size(); ++i) sr[st.cases[i]] = st.steady_residual[i];
    o["steady_state_residual_relative"] = std::move(sr);
    o["steady_state_period_s"] = st.steady_period.empty() ? 0.0 : st.steady_period[0];
  }
  o["axes"] = json::Json::array({"x", "y", "z"});
  o["quasi_steady_limit_ug"] = kQuasiSteadyLimitUg;
  o["rule"] = term_study_rule();
  o["terms"] = std::move(terms);
  return json::pretty(o);
}

std::string term_study_table(const TermStudy& st) {
  std::ostringstream o;
  char line[1024];
  std::snprintf(line, sizeof line,
                "term study: difference from the all-terms run, micro-g (1 ug = 9.80665e-6 m/s^2); requirement %s "
                "(vibratory), %g ug (quasi-steady)\n"
                "window: t = %g s to %g s (--discard %g s: the first %g s of every run are dropped)\n",
                st.requirement.c_str(), kQuasiSteadyLimitUg, st.discard, st.to_s, st.discard, st.discard);
  o << line;
  if (st.steady) {
    double worst = 0.0;
    for (double r : st.steady_residual) worst = std::max(worst, r);
    std::snprintf(line, sizeof line,
                  "start: every run at its own periodic steady state (--steady: shooting over T = %g s), largest "
                  "relative residual |P(x)-x| of the %zu starts %.2e\n",
                  st.steady_period.empty() ? 0.0 : st.steady_period[0], st.steady_residual.size(), worst);
    o << line;
  }
  std::snprintf(line, sizeof line, "%-24s %-34s %10s %10s %10s %10s %8s %9s %9s  %-58s %s\n", "term", "signal",
                "peak", "rms", "quasi-st.", "vib. rms", "band Hz", "ratio", "thesis_ug", "verdict (vibratory)",
                "quasi-steady verdict");
  o << line;
  for (const auto& r : st.rows) {
    const std::string th = r.thesis_estimate_ug > 0 ? num("%9.2g", r.thesis_estimate_ug) : std::string("        -");
    std::snprintf(line, sizeof line, "%-24s %-34s %10.3e %10.3e %10.3e %10.3e %8.4g %9.2e %s  %-58s %s\n",
                  r.name.c_str(), r.signal.c_str(), r.peak_ug, r.rms_ug, r.quasi_steady_ug, r.vibratory_rms_ug,
                  r.worst_band_hz, r.worst_band_ratio, th.c_str(), r.verdict.c_str(), r.quasi_steady_verdict.c_str());
    o << line;
  }
  o << "\n" << term_study_rule() << "\n";
  o << "thesis estimates (thesis_ug is the number where the thesis gives one):\n";
  std::vector<std::string> seen;
  for (const auto& r : st.rows) {
    if (std::find(seen.begin(), seen.end(), r.name) != seen.end()) continue;
    seen.push_back(r.name);
    o << "  " << r.name << ": " << (r.thesis_estimate.empty() ? "-" : r.thesis_estimate) << "\n";
  }
  return o.str();
}

void write_term_study(const std::string& file, const TermStudy& st) {
  const long n = static_cast<long>(st.rows.size());
  Eigen::MatrixXd m(n, 7);
  for (long i = 0; i < n; ++i) {
    const auto& r = st.rows[i];
    m.row(i) << r.peak_ug, r.rms_ug, r.quasi_steady_ug, r.vibratory_peak_ug, r.vibratory_rms_ug, r.worst_band_hz,
        r.worst_band_ratio;
  }
  h5_write_matrix(file, "/terms/table", m, "ug,ug,ug,ug,ug,Hz,1", "",
                  "rows: see /terms attribute rows; columns: peak, rms, quasi_steady, vibratory_peak, vibratory_rms "
                  "(micro-g), worst_band_hz, worst_band_ratio");
  std::string rows;
  for (const auto& r : st.rows) rows += r.name + " " + r.signal + "\n";
  h5_write_string_attribute(file, "/terms", "rows", rows);
  h5_write_string_attribute(file, "/terms", "json", term_study_json(st));
}

}  // namespace arisim::analysis
