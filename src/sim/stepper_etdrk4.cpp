// The ETDRK4 adapter of the Stepper interface (sim/stepper.hpp): exponential
// time differencing about the model's own linearisation.
//
// y' = f(t, y) is written, without dropping anything, as
//   y' = A y + N(t, y),   N(t, y) = f(t, y) - A y,
// with A = df/dy at the linearisation point (central difference quotients of
// f itself, once per run).  The linear part is advanced exactly by the phi
// functions of h A (aris::phi_functions, the exact discretisation's
// balancing); only N is sampled, at four stages per step (Cox & Matthews
// 2002, "Exponential time differencing for stiff systems", J. Comput. Phys.
// 176, Eq. 26-29).  N holds the forcing, the nonlinear and orbital terms and
// the difference between the Jacobian along the motion and A: it has no stiff
// part, so the step is not bound by the ARIS filter poles; it is bound by how
// well a quadratic in time follows N over a step (the forcing's frequency).
//
// Fixed steps: the step is the problem's max_step (Simulator: the output
// interval, or a whole fraction of it), shortened so that every output time
// and every stop is a step end.  There is no error estimate: the accuracy
// setting plays no part, and the error is measured against a reference
// (docs/performance.md).  The phi matrices of the nominal step are computed
// once; a step of another length (before a stop off the output grid) gets its
// own, cached by the length rounded to 2^-40 relative.
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>
#include <Eigen/SparseCore>

#include "arisim/aris/discretize.hpp"
#include "arisim/error.hpp"
#include "arisim/sim/exponential_parts.hpp"
#include "arisim/sim/stepper.hpp"

namespace arisim {
namespace {

// The ETDRK4 matrices of one step length h.
struct EtdMatrices {
  Eigen::MatrixXd E2, P2;      // e^{hA/2}, (h/2) phi_1(hA/2)
  Eigen::MatrixXd E, F1, F2, F3;  // e^{hA}; the weights of N_n, N_a + N_b, N_c
};

EtdMatrices etd_matrices(const Eigen::MatrixXd& A, double h) {
  std::vector<Eigen::MatrixXd> phi, half;
  aris::phi_functions(A, h, 3, phi, &half);
  EtdMatrices m;
  m.E2 = half[0];
  m.P2 = 0.5 * h * half[1];
  m.E = phi[0];
  m.F1 = h * (phi[1] - 3.0 * phi[2] + 4.0 * phi[3]);
  m.F2 = 2.0 * h * (phi[2] - 2.0 * phi[3]);
  m.F3 = h * (4.0 * phi[3] - phi[2]);
  return m;
}

class Etdrk4Stepper final : public Stepper {
 public:
  explicit Etdrk4Stepper(const StepperProblem& p) : n_(p.n), rhs_(p.rhs), h_(p.max_step) {
    if (!(h_ > 0.0) || !std::isfinite(h_)) throw std::invalid_argument("etdrk4: the step (max_step) must be > 0");
    if (static_cast<int>(p.y_linear.size()) != n_)
      throw std::invalid_argument("etdrk4: the linearisation point must have n values");
    A_ = state_jacobian([this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) { eval(t, y, f); },
                        p.t_linear, p.y_linear, p.atol, p.rtol);
    As_ = A_.sparseView();
    matrices(h_);  // the nominal step's, before the first step
    for (Eigen::VectorXd* v : {&y_, &f_, &y_prev_, &f_prev_, &nn_, &na_, &nb_, &nc_, &e2y_, &a_, &b_, &c_, &fa_,
                               &fb_, &fc_, &w_, &y1_})
      v->setZero(n_);
    out_.assign(n_, 0.0);
  }
  void restart(double t, const std::vector<double>& y) override {
    t_ = t_prev_ = t;
    y_ = Eigen::Map<const Eigen::VectorXd>(y.data(), n_);
    eval(t_, y_, f_);  // the loads of the new segment
    y_prev_ = y_;
    f_prev_ = f_;
    stop_ = 1e300;
  }
  void set_stop_time(double t) override { stop_ = t; }
  // steps exactly to t (every output time is a step end)
  const std::vector<double>& advance_to(double t) override {
    t = std::min(t, stop_);
    step_to(t);
    if (t >= t_ - 1e-12 * std::max(1.0, std::abs(t_))) {
      Eigen::Map<Eigen::VectorXd>(out_.data(), n_) = y_;
    } else {  // before the last step's end (not asked by the run loop): cubic Hermite
      hermite(t, out_.data(), nullptr);
    }
    return out_;
  }
  bool has_derivative() const override { return true; }
  // f(t, y) itself at a step end; the cubic Hermite's slope inside the last step
  void derivative(double t, std::vector<double>& dy) const override {
    dy.resize(n_);
    if (std::abs(t - t_) <= 1e-12 * std::max(1.0, std::abs(t_))) {
      Eigen::Map<Eigen::VectorXd>(dy.data(), n_) = f_;
      return;
    }
    hermite(t, nullptr, dy.data());
  }
  const std::vector<double>& finish() override {
    step_to(stop_);
    Eigen::Map<Eigen::VectorXd>(out_.data(), n_) = y_;
    return out_;
  }
  double time() const override { return t_; }
  StepperCounters counters() const override { return {steps_, 0, evaluations_}; }
  std::string counters_text() const override {
    return "etdrk4: steps=" + std::to_string(steps_) + " rhs_evals=" + std::to_string(evaluations_) +
           " (jacobian " + std::to_string(2 * n_) + ") step=" + std::to_string(h_) +
           " s matrix_sets=" + std::to_string(cache_.sets()) + " n=" + std::to_string(n_) +
           " nnz(A)=" + std::to_string(As_.nonZeros());
  }

 private:
  void eval(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
    ++evaluations_;
    rhs_(t, y.data(), f.data());
    if (!f.allFinite()) throw RunError("integrator failed: etdrk4: a non-finite derivative at t = " + std::to_string(t) + " s");
  }
  const EtdMatrices& matrices(double h) {
    return cache_.get(h, h_, [this](double len) { return etd_matrices(A_, len); });
  }
  // equal steps of at most h_ from t_ to t, the last one ending at t exactly
  void step_to(double t) {
    while (t_ < t) {
      const double r = t - t_;
      if (r <= 1e-12 * std::max(1.0, std::abs(t))) return;  // an output time within rounding of a step end
      const double pieces = std::max(1.0, std::ceil(r / h_ - 1e-9));
      const double h = r / pieces;
      step(h, pieces == 1.0 ? t : t_ + h);
    }
  }
  // one ETDRK4 step of length h from (t_, y_), f_ = f(t_, y_), to t1
  void step(double h, double t1) {
    const EtdMatrices& m = matrices(h);
    const double th = t_ + 0.5 * h;
    nn_.noalias() = f_ - As_ * y_;
    e2y_.noalias() = m.E2 * y_;
    a_ = e2y_;
    a_.noalias() += m.P2 * nn_;
    eval(th, a_, fa_);
    na_.noalias() = fa_ - As_ * a_;
    b_ = e2y_;
    b_.noalias() += m.P2 * na_;
    eval(th, b_, fb_);
    nb_.noalias() = fb_ - As_ * b_;
    c_.noalias() = m.E2 * a_;
    w_ = 2.0 * nb_ - nn_;
    c_.noalias() += m.P2 * w_;
    eval(t1, c_, fc_);
    nc_.noalias() = fc_ - As_ * c_;
    y_prev_ = y_;
    f_prev_ = f_;
    t_prev_ = t_;
    w_ = na_ + nb_;
    y1_.noalias() = m.E * y_;
    y1_.noalias() += m.F1 * nn_;
    y1_.noalias() += m.F2 * w_;
    y1_.noalias() += m.F3 * nc_;
    y_.swap(y1_);
    t_ = t1;
    eval(t_, y_, f_);  // the next step's first stage, and the derivative at this step end
    ++steps_;
  }
  // the cubic Hermite through the last step's ends (state and derivative)
  void hermite(double t, double* y, double* dy) const {
    const double h = t_ - t_prev_;
    const double s = h > 0.0 ? (t - t_prev_) / h : 1.0;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    const double d00 = (6 * s * s - 6 * s) / (h > 0 ? h : 1.0), d10 = 3 * s * s - 4 * s + 1;
    const double d01 = -d00, d11 = 3 * s * s - 2 * s;
    for (int i = 0; i < n_; ++i) {
      if (y) y[i] = h00 * y_prev_[i] + h10 * h * f_prev_[i] + h01 * y_[i] + h11 * h * f_[i];
      if (dy) dy[i] = d00 * y_prev_[i] + d10 * f_prev_[i] + d01 * y_[i] + d11 * f_[i];
    }
  }

  int n_;
  std::function<void(double, const double*, double*)> rhs_;
  double h_;
  Eigen::MatrixXd A_;
  Eigen::SparseMatrix<double> As_;
  LengthCache<EtdMatrices> cache_;
  double t_ = 0.0, t_prev_ = 0.0, stop_ = 1e300;
  Eigen::VectorXd y_, f_, y_prev_, f_prev_;
  Eigen::VectorXd nn_, na_, nb_, nc_, e2y_, a_, b_, c_, fa_, fb_, fc_, w_, y1_;
  std::vector<double> out_;
  long steps_ = 0, evaluations_ = 0;
};

}  // namespace

std::unique_ptr<Stepper> make_etdrk4_stepper(const StepperProblem& p) { return std::make_unique<Etdrk4Stepper>(p); }

}  // namespace arisim
