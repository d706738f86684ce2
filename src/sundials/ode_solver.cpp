// SUNDIALS 6 backend for arisim::OdeSolver (CVODE and ARKODE).
//
// This file is compiled into libarisim_sundials.so with -fvisibility=hidden
// and linked against SUNDIALS' static PIC archives with
// -Wl,--exclude-libs,ALL -Wl,-Bsymbolic, so no SUNDIALS symbol is exported
// and every SUNDIALS call made here binds to the copy inside this library,
// never to CPodes' same-named functions in libSimTKmath (stack-notes trap 2).
// Do not include Simbody headers here.

#include "arisim/integrate/ode_solver.hpp"

#include "fast_kernels.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>

namespace arisim {

namespace {

struct MethodName {
  OdeMethod method;
  const char* name;
};
constexpr MethodName kMethods[] = {
    {OdeMethod::CvodeBdf, "cvode_bdf"},     {OdeMethod::CvodeAdams, "cvode_adams"},
    {OdeMethod::ArkodeErk, "arkode_erk"},   {OdeMethod::ArkodeDirk, "arkode_dirk"},
    {OdeMethod::ArkodeImex, "arkode_imex"},
};

bool is_cvode(OdeMethod m) { return m == OdeMethod::CvodeBdf || m == OdeMethod::CvodeAdams; }

std::string fmt_double(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

// The *GetReturnFlagName functions return a malloc'ed string.
std::string flag_name(OdeMethod m, long flag) {
  char* s = nullptr;
  if (is_cvode(m)) {
    s = CVodeGetReturnFlagName(flag);
  } else if (m == OdeMethod::ArkodeErk) {
    s = ERKStepGetReturnFlagName(flag);
  } else {
    s = ARKStepGetReturnFlagName(flag);
  }
  std::string out = s ? s : ("flag " + std::to_string(flag));
  std::free(s);
  return out;
}

}  // namespace

struct OdeSolver::Impl {
  OdeMethod method;
  OdeProblem prob;
  bool split = false;  // rhs_explicit given
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  N_Vector atol = nullptr;
  N_Vector dky = nullptr;  // derivative() output
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  double t = 0.0;
  long steps_before = 0;  // steps of the integrator runs before the last reinit
  long nrhs = 0;          // calls to the user's callbacks
  std::vector<double> scratch;
  // the Jacobian with constant columns (OdeProblem::constant_jacobian_columns)
  std::vector<char> constant_col;     // per column
  std::vector<double> constant_cache;  // n x n, column-major; valid once have_constant
  bool have_constant = false;
  N_Vector ewt = nullptr;
  std::exception_ptr pending;  // exception thrown by a user callback
  std::string last_msg;        // last message from SUNDIALS' error handler

  Impl(OdeMethod m, const OdeProblem& p) : method(m), prob(p) {}
  ~Impl() { release(); }

  void release() {
    if (mem) {
      if (is_cvode(method)) {
        CVodeFree(&mem);
      } else if (method == OdeMethod::ArkodeErk) {
        ERKStepFree(&mem);
      } else {
        ARKStepFree(&mem);
      }
    }
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (atol) N_VDestroy(atol);
    if (dky) N_VDestroy(dky);
    if (ewt) N_VDestroy(ewt);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
    mem = nullptr;
    LS = nullptr;
    A = nullptr;
    atol = y = dky = ewt = nullptr;
  }

  [[noreturn]] void fail(const std::string& what, long flag) const {
    std::string msg = "arisim::OdeSolver(" + ode_method_name(method) + "): " + what;
    if (flag != 0) msg += " failed with " + flag_name(method, flag);
    msg += " at t=" + fmt_double(t);
    if (!last_msg.empty()) msg += ": " + last_msg;
    throw std::runtime_error(msg);
  }
  void check(int flag, const char* what) const {
    if (flag < 0) fail(what, flag);
  }

  // -- callbacks ------------------------------------------------------------
  // Full right-hand side (rhs + rhs_explicit when split).
  int eval_full(double tt, const double* yy, double* yd) {
    ++nrhs;
    int r = prob.rhs(tt, yy, yd);
    if (r != 0 || !split) return r;
    ++nrhs;
    r = prob.rhs_explicit(tt, yy, scratch.data());
    if (r != 0) return r;
    for (int i = 0; i < prob.n; ++i) yd[i] += scratch[i];
    return 0;
  }
  int eval_implicit(double tt, const double* yy, double* yd) {
    ++nrhs;
    return prob.rhs(tt, yy, yd);
  }
  int eval_explicit(double tt, const double* yy, double* yd) {
    if (!split) {
      std::fill(yd, yd + prob.n, 0.0);
      return 0;
    }
    ++nrhs;
    return prob.rhs_explicit(tt, yy, yd);
  }

  template <int (Impl::*F)(double, const double*, double*)>
  static int thunk(realtype tt, N_Vector yv, N_Vector ydv, void* user) {
    auto* self = static_cast<Impl*>(user);
    if (self->pending) return -1;
    try {
      return (self->*F)(tt, N_VGetArrayPointer(yv), N_VGetArrayPointer(ydv));
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }

  // Dense difference-quotient Jacobian as CVODE's cvLsDenseDQJac computes it
  // (increment max(sqrt(uround) |y_j|, min_inc / ewt_j), min_inc from |h| and
  // the weighted norm of f), except that the constant columns are taken from
  // the first evaluation.
  int jacobian(double tt, N_Vector yv, N_Vector fy, SUNMatrix J, N_Vector ftemp) {
    const int n = prob.n;
    realtype h = 0.0;
    check(CVodeGetCurrentStep(mem, &h), "CVodeGetCurrentStep");
    check(CVodeGetErrWeights(mem, ewt), "CVodeGetErrWeights");
    const double uround = std::numeric_limits<double>::epsilon(), srur = std::sqrt(uround);
    const double fnorm = N_VWrmsNorm(fy, ewt);
    const double min_inc = fnorm != 0.0 ? 1000.0 * std::abs(h) * uround * n * fnorm : 1.0;
    double* y = N_VGetArrayPointer(yv);
    const double* f0 = N_VGetArrayPointer(fy);
    const double* w = N_VGetArrayPointer(ewt);
    double* ft = N_VGetArrayPointer(ftemp);
    for (int j = 0; j < n; ++j) {
      double* col = SUNDenseMatrix_Column(J, j);
      if (have_constant && constant_col[j]) {
        std::copy(constant_cache.begin() + static_cast<long>(j) * n,
                  constant_cache.begin() + static_cast<long>(j + 1) * n, col);
        continue;
      }
      const double yj = y[j];
      // a constant column is computed once and kept: its increment is the
      // tolerance scale 1/ewt_j (not CVODE's min_inc, which the tiny first step
      // makes so small that the difference is mostly rounding); f is linear in
      // y_j there, so the larger increment costs nothing in truncation
      const double inc = constant_col[j] ? std::max(srur * std::abs(yj), 1.0 / w[j])
                                         : std::max(srur * std::abs(yj), min_inc / w[j]);
      y[j] = yj + inc;
      const int r = eval_full(tt, y, ft);
      y[j] = yj;
      if (r != 0) return r;
      for (int i = 0; i < n; ++i) col[i] = (ft[i] - f0[i]) / inc;
    }
    if (!have_constant) {
      for (int j = 0; j < n; ++j)
        if (constant_col[j]) std::copy(SUNDenseMatrix_Column(J, j), SUNDenseMatrix_Column(J, j) + n,
                                       constant_cache.begin() + static_cast<long>(j) * n);
      have_constant = true;
    }
    return 0;
  }
  static int jac_thunk(realtype tt, N_Vector yv, N_Vector fy, SUNMatrix J, void* user, N_Vector tmp1, N_Vector,
                       N_Vector) {
    auto* self = static_cast<Impl*>(user);
    if (self->pending) return -1;
    try {
      return self->jacobian(tt, yv, fy, J, tmp1);
    } catch (...) {
      self->pending = std::current_exception();
      return -1;
    }
  }

  static void err_handler(int code, const char* module, const char* function, char* msg,
                          void* user) {
    auto* self = static_cast<Impl*>(user);
    self->last_msg = std::string(module ? module : "") + "/" + (function ? function : "") +
                     ": " + (msg ? msg : "");
    (void)code;
  }

  // -- setup ----------------------------------------------------------------
  void setup(double t0, const double* y0) {
    const int n = prob.n;
    t = t0;
    check(SUNContext_Create(nullptr, &ctx), "SUNContext_Create");
    y = N_VNew_Serial(n, ctx);
    if (!y) fail("N_VNew_Serial", 0);
    detail::use_fast_vector_ops(y);  // the solvers' vectors are clones of y and inherit it (fast_kernels.hpp)
    dky = N_VClone(y);
    if (!dky) fail("N_VClone", 0);
    std::copy(y0, y0 + n, N_VGetArrayPointer(y));
    const bool vector_atol = prob.atol.size() > 1;
    if (vector_atol) {
      atol = N_VNew_Serial(n, ctx);
      if (!atol) fail("N_VNew_Serial", 0);
      std::copy(prob.atol.begin(), prob.atol.end(), N_VGetArrayPointer(atol));
    }
    const double atol_s = prob.atol.empty() ? 0.0 : prob.atol[0];
    // Adams in CVODE also needs a nonlinear solver; Newton with the dense DQ
    // Jacobian is CVODE's default and robust, so every method but ERK gets one.
    if (method != OdeMethod::ArkodeErk) {
      A = SUNDenseMatrix(n, n, ctx);
      if (!A) fail("SUNDenseMatrix", 0);
      LS = detail::fast_dense_solver(y, A, ctx);  // dense LU, optimised (fast_kernels.hpp)
      if (!LS) fail("fast_dense_solver", 0);
    }

    switch (method) {
      case OdeMethod::CvodeBdf:
      case OdeMethod::CvodeAdams: {
        mem = CVodeCreate(method == OdeMethod::CvodeBdf ? CV_BDF : CV_ADAMS, ctx);
        if (!mem) fail("CVodeCreate", 0);
        check(CVodeSetErrHandlerFn(mem, &Impl::err_handler, this), "CVodeSetErrHandlerFn");
        check(CVodeInit(mem, &Impl::thunk<&Impl::eval_full>, t0, y), "CVodeInit");
        check(CVodeSetUserData(mem, this), "CVodeSetUserData");
        check(vector_atol ? CVodeSVtolerances(mem, prob.rtol, atol)
                          : CVodeSStolerances(mem, prob.rtol, atol_s),
              "CVode tolerances");
        check(CVodeSetLinearSolver(mem, LS, A), "CVodeSetLinearSolver");  // DQ Jacobian
        if (!prob.constant_jacobian_columns.empty()) {
          constant_col.assign(n, 0);
          for (int j : prob.constant_jacobian_columns)
            if (j >= 0 && j < n) constant_col[j] = 1;
          constant_cache.assign(static_cast<size_t>(n) * static_cast<size_t>(n), 0.0);
          ewt = N_VClone(y);
          if (!ewt) fail("N_VClone", 0);
          check(CVodeSetJacFn(mem, &Impl::jac_thunk), "CVodeSetJacFn");
        }
        check(CVodeSetMaxNumSteps(mem, prob.max_steps), "CVodeSetMaxNumSteps");
        if (prob.max_step > 0) check(CVodeSetMaxStep(mem, prob.max_step), "CVodeSetMaxStep");
        break;
      }
      case OdeMethod::ArkodeErk: {
        mem = ERKStepCreate(&Impl::thunk<&Impl::eval_full>, t0, y, ctx);
        if (!mem) fail("ERKStepCreate", 0);
        check(ERKStepSetErrHandlerFn(mem, &Impl::err_handler, this), "ERKStepSetErrHandlerFn");
        check(ERKStepSetUserData(mem, this), "ERKStepSetUserData");
        check(vector_atol ? ERKStepSVtolerances(mem, prob.rtol, atol)
                          : ERKStepSStolerances(mem, prob.rtol, atol_s),
              "ERKStep tolerances");
        check(ERKStepSetMaxNumSteps(mem, prob.max_steps), "ERKStepSetMaxNumSteps");
        if (prob.max_step > 0) check(ERKStepSetMaxStep(mem, prob.max_step), "ERKStepSetMaxStep");
        break;
      }
      case OdeMethod::ArkodeDirk:
      case OdeMethod::ArkodeImex: {
        if (method == OdeMethod::ArkodeDirk) {
          mem = ARKStepCreate(nullptr, &Impl::thunk<&Impl::eval_full>, t0, y, ctx);
          // The implicit table of ARK4(3)6L[2]SA (stiffly accurate, L-stable;
          // the same one ArkodeImex uses), not ARKStep's default DIRK
          // SDIRK-5-3-4, whose embedded error estimate throttles stiff
          // problems: y' = -1e4 (y - cos t) to t = 10 at rtol 1e-6 took 6760
          // steps with SDIRK-5-3-4 and 291 with this table (BDF: 178).
          if (mem) {
            check(ARKStepSetTableName(mem, "ARKODE_ARK436L2SA_DIRK_6_3_4", "ARKODE_ERK_NONE"),
                  "ARKStepSetTableName");
          }
        } else {
          mem = ARKStepCreate(&Impl::thunk<&Impl::eval_explicit>,
                              &Impl::thunk<&Impl::eval_implicit>, t0, y, ctx);
        }
        if (!mem) fail("ARKStepCreate", 0);
        check(ARKStepSetErrHandlerFn(mem, &Impl::err_handler, this), "ARKStepSetErrHandlerFn");
        check(ARKStepSetUserData(mem, this), "ARKStepSetUserData");
        check(vector_atol ? ARKStepSVtolerances(mem, prob.rtol, atol)
                          : ARKStepSStolerances(mem, prob.rtol, atol_s),
              "ARKStep tolerances");
        check(ARKStepSetLinearSolver(mem, LS, A), "ARKStepSetLinearSolver");  // DQ Jacobian
        // Rebuild the Newton matrix I - gamma*J every step (J itself is still
        // reused for up to 51 steps).  With ARKStep's default (every 20 steps,
        // or when gamma changed by 20 %), the modified Newton iteration on an
        // oscillatory problem passes its convergence test with errors far
        // above the tolerance, which the embedded error estimate cannot see:
        // measured on x'' = -4x to t = 10, max error 2.2e-5 at rtol = 1e-10
        // (1.8e-3 at 1e-6) with the default, 2.6e-11 (2.9e-7) with this.
        check(ARKStepSetLSetupFrequency(mem, 1), "ARKStepSetLSetupFrequency");
        check(ARKStepSetMaxNumSteps(mem, prob.max_steps), "ARKStepSetMaxNumSteps");
        if (prob.max_step > 0) check(ARKStepSetMaxStep(mem, prob.max_step), "ARKStepSetMaxStep");
        break;
      }
    }
  }

  long raw_steps() const {
    long ns = 0;
    if (is_cvode(method)) {
      CVodeGetNumSteps(mem, &ns);
    } else if (method == OdeMethod::ArkodeErk) {
      ERKStepGetNumSteps(mem, &ns);
    } else {
      ARKStepGetNumSteps(mem, &ns);
    }
    return ns;
  }
};

OdeSolver::OdeSolver(OdeMethod method, const OdeProblem& problem, double t0, const double* y0) {
  if (problem.n <= 0) throw std::invalid_argument("arisim::OdeSolver: problem.n must be > 0");
  if (!problem.rhs) throw std::invalid_argument("arisim::OdeSolver: problem.rhs is empty");
  if (!y0) throw std::invalid_argument("arisim::OdeSolver: y0 is null");
  if (problem.atol.size() != 1 && problem.atol.size() != static_cast<size_t>(problem.n)) {
    throw std::invalid_argument("arisim::OdeSolver: atol must have 1 or n=" +
                                std::to_string(problem.n) + " values, has " +
                                std::to_string(problem.atol.size()));
  }
  for (double a : problem.atol) {
    if (!(a >= 0.0)) throw std::invalid_argument("arisim::OdeSolver: atol must be >= 0");
  }
  if (!(problem.rtol >= 0.0)) throw std::invalid_argument("arisim::OdeSolver: rtol must be >= 0");
  if (problem.max_steps <= 0) throw std::invalid_argument("arisim::OdeSolver: max_steps must be > 0");
  if (!(problem.max_step >= 0.0)) throw std::invalid_argument("arisim::OdeSolver: max_step must be >= 0");
  for (int i = 0; i < problem.n; ++i) {
    if (!std::isfinite(y0[i])) {
      throw std::invalid_argument("arisim::OdeSolver: y0[" + std::to_string(i) + "] is not finite");
    }
  }
  impl_ = std::make_unique<Impl>(method, problem);
  impl_->split = static_cast<bool>(problem.rhs_explicit);
  impl_->scratch.assign(problem.n, 0.0);
  impl_->setup(t0, y0);
}

OdeSolver::~OdeSolver() = default;
OdeSolver::OdeSolver(OdeSolver&&) noexcept = default;
OdeSolver& OdeSolver::operator=(OdeSolver&&) noexcept = default;

void OdeSolver::advance(double tout, double* y) {
  Impl& m = *impl_;
  const int n = m.prob.n;
  double* yv = N_VGetArrayPointer(m.y);
  if (tout == m.t) {
    std::copy(yv, yv + n, y);
    return;
  }
  m.last_msg.clear();
  m.pending = nullptr;
  double tret = m.t;
  int flag = 0;
  const char* what = "";
  if (is_cvode(m.method)) {
    flag = CVode(m.mem, tout, m.y, &tret, CV_NORMAL);
    what = "CVode";
  } else if (m.method == OdeMethod::ArkodeErk) {
    flag = ERKStepEvolve(m.mem, tout, m.y, &tret, ARK_NORMAL);
    what = "ERKStepEvolve";
  } else {
    flag = ARKStepEvolve(m.mem, tout, m.y, &tret, ARK_NORMAL);
    what = "ARKStepEvolve";
  }
  m.t = tret;
  std::copy(yv, yv + n, y);  // the last state reached, also on failure
  if (m.pending) {
    std::exception_ptr e = m.pending;
    m.pending = nullptr;
    std::rethrow_exception(e);
  }
  if (flag < 0) {
    m.fail(std::string(what) + " (tout=" + fmt_double(tout) + ")", flag);
  }
}

void OdeSolver::derivative(double t, double* dy) const {
  Impl& m = *impl_;
  t = std::min(t, m.t);  // an output time a rounding error past a stop time is the stop time
  const int n = m.prob.n;
  N_Vector d = m.dky;
  int flag = 0;
  const char* what = "";
  if (is_cvode(m.method)) {
    flag = CVodeGetDky(m.mem, t, 1, d);
    what = "CVodeGetDky";
  } else if (m.method == OdeMethod::ArkodeErk) {
    flag = ERKStepGetDky(m.mem, t, 1, d);
    what = "ERKStepGetDky";
  } else {
    flag = ARKStepGetDky(m.mem, t, 1, d);
    what = "ARKStepGetDky";
  }
  if (flag < 0) m.fail(std::string(what) + " (t=" + fmt_double(t) + ")", flag);
  const double* dv = N_VGetArrayPointer(d);
  std::copy(dv, dv + n, dy);
}

void OdeSolver::set_stop_time(double t) {
  Impl& m = *impl_;
  if (is_cvode(m.method)) m.check(CVodeSetStopTime(m.mem, t), "CVodeSetStopTime");
  else if (m.method == OdeMethod::ArkodeErk) m.check(ERKStepSetStopTime(m.mem, t), "ERKStepSetStopTime");
  else m.check(ARKStepSetStopTime(m.mem, t), "ARKStepSetStopTime");
}

double OdeSolver::time() const { return impl_->t; }
long OdeSolver::steps() const { return impl_->steps_before + impl_->raw_steps(); }
long OdeSolver::rhs_evals() const { return impl_->nrhs; }
OdeMethod OdeSolver::method() const { return impl_->method; }
int OdeSolver::size() const { return impl_->prob.n; }

std::string OdeSolver::stats() const {
  const Impl& m = *impl_;
  std::ostringstream os;
  os << ode_method_name(m.method) << ": t=" << m.t << " steps=" << steps()
     << " rhs_evals=" << m.nrhs;
  long etf = 0, nni = 0, ncf = 0, nje = 0, nls = 0, nfe = 0, nfi = 0, nfels = 0, att = 0;
  if (is_cvode(m.method)) {
    CVodeGetNumRhsEvals(m.mem, &nfe);
    CVodeGetNumLinRhsEvals(m.mem, &nfels);
    CVodeGetNumErrTestFails(m.mem, &etf);
    CVodeGetNumNonlinSolvIters(m.mem, &nni);
    CVodeGetNumNonlinSolvConvFails(m.mem, &ncf);
    CVodeGetNumJacEvals(m.mem, &nje);
    CVodeGetNumLinSolvSetups(m.mem, &nls);
    os << " | since init: nfe=" << nfe << " nfe_jac=" << nfels << " err_test_fails=" << etf
       << " newton_iters=" << nni << " newton_conv_fails=" << ncf << " jac_evals=" << nje
       << " lin_setups=" << nls;
  } else if (m.method == OdeMethod::ArkodeErk) {
    ERKStepGetNumRhsEvals(m.mem, &nfe);
    ERKStepGetNumStepAttempts(m.mem, &att);
    ERKStepGetNumErrTestFails(m.mem, &etf);
    os << " | since init: nfe=" << nfe << " step_attempts=" << att << " err_test_fails=" << etf;
  } else {
    ARKStepGetNumRhsEvals(m.mem, &nfe, &nfi);
    ARKStepGetNumLinRhsEvals(m.mem, &nfels);
    ARKStepGetNumStepAttempts(m.mem, &att);
    ARKStepGetNumErrTestFails(m.mem, &etf);
    ARKStepGetNumNonlinSolvIters(m.mem, &nni);
    ARKStepGetNumNonlinSolvConvFails(m.mem, &ncf);
    ARKStepGetNumJacEvals(m.mem, &nje);
    ARKStepGetNumLinSolvSetups(m.mem, &nls);
    os << " | since init: nfe=" << nfe << " nfi=" << nfi << " nfi_jac=" << nfels
       << " step_attempts=" << att << " err_test_fails=" << etf << " newton_iters=" << nni
       << " newton_conv_fails=" << ncf << " jac_evals=" << nje << " lin_setups=" << nls;
  }
  return os.str();
}

void OdeSolver::reinit(double t0, const double* y0) {
  Impl& m = *impl_;
  const int n = m.prob.n;
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(y0[i])) {
      throw std::invalid_argument("arisim::OdeSolver::reinit: y0[" + std::to_string(i) +
                                  "] is not finite");
    }
  }
  m.steps_before += m.raw_steps();
  // the constant Jacobian columns are computed again at the restart's first
  // Jacobian, so that a run resumed at a restart repeats the uninterrupted one
  m.have_constant = false;
  std::copy(y0, y0 + n, N_VGetArrayPointer(m.y));
  m.t = t0;
  m.last_msg.clear();
  m.pending = nullptr;
  if (is_cvode(m.method)) {
    m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  } else if (m.method == OdeMethod::ArkodeErk) {
    m.check(ERKStepReInit(m.mem, &Impl::thunk<&Impl::eval_full>, t0, m.y), "ERKStepReInit");
  } else if (m.method == OdeMethod::ArkodeDirk) {
    m.check(ARKStepReInit(m.mem, nullptr, &Impl::thunk<&Impl::eval_full>, t0, m.y),
            "ARKStepReInit");
  } else {
    m.check(ARKStepReInit(m.mem, &Impl::thunk<&Impl::eval_explicit>,
                          &Impl::thunk<&Impl::eval_implicit>, t0, m.y),
            "ARKStepReInit");
  }
}

std::vector<std::string> ode_method_names() {
  std::vector<std::string> out;
  for (const auto& m : kMethods) out.emplace_back(m.name);
  return out;
}

std::string ode_method_name(OdeMethod method) {
  for (const auto& m : kMethods) {
    if (m.method == method) return m.name;
  }
  return "unknown";
}

OdeMethod ode_method_from_name(const std::string& name) {
  for (const auto& m : kMethods) {
    if (name == m.name) return m.method;
  }
  std::string valid;
  for (const auto& m : kMethods) valid += std::string(valid.empty() ? "" : ", ") + m.name;
  throw std::invalid_argument("unknown ODE method '" + name + "' (valid: " + valid + ")");
}

}  // namespace arisim
