// The term-significance study (`arisim terms`): how much each orbital term the
// thesis drops matters, in micro-g, where the science is.
//
// Cases: the scenario with every term on (the reference); then each term off
// in turn (tidal_gravity, centripetal, coriolis, tangential,
// gravity_gradient_torque, rotational_coupling); disturber_coupling (rotors as
// bodies in Simbody versus the prescribed imbalance force); thesis_linear (the
// thesis's Eq. 73).  Each case solves its own equilibrium.  For each case and
// signal (rack CM and science-point specific force) the difference from the
// reference is split into its quasi-steady part (the mean) and its vibratory
// part (mean removed), reported as peak and RMS (micro-g) and band by band on
// the 1/3-octave scheme as a fraction of the requirement.  Samples before
// `discard` seconds are dropped from every statistic (transients: the slowest
// passive mode decays with a time constant of ~200 s).  On a flexible station,
// two more entries measure the thesis's structural assumptions (see
// station_term_names below).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "arisim/scenario/scenario.hpp"
#include "arisim/sim/simulation.hpp"

namespace arisim::analysis {

struct TermStudyOptions {
  int jobs = 1;
  double discard = 0.0;             // [s]
  std::string requirement = "iss";  // iss | thesis
  std::string work_dir;             // where the per-case HDF5 files go ("" = a temporary folder, removed)
  // Called after each run (the reference and every case) with the runs done,
  // the total and the name of the run that finished; from the worker threads,
  // one call at a time.
  std::function<void(int done, int total, const std::string& name)> progress;
  // Every run (the reference and each case) starts at its own periodic steady
  // state (RunOptions::steady: shooting on the full model; the linear model's
  // one-period map for thesis_linear), so that no transient needs discarding.
  bool steady = false;
};

// The verdict rule (term_study_rule() prints it under the table):
//   vibratory: "negligible" when the vibratory difference's band RMS stays below
//   kNegligibleFraction of the requirement in every 1/3-octave band, else
//   "not negligible (P% of the requirement at F Hz)"; where the thesis gives a
//   number for the term and the vibratory peak exceeds kThesisFactor times it,
//   "... but above the thesis estimate xN" (N = peak / estimate).
//   quasi-steady: "negligible" when |mean difference| is below
//   kNegligibleFraction of the quasi-steady requirement (1 ug), else
//   "not negligible (P% of the 1 ug quasi-steady requirement)".
constexpr double kNegligibleFraction = 0.01;
constexpr double kThesisFactor = 10.0;

struct TermRow {
  std::string name, signal;
  double peak_ug = 0, rms_ug = 0;              // of the whole difference (vector magnitude)
  double quasi_steady_ug = 0;                  // |mean of the difference|
  double vibratory_peak_ug = 0, vibratory_rms_ug = 0;
  double worst_band_hz = 0, worst_band_ratio = 0;
  std::vector<double> band_center_hz, band_ratio;
  std::string thesis_estimate;                 // the thesis's own words/number for the term
  double thesis_estimate_ug = -1;              // numeric estimate where the thesis gives one, else -1
  std::string verdict;                         // vibratory verdict (the rule above)
  // Per axis (x, y, z of the signal's frame) beside the norms above:
  Eigen::Vector3d peak_axes_ug = Eigen::Vector3d::Zero();          // max |difference| per axis
  Eigen::Vector3d rms_axes_ug = Eigen::Vector3d::Zero();
  Eigen::Vector3d quasi_steady_axes_ug = Eigen::Vector3d::Zero();  // mean of the difference (signed)
  Eigen::Vector3d vibratory_peak_axes_ug = Eigen::Vector3d::Zero();
  Eigen::Vector3d vibratory_rms_axes_ug = Eigen::Vector3d::Zero();
  double quasi_steady_limit_ug = 1.0;
  double quasi_steady_ratio = 0;    // quasi_steady_ug / quasi_steady_limit_ug
  std::string quasi_steady_verdict;
  double thesis_ratio = -1;         // vibratory_peak_ug / thesis_estimate_ug; -1 without a thesis number
};

struct TermStudy {
  std::vector<std::string> cases;  // names, in order, the reference first ("all_terms")
  std::vector<TermRow> rows;
  double discard = 0.0;            // statistics from t = discard ...
  std::string requirement;
  double to_s = 0.0;               // ... to the end of the run, t = to_s [s]
  bool steady = false;             // every run started at its periodic steady state (TermStudyOptions::steady)
  std::vector<double> steady_residual;  // per case (cases order): largest relative |P(x) - x| of its start
  std::vector<double> steady_period;    // per case: the period T [s]
};

// The verdict rule in words (printed under the table, in the JSON as "rule").
std::string term_study_rule();
// The vibratory and quasi-steady verdicts of a row whose numbers are filled in.
std::string vibratory_verdict(const TermRow& r);
std::string quasi_steady_verdict(const TermRow& r);

const std::vector<std::string>& term_case_names();  // the fixed names, without all_terms
// One case of the study, shared with `arisim sweep` (outputs.terms):
// the scenario with the named term off (disturber_coupling: rotor model
// swapped); run_term_case runs it to ro.output_path (thesis_linear: the
// thesis's linear model).  compare_term_case compares a case's record of
// `signal` with the reference's (rows from `first` on, sample rate fs).
Scenario term_case_scenario(const Scenario& base, const std::string& name);
void run_term_case(const Scenario& base, const std::string& name, const RunOptions& ro);
TermRow compare_term_case(const std::string& name, const std::string& signal, const Eigen::MatrixXd& ref,
                          const Eigen::MatrixXd& other, double fs, long first, const std::string& requirement);

// On a flexible station (station.mode: flexible) the study adds two entries for
// the thesis's structural assumptions, each the difference of two runs of the
// same assembly with one switch of station.* changed:
//   station_feedback        two_way minus one_way coupling (station.coupling:
//                           the rack's reaction on the station's modes, assumption (a))
//   station_local_rigidity  per_node minus rigid_patch interface (station.interface:
//                           the station locally rigid at a rack's attachments, assumption (b))
// The other switch keeps the scenario's value.  None on a rigid station.
const std::vector<std::string>& station_term_names();
// The runs of a study and the rows' pairs: row `name` is the record of
// runs[minuend] minus that of runs[subtrahend], signal by signal.  runs[0] is
// the scenario as given (all_terms); a station variant equal to it reuses it.
struct TermRun {
  std::string name;        // also the case file's name
  Scenario scenario;
  bool thesis_linear = false;  // run the thesis's linear model instead of the full one
};
struct TermComparison {
  std::string name;
  size_t minuend = 0, subtrahend = 0;  // indices into TermStudyPlan::runs
};
struct TermStudyPlan {
  std::vector<TermRun> runs;
  std::vector<TermComparison> rows;
};
TermStudyPlan term_study_plan(const Scenario& base);
TermStudy run_term_study(const Scenario& base, const TermStudyOptions& opt);
std::string term_study_json(const TermStudy& st);
std::string term_study_table(const TermStudy& st);
void write_term_study(const std::string& file, const TermStudy& st);

}  // namespace arisim::analysis
