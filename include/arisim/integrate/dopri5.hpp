// Dormand-Prince 5(4) with per-component absolute tolerances, FSAL and the
// 4th-order continuous extension (Hairer, Norsett & Wanner, contd5), so that
// output times need not be step ends.  Error norm: RMS of
// err_i / (atol_i + rtol * max(|y0_i|, |y1_i|)).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace arisim {

class Dopri5 {
 public:
  using Rhs = std::function<void(double t, const std::vector<double>& y, std::vector<double>& dy)>;
  Dopri5(Rhs rhs, std::vector<double> atol, double rtol, double max_step);
  void reset(double t0, const std::vector<double>& y0);
  // Takes one accepted step (retrying rejected ones); throws RunError on failure.
  void step();
  // Dense output on [t_prev, t_now].
  void interpolate(double t, std::vector<double>& y) const;
  // Time derivative of the dense output (third order) at t in [t_prev, t_now].
  void interpolate_derivative(double t, std::vector<double>& dy) const;
  double t() const { return t_; }
  double t_prev() const { return t_prev_; }
  const std::vector<double>& y() const { return y_; }
  long steps() const { return accepted_; }
  long rejected() const { return rejected_; }
  long evaluations() const { return evals_; }
  void set_limit(double t_limit) { t_limit_ = t_limit; }  // never step past this

 private:
  Rhs rhs_;
  std::vector<double> atol_;
  double rtol_, hmax_, h_ = 0.0, t_ = 0.0, t_prev_ = 0.0, t_limit_ = 1e300;
  std::vector<double> y_, k1_, k2_, k3_, k4_, k5_, k6_, k7_, ytmp_, ynew_;
  std::vector<double> r1_, r2_, r3_, r4_, r5_;  // dense output coefficients
  long accepted_ = 0, rejected_ = 0, evals_ = 0;
  double initial_step();
};

}  // namespace arisim
