// K hold steps at once (aris/lifted_hold.hpp) against the plain step-by-step
// recursion x_{i+1} = Ad x_i + Bd u_i (+ Bd1 u_{i+1}), y_{i+1} = C x_{i+1} + D u_{i+1}
// that the linear runs used before: the stiff, badly scaled ARIS closed loop
// (86 states) with a double integrator appended (a Jordan block, as the
// station's [y; y'] states), driven by smooth inputs, zero- and first-order
// hold, several block lengths.  Only the order of the sums differs, so the
// outputs and the state agree to roundoff.
#include "arisim/aris/controller.hpp"
#include "arisim/aris/discretize.hpp"
#include "arisim/aris/lifted_hold.hpp"
#include "arisim/elements/stiffness.hpp"
#include "common/fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

using namespace arisim;

namespace {

// The ARIS loop's first 6 inputs (the station's acceleration) and 12 outputs,
// with x'' = input 0 appended and recorded as a 13th output.
aris::Lti loop_with_integrator() {
  const Mat6 M = rigid_body_mass_matrix(test::kMassSlug * test::kSlug, test::baseline_inertia_si());
  Mat6 K6 = Mat6::Zero();
  K6.diagonal() << test::baseline_ktr_si(), test::baseline_ktor_si();
  const Mat6 K_umb = transfer_to_origin(K6, test::baseline_d_si());
  const aris::Lti& g = aris::build_closed_loop(M, K_umb, 0.015, Vec3::Zero()).loop;
  const int n = static_cast<int>(g.A.rows()), m = 6, p = 12;
  aris::Lti s;
  s.A = Eigen::MatrixXd::Zero(n + 2, n + 2);
  s.A.topLeftCorner(n, n) = g.A;
  s.A(n, n + 1) = 1.0;
  s.B = Eigen::MatrixXd::Zero(n + 2, m);
  s.B.topRows(n) = g.B.leftCols(m);
  s.B(n + 1, 0) = 1.0;
  s.C = Eigen::MatrixXd::Zero(p + 1, n + 2);
  s.C.topLeftCorner(p, n) = g.C.topRows(p);
  s.C(p, n) = 1.0;
  s.D = Eigen::MatrixXd::Zero(p + 1, m);
  s.D.topRows(p) = g.D.topLeftCorner(p, m);
  return s;
}

// a smooth input: channel j a sine of (j + 1) * 0.7 Hz, 1e-3 m/s^2
Eigen::VectorXd input(double t, int m) {
  Eigen::VectorXd u(m);
  for (int j = 0; j < m; ++j) u[j] = 1e-3 * std::sin(6.283185307179586 * 0.7 * (j + 1) * t + j);
  return u;
}

}  // namespace

TEST(LiftedHold, EqualsTheStepByStepRecursion) {
  const aris::Lti s = loop_with_integrator();
  const int n = static_cast<int>(s.A.rows()), m = static_cast<int>(s.B.cols()), p = static_cast<int>(s.C.rows());
  const double h = 0.01;
  const int steps = 48;
  for (bool foh : {false, true}) {
    const aris::HoldStep d = foh ? aris::foh(s.A, s.B, h) : aris::zoh(s.A, s.B, h);
    // the reference: step by step, x0 away from rest
    Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
    x0[0] = 1e-3, x0[n - 2] = 0.02, x0[n - 1] = -0.01;
    Eigen::VectorXd x = x0;
    Eigen::MatrixXd y_ref(p, steps);
    for (int k = 0; k < steps; ++k) {
      const Eigen::VectorXd u0 = input(k * h, m), u1 = input((k + 1) * h, m);
      x = foh ? Eigen::VectorXd(d.Ad * x + d.Bd * u0 + d.Bd1 * u1) : Eigen::VectorXd(d.Ad * x + d.Bd * u0);
      y_ref.col(k) = s.C * x + s.D * u1;
    }
    for (int K : {1, 2, 3, 8}) {
      aris::LiftedHold lift(d, s.C, s.D, K);
      ASSERT_EQ(lift.block(), K);
      const int q = lift.inputs_per_step();
      ASSERT_EQ(q, foh ? 2 * m : m);
      Eigen::VectorXd z = x0, v(q * K);
      Eigen::MatrixXd w(m, K), y, y_lift(p, steps);
      for (int k = 0; k < steps; k += K) {
        for (int i = 0; i < K; ++i) {
          v.segment(q * i, m) = input((k + i) * h, m);
          if (foh) v.segment(q * i + m, m) = input((k + i + 1) * h, m);
          w.col(i) = input((k + i + 1) * h, m);
        }
        lift.advance(z, v, w, y);
        y_lift.middleCols(k, K) = y;
      }
      // each output on its own scale; the state on the balanced one
      double ey = 0.0;
      for (int r = 0; r < p; ++r)
        ey = std::max(ey, (y_lift.row(r) - y_ref.row(r)).cwiseAbs().maxCoeff() / y_ref.row(r).cwiseAbs().maxCoeff());
      const Eigen::VectorXd sc = aris::balance_scaling(s.A);
      const double ex = (sc.cwiseInverse().asDiagonal() * (z - x)).cwiseAbs().maxCoeff() /
                        (sc.cwiseInverse().asDiagonal() * x).cwiseAbs().maxCoeff();
      std::printf("lifted %s, K = %d, %d steps of %d states: outputs %.2e, state %.2e (relative)\n",
                  foh ? "foh" : "zoh", K, steps, n, ey, ex);
      EXPECT_LT(ey, 1e-12) << (foh ? "foh" : "zoh") << " K " << K;
      EXPECT_LT(ex, 1e-12) << (foh ? "foh" : "zoh") << " K " << K;
    }
  }
}

// The block length: 1 for a small system (the products cost more than they
// save), more for the linear runs' 100-200 states over thousands of steps.
TEST(LiftedHold, BlockLengthAndBadArguments) {
  EXPECT_EQ(aris::LiftedHold::best_block(6, 12, 12, 10000), 1);
  const int K = aris::LiftedHold::best_block(158, 12, 24, 20000);
  EXPECT_GE(K, 4);
  EXPECT_LE(K, 16);
  EXPECT_EQ(aris::LiftedHold::best_block(158, 12, 24, 2), 1);  // too few steps to pay for Ad^K
  const aris::Lti s = loop_with_integrator();
  const aris::HoldStep d = aris::zoh(s.A, s.B, 0.01);
  EXPECT_THROW(aris::LiftedHold(d, s.C, s.D, 0), std::invalid_argument);
  EXPECT_THROW(aris::LiftedHold(d, s.C.leftCols(3), s.D, 2), std::invalid_argument);
}
