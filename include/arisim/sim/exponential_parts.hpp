// What the exponential integrators (sim/stepper.hpp: etdrk4, encke) share:
// the model's own linear part, taken by central differences of f, and the
// rounding of step lengths under which their cached matrices are kept.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Dense>

namespace arisim {

// df/dy at (t, y) by central differences of f = rhs (n values): the
// increment of state j is 1e-4 of its tolerance scale atol_j / rtol (the
// length, angle, velocity and controller scales of the error weights), at
// least 1e-8 |y_j|.  2n evaluations.
Eigen::MatrixXd state_jacobian(const std::function<void(double, const Eigen::VectorXd&, Eigen::VectorXd&)>& rhs,
                               double t, const std::vector<double>& y, const std::vector<double>& atol, double rtol);

// A step length rounded to 2^-40 relative: lengths that differ in their last
// bits (k dt - (k-1) dt) share one set of matrices, whatever came first.
double canonical_step_length(double h);

}  // namespace arisim
