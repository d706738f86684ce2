// The Stepper adapters (sim/stepper.hpp) and the stop schedule
// (sim/stop_schedule.hpp), driven the way Simulator::run drives them, against
// the harmonic oscillator's exact solution.
#include <gtest/gtest.h>

#include <Simbody.h>

#include <Eigen/Dense>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "arisim/sim/stepper.hpp"
#include "arisim/sim/stop_schedule.hpp"
#include "stiff_forced.hpp"

namespace {

constexpr double kOmega = 2.0 * M_PI * 0.5;  // 0.5 Hz oscillator [rad/s]

// x'' = -w^2 x as y = [x, x'].
arisim::StepperProblem oscillator(double rtol) {
  arisim::StepperProblem p;
  p.n = 2;
  p.rhs = [](double, const double* y, double* dy) {
    dy[0] = y[1];
    dy[1] = -kOmega * kOmega * y[0];
  };
  p.atol = {rtol, rtol};
  p.rtol = rtol;
  p.max_step = 0.1;
  return p;
}

// Exact motion from x(t0) = x0, x'(t0) = v0.
double exact_x(double t, double t0, double x0, double v0) {
  return x0 * std::cos(kOmega * (t - t0)) + v0 / kOmega * std::sin(kOmega * (t - t0));
}
double exact_v(double t, double t0, double x0, double v0) {
  return -x0 * kOmega * std::sin(kOmega * (t - t0)) + v0 * std::cos(kOmega * (t - t0));
}

class StepperFamily : public ::testing::TestWithParam<std::string> {
 protected:
  std::unique_ptr<arisim::Stepper> make(double rtol) {
    const std::string m = GetParam();
    if (m == "dopri5") return arisim::make_dopri5_stepper(oscillator(rtol));
    if (m == "etdrk4") {  // linear: its linear part is the whole problem
      arisim::StepperProblem p = oscillator(rtol);
      p.y_linear = {0.0, 0.0};
      return arisim::make_etdrk4_stepper(p);
    }
    return arisim::make_sundials_stepper(m, oscillator(rtol));
  }
};

// Segments [0, 0.7], [0.7, 2], [2, 3] with output times every 0.25 s (none on
// the first stop): every output and every segment end on the exact solution,
// and the interpolant's derivative on the exact velocity and acceleration.
TEST_P(StepperFamily, SegmentsAndOutputsFollowTheExactSolution) {
  auto st = make(1e-10);
  const arisim::StopSchedule sched(3.0, 0.25, {2.0, 0.7}, 0.0);
  std::vector<double> y{1.0, 0.0}, dy(2);
  long k = 1;
  int segments = 0;
  for (double lo = 0.0; lo < sched.t_end();) {
    const arisim::Stop stop = sched.next_stop(lo);
    st->restart(lo, y);
    st->set_stop_time(stop.t);
    for (; sched.output_before(k, stop.t); ++k) {
      const double t = sched.output_time(k);
      const std::vector<double>& yk = st->advance_to(t);
      EXPECT_NEAR(yk[0], exact_x(t, 0, 1, 0), 1e-7) << "t = " << t;
      EXPECT_NEAR(yk[1], exact_v(t, 0, 1, 0), 1e-6) << "t = " << t;
      ASSERT_TRUE(st->has_derivative());
      st->derivative(t, dy);
      // DOPRI5's derivative interpolant is third order, CVODE's of its current order
      EXPECT_NEAR(dy[0], exact_v(t, 0, 1, 0), 1e-4) << "t = " << t;
      EXPECT_NEAR(dy[1], -kOmega * kOmega * exact_x(t, 0, 1, 0), 1e-4) << "t = " << t;
    }
    y = st->finish();
    EXPECT_NEAR(st->time(), stop.t, 1e-12);
    EXPECT_NEAR(y[0], exact_x(stop.t, 0, 1, 0), 1e-7);
    lo = stop.t;
    ++segments;
  }
  EXPECT_EQ(segments, 3);
  EXPECT_EQ(k, 13);  // 12 outputs: 0.25 .. 3
  EXPECT_GT(st->counters().steps, 10);
  EXPECT_GT(st->counters().evaluations, st->counters().steps);
}

// A restart after a state change (an impulse: x' jumps by 1 m/s at t = 1)
// continues from the new state, not from the interpolant of the old one.
TEST_P(StepperFamily, RestartAfterAJumpContinuesFromTheNewState) {
  auto st = make(1e-10);
  std::vector<double> y{1.0, 0.0};
  st->restart(0.0, y);
  st->set_stop_time(1.0);
  y = st->finish();
  y[1] += 1.0;
  const double x1 = y[0], v1 = y[1];
  st->restart(1.0, y);
  st->set_stop_time(2.5);
  const std::vector<double>& y2 = st->advance_to(1.5);
  EXPECT_NEAR(y2[0], exact_x(1.5, 1.0, x1, v1), 1e-7);
  EXPECT_NEAR(y2[1], exact_v(1.5, 1.0, x1, v1), 1e-6);
  // 1 m/s at 0.5 Hz adds (1/w) sin(w (t - 1)), 1/w = 0.32 m at t = 1.5 s
  EXPECT_NEAR(y2[0] - exact_x(1.5, 0, 1, 0), 1.0 / kOmega, 1e-7);
}

// One interpolant for the state and its derivative: the central difference
// of the state over +-0.1 ms matches the derivative at the middle.
TEST_P(StepperFamily, DerivativeIsTheSlopeOfTheInterpolant) {
  auto st = make(1e-8);
  st->restart(0.0, {1.0, 0.0});
  st->set_stop_time(5.0);
  const double t = 1.3, h = 1e-4;
  const double xm = st->advance_to(t - h)[0];
  const double xp = st->advance_to(t + h)[0];
  std::vector<double> dy(2);
  st->derivative(t, dy);  // t is inside the last step (steps here are > 10 ms)
  EXPECT_NEAR((xp - xm) / (2 * h), dy[0], 2e-4);
}

INSTANTIATE_TEST_SUITE_P(Families, StepperFamily,
                         ::testing::Values("dopri5", "cvode_bdf", "cvode_adams", "arkode_erk", "etdrk4"));

// ---------------------------------------------------------------- etdrk4

// y(t_end) of the stiff forced problem (stiff_forced.hpp) with fixed steps h (etdrk4)
std::vector<double> stiff_forced_end(double h, double t_end) {
  arisim::StepperProblem p = StiffForced().problem(1e-12);
  p.max_step = h;
  return StiffForced::end_state(*arisim::make_etdrk4_stepper(p), t_end);
}

// Fourth order in the step (Cox & Matthews' ETDRK4 on a problem whose N
// depends on y through eps x^3 and the forcing): the error against dopri5 at
// 1e-12 falls by >= 2^3.5 per halving from h = 0.1 s, with the stiff filter
// at lam h = 2000.  With a wrong weight of N_c (F3 = 0) the method is
// inconsistent (measured: error 0.11 at every h, order 0) and the test fails.
TEST(Etdrk4Stepper, FourthOrderOnAStiffForcedNonlinearProblem) {
  const double t_end = 10.0;
  const std::vector<double> ref = StiffForced().reference_end(t_end);
  std::vector<double> err;
  for (double h : {0.1, 0.05, 0.025, 0.0125}) {
    const std::vector<double> y = stiff_forced_end(h, t_end);
    err.push_back(std::max(std::abs(y[0] - ref[0]), std::abs(y[1] - ref[1])));
  }
  for (size_t i = 0; i + 1 < err.size(); ++i) {
    const double order = std::log2(err[i] / err[i + 1]);
    std::printf("etdrk4 h = %.4f s: error %.3e, observed order %.2f\n", 0.1 / std::exp2(i), err[i], order);
    EXPECT_GT(order, 3.5) << "halving " << i;
  }
  EXPECT_LT(err.back(), 1e-8);
}

// Exact (to rounding) when N does not depend on y and is a quadratic in t:
// x' = A x + b (1 + t + t^2) with A stiff (eigenvalues -1, -3e4) and steps
// of 1 s, against the closed form by the matrix exponential.
TEST(Etdrk4Stepper, ExactForAQuadraticInputOnAStiffLinearSystem) {
  arisim::StepperProblem p;
  p.n = 2;
  p.rhs = [](double t, const double* y, double* dy) {
    const double u = 1 + t + t * t;
    dy[0] = -y[0] + y[1] + u;
    dy[1] = -3e4 * y[1] + 2 * u;
  };
  p.atol = {1e-9, 1e-9};
  p.rtol = 1e-9;
  p.max_step = 1.0;
  p.y_linear = {0.0, 0.0};
  auto st = arisim::make_etdrk4_stepper(p);
  st->restart(0.0, {1.0, -1.0});
  st->set_stop_time(5.0);
  const std::vector<double> y = st->finish();
  EXPECT_EQ(st->counters().steps, 5);
  // x' = A x + b u(t), u = 1 + t + t^2: x(T) by the augmented exponential of
  // [A b 0 0; 0 0 1 0; 0 0 0 2; 0 0 0 0] acting on [x0; u(0); u'(0); u''(0)/2 ... ]
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(5, 5);
  M(0, 0) = -1, M(0, 1) = 1, M(1, 1) = -3e4;
  M(0, 2) = 1, M(1, 2) = 2;            // b times the input state w0 = u
  M(2, 3) = 1;                          // w0' = w1 (= u')
  M(3, 4) = 2;                          // w1' = 2 w2 (u'' = 2)
  Eigen::VectorXd x0(5);
  x0 << 1, -1, 1, 1, 1;                 // u(0) = 1, u'(0) = 1, w2 = 1
  const Eigen::VectorXd x5 = (M * 5.0).exp() * x0;
  EXPECT_NEAR(y[0], x5[0], 1e-11 * std::abs(x5[0]));
  EXPECT_NEAR(y[1], x5[1], 1e-11 * std::abs(x5[1]));
}

TEST(Etdrk4Stepper, NeedsAStepAndALinearisationPoint) {
  arisim::StepperProblem p = oscillator(1e-6);
  p.y_linear = {0.0, 0.0};
  p.max_step = 0.0;
  EXPECT_THROW(arisim::make_etdrk4_stepper(p), std::invalid_argument);
  p.max_step = 0.1;
  p.y_linear = {0.0};
  EXPECT_THROW(arisim::make_etdrk4_stepper(p), std::invalid_argument);
}

TEST(SundialsStepper, UnknownMethodIsRejected) {
  EXPECT_THROW(arisim::make_sundials_stepper("euler", oscillator(1e-6)), std::invalid_argument);
}

// Simbody's integrators through the same interface: a 1 kg mass on a slider
// with a spring of w^2 N/m, from x = 1 m at rest.
TEST(SimbodyStepper, RkmAndCpodesFollowTheExactSolution) {
  for (const std::string method : {"rkm", "cpodes"}) {
    SimTK::MultibodySystem system;
    SimTK::SimbodyMatterSubsystem matter(system);
    SimTK::GeneralForceSubsystem forces(system);
    const SimTK::Body::Rigid body(SimTK::MassProperties(1.0, SimTK::Vec3(0), SimTK::UnitInertia(1)));
    SimTK::MobilizedBody::Slider slider(matter.updGround(), SimTK::Transform(), body, SimTK::Transform());
    SimTK::Force::MobilityLinearSpring(forces, slider, SimTK::MobilizerQIndex(0), kOmega * kOmega, 0.0);
    SimTK::State s = system.realizeTopology();
    slider.setOneQ(s, 0, 1.0);
    system.realize(s, SimTK::Stage::Acceleration);
    auto st = arisim::make_simbody_stepper(method, system, s, 1e-9, 0.05);
    EXPECT_FALSE(st->restartable());
    EXPECT_FALSE(st->has_derivative());
    st->restart(0.0, {1.0, 0.0});
    st->set_stop_time(2.1);
    for (double t : {0.5, 1.0, 2.0}) {
      const std::vector<double>& y = st->advance_to(t);
      EXPECT_NEAR(st->time(), t, 1e-12) << method;
      EXPECT_NEAR(y[0], exact_x(t, 0, 1, 0), 1e-5) << method << " t = " << t;
      EXPECT_NEAR(y[1], exact_v(t, 0, 1, 0), 1e-4) << method << " t = " << t;
    }
    const std::vector<double>& y = st->finish();
    EXPECT_NEAR(st->time(), 2.1, 1e-12) << method;
    EXPECT_NEAR(y[0], exact_x(2.1, 0, 1, 0), 1e-5) << method;
    EXPECT_GT(st->counters().steps, 0) << method;
  }
}

// ---------------------------------------------------------------- schedule

TEST(StopSchedule, MergesRestartsAndCheckpointsInTimeOrder) {
  // two instants within 1e-9 s are one; 0 and t_end are no stops of their own
  const arisim::StopSchedule s(10.0, 0.5, {7.0, 2.5, 2.5 + 1e-10, 0.0}, 4.0);
  std::vector<double> ts;
  std::vector<bool> ck;
  for (double t = 0.0; t < s.t_end();) {
    const arisim::Stop st = s.next_stop(t);
    ts.push_back(st.t);
    ck.push_back(st.checkpoint);
    t = st.t;
  }
  EXPECT_EQ(ts, (std::vector<double>{2.5, 4.0, 7.0, 8.0, 10.0}));
  EXPECT_EQ(ck, (std::vector<bool>{false, true, false, true, false}));
  EXPECT_EQ(s.outputs(), 20);
  EXPECT_TRUE(s.output_before(5, 2.5));   // 2.5 s ends the first segment
  EXPECT_FALSE(s.output_before(6, 2.5));
  EXPECT_FALSE(s.output_before(21, 1e9));  // past t_end
}

// A checkpoint at t_end is none (the run is complete there), and one that
// coincides with a restart is flagged once.
TEST(StopSchedule, CheckpointAtARestartIsOneStop) {
  const arisim::StopSchedule s(6.0, 0.1, {3.0}, 3.0);
  const arisim::Stop a = s.next_stop(0.0);
  EXPECT_DOUBLE_EQ(a.t, 3.0);
  EXPECT_TRUE(a.checkpoint);
  const arisim::Stop b = s.next_stop(3.0);
  EXPECT_DOUBLE_EQ(b.t, 6.0);
  EXPECT_FALSE(b.checkpoint);
  EXPECT_EQ(s.outputs(), 60);  // 0.1 .. 6 s
}

}  // namespace
