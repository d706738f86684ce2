// The periodic steady state of a periodically forced model, by shooting: the
// state x* at t = 0 with x* = P(x*), P the one-period map (integrate the full
// nonlinear model, every term the scenario has on, from t = 0 to T).  Newton
// on P:  x <- x - (M - I)^-1 (P(x) - x), with M the monodromy matrix of the
// full model linearised about its quiet equilibrium (linear/linearize_full.hpp:
// M = expm(A T) over the states the search solves for) and P evaluated by the
// nonlinear model, so that the iteration converges to the nonlinear orbit and
// the residual |P(x) - x| is measured, not assumed.
//
// The forcing must be periodic (forcing_period): station sines, sine point
// forces and constant-speed rotors whose frequencies share a common period T
// (at most max_period), steps on from t = 0, nothing starting or ramping
// after t = 0, no random or CSV station input, no sampled ARIS controller
// (a discrete controller or accelerometer noise), a circular reference
// orbit.  Anything else is refused (InputError naming the key, with how to
// get a steady state another way: a long transient discarded).
//
// What is solved for (the unknowns): every rack's q and u (the Free
// mobilizer's 1-2-3 angles, translation, angular velocity and velocity about
// its equilibrium frame), a free station's q and u, and every ARIS
// controller's states.  Not solved for: a prescribed station (its motion is
// the input) and the rotors (prescribed speed: the angle after one period is
// the angle at the start plus Omega T, a whole number of turns; the rotor
// group's residual is |q(T) - q(0) - Omega T|).  A free station's orbital
// drift (the composite CM's neutral along-track direction, Hill's equations)
// makes M - I singular: such directions (singular values of the tolerance-scaled M - I below 1e-7 of the
// largest) are left where they start and named in the notes.
//
// The linear models (`run --model thesis|linearized`) have their own affine
// one-period map; linear_periodic_start solves it with the same Newton step
// (exact in one step for an affine map), see sim/thesis_run.hpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "arisim/io/recorder.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

// The common period T [s] of the scenario's forcing (see above); InputError
// when it is not periodic or its common period exceeds max_period.  Constant
// forcing (no sine, no rotor): constant_period (the map over any T has the
// equilibrium-like steady state as its fixed point).
struct ForcingPeriod {
  double period = 0.0;              // [s]
  std::vector<double> frequencies;  // [Hz] every line the forcing has
  bool constant = false;            // no periodic line at all
};
ForcingPeriod forcing_period(const Scenario& sc, double max_period = 1000.0, double constant_period = 10.0);

struct SteadyStateOptions {
  double max_period = 1000.0;   // [s] longest common period accepted
  int max_iterations = 8;       // Newton steps
  // Converged when every unknown's |P(x) - x| is below its tolerance
  //   max(rel_tol * (largest |x| of its group), abs_factor * the integrator's absolute tolerance of it).
  // Newton steps go on while that scaled residual at least halves (until the
  // one-period map's own noise floor, which can lie below the integrator's
  // absolute tolerance: 1e-16 m against 1e-15 m on baseline_passive at
  // accuracy 1e-12), or max_iterations.  A slow mode with multiplier
  // lambda = exp(-T / tau) turns a residual r into a state error
  // r / (1 - lambda) (20x for the 211 s mode at T = 10 s).
  double rel_tol = 1e-9;
  double abs_factor = 100.0;
  // Stop at the first evaluation within the tolerance instead (a sine dwell:
  // its fit needs the start only that well, and each evaluation costs a period).
  bool stop_when_converged = false;
  // With on_sample: every evaluation of P (0, 1, ...) reports its state at
  // t = 0 (its start) and every sample_interval seconds up to T (a divisor of
  // T, e.g. T / 64), so that a caller can use the evaluation that started at
  // the returned state (PeriodicSteadyState::evaluation) as its first period
  // instead of integrating it again.
  double sample_interval = 0.0;  // [s]; 0: T
  std::function<void(int evaluation, double t, const std::vector<double>& y)> on_sample;
};

// One group of states and its residual |P(x) - x| (infinity norm).
struct StateGroupResidual {
  std::string name;      // "rack position", "rack rotation", "rack velocity", "rack angular velocity",
                         // "station ..." (free), "aris rack controller", "rotor NAME angle"
  std::string unit;      // m, rad, m/s, rad/s, "controller units" (mixed)
  double absolute = 0.0; // max |P(x) - x| over the group [unit]
  double scale = 0.0;    // max of |x|, |P(x)| and the integrator's absolute tolerance over the group [unit]
  double relative = 0.0; // absolute / scale (0 when scale is 0)
};

struct PeriodicSteadyState {
  double period = 0.0;                  // T [s]
  int iterations = 0;                   // Newton steps taken
  int evaluation = 0;                   // the evaluation of P (0-based) that started at y
  bool converged = false;
  std::vector<double> y;                // the whole Simbody state Y = [q; u; z] at t = 0 (ModelStart::y)
  std::vector<StateGroupResidual> groups;
  double residual_absolute = 0.0;       // largest group absolute residual (mixed units: see groups)
  double residual_relative = 0.0;       // largest group relative residual
  std::vector<double> history;          // the largest relative residual after each evaluation of P
  int unknowns = 0;
  double wall_seconds = 0.0;
  std::vector<std::string> notes;
  // One line: "periodic steady state: T = 10 s, 2 Newton steps, residual 3.1e-12 relative (...)".
  std::string summary() const;
  // The same as JSON (groups, history).
  std::string json() const;
};

// Shooting on the model of `sc` started as `start` says (its initial state is
// the first guess: the equilibrium, or a linear steady start).  Throws
// InputError for non-periodic forcing, RunError when the integration fails.
PeriodicSteadyState periodic_steady_state(const Scenario& sc, const SteadyStateOptions& opt = {},
                                          const ModelStart& start = {});
// The same on a model already built (its initial state the first guess).
PeriodicSteadyState periodic_steady_state(const OrbitalModel& model, const SteadyStateOptions& opt = {});

// The root attributes of a run started there: steady_state_period [s],
// steady_state_iterations, steady_state_converged (1/0),
// steady_state_residual_relative, steady_state_residual_absolute and
// steady_state (the JSON of json()).
void write_steady_state_attributes(Recorder& rec, const PeriodicSteadyState& st);

// The generic Newton step on an affine or nonlinear one-period map, for the
// linear models: x0 the first guess, P the map, M its Jacobian; the entries
// in `fixed` keep their first-guess values (the station integrators of a
// linear model).  Returns the solved x; *residual (if given) receives
// max |P(x) - x| over the entries not fixed.
Eigen::VectorXd linear_periodic_start(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& P,
                                      const Eigen::MatrixXd& M, const Eigen::VectorXd& x0,
                                      const std::vector<bool>& fixed, double* residual = nullptr);

}  // namespace arisim
