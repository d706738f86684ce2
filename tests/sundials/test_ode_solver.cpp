// arisim::OdeSolver (libarisim_sundials.so): accuracy of every method against
// exact solutions, error reporting, reinit, the IMEX split and step limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "arisim/integrate/ode_solver.hpp"

using arisim::OdeMethod;
using arisim::OdeProblem;
using arisim::OdeSolver;

namespace {

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

const std::vector<OdeMethod> kAll = {OdeMethod::CvodeBdf, OdeMethod::CvodeAdams,
                                     OdeMethod::ArkodeErk, OdeMethod::ArkodeDirk,
                                     OdeMethod::ArkodeImex};

OdeProblem decay_problem(double rtol, double atol) {
  OdeProblem p;
  p.n = 1;
  p.rhs = [](double, const double* y, double* yd) {
    yd[0] = -y[0];
    return 0;
  };
  p.atol = {atol};
  p.rtol = rtol;
  return p;
}

constexpr double kOmega = 2.0;  // x'' = -w^2 x, x(0)=1, v(0)=0

OdeProblem oscillator_problem(double rtol, double atol) {
  OdeProblem p;
  p.n = 2;
  p.rhs = [](double, const double* y, double* yd) {
    yd[0] = y[1];
    yd[1] = -kOmega * kOmega * y[0];
    return 0;
  };
  p.atol = {atol, atol * kOmega};  // per-component (CVodeSVtolerances path)
  p.rtol = rtol;
  return p;
}

// Integrates to t = 10 through outputs every 0.5 and returns the largest error
// against the exact solution seen at the outputs.
double decay_error(OdeMethod m, double rtol, double atol, long* steps = nullptr) {
  OdeProblem p = decay_problem(rtol, atol);
  double y0 = 1.0, y = 0.0;
  OdeSolver s(m, p, 0.0, &y0);
  double err = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.5 * k;
    s.advance(t, &y);
    EXPECT_DOUBLE_EQ(s.time(), t);
    err = std::max(err, std::abs(y - std::exp(-t)));
  }
  if (steps) *steps = s.steps();
  return err;
}

double oscillator_error(OdeMethod m, double rtol, double atol) {
  OdeProblem p = oscillator_problem(rtol, atol);
  const double y0[2] = {1.0, 0.0};
  double y[2];
  OdeSolver s(m, p, 0.0, y0);
  double err = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.5 * k;
    s.advance(t, y);
    err = std::max(err, std::abs(y[0] - std::cos(kOmega * t)));
    err = std::max(err, std::abs(y[1] + kOmega * std::sin(kOmega * t)) / kOmega);
  }
  return err;
}

class EveryMethod : public ::testing::TestWithParam<OdeMethod> {};

std::string param_name(const ::testing::TestParamInfo<OdeMethod>& info) {
  return arisim::ode_method_name(info.param);
}

}  // namespace

// (1) y' = -y to t = 10.  Local error control at rtol gives a global error of
// a modest multiple of rtol*max|y| (= rtol here, since |y| <= 1); and the
// error must shrink when the tolerance is tightened.
TEST_P(EveryMethod, DecayMatchesExpWithinTolerance) {
  const double loose = decay_error(GetParam(), 1e-6, 1e-10);
  const double tight = decay_error(GetParam(), 1e-10, 1e-14);
  EXPECT_LT(loose, 50 * 1e-6) << arisim::ode_method_name(GetParam());
  EXPECT_LT(tight, 50 * 1e-10) << arisim::ode_method_name(GetParam());
  EXPECT_LT(tight, loose);
  RecordProperty("err_rtol_1e-6", sci(loose));
  RecordProperty("err_rtol_1e-10", sci(tight));
}

// (1) Harmonic oscillator (w = 2, about 3.2 periods) to t = 10.  Phase error
// accumulates over the periods, hence the larger factor.
TEST_P(EveryMethod, OscillatorMatchesCosineWithinTolerance) {
  const double loose = oscillator_error(GetParam(), 1e-6, 1e-9);
  const double tight = oscillator_error(GetParam(), 1e-10, 1e-13);
  EXPECT_LT(loose, 200 * 1e-6) << arisim::ode_method_name(GetParam());
  EXPECT_LT(tight, 200 * 1e-10) << arisim::ode_method_name(GetParam());
  EXPECT_LT(tight, loose);
}

// The default step limit is 1e6 per advance() (SUNDIALS' 500 is too low):
// 2000 steps in one call must pass.
TEST_P(EveryMethod, DefaultStepLimitAllowsLongCalls) {
  OdeProblem p = decay_problem(1e-8, 1e-12);
  p.max_step = 1e-3;
  double y0 = 1.0, y = 0.0;
  OdeSolver s(GetParam(), p, 0.0, &y0);
  ASSERT_NO_THROW(s.advance(2.0, &y));
  EXPECT_GE(s.steps(), 2000);
  EXPECT_NEAR(y, std::exp(-2.0), 1e-6);
}

TEST_P(EveryMethod, TooSmallStepLimitThrowsWithFlagAndTime) {
  OdeProblem p = decay_problem(1e-8, 1e-12);
  p.max_step = 1e-3;
  p.max_steps = 100;
  double y0 = 1.0, y = 0.0;
  OdeSolver s(GetParam(), p, 0.0, &y0);
  try {
    s.advance(1.0, &y);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("TOO_MUCH_WORK"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t="), std::string::npos) << msg;
    EXPECT_NE(msg.find(arisim::ode_method_name(GetParam())), std::string::npos) << msg;
  }
  // It stopped after about 100 steps of at most 1e-3, and reports where.
  EXPECT_GT(s.time(), 0.05);
  EXPECT_LT(s.time(), 0.2);
  EXPECT_NEAR(y, std::exp(-s.time()), 1e-6);
}

TEST_P(EveryMethod, FatalRhsFailureThrowsRhsFuncFail) {
  OdeProblem p = decay_problem(1e-8, 1e-12);
  p.rhs = [](double t, const double* y, double* yd) {
    yd[0] = -y[0];
    return t > 0.5 ? -1 : 0;
  };
  double y0 = 1.0, y = 0.0;
  OdeSolver s(GetParam(), p, 0.0, &y0);
  try {
    s.advance(1.0, &y);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("RHSFUNC_FAIL"), std::string::npos) << e.what();
  }
}

TEST_P(EveryMethod, ExceptionFromRhsIsRethrown) {
  OdeProblem p = decay_problem(1e-8, 1e-12);
  p.rhs = [](double t, const double* y, double* yd) -> int {
    if (t > 0.5) throw std::logic_error("boom from rhs");
    yd[0] = -y[0];
    return 0;
  };
  double y0 = 1.0, y = 0.0;
  OdeSolver s(GetParam(), p, 0.0, &y0);
  EXPECT_THROW(s.advance(1.0, &y), std::logic_error);
}

TEST_P(EveryMethod, ReinitAfterDiscontinuity) {
  OdeProblem p = decay_problem(1e-9, 1e-13);
  double y0 = 1.0, y = 0.0;
  OdeSolver s(GetParam(), p, 0.0, &y0);
  s.advance(5.0, &y);
  EXPECT_NEAR(y, std::exp(-5.0), 1e-7);
  const long steps_before = s.steps();
  const long evals_before = s.rhs_evals();
  EXPECT_GT(steps_before, 0);
  EXPECT_GT(evals_before, steps_before);
  double jump = 2.0;  // state jumps from e^-5 to 2 at t = 5
  s.reinit(5.0, &jump);
  EXPECT_DOUBLE_EQ(s.time(), 5.0);
  s.advance(6.0, &y);
  EXPECT_NEAR(y, 2.0 * std::exp(-1.0), 1e-7);
  EXPECT_GT(s.steps(), steps_before);  // cumulative over reinit
  EXPECT_GT(s.rhs_evals(), evals_before);
  EXPECT_NE(s.stats().find("steps="), std::string::npos) << s.stats();
}

TEST_P(EveryMethod, RecoverableRhsFailureIsRetried) {
  // The rhs refuses the first few evaluations beyond t = 2 (as a model might
  // for an out-of-range state); the integrator must cut the step and go on.
  // Exception: ERKStep in SUNDIALS 6.4 cannot recover from an rhs failure
  // (it reports ARK_UNREC_RHSFUNC_ERR), so there the failure must be reported.
  int refusals = 0;
  OdeProblem p = decay_problem(1e-8, 1e-12);
  p.rhs = [&refusals](double t, const double* y, double* yd) {
    yd[0] = -y[0];
    if (t > 2.0 && refusals < 3) {
      ++refusals;
      return 1;
    }
    return 0;
  };
  double y0 = 1.0, y = 0.0;
  OdeSolver s(GetParam(), p, 0.0, &y0);
  if (GetParam() == OdeMethod::ArkodeErk) {
    try {
      s.advance(4.0, &y);
      FAIL() << "ERKStep recovered; update the documentation in ode_solver.hpp";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("ARK_UNREC_RHSFUNC_ERR"), std::string::npos)
          << e.what();
    }
    return;
  }
  ASSERT_NO_THROW(s.advance(4.0, &y));
  EXPECT_EQ(refusals, 3);
  EXPECT_NEAR(y, std::exp(-4.0), 1e-6);
}

TEST_P(EveryMethod, AdvanceToCurrentTimeReturnsState) {
  OdeProblem p = decay_problem(1e-8, 1e-12);
  double y0 = 0.75, y = 0.0;
  OdeSolver s(GetParam(), p, 1.0, &y0);
  s.advance(1.0, &y);
  EXPECT_EQ(y, 0.75);
  EXPECT_EQ(s.time(), 1.0);
}

INSTANTIATE_TEST_SUITE_P(Sundials, EveryMethod, ::testing::ValuesIn(kAll), param_name);

TEST(OdeSolver, MethodNamesRoundTrip) {
  const std::vector<std::string> expected = {"cvode_bdf", "cvode_adams", "arkode_erk",
                                             "arkode_dirk", "arkode_imex"};
  EXPECT_EQ(arisim::ode_method_names(), expected);
  for (const auto& name : arisim::ode_method_names()) {
    EXPECT_EQ(arisim::ode_method_name(arisim::ode_method_from_name(name)), name);
  }
  try {
    arisim::ode_method_from_name("rk45");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cvode_bdf"), std::string::npos) << e.what();
  }
}

TEST(OdeSolver, RejectsBadProblems) {
  double y0[2] = {1.0, 0.0};
  OdeProblem p = oscillator_problem(1e-6, 1e-9);
  p.atol = {1e-9, 1e-9, 1e-9};
  EXPECT_THROW(OdeSolver(OdeMethod::CvodeBdf, p, 0.0, y0), std::invalid_argument);
  p = oscillator_problem(1e-6, 1e-9);
  p.rhs = nullptr;
  EXPECT_THROW(OdeSolver(OdeMethod::CvodeBdf, p, 0.0, y0), std::invalid_argument);
  p = oscillator_problem(1e-6, 1e-9);
  p.n = 0;
  EXPECT_THROW(OdeSolver(OdeMethod::CvodeBdf, p, 0.0, y0), std::invalid_argument);
  p = oscillator_problem(1e-6, 1e-9);
  y0[1] = std::nan("");
  EXPECT_THROW(OdeSolver(OdeMethod::ArkodeErk, p, 0.0, y0), std::invalid_argument);
}

// IMEX with a real split: y' = -y as (-0.9 y, implicit) + (-0.1 y, explicit);
// every other method integrates the sum of the two.
TEST(OdeSolver, ImexSplitAndSumForOtherMethods) {
  for (OdeMethod m : kAll) {
    int n_implicit = 0, n_explicit = 0;
    OdeProblem p = decay_problem(1e-9, 1e-13);
    p.rhs = [&n_implicit](double, const double* y, double* yd) {
      ++n_implicit;
      yd[0] = -0.9 * y[0];
      return 0;
    };
    p.rhs_explicit = [&n_explicit](double, const double* y, double* yd) {
      ++n_explicit;
      yd[0] = -0.1 * y[0];
      return 0;
    };
    double y0 = 1.0, y = 0.0;
    OdeSolver s(m, p, 0.0, &y0);
    s.advance(3.0, &y);
    EXPECT_NEAR(y, std::exp(-3.0), 1e-7) << arisim::ode_method_name(m);
    EXPECT_GT(n_explicit, 0) << arisim::ode_method_name(m);
    EXPECT_EQ(s.rhs_evals(), n_implicit + n_explicit) << arisim::ode_method_name(m);
    if (m == OdeMethod::ArkodeImex) {
      // The implicit part is also evaluated for the DQ Jacobian and Newton.
      EXPECT_GT(n_implicit, n_explicit);
    } else {
      EXPECT_EQ(n_implicit, n_explicit) << arisim::ode_method_name(m);
    }
  }
}

// Stiff problem y' = -1e4 (y - cos t): the implicit methods take far fewer
// steps than the explicit one, which is stability-limited (h < ~3e-4).
TEST(OdeSolver, StiffProblemImplicitMethodsTakeFewSteps) {
  std::map<OdeMethod, long> steps;
  for (OdeMethod m : kAll) {
    OdeProblem p;
    p.n = 1;
    p.rhs = [](double t, const double* y, double* yd) {
      yd[0] = -1e4 * (y[0] - std::cos(t));
      return 0;
    };
    p.atol = {1e-10};
    p.rtol = 1e-6;
    double y0 = 1.0, y = 0.0;
    OdeSolver s(m, p, 0.0, &y0);
    s.advance(10.0, &y);
    // Slow manifold: y = (1e8 cos t + 1e4 sin t) / (1e8 + 1).
    const double exact = (1e8 * std::cos(10.0) + 1e4 * std::sin(10.0)) / (1e8 + 1.0);
    EXPECT_NEAR(y, exact, 1e-5) << arisim::ode_method_name(m);
    steps[m] = s.steps();
  }
  EXPECT_GT(steps[OdeMethod::ArkodeErk], 10000);
  EXPECT_LT(steps[OdeMethod::CvodeBdf], 2000);
  EXPECT_LT(steps[OdeMethod::ArkodeDirk], 2000);
  EXPECT_LT(steps[OdeMethod::ArkodeImex], 2000);
}

TEST(OdeSolver, MoveKeepsSolverUsable) {
  OdeProblem p = decay_problem(1e-9, 1e-13);
  double y0 = 1.0, y = 0.0;
  OdeSolver a(OdeMethod::CvodeBdf, p, 0.0, &y0);
  a.advance(1.0, &y);
  OdeSolver b(std::move(a));
  b.advance(2.0, &y);
  EXPECT_NEAR(y, std::exp(-2.0), 1e-7);
}

// derivative(t) between steps is the interpolant's slope: on x'' = -w^2 x it
// must match the exact velocity and acceleration (-w sin wt, -w^2 cos wt) to
// the order of the solution error, at output times that are not step ends.
TEST(OdeSolver, DerivativeMatchesExactSlopeBetweenSteps) {
  for (OdeMethod m : kAll) {
    OdeSolver s(m, oscillator_problem(1e-9, 1e-11), 0.0, std::vector<double>{1.0, 0.0}.data());
    double worst = 0.0;
    std::vector<double> y(2), dy(2);
    for (int k = 1; k <= 40; ++k) {
      const double t = 0.123 * k;
      s.advance(t, y.data());
      s.derivative(t, dy.data());
      worst = std::max(worst, std::abs(dy[0] - (-kOmega * std::sin(kOmega * t))));
      worst = std::max(worst, std::abs(dy[1] - (-kOmega * kOmega * std::cos(kOmega * t))) / kOmega);
    }
    std::printf("%s: max slope error %.2e (w = %g)\n", arisim::ode_method_name(m).c_str(), worst, kOmega);
    EXPECT_LT(worst, 1e-5) << arisim::ode_method_name(m);
    EXPECT_GT(worst, 0.0) << arisim::ode_method_name(m) << ": an interpolant is not exact";
  }
}

// constant_jacobian_columns (CVODE): a stiff linear pair (y1, y2) driven by a
// nonlinear first state.  With the two linear columns marked constant the
// solution is the same to the tolerance and every Jacobian after the first
// costs one evaluation instead of three; marking the nonlinear column too
// (wrongly) leaves the solution right: only Newton's convergence depends on it.
TEST(OdeSolver, ConstantJacobianColumnsKeepTheSolutionAndSaveEvaluations) {
  auto problem = [](std::vector<int> constant) {
    OdeProblem p;
    p.n = 3;
    p.rhs = [](double t, const double* y, double* yd) {
      yd[0] = -std::sin(y[0]) + std::cos(t);  // nonlinear in y0
      yd[1] = -1e3 * y[1] + 1e3 * y[0] + 10.0 * y[2];  // linear in y1, y2
      yd[2] = -2e3 * y[2] + y[1];
      return 0;
    };
    p.atol = {1e-10, 1e-10, 1e-10};
    p.rtol = 1e-8;
    p.constant_jacobian_columns = std::move(constant);
    return p;
  };
  auto run = [&](std::vector<int> constant, long* evals) {
    const std::vector<double> y0 = {0.3, 0.0, 0.0};
    OdeSolver s(OdeMethod::CvodeBdf, problem(std::move(constant)), 0.0, y0.data());
    std::vector<double> y(3);
    s.advance(20.0, y.data());
    *evals = s.rhs_evals();
    return y;
  };
  long e_dq = 0, e_const = 0, e_wrong = 0;
  const std::vector<double> a = run({}, &e_dq), b = run({1, 2}, &e_const), c = run({0, 1, 2}, &e_wrong);
  std::printf("rhs evaluations: CVODE's DQ Jacobian %ld, columns 1-2 constant %ld, all marked %ld\n", e_dq, e_const,
              e_wrong);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b[i], a[i], 1e-7 * (1.0 + std::abs(a[i]))) << i;
    EXPECT_NEAR(c[i], a[i], 1e-7 * (1.0 + std::abs(a[i]))) << i;
  }
  EXPECT_LT(e_const, e_dq);
}
