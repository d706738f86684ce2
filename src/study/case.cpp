// One case of a sweep: load, run, summarise into a row of numbers.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>

#include "arisim/analysis/analyze.hpp"
#include "arisim/analysis/term_study.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/model/aris_stability.hpp"
#include "arisim/scenario/check_sampling.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/study/sweep.hpp"
#include "arisim/units/units.hpp"


namespace arisim::study {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string signal_group(const std::string& sig) {
  std::string s = sig;
  for (char& c : s)
    if (c == '/') c = '_';
  return s;
}

int n_bands() { return static_cast<int>(analysis::requirement_bands().size()); }

// The node at `segs` below n, or an undefined node.  Read-only: YAML::Node's
// operator[] and operator= would insert into or rewrite the tree.
YAML::Node walk(const YAML::Node& n, const std::vector<std::string>& segs, size_t i = 0) {
  if (i == segs.size()) return n;
  if (!n.IsDefined() || n.IsNull()) return YAML::Node(YAML::NodeType::Undefined);
  const std::string& s = segs[i];
  if (s[0] == '[') {
    const size_t k = std::stoul(s.substr(1, s.size() - 2));
    if (!n.IsSequence() || k >= n.size()) return YAML::Node(YAML::NodeType::Undefined);
    return walk(n[k], segs, i + 1);
  }
  if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node c = n[s];
  if (!c) return YAML::Node(YAML::NodeType::Undefined);
  return walk(c, segs, i + 1);
}

bool as_number(const YAML::Node& n, double& v) {
  if (!n.IsScalar()) return false;
  const std::string s = n.Scalar();
  if (s == "true") return v = 1.0, true;
  if (s == "false") return v = 0.0, true;
  try {
    v = units::parse_quantity(s).value;
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The parameter's SI value as the case ran: from the resolved scenario (JSON
// keys are the YAML keys) when the key is there, else the given value read
// with its unit (orbit.altitude, k_translation, ...).  NaN when not numeric.
std::vector<double> param_values(const YAML::Node& resolved, const std::string& key, const std::string& given,
                                 int width) {
  std::vector<double> out(width, kNaN);
  if (given.empty()) return out;
  YAML::Node n = walk(resolved, split_key(key));
  if (!n.IsDefined() || n.IsNull()) {
    try {
      n.reset(YAML::Load(given));
    } catch (const YAML::Exception&) {
      return out;
    }
  }
  if (n.IsSequence()) {
    for (int i = 0; i < width && i < static_cast<int>(n.size()); ++i) as_number(n[i], out[i]);
  } else if (width == 1) {
    as_number(n, out[0]);
  }
  return out;
}

long first_row(double discard, double fs) { return static_cast<long>(std::ceil(discard * fs - 1e-9)); }

// The summary of one signal, appended to `row`: quasi_steady_ug (3), band_rms_ug (45),
// worst_band_ratio, worst_band_hz.
void summarise_signal(const std::string& file, const std::string& dataset, const SweepSpec& sp,
                      std::vector<double>& row) {
  const Eigen::MatrixXd tm = h5_read_matrix(file, "/time");
  const Eigen::MatrixXd f = h5_read_matrix(file, dataset);
  const double fs = (tm.rows() - 1) / (tm(tm.rows() - 1, 0) - tm(0, 0));
  const long first = first_row(sp.outputs.discard, fs);
  const long n = tm.rows() - first;
  analysis::AnalysisOptions ao;
  ao.requirement = sp.outputs.requirement;
  const analysis::SignalAnalysis a =
      analysis::analyze_signal(tm.col(0).tail(n), f.bottomRows(n), ao, nullptr, file, dataset);
  for (int c = 0; c < 3; ++c) row.push_back(c < a.mean_ug.size() ? a.mean_ug[c] : kNaN);
  std::vector<double> bands(n_bands(), kNaN);
  for (size_t k = 0; k < a.bands.bands.size(); ++k)
    bands[a.bands.bands[k].index - analysis::kFirstRequirementBand] = a.band_rms_ug[static_cast<Eigen::Index>(k)];
  row.insert(row.end(), bands.begin(), bands.end());
  row.push_back(a.worst >= 0 ? a.ratio[a.worst] : kNaN);
  row.push_back(a.worst >= 0 ? a.band_center_hz[a.worst] : kNaN);
}

// The largest actuator force of every ARIS controller of the run (one column
// whatever their number: the peak over all of them).
double peak_actuator_force(const std::string& file, const SweepSpec& sp, const Scenario& sc) {
  const std::vector<const ArisSpec*> on = enabled_aris(sc);
  const Eigen::MatrixXd tm = h5_read_matrix(file, "/time");
  const double fs = (tm.rows() - 1) / (tm(tm.rows() - 1, 0) - tm(0, 0));
  const long first = first_row(sp.outputs.discard, fs);
  double peak = kNaN;
  for (const ArisSpec* a : on) {
    const std::string ds = aris_output_group(on.size(), a->rack) + "/actuator_force";
    if (!h5_exists(file, ds)) continue;
    const Eigen::MatrixXd u = h5_read_matrix(file, ds);
    const double p = u.bottomRows(u.rows() - first).cwiseAbs().maxCoeff();
    peak = std::isnan(peak) ? p : std::max(peak, p);
  }
  return peak;
}

}  // namespace

double stability_margin(const Scenario& sc) {
  if (enabled_aris(sc).empty()) return kNaN;
  return aris_loop_stability(sc).max_real;
}

std::vector<Column> table_columns(const SweepSpec& sp) {
  std::vector<Column> cols;
  for (size_t k = 0; k < sp.param_keys.size(); ++k)
    cols.push_back({"param/" + sp.param_keys[k], sp.param_width[k], sp.param_units[k],
                    "value of " + sp.param_keys[k] + " the case ran with, SI"});
  for (size_t s = 0; s < sp.outputs.signals.size(); ++s) {
    const std::string g = "summary/" + signal_group(sp.outputs.signals[s]) + "/";
    const std::string src = sp.outputs.datasets[s] + ", samples from discard_s on";
    cols.push_back({g + "quasi_steady_ug", 3, "ug", "quasi-steady level: mean of each axis of " + src});
    cols.push_back({g + "band_rms_ug", n_bands(), "ug",
                    "1/3-octave band RMS of the vector magnitude of " + src +
                        " at /cases/band_center_hz (NaN: band not resolved)"});
    cols.push_back({g + "worst_band_ratio", 1, "1", "max over the resolved bands of band RMS / requirement"});
    cols.push_back({g + "worst_band_hz", 1, "Hz", "centre of the band with the worst ratio"});
    for (const auto& t : sp.outputs.terms)
      cols.push_back({g + "term_ratio/" + t, 1, "1",
                      "worst band ratio (to the requirement) of the difference between the case with " + t +
                          " off and the case"});
  }
  cols.push_back({"summary/peak_actuator_force_n", 1, "N",
                  "max over samples and the 8 actuators of |u_j| (/aris/actuator_force; with several ARIS racks, over all of /aris/RACK/actuator_force); NaN without ARIS"});
  cols.push_back({"summary/stability_margin", 1, "1/s",
                  "max real part of the ARIS closed-loop poles (< 0: stable); NaN without ARIS"});
  return cols;
}

int row_width(const std::vector<Column>& cols) {
  int w = 0;
  for (const auto& c : cols) w += c.width;
  return w;
}

CaseResult run_case(const SweepSpec& sp, size_t id, const std::string& work_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  CaseResult r;
  r.id = static_cast<long>(id);
  const SweepCase& c = sp.cases.at(id);
  std::vector<double> row;
  const std::string file = (fs::path(work_dir) / (c.name + ".h5")).string();
  std::vector<std::string> scratch;
  try {
    const Scenario sc = load_scenario(sp.base_path, sp.case_overrides(id));
    check_sampling(sc);  // a case whose excitation would alias fails like any bad case (its notes are not needed)
    const YAML::Node resolved = YAML::Load(scenario_to_json(sc));
    for (size_t k = 0; k < sp.param_keys.size(); ++k) {
      const auto v = param_values(resolved, sp.param_keys[k], c.values[k], sp.param_width[k]);
      row.insert(row.end(), v.begin(), v.end());
    }
    RunOptions ro;
    ro.output_path = file;
    if (!sp.outputs.time_histories) scratch.push_back(file);
    run_to_file(sc, ro);
    std::vector<std::string> term_files;
    for (const auto& t : sp.outputs.terms) {
      RunOptions tro;
      tro.output_path = (fs::path(work_dir) / (c.name + "." + t + ".h5")).string();
      scratch.push_back(tro.output_path);
      analysis::run_term_case(sc, t, tro);
      term_files.push_back(tro.output_path);
    }
    for (size_t s = 0; s < sp.outputs.datasets.size(); ++s) {
      const std::string& ds = sp.outputs.datasets[s];
      summarise_signal(file, ds, sp, row);
      if (!term_files.empty()) {
        const Eigen::MatrixXd ref = h5_read_matrix(file, ds);
        const long first = first_row(sp.outputs.discard, sc.output.rate);
        for (size_t k = 0; k < term_files.size(); ++k)
          row.push_back(analysis::compare_term_case(sp.outputs.terms[k], ds, ref, h5_read_matrix(term_files[k], ds),
                                                    sc.output.rate, first, sp.outputs.requirement)
                            .worst_band_ratio);
      }
    }
    row.push_back(enabled_aris(sc).empty() ? kNaN : peak_actuator_force(file, sp, sc));
    row.push_back(stability_margin(sc));
    r.status = "ok";
  } catch (const std::exception& e) {
    r.status = g_stop_signal.load() ? "interrupted" : std::string("failed: ") + e.what();
  }
  std::error_code ec;
  for (const auto& f : scratch) fs::remove(f, ec);
  const int w = row_width(table_columns(sp));
  if (r.status != "ok") {  // the parameters are kept when the case loaded; the summary is NaN
    int np = 0;
    for (int wk : sp.param_width) np += wk;
    if (static_cast<int>(row.size()) > np) row.resize(np);
  }
  row.resize(w, kNaN);
  r.values = std::move(row);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace arisim::study
