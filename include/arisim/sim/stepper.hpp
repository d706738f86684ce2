// One integrator behind one interface: the run loop (Simulator::run) drives
// every integrator family the same way through a Stepper.
//
// A run is a sequence of segments [lo, hi] between stops (load jumps,
// controller sample instants, checkpoints; sim/simulation.cpp).  For each
// segment the loop calls
//   restart(lo, y)        start (or start again) from the state y at lo
//   set_stop_time(hi)     never step past hi
//   advance_to(t)         for every output time t in the segment: y(t)
//   derivative(t, dy)     y'(t) of the same interpolant (has_derivative())
//   finish()              integrate up to hi exactly: the state there, which
//                         starts the next segment
// Adapters, one per family:
//   DOPRI5    arisim's Dormand-Prince 5(4) (integrate/dopri5.hpp)
//   SUNDIALS  CVODE (BDF, Adams), ARKODE (ERK, DIRK, IMEX) through
//             libarisim_sundials (integrate/ode_solver.hpp)
//   ETDRK4    exponential time differencing about the model's linearisation:
//             the linear part exact, the rest sampled at four stages; fixed
//             steps of max_step, every output time a step end (stepper_etdrk4.cpp)
//   Encke     the same linear part and the known inputs' linear response
//             (the station motion) integrated exactly at every output time,
//             and only the small rest of f sampled, once per macro step of
//             max_step (several output intervals) (stepper_encke.cpp)
//   Simbody   RKM, CPodes through SimTK::TimeStepper; they run from the
//             start of the run to its end in one piece (restartable() false:
//             one restart, at the start; no stops but the output times)
// Failures are thrown as RunError.
#pragma once

#include <functional>
#include <memory>

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace SimTK {
class MultibodySystem;
class State;
}  // namespace SimTK

namespace arisim {

struct StepperCounters {
  long steps = 0;        // accepted steps, cumulative over restarts
  long rejected = 0;     // rejected steps (DOPRI5; 0 where the method does not report them)
  long evaluations = 0;  // right-hand side evaluations (Simbody: realizations)
};

class Stepper {
 public:
  virtual ~Stepper() = default;
  // Starts at (t, y); called at the start of the run and of every segment
  // after it (after a load jump, a controller sample or a checkpoint).
  virtual void restart(double t, const std::vector<double>& y) = 0;
  // The end of the current segment: no step goes past it.
  virtual void set_stop_time(double t) = 0;
  // Advances to t (at most the stop time) and returns y(t): the method's
  // interpolant when it stepped past t.  Valid until the next call.
  virtual const std::vector<double>& advance_to(double t) = 0;
  // Whether derivative() is available (the method's dense output of y').
  virtual bool has_derivative() const { return false; }
  // y'(t) of the interpolant of the last advance_to (t within its last step).
  virtual void derivative(double t, std::vector<double>& dy) const {}
  // Advances to the stop time and returns the state there.
  virtual const std::vector<double>& finish() = 0;
  // The time reached (end of the last step, or of the last advance).
  virtual double time() const = 0;
  virtual StepperCounters counters() const = 0;
  // The method's own counters in one line (SUNDIALS: Newton iterations, ...), or "".
  virtual std::string counters_text() const { return {}; }
  // Whether it can restart at a stop inside the run (false: one segment,
  // from the start of the run to its end).
  virtual bool restartable() const { return true; }
};

// y' = f(t, y) with per-component error weights.
struct StepperProblem {
  int n = 0;
  // Writes f(t, y) (n values) to dy; throws RunError when it cannot.
  std::function<void(double t, const double* y, double* dy)> rhs;
  std::vector<double> atol;  // n values
  double rtol = 1e-6;
  double max_step = 0.0;  // largest step (etdrk4: its step)
  // CVODE: Jacobian columns that do not depend on the state (OdeProblem).
  std::vector<int> constant_jacobian_columns;
  // etdrk4: where its linear part A = df/dy is taken (n values; the model's
  // initial state at t = 0 in every run, resumed or not, so that A is the same)
  double t_linear = 0.0;
  std::vector<double> y_linear;
  // encke: its substep (the output interval or a whole fraction of it: every
  // multiple of it is a substep end), the known inputs w(t) (inputs values, functions of time)
  // that drive f, and their response B = df/dw at (t_linear, y_linear)
  // (n x inputs; input_matrix adds the evaluations of f it took).  The states
  // in input_states are those whose effect on f the inputs carry (a rotor's
  // angle, with cos and sin of it as inputs): their columns of A are zero.
  double output_interval = 0.0;
  int inputs = 0;
  std::function<void(double t, double* w)> input;
  std::function<Eigen::MatrixXd(long& evaluations)> input_matrix;
  std::vector<int> input_states;
};

std::unique_ptr<Stepper> make_dopri5_stepper(const StepperProblem& p);
// std::invalid_argument when max_step is not > 0 or y_linear has not n values.
std::unique_ptr<Stepper> make_etdrk4_stepper(const StepperProblem& p);
// std::invalid_argument when max_step or output_interval is not > 0, y_linear
// has not n values or the input parts do not match `inputs`.
std::unique_ptr<Stepper> make_encke_stepper(const StepperProblem& p);
// method: one of ode_method_names() ("cvode_bdf", ...); std::invalid_argument
// for an unknown name.
std::unique_ptr<Stepper> make_sundials_stepper(const std::string& method, const StepperProblem& p);
// method "rkm" | "cpodes": Simbody's integrator on `system`, with its own
// error weights (accuracy), started from `initial` (restart copies it and sets
// its time and Y).
std::unique_ptr<Stepper> make_simbody_stepper(const std::string& method, const SimTK::MultibodySystem& system,
                                              const SimTK::State& initial, double accuracy, double max_step);

}  // namespace arisim
