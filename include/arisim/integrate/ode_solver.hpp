// Generic ODE solver on top of SUNDIALS 6 (CVODE, ARKODE).
//
// This header deliberately has no SUNDIALS or Simbody types: the SUNDIALS
// code lives in the shared library libarisim_sundials.so, which links
// SUNDIALS' static archives with hidden visibility and exports only the
// classes and functions below (stack-notes trap 2: libSimTKmath exports
// CPodes' copies of N_V*, Dense*, Band* under SUNDIALS 6's names, so the two
// must never share a global symbol namespace).
//
// Exceptions: every failure is reported as std::runtime_error (whose type
// information lives in libstdc++, so it can be caught across the library
// boundary); the message names the SUNDIALS flag and the time reached.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#if defined(_WIN32)
#define ARISIM_SUNDIALS_API
#else
#define ARISIM_SUNDIALS_API __attribute__((visibility("default")))
#endif

namespace arisim {

// Right-hand side: ydot = f(t, y).  Return 0 on success, >0 for a recoverable
// failure (the integrator retries with a smaller step; not ArkodeErk, where
// SUNDIALS 6.4's ERKStep treats it as fatal: ARK_UNREC_RHSFUNC_ERR), <0 for a
// fatal one.
// An exception thrown from the callback is caught, the integration stops, and
// advance() rethrows the same exception.
using OdeRhs = std::function<int(double t, const double* y, double* ydot)>;

struct OdeProblem {
  int n = 0;                  // number of states
  OdeRhs rhs;                 // required
  std::vector<double> atol;   // absolute tolerances: n values, or 1 for all
  double rtol = 1e-6;         // relative tolerance
  double max_step = 0.0;      // largest internal step; 0 = no limit
  long max_steps = 1000000;   // internal steps allowed per advance() call
                              // (SUNDIALS' own default of 500 is too low)
  // Optional additive split ydot = rhs + rhs_explicit.  ArkodeImex treats
  // rhs implicitly and rhs_explicit explicitly; every other method integrates
  // the sum.  When empty, ArkodeImex treats the whole rhs implicitly (with a
  // zero explicit part).
  OdeRhs rhs_explicit;
  // CVODE only: columns j of the Jacobian df/dy that do not depend on the
  // state (f linear in y_j, e.g. an LTI controller's states).  They are
  // computed by difference quotients at the first Jacobian (after the start
  // and after each reinit) and reused; the
  // other columns are recomputed whenever CVODE asks (as its own dense DQ
  // Jacobian does, with the same increments).  Only Newton's convergence rate
  // depends on the Jacobian, not the accuracy of the solution.  Empty: CVODE's
  // own DQ Jacobian.
  std::vector<int> constant_jacobian_columns;
};

enum class OdeMethod {
  CvodeBdf,    // CVODE, variable-order BDF, Newton + dense LU (DQ Jacobian): stiff
  CvodeAdams,  // CVODE, Adams-Moulton, Newton + dense LU: non-stiff, smooth
  ArkodeErk,   // ARKODE ERKStep, explicit Runge-Kutta (default order 4)
  ArkodeDirk,  // ARKODE ARKStep, DIRK (implicit table of ARK4(3)6L[2]SA,
               // order 4, L-stable), Newton + dense LU (DQ Jacobian): stiff
  ArkodeImex   // ARKODE ARKStep, additive IMEX ARK4(3)6L[2]SA, order 4
               // (see OdeProblem::rhs_explicit)
};

class ARISIM_SUNDIALS_API OdeSolver {
 public:
  // Copies the problem; y0 has problem.n values.  Throws std::invalid_argument
  // for a bad problem and std::runtime_error if SUNDIALS setup fails.
  OdeSolver(OdeMethod method, const OdeProblem& problem, double t0, const double* y0);
  ~OdeSolver();
  OdeSolver(OdeSolver&&) noexcept;
  OdeSolver& operator=(OdeSolver&&) noexcept;
  OdeSolver(const OdeSolver&) = delete;
  OdeSolver& operator=(const OdeSolver&) = delete;

  // Advances to tout (interpolating, CV_NORMAL / ARK_NORMAL) and writes the
  // n states at tout to y.  Throws std::runtime_error naming the SUNDIALS
  // flag (e.g. CV_TOO_MUCH_WORK) and the time reached on failure.
  void advance(double tout, double* y);

  // The interpolant's time derivative at t within the last step (after
  // advance(); CVodeGetDky / ARKStepGetDky / ERKStepGetDky with k = 1).
  void derivative(double t, double* dy) const;

  double time() const;     // time of the last result (t0 after construction)
  long steps() const;      // internal steps taken, cumulative over reinit()
  long rhs_evals() const;  // calls to the user's rhs (and rhs_explicit),
                           // including Jacobian difference quotients;
                           // cumulative over reinit()
  std::string stats() const;  // one-line summary of the integrator counters
  OdeMethod method() const;
  int size() const;

  // Never integrate past t (the end of a load window: beyond it the
  // right-hand side is not the one of this segment).  Holds until reached;
  // give it again after reinit().  CVodeSetStopTime / ARKStepSetStopTime.
  void set_stop_time(double t);

  // Restarts at (t0, y0), e.g. after a discontinuity; keeps the settings.
  void reinit(double t0, const double* y0);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// "cvode_bdf", "cvode_adams", "arkode_erk", "arkode_dirk", "arkode_imex"
ARISIM_SUNDIALS_API std::vector<std::string> ode_method_names();
ARISIM_SUNDIALS_API std::string ode_method_name(OdeMethod method);
// Throws std::invalid_argument (listing the valid names) for an unknown name.
ARISIM_SUNDIALS_API OdeMethod ode_method_from_name(const std::string& name);

}  // namespace arisim
