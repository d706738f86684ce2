// The stiff, forced, nonlinear problem the exponential steppers (etdrk4,
// encke; sim/stepper.hpp) are checked on, in the shape of the rack and its
// controller: x'' + 2 zeta w x' + w^2 x + eps x^3 = F cos(W t) + g z with a
// stiff filter state z' = -lam (z - x) (lam = 2e4 1/s, far beyond an explicit
// method's step of 0.1 s), from rest; and its dopri5 1e-12 reference.
#pragma once

#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include "arisim/sim/stepper.hpp"

struct StiffForced {
  double w = 2.0, zeta = 0.05, eps = 0.5, F = 1.0, W = 3.0, g = -0.5, lam = 2e4;
  // y' = f(t, y), tolerances rtol, linearised at rest
  arisim::StepperProblem problem(double rtol) const {
    arisim::StepperProblem p;
    p.n = 3;
    p.rhs = [c = *this](double t, const double* y, double* dy) {
      dy[0] = y[1];
      dy[1] = -2 * c.zeta * c.w * y[1] - c.w * c.w * y[0] - c.eps * y[0] * y[0] * y[0] + c.F * std::cos(c.W * t) +
              c.g * y[2];
      dy[2] = -c.lam * (y[2] - y[0]);
    };
    p.atol = {rtol, rtol, rtol};
    p.rtol = rtol;
    p.y_linear = {0.0, 0.0, 0.0};
    return p;
  }
  // the same for encke, its forcing cos(W t) a known input (B = [0, F, 0])
  arisim::StepperProblem with_known_input(double substep, double macro) const {
    arisim::StepperProblem p = problem(1e-12);
    p.output_interval = substep;
    p.max_step = macro;
    p.inputs = 1;
    p.input = [W = W](double t, double* wv) { wv[0] = std::cos(W * t); };
    p.input_matrix = [F = F](long&) { return Eigen::MatrixXd(Eigen::Vector3d(0.0, F, 0.0)); };
    return p;
  }
  // y(t_end) from rest with a stepper made for one of the problems above
  static std::vector<double> end_state(arisim::Stepper& st, double t_end) {
    st.restart(0.0, {0.0, 0.0, 0.0});
    st.set_stop_time(t_end);
    return st.finish();
  }
  // y(t_end) by dopri5 at 1e-12, steps of at most 0.01 s
  std::vector<double> reference_end(double t_end) const {
    arisim::StepperProblem p = problem(1e-12);
    p.max_step = 0.01;
    return end_state(*arisim::make_dopri5_stepper(p), t_end);
  }
};
