// What the exponential integrators (sim/stepper.hpp: etdrk4, encke) share:
// the model's own linear part, taken by central differences of f, and the
// rounding of step lengths under which their cached matrices are kept.
#pragma once

#include <functional>
#include <map>
#include <memory>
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

// A stepper's matrices by step length (canonical_step_length): the nominal
// length's kept for the run, at most 8 others (a segment's end off the grid);
// make(length) computes a set, sets() counts those computed.
template <class M>
class LengthCache {
 public:
  template <class Make>
  const M& get(double h, double nominal, const Make& make) {
    const double key = canonical_step_length(h);
    if (key == canonical_step_length(nominal)) {
      if (!nominal_) nominal_ = std::make_unique<M>(made(make, key));
      return *nominal_;
    }
    auto it = others_.find(key);
    if (it != others_.end()) return it->second;
    if (others_.size() >= 8) others_.clear();  // values do not depend on what was cached
    return others_.emplace(key, made(make, key)).first->second;
  }
  long sets() const { return sets_; }

 private:
  template <class Make>
  M made(const Make& make, double key) {
    ++sets_;
    return make(key);
  }
  std::unique_ptr<M> nominal_;
  std::map<double, M> others_;
  long sets_ = 0;
};

}  // namespace arisim
