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
// passive mode decays with a time constant of ~200 s).
#pragma once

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
};

struct TermRow {
  std::string name, signal;
  double peak_ug = 0, rms_ug = 0;              // of the whole difference (vector magnitude)
  double quasi_steady_ug = 0;                  // |mean of the difference|
  double vibratory_peak_ug = 0, vibratory_rms_ug = 0;
  double worst_band_hz = 0, worst_band_ratio = 0;
  std::vector<double> band_center_hz, band_ratio;
  std::string thesis_estimate;                 // the thesis's own words/number for the term
  double thesis_estimate_ug = -1;              // numeric estimate where the thesis gives one, else -1
  std::string verdict;
};

struct TermStudy {
  std::vector<std::string> cases;  // names, in order, the reference first ("all_terms")
  std::vector<TermRow> rows;
  double discard = 0.0;
  std::string requirement;
};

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
TermStudy run_term_study(const Scenario& base, const TermStudyOptions& opt);
std::string term_study_json(const TermStudy& st);
std::string term_study_table(const TermStudy& st);
void write_term_study(const std::string& file, const TermStudy& st);

}  // namespace arisim::analysis
