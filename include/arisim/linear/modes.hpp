// Modes of the thesis model (Sec. 8.2; Appendix D).
//   undamped_hz:   sqrt(eig(M^-1 K)) / 2 pi with K = K_umb + Kx (no C, no G);
//                  an eigenvalue w^2 < 0 (unstable) is reported as -sqrt(|w^2|)/2pi.
//   damped_hz:     |Im lambda| / 2 pi, lambda the eigenvalues of the rack block
//                  A_zz = [0, I; -M^-1 K, -M^-1 (C_umb + G)] (the [y; y'] input
//                  integrators of an augmented state-space are excluded);
//                  one per conjugate pair (overdamped pairs: 0 Hz).
//   damping_ratio: -Re lambda / |lambda| (overdamped pair: -(l1 + l2) / 2 sqrt(l1 l2)).
//   shapes:        undamped mode shapes (6-vectors [dr; dth]) scaled to unit max
//                  abs, sign such that the largest component is positive.
// Each list is sorted by its own frequency.
#pragma once

#include <complex>

#include "arisim/json/fwd.hpp"
#include "arisim/linear/thesis_model.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace arisim::linear {

struct ModalResult {
  std::vector<double> undamped_hz;
  std::vector<double> damped_hz;
  std::vector<double> damping_ratio;
  std::vector<Vec6> shapes;  // shapes[j] belongs to undamped_hz[j]
};

ModalResult modes(const ThesisModel& m);

// {"undamped_hz": [...], "damped_hz": [...], "damping_ratio": [...], "shapes": [[...], ...]}
// as a value a caller may add keys to (json::line prints it), or printed on one
// line with a newline.
json::Json modes_json(const ModalResult& r);
void write_modes_json(std::ostream& os, const ModalResult& r);

// Damped frequencies [Hz] and damping ratios from the eigenvalues of a
// second-order system's first-order form, sorted by frequency.
void damped_modes(const std::vector<std::complex<double>>& eigenvalues, std::vector<double>& damped_hz,
                  std::vector<double>& damping_ratio);

// Poles of a closed loop (or any LTI system) as modes.  The eigenvalues of A
// restricted to the states `keep` (a block that the others do not feed: e.g.
// without the [y; y'] input integrators), one per conjugate pair (Im >= 0; a
// real pole on its own), sorted by |lambda|:
//   natural_hz = |lambda| / 2 pi, damped_hz = |Im lambda| / 2 pi,
//   damping_ratio = -Re lambda / |lambda| (a real pole: +-1),
//   participation = sum over k in `group` of |l_jk r_kj| / sum over all k
//     (r_j the right eigenvector, l_j the left one with l_j r_j = 1: the share
//     of the group's states in the mode, independent of the states' units),
//   shapes = the `shape` components of r_j over its largest-magnitude one
//     (real part: for a lightly damped mode the shape, unit max abs),
//   shares[p] = the participation of parts[p] (as participation, for each
//     group of states in `parts`).
// `group`, `shape` and `parts` index the full state vector and must lie in `keep`.
struct LoopModalResult {
  std::vector<std::complex<double>> poles;
  std::vector<double> natural_hz, damped_hz, damping_ratio, participation;
  std::vector<Eigen::VectorXd> shapes;
  std::vector<std::vector<double>> shares;  // [part][mode]
};
LoopModalResult loop_modes(const aris::Lti& ss, const std::vector<int>& keep, const std::vector<int>& group,
                           const std::vector<int>& shape, const std::vector<std::vector<int>>& parts = {});

// Modes as the `modes` command reports them (analysis/views.hpp view_modes):
// either the undamped list (shapes belong to it) and the damped list, each in
// its own order (poles false), or closed-loop poles, every list in one order
// (poles true, participation filled).
struct ModeTable {
  std::string model, loop, rack;          // "thesis" | "linearized"; "closed" | "open"; rack name
  std::vector<double> undamped_hz, damped_hz, damping_ratio, participation;
  std::vector<Eigen::VectorXd> shapes;
  std::vector<std::string> dofs;          // the components of each shape
  bool poles = false;
  // A flexible station (poles true): each mode's share of participation in
  // each part of the system (part_names: "station", "rack", "controller";
  // shares[part][mode]) and the part with the largest share (dominant[mode]).
  std::vector<std::string> part_names, dominant;
  std::vector<std::vector<double>> shares;
};
// {"model", "loop", "rack", "undamped_hz", "damped_hz", "damping_ratio", "shapes", "dofs"
//  [, "participation"][, "dominant": ["station" | "rack" | "controller", ...],
//  "share": {"station": [...], "rack": [...], "controller": [...]}]}
void write_mode_table_json(std::ostream& os, const ModeTable& t);

// The four keys both modal JSON outputs share: "undamped_hz", "damped_hz",
// "damping_ratio", "shapes" (an object a caller adds its own keys to).
json::Json modal_json(const std::vector<double>& undamped_hz, const std::vector<double>& damped_hz,
                      const std::vector<double>& damping_ratio, const std::vector<Eigen::VectorXd>& shapes);

}  // namespace arisim::linear
