// Frequency response of an aris::Lti: H(jw) = C (jw I - A)^-1 B + D.
// A is reduced once to Hessenberg form A = Q H Q^T (Eigen::HessenbergDecomposition);
// each frequency then costs O(n^2) per input: the elimination of the
// Hessenberg matrix (jw I - H) (adjacent-row partial pivoting) gives
//   X0 = Q (jw I - H)^-1 Q^T B,
// and kRefinementSteps steps of iterative refinement with the residual of the
// ORIGINAL system, accumulated in long double,
//   R = B - (jw I - A) X,   X += Q (jw I - H)^-1 Q^T R,
// give H(jw) = C X + D.  The refinement matters for an ARIS closed loop: its
// A spans ~1e-2 (the rack) to ~1e6 (the controller's filters), and the
// orthogonal reduction alone has an error of ~eps |A| in every entry, which
// at 0.01 Hz moved weak pairs by up to 0.22 dB (baseline_aris, every term off,
// station.accel.z -> rack.angaccel.z) against a long-double dense solve; with
// two steps the worst pair is within 4e-9 dB of it (docs/linear-model.md §4).
#pragma once

#include "arisim/json/fwd.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/units/units.hpp"

#include <Eigen/Dense>

#include <complex>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace arisim::linear {

struct FreqResp {
  std::string input, output;
  std::vector<double> frequency_hz;
  std::vector<double> magnitude;     // |H|, linear, in `units`
  std::vector<double> magnitude_db;  // 20 log10 |H|
  std::vector<double> phase_deg;     // arg H in degrees, unwrapped along frequency
  std::string units;                 // e.g. "(m/s^2)/(m/s^2)", "(m/s^2)/N"
};

class FreqRespSolver {
 public:
  explicit FreqRespSolver(const aris::Lti& ss);
  // Full matrix H(j 2 pi f), outputs x inputs.
  Eigen::MatrixXcd evaluate(double f_hz) const;
  // Column `input` of H at f: all outputs for one input.
  Eigen::VectorXcd evaluate_input(double f_hz, int input) const;
  FreqResp response(int input, int output, const std::vector<double>& freqs_hz) const;
  // Every (input, output) pair, indexed [input][output]; one solve per frequency.
  std::vector<std::vector<FreqResp>> all(const std::vector<double>& freqs_hz) const;
  const aris::Lti& state_space() const { return ss_; }

 private:
  static constexpr int kRefinementSteps = 2;
  aris::Lti ss_;
  Eigen::MatrixXcd H_;   // Hessenberg form of A (complex copy)
  Eigen::MatrixXd Q_;    // A = Q H Q^T
  Eigen::MatrixXcd QtB_; // Q^T B
  Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> A_ld_;  // A, for the residual
  // (s I - H)^-1 rhs for an upper Hessenberg H.
  Eigen::MatrixXcd solve(std::complex<double> s, const Eigen::MatrixXcd& rhs) const;
  // X = (jw I - A)^-1 B, refined (above); QtB = Q^T B.
  Eigen::MatrixXcd state_response(double w, const Eigen::MatrixXd& B, const Eigen::MatrixXcd& QtB) const;
};

// One pair; reduces A for this call (use FreqRespSolver for many pairs).
FreqResp freqresp(const aris::Lti& ss, int input_index, int output_index,
                  const std::vector<double>& freqs_hz);

// Build a FreqResp from complex samples (magnitude, dB, unwrapped phase).
FreqResp make_freqresp(const std::string& input, const std::string& output,
                       const std::vector<double>& freqs_hz,
                       const std::vector<std::complex<double>>& h);

// SI unit of a named input / output ("m/s^2", "rad/s^2", "N", "m", "rad"; the
// node channels station.node.NAME.force.* "N", station.node.NAME.accel.* "m/s^2") and of
// the pair ("(m/s^2)/N"; "1" when both are the same).
std::string si_unit(const std::string& name);
// The dimension of input `input` (parse_input_name's or full_input_index's
// index): acceleration, angular acceleration or force (rack and node forces;
// a sine amplitude's unit is checked against it).
units::Dimension input_dimension(int input);
std::string pair_units(const std::string& input, const std::string& output);

// Thesis (English) units: m/s^2 -> ft/s^2, m -> ft, N -> lbf, rad unchanged.
// scale multiplies an SI magnitude; e.g. rack.force -> rack.accel gives ft/s^2
// per lbf, so a free mass of 54.916 slug reads 20 log10(1/54.916) = -34.79 dB.
std::string thesis_unit(const std::string& name);
double thesis_scale(const std::string& input, const std::string& output);
FreqResp to_thesis_units(const FreqResp& r);

// {"frequency_hz": [...], "magnitude": [...], "magnitude_db": [...],
//  "phase_deg": [...], "units": "...", "input": "...", "output": "..."}
// as a value (keys may be added), or printed on one line with a newline,
// followed by each of `fields` as a string ("model", "loop", "rack" from the
// freqresp command).
json::Json freqresp_json(const FreqResp& r);
void write_freqresp_json(std::ostream& os, const FreqResp& r,
                         const std::vector<std::pair<std::string, std::string>>& fields = {});

// n log-spaced frequencies from f0 to f1 inclusive [Hz].
std::vector<double> logspace_hz(double f0, double f1, int n);

}  // namespace arisim::linear
