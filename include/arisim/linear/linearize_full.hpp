// Linearisation of the full nonlinear Simbody model (model/orbital_model.hpp)
// about its equilibrium, as an LTI aris::Lti with the same input and output
// names as the thesis model (linear/thesis_model.hpp), so that the two can be
// compared pair by pair with linear/freqresp.hpp.  Equations and conventions:
// docs/linear-model.md, section "Full-model linearisation".
//
// What is linearised
//   The scenario is first reduced to its time-invariant plant
//   (linearization_scenario): station sines / PSD / CSV motion, point forces and
//   "force"-model disturbers are removed, rotor ("body") disturbers are kept as
//   balanced rotors (imbalance mass 0, so the plant does not change with the
//   rotor phase), initial offsets are zeroed; a free station is made prescribed
//   when FullLinearOptions::prescribe_free_station (the default).  The
//   OrbitalModel built from it solves the equilibrium; the state is linearised
//   there at t = 0.
//
// States (SI), in this order
//   x  (n_mech = 6 per free body: every rack, then a free station)
//      [dr (3, CM translation, equilibrium axes); dth (3, the Free mobilizer's
//      1-2-3 angles = small rotation vector)] per body; with a prescribed
//      station these are z = x - T y, the motion relative to the station-fixed
//      frame that coincides with the body's equilibrium frame (the thesis's
//      z; T = rigid_map: [R_RS, -R_RS [p x]; 0, R_RS], p the rack position)
//   x' (n_mech) [v (3); w (3)]: the Free mobilizer's u reordered translation
//      first (u = [w; v] in the inboard = equilibrium axes); z' = x' - T y'
//   y, y' (6 + 6, prescribed station only): the station Bushing's q =
//      [translation of the station CM (station axes); 1-2-3 angles] reordered
//      translation first, and its qdot.  The station acceleration input is
//      integrated twice (y'' = Ty u), as in the thesis model's augmented form.
//   xc (ARIS on: the 74 states of the controller force element,
//      model/aris_force.hpp, in its order), after [x; x'] and [y; y']; with
//      several ARIS racks each controller's block in rack order
//      (FullLinearModel::controllers), every loop closed.  The
//      whole closed loop: its columns and the xc' rows are central differences
//      of the Simbody derivative like the others (the element's z-dots), with
//      a step of ~1 N of actuator force (exact: the model is linear in xc); the
//      xc' rows of B are B_c,a D_a (the controller sees its rack's CM specific
//      force and angular acceleration, for the rack of the rack.* signals
//      outputs 0-5, whose direct input dependence is D_a).  The controllers are linearised at rest.
//   A column of A and C is a central difference of [qdot; udot] and of the
//   outputs in one state (perturbing the State directly and realizing without
//   re-prescribing the station), with steps length_step [m], angle_step [rad],
//   velocity_step [m/s], rate_step [rad/s], each times step_scale, extrapolated
//   (Richardson) from the steps h and h/2: (4 D(h/2) - D(h)) / 3, so that the
//   h^2 truncation error cancels.  A y or y'
//   column moves the station and every rack together rigidly (y: the racks
//   placed exactly with setQToFitTransform, step rigid_step; y': by T), so the
//   large low-frequency y never meets a numerically cancelling pair of columns.
//
// Inputs (input_names(), SI)
//   station.accel.x|y|z     prescribed station: y''_tr += a (station axes), the
//                           whole station translating.  Free station: force
//                           m_s a at its CM (what the model's Control applies).
//   station.angaccel.x|y|z  prescribed: station rotation about the umbilical
//                           centroid c of the rack (like the thesis):
//                           y''_rot += alpha, y''_tr += [r_c x] alpha with r_c the
//                           centroid from the station CM (station axes).  Free
//                           station: torque I_s alpha.
//   rack.force.x|y|z        force in rack axes at force_point (rack axes from
//                           the CM); B and D from SimbodyMatterSubsystem::
//                           calcAcceleration with that body force alone (exact:
//                           the accelerations are linear in applied forces).
//   station.node.NAME.force.x|y|z  (flexible station, 3 per node of station.nodes,
//                           in their order, after the 9 above) force [N] at node
//                           NAME along the node's axes (the station axes moved
//                           with the node): what a point force with body: station,
//                           node: NAME applies.  B: the rigid station's
//                           accelerations (calcAcceleration, as above) and the
//                           modes' eta'' = Phi_n^T f (StationSide::modal_force).
// Outputs (output_names(), SI), computed by full_outputs()
//   rack.accel.x|y|z     specific force at the rack CM, rack axes (the formula
//                        of sim/outputs.hpp sample_body, with
//                        output.specific_force's term set; a test checks they agree)
//   rack.angaccel.x|y|z  inertial angular acceleration, rack axes (sample_body)
//   rack.pos.x|y|z       rack CM relative to the station-fixed point that
//                        coincides with it at equilibrium, rack axes [m]
//   rack.rot.x|y|z       rotation vector of the rack relative to the station [rad]
//   station.node.NAME.accel.x|y|z  (flexible station, 3 per node, after the 12)
//                        specific force at node NAME, the node's axes [m/s^2]:
//                        what an accelerometer there reads (a science point on
//                        the node records the same); its D from the rigid
//                        station's and the modes' direct accelerations
#pragma once

#include <Simbody.h>

#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/model/sample.hpp"
#include "arisim/scenario/scenario.hpp"

#include <Eigen/Dense>

#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace arisim::linear {

struct FullLinearOptions {
  int rack_index = 0;                    // the rack of the rack.* inputs and outputs
  std::optional<Vec3> force_point;       // rack.force point, rack axes [m]; unset: as the thesis model
  // More rack.force points (rack axes [m]): their B and D columns in
  // FullLinearModel::extra_force_B / extra_force_D, the same numbers as
  // linearising again with force_point there (the state matrices do not
  // depend on it), without the finite differences
  std::vector<Vec3> extra_force_points;
  std::optional<Vec3> angaccel_center;   // station.angaccel centre, rack axes [m]; unset: umbilical centroid
  bool prescribe_free_station = true;    // linearise a free station as prescribed (freqresp)
  bool rack_aris = true;                 // false: the ARIS of the rack of rack_index is left out (its loop
                                         // open: no controller, no actuator force or flex-joint stiffness)
  // Steps: roundoff in the umbilical's relative pose (absolute positions of a
  // few metres, 1e-16 relative) over the step vs the truncation error
  // (rotations), which the Richardson extrapolation makes O(h^4); with these
  // the mechanical blocks of A agree with the thesis model's to 2e-12..1.2e-10
  // relative, every term off (docs/linear-model.md).
  double length_step = 1e-4;             // [m]
  double angle_step = 1e-5;              // [rad]
  double velocity_step = 1e-4;           // [m/s]
  double rate_step = 1e-5;               // [rad/s]
  double rigid_step = 1e-3;              // [m, rad] station displacement columns (exact rigid placement)
  double step_scale = 1.0;               // multiplies every step (accuracy checks)
};

struct FullLinearModel {
  aris::Lti ss;                     // A, B, C, D as described above
  int n_mech = 0;                    // 6 per free body; states [0, 2 n_mech) are [x; x']
  bool station_states = false;       // states [2 n_mech, 2 n_mech + 12) are [y; y']
  int controller_states = 0;         // ARIS on: every controller's states (74 each) ...
  int controller_start = 0;          // ... are states [controller_start, controller_start + controller_states)
  struct ControllerBlock {
    std::string rack;                // the rack this ARIS isolates
    int start = 0, states = 0;       // its states [start, start + states)
  };
  std::vector<ControllerBlock> controllers;  // one per enabled ARIS, in rack order, contiguous
  Eigen::MatrixXd rigid_map;         // T (n_mech x 6): x = z + T y (zero without station states)
  std::vector<std::string> dofs;     // n_mech names, "rack.x" ... "rack.rx"
  std::string rack;                  // the rack of the rack.* signals
  int rack_body = -1;                // its index in OrbitalModel::bodies()
  Vec3 force_point = Vec3::Zero();
  std::vector<Eigen::MatrixXd> extra_force_B, extra_force_D;  // per extra_force_points entry: n x 3, outputs x 3
  Vec3 angaccel_center = Vec3::Zero();
  bool station_was_free = false;     // the scenario's station is free
  bool station_prescribed_for_analysis = false;  // ... and was prescribed here
  double equilibrium_residual = 0.0; // largest |udot| at the linearisation point
  Eigen::VectorXd equilibrium_outputs;  // the 12 outputs at the linearisation point (SI)
  std::vector<std::string> notes;    // what was changed for the analysis (for the CLI to print)
  Scenario scenario;                 // the scenario that was linearised
  // a flexible station's modes: states [modal_start, modal_start + modal_states)
  // are [eta; eta'] (after the controllers' states)
  int modal_start = 0, modal_states = 0;
  // A free station (no [y; y'] states): state i of ss is Y[y_index[i]] -
  // equilibrium_y[y_index[i]] of the model's Simbody state Y = [q; u; z]
  // (a sine dwell's steady start); both empty with a prescribed station.
  Eigen::VectorXd equilibrium_y;
  std::vector<int> y_index;
};

// The input and output names of the full linearisation of sc, in its order:
// input_names() and output_names(), then on a flexible station 3 per node
// (station.nodes order): station.node.NAME.force.x|y|z and
// station.node.NAME.accel.x|y|z (above).
std::vector<std::string> full_input_names(const Scenario& sc);
std::vector<std::string> full_output_names(const Scenario& sc);
// The index of a name in them.  Throws InputError(key) that says why a name is
// not there: a node channel on a rigid station, a node the station does not
// have (the known nodes listed), or an unknown name (the valid ones listed).
int full_input_index(const Scenario& sc, const std::string& name, const std::string& key = "input");
int full_output_index(const Scenario& sc, const std::string& name, const std::string& key = "output");

// The time-invariant plant of a scenario (see the header comment); `notes`
// receives one line per change.
Scenario linearization_scenario(const Scenario& sc, bool prescribe_free_station,
                                std::vector<std::string>* notes = nullptr);

// Builds the OrbitalModel of linearization_scenario(sc) and linearises it.
// Throws InputError on a bad rack index.
FullLinearModel linearize_full(const Scenario& sc, const FullLinearOptions& opt = {});

// The outputs (full_output_names() order: the 12 of output_names(), then a
// flexible station's node channels) of a sample (model/sample.hpp).
// rack_body indexes m.bodies(); the reference pose is the mobilizers' inboard
// frames (the equilibrium), so initial offsets do not shift it.
Eigen::VectorXd full_outputs(const OrbitalModel& m, int rack_body, const Sample& s);

// Stability of a linearised full model with every ARIS loop closed (and the
// station as it was linearised: prescribed, or a free body with its attitude
// hold, which couples the racks): the poles of A without the station-input
// integrators [y; y'] (A is block triangular in them).  A pole counts as
// unstable when Re p > 1e-9 max(1, |p|) (the rounding of the balanced
// eigenvalues), except the slow poles |p| < 2 n of the composite CM's orbital
// motion on a free station (Hill's equations: a double pole at 0, the along-
// track drift, and +-j n; the double pole's finite-difference copies scatter
// by ~sqrt(error of A) around 0: measured 1.1e-6 1/s = 1e-3 n on
// two_aris_racks.yaml), which may have Re p < slow_tolerance * n: by default
// 0.01 n, an e-folding time of 16 orbits, immaterial for any run.
struct FullStability {
  bool stable = true;
  double max_real = 0.0;         // largest real part of the poles that are checked against 1e-9 [1/s]
  std::complex<double> pole;     // the pole that has it [rad/s]
  double frequency_hz = 0.0;     // |Im pole| / 2 pi
  double slow_max_real = 0.0;    // largest real part of the slow poles (free station) [1/s]
  int states = 0;                // order of A
  int controllers = 0;           // closed ARIS loops
  std::string message;           // one line, for the user
};
FullStability full_loop_stability(const FullLinearModel& m, double slow_tolerance = 0.01);

// Modes of the linearised mechanical block (the [y; y'] integrators excluded):
//   undamped_hz   sqrt(eig(Kbar)) / 2 pi, Kbar = -A_xv A_vx (= M^-1 K: the
//                 stiffness part, orbital stiffness included); negative
//                 eigenvalue -> -sqrt(|.|)/2 pi
//   damped_hz     |Im lambda| / 2 pi of eig([A_xx A_xv; A_vx A_vv]), one per pair
//   damping_ratio -Re lambda / |lambda| (real pairs: as linear/modes.hpp)
//   shapes        eigenvectors of Kbar (n_mech components, dofs order), unit max
//                 abs, largest component positive.  Each list sorted by frequency.
struct FullModalResult {
  std::vector<double> undamped_hz, damped_hz, damping_ratio;
  std::vector<Eigen::VectorXd> shapes;
  std::vector<std::string> dofs;
};
FullModalResult full_modes(const FullLinearModel& m);
// {"undamped_hz": [...], "damped_hz": [...], "damping_ratio": [...], "shapes": [[...], ...], "dofs": [...]}
// as a value (keys may be added) or printed on one line with a newline.
json::Json full_modes_json(const FullModalResult& r);
void write_full_modes_json(std::ostream& os, const FullModalResult& r);

// ---------------------------------------------------------------------------
// Sine dwell on the full nonlinear model (freqresp --method sine).
//
// For each frequency f: a copy of linearization_scenario(sc) driven by one sine
// (station.accel: a station translation sine; station.angaccel: a rotation sine
// plus the translation sine [r_c x] alpha that makes it a rotation about the
// centroid; rack.force: a sine point force in rack axes at the force point;
// station.node.NAME.force: a sine point force on the station node NAME, as a
// scenario's forces[i] with body: station, node: NAME) of amplitude A; the
// input and output indices are those of full_input_names / full_output_names.
// With steady_start (default) every rack starts on the steady-state response
// of the linearised full model at t = 0 (racks[i].initial_offset / rotation /
// velocity / angular_velocity; a free station: the whole state, the station's
// and its modes' too, ModelStart::y), so the run starts
// on its periodic orbit up to the linearisation error; settle_time seconds
// (rounded up to whole periods) are then discarded and out(t) is fitted by least
// squares with c0 + a sin(wt) + b cos(wt) over fit_periods whole periods
// (samples_per_period samples each).  H = (a + j b) / A.
//   amplitude 0 (default): per frequency, A = w^2 * 1e-4 m (station.accel),
//   w^2 * 1e-5 rad (station.angaccel), max(0.01 N, m w^2 * 1e-5 m) (rack.force;
//   a node force: the same with m the station's mass):
//   small motions, well above the integrator's absolute tolerance.
// The integration is left to `run` (the sim module's Simulator; this library
// sits below it): run(model, t_end, dt, on_sample) must call on_sample at
// t = 0, dt, 2 dt, ... (Simulator::run does).
struct SineDwellPoint {
  double frequency_hz = 0.0, amplitude = 0.0;
  std::complex<double> h;         // output / input, SI
  double settle_s = 0.0, fit_s = 0.0;
  int periods = 0;
  double residual_rel = 0.0;      // RMS of the fit residual / fitted amplitude
  double dc = 0.0;                // fitted constant (quasi-steady part of the output)
};
using DwellMap = std::function<std::vector<SineDwellPoint>(size_t n, const std::function<SineDwellPoint(size_t)>& dwell)>;
struct SineOptions {
  double amplitude = 0.0;      // SI unit of the input; 0: automatic (above)
  bool steady_start = true;
  double settle_time = 0.0;    // [s] discarded (whole periods)
  int min_settle_periods = 0;  // ... and at least this many periods
  int fit_periods = 0;         // 0: max(min_fit_periods, enough periods to cover min_fit_time)
  double min_fit_time = 20.0;  // [s]
  int min_fit_periods = 2;
  int samples_per_period = 64;
  // With steady_start: sets the start state of the run (its scenario's racks[i].
  // initial_*, and the controllers' states in start.aris_states) for the sine
  // of f_hz and amplitude, in place of the linearised full model's steady state
  // (rme starts on the thesis closed loop's).  The sine is already in
  // run.station_motion.
  std::function<void(Scenario& run, ModelStart& start, double f_hz, double amplitude)> start;
  std::function<void(const SineDwellPoint&)> on_point;  // after each frequency's fit (progress)
  // How the frequencies' dwells are spread: map_dwells(n, dwell) returns
  // dwell(i) for i = 0 .. n-1, in that order, computed on any threads (or
  // processes) in any order (analysis::dwell_map: threads).  Each dwell builds
  // its own scenario copy, model and integrator, so the result is the same bit
  // for bit however they are spread.  Empty: one after the other.  With it,
  // on_point is called as dwells finish, one call at a time, but `run` and
  // `start` are called from several threads at once: whatever they write
  // outside the dwell's own model needs a lock.
  DwellMap map_dwells;
  // With steady_start: refine the start (the linear steady state, or so.start's)
  // to the periodic steady state of the nonlinear model by shooting (analysis::
  // sine_dwell's runner; sim/periodic_steady_state.hpp), so that no settling
  // is needed (settle_time 0 then suffices).
  bool shooting = false;
};
struct SineDwellResult {
  FreqResp resp;                  // SI; make_freqresp of the fitted h
  std::vector<SineDwellPoint> points;
  std::vector<std::string> notes;
};
using SimRunner = std::function<void(const OrbitalModel& model, double t_end, double dt,
                                     const std::function<void(const Sample&)>& on_sample)>;
SineDwellResult sine_dwell(const Scenario& sc, int input, int output, const std::vector<double>& freqs_hz,
                           const FullLinearOptions& lo, const SineOptions& so, const SimRunner& run);

// Least-squares fit of y ~ c0 + a sin(w t) + b cos(w t); returns (a, b, c0, rms residual).
struct SineFit {
  double a = 0.0, b = 0.0, c0 = 0.0, rms = 0.0;
};
SineFit fit_sine(const std::vector<double>& t, const std::vector<double>& y, double omega);

}  // namespace arisim::linear
