// The encke stepper (sim/stepper.hpp, stepper_encke.cpp) on problems with a
// closed form or a tight reference: the known input's linear response is
// exact, the deviation's macro step has the order of its exponential Adams
// corrector, and the step is not bound by the input's frequency.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "arisim/sim/stepper.hpp"
#include "stiff_forced.hpp"

namespace {

// x' = A x + b u(t) with u a quintic in t (the encke input polynomial's
// degree), A stiff (eigenvalues -1, -3e4); the input is the known input, so
// f - A x - B w is zero and the result is the exact solution to rounding.
TEST(EnckeStepper, ExactForAQuinticKnownInputOnAStiffLinearSystem) {
  auto u = [](double t) { return 1 + t - 0.5 * t * t + 0.2 * t * t * t - 0.03 * std::pow(t, 4) + 0.002 * std::pow(t, 5); };
  arisim::StepperProblem p;
  p.n = 2;
  p.rhs = [u](double t, const double* y, double* dy) {
    dy[0] = -y[0] + y[1] + u(t);
    dy[1] = -3e4 * y[1] + 2 * u(t);
  };
  p.atol = {1e-9, 1e-9};
  p.rtol = 1e-9;
  p.output_interval = 0.5;
  p.max_step = 1.0;
  p.y_linear = {0.0, 0.0};
  p.inputs = 1;
  p.input = [u](double t, double* w) { w[0] = u(t); };
  p.input_matrix = [](long&) { return Eigen::MatrixXd(Eigen::Vector2d(1.0, 2.0)); };
  auto st = arisim::make_encke_stepper(p);
  st->restart(0.0, {1.0, -1.0});
  st->set_stop_time(5.0);
  std::vector<double> at_2_5 = st->advance_to(2.5);  // a substep end inside a macro step
  const std::vector<double> y = st->finish();
  EXPECT_EQ(st->counters().steps, 5);
  // the closed form: the augmented exponential of [A b 0...; 0 N] with N the
  // shift of u's Taylor coefficients (u^(k) / k! at 0)
  const double c[6] = {1, 1, -0.5, 0.2, -0.03, 0.002};
  auto exact = [&](double T) {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(8, 8);
    M(0, 0) = -1, M(0, 1) = 1, M(1, 1) = -3e4;
    M(0, 2) = 1, M(1, 2) = 2;                          // b times w0 = u
    for (int k = 1; k < 6; ++k) M(1 + k, 2 + k) = k;  // w_{k-1}' = k w_k, w_k = coefficient of t^k
    Eigen::VectorXd x0(8);
    x0 << 1, -1, c[0], c[1], c[2], c[3], c[4], c[5];
    return Eigen::VectorXd((M * T).exp() * x0);
  };
  const Eigen::VectorXd x5 = exact(5.0), x25 = exact(2.5);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(y[i], x5[i], 1e-11 * std::abs(x5[i])) << i;
    EXPECT_NEAR(at_2_5[i], x25[i], 1e-11 * std::abs(x25[i])) << i;
  }
}

// y(t_end) of the stiff forced problem (stiff_forced.hpp), its forcing a
// known input, with encke's substep and macro step
std::vector<double> stiff_forced_end(const StiffForced& c, double substep, double macro, double t_end) {
  return StiffForced::end_state(*arisim::make_encke_stepper(c.with_known_input(substep, macro)), t_end);
}

// Third order in the macro step (the quadratic of the corrector; the deviation
// M = -eps x^3 depends on y): the error against dopri5 at 1e-12 falls by more
// than 2^2.5 per halving from 0.1 s to 0.0125 s (at lam H up to 2000), with
// substeps of 0.0125 s.  Measured orders and errors are printed.  Without the corrector's
// quadratic term (a2 = 0) the order is 2.00 at every halving and the test
// fails.
TEST(EnckeStepper, ThirdOrderInTheMacroStepOnAStiffForcedNonlinearProblem) {
  const StiffForced c;
  const double t_end = 10.0;
  const std::vector<double> ref = c.reference_end(t_end);
  std::vector<double> err;
  for (double H : {0.2, 0.1, 0.05, 0.025, 0.0125}) {
    const std::vector<double> y = stiff_forced_end(c, 0.0125, H, t_end);
    err.push_back(std::max(std::abs(y[0] - ref[0]), std::abs(y[1] - ref[1])));
  }
  for (size_t i = 0; i + 1 < err.size(); ++i) {
    const double order = std::log2(err[i] / err[i + 1]);
    std::printf("encke macro step %.4f s: error %.3e, observed order %.2f\n", 0.2 / std::exp2(i), err[i], order);
    if (i > 0) EXPECT_GT(order, 2.5) << "halving " << i;  // the first is not yet asymptotic (2.05)
  }
  EXPECT_LT(err.back(), 1e-7);
}

// The macro step is bound by the deviation, not by the input: a forcing at
// W = 60 rad/s (10 Hz) taken as a known input, macro steps of 0.2 s (two
// forcing periods), substeps of 0.01 s (output every 0.1 periods).  The
// error against dopri5 at 1e-12 is below 1e-6 of the response, where the
// same macro step with the forcing left in M (no known input) is off by
// orders of magnitude more.
TEST(EnckeStepper, TheKnownInputDoesNotBindTheMacroStep) {
  StiffForced c;
  c.W = 60.0;
  c.F = 100.0;  // a response of about F / W^2 ~ 0.03
  c.eps = 0.05;
  const double t_end = 5.0;
  const std::vector<double> ref = c.reference_end(t_end);
  const std::vector<double> y = stiff_forced_end(c, 0.01, 0.2, t_end);
  const double scale = std::max(std::abs(ref[0]), 1e-3);
  const double err = std::abs(y[0] - ref[0]) / scale;
  // the forcing in M instead: no known input, f unchanged
  arisim::StepperProblem p = c.with_known_input(0.01, 0.2);
  p.inputs = 0;
  p.input = nullptr;
  p.input_matrix = nullptr;
  auto st = arisim::make_encke_stepper(p);
  st->restart(0.0, {0.0, 0.0, 0.0});
  st->set_stop_time(t_end);
  const double err_in_m = std::abs(st->finish()[0] - ref[0]) / scale;
  std::printf("10 Hz forcing, macro step 0.2 s: relative error %.3e as a known input, %.3e in M\n", err, err_in_m);
  EXPECT_LT(err, 1e-6);
  EXPECT_GT(err_in_m, 1e3 * err);
}

TEST(EnckeStepper, NeedsItsStepsALinearisationPointAndWholeInputs) {
  StiffForced c;
  arisim::StepperProblem p = c.with_known_input(0.01, 0.1);
  p.output_interval = 0.0;
  EXPECT_THROW(arisim::make_encke_stepper(p), std::invalid_argument);
  p = c.with_known_input(0.01, 0.0);
  EXPECT_THROW(arisim::make_encke_stepper(p), std::invalid_argument);
  p = c.with_known_input(0.01, 0.1);
  p.y_linear = {0.0};
  EXPECT_THROW(arisim::make_encke_stepper(p), std::invalid_argument);
  p = c.with_known_input(0.01, 0.1);
  p.input_matrix = nullptr;
  EXPECT_THROW(arisim::make_encke_stepper(p), std::invalid_argument);
}

}  // namespace
