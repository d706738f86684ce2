// The Encke adapter of the Stepper interface (sim/stepper.hpp): the motion
// is a known linear response plus a small deviation, and only the deviation
// is sampled.
//
// y' = f(t, y) is written, without dropping anything, as
//   y' = A y + B w(t) + M(t, y),   M(t, y) = f(t, y) - A y - B w(t),
// A = df/dy and B = df/dw at the linearisation point (central differences of
// f itself, once per run), w(t) the known inputs (the station's interface
// motion: a cheap function of time).  y = x + d with
//   x' = A x + B w(t)   (the linear response to the known inputs)
//   d' = A d + M(t)     (Encke's deviation: what is not linear in y and w)
//  * x is advanced exactly over every substep h (the output interval), w
//    taken as the quintic through its values at s h, s = 0, 1/5, ..., 1:
//    x(h) = e^{hA} x(0) + sum_i G_i w(s_i h), G_i from phi_1..phi_6(hA) B
//    (aris::phi_functions).  Error O(h^6) in w only: for a sine of
//    frequency f, about (2 pi f h)^6 / 3e5 of its amplitude.
//  * d is advanced over macro steps H (a whole number of substeps, the
//    scenario's max_step) by the exponential Adams scheme (Hochbruck &
//    Ostermann 2010, "Exponential integrators", Acta Numerica 19, 209-286,
//    Sec. 2.5) in predict-evaluate-correct form: d predicted at the step's
//    end by its Taylor quadratic from d' at the last two step ends, f
//    evaluated there once, M taken as the quadratic through its last three
//    values (the line through two after a restart) and d corrected exactly
//    for it;
//    d(H) = e^{HA} d(0) + H phi_1 a0 + H phi_2 a1 + 2 H phi_3 a2 for
//    M = a0 + a1 s + a2 s^2, s = tau / H.  One evaluation of f per macro step.
//  * Inside a macro step d is the cubic Hermite of d and d' = A d + M at its
//    ends, and y' = A y + B w + M(s) (the corrector's quadratic): the samples
//    cost one substep of x, the Hermite and a sparse product, no evaluation.
// M holds the nonlinear and orbital remainders, the loads that are not known
// inputs (forces, disturbers) and the difference between the Jacobian along
// the motion and A: the macro step is bound by how well a quadratic in time
// follows M, not by the ARIS filter poles or the station input's frequency.
// No error control: the accuracy setting plays no part; the largest weighted
// difference between predictor and corrector is reported
// (counters_text()), and the error is measured against a reference
// (docs/performance.md).  Matrices of lengths other than the nominal substep
// and macro step (a segment's end off the grid) are cached by the length
// rounded to 2^-40 relative.
#include <array>
#include <cmath>
#include <cstdio>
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

// The exact step of x' = A x + B w over h with w the polynomial of degree
// kDegree through its values at the nodes s_i h, s_i = i / kDegree.
constexpr int kDegree = 5;
constexpr long kMaxSubsteps = 4096;  // per macro step
constexpr int kNodes = kDegree + 1;
struct SubstepMatrices {
  // [e^{hA}, G_0, ..., G_kDegree]: x(h) = PG [x(0); w(s_0 h); ...; w(s_kDegree h)]
  // (one matrix-vector product per substep)
  Eigen::MatrixXd PG;
};

SubstepMatrices substep_matrices(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double h) {
  const Eigen::Index n = A.rows(), mi = B.cols();
  // e^{hA} and h^j phi_j(hA) B, j = 1..kNodes, as the first block row of the
  // exponential of the augmented W = [A B 0 ..; 0 0 I ..; ..; 0 .. 0] (the
  // input a polynomial chain v1' = v2, ..., v_kNodes' = 0): n + kNodes m
  // states, cheaper than phi_0..phi_kNodes of the n x n A when m is small
  const Eigen::Index N = n + kNodes * mi;
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(N, N);
  W.topLeftCorner(n, n) = A;
  if (mi > 0) {
    W.block(0, n, n, mi) = B;
    for (int j = 1; j < kNodes; ++j) W.block(n + (j - 1) * mi, n + j * mi, mi, mi).setIdentity();
  }
  std::vector<Eigen::MatrixXd> e;
  aris::phi_functions(W, h, 0, e);
  SubstepMatrices m;
  m.PG.resize(n, n + kNodes * mi);
  m.PG.leftCols(n) = e[0].topLeftCorner(n, n);
  // w(tau) = sum_j c_j (tau/h)^j, c = V^-1 w(nodes), V_ij = s_i^j; and
  // int_0^h e^{(h - tau) A} B (tau/h)^j dtau = j! h phi_{j+1}(hA) B
  Eigen::Matrix<double, kNodes, kNodes> V;
  for (int i = 0; i < kNodes; ++i)
    for (int j = 0; j < kNodes; ++j) V(i, j) = std::pow(static_cast<double>(i) / kDegree, j);
  const Eigen::Matrix<double, kNodes, kNodes> Vi = V.inverse();
  std::array<Eigen::MatrixXd, kNodes> PB;  // j! h phi_{j+1}(hA) B = j! / h^j [e^{hW}]_{0, j+1}
  double fact = 1.0;
  for (int j = 0; j < kNodes; ++j) {
    if (j > 0) fact *= j;
    PB[j] = (fact / std::pow(h, j)) * e[0].block(0, n + j * mi, n, mi);
  }
  for (int i = 0; i < kNodes; ++i) {
    auto G = m.PG.middleCols(n + i * mi, mi);
    G.setZero();
    for (int j = 0; j < kNodes; ++j) G += Vi(j, i) * PB[j];
  }
  return m;
}

// The macro step of d' = A d + M(t), M = a0 + a1 s + a2 s^2 over H.
struct MacroMatrices {
  Eigen::MatrixXd E, P1, P2, P3;  // e^{HA}, H phi_1, H phi_2, 2 H phi_3
};

MacroMatrices macro_matrices(const Eigen::MatrixXd& A, double H) {
  std::vector<Eigen::MatrixXd> phi;
  aris::phi_functions(A, H, 3, phi);
  return {phi[0], H * phi[1], H * phi[2], 2.0 * H * phi[3]};
}

class EnckeStepper final : public Stepper {
 public:
  explicit EnckeStepper(const StepperProblem& p)
      : n_(p.n), m_(p.inputs), rhs_(p.rhs), input_(p.input), h_(p.output_interval), atol_(p.atol), rtol_(p.rtol) {
    if (!(h_ > 0.0) || !std::isfinite(h_))
      throw std::invalid_argument("encke: the substep (output interval) must be > 0");
    if (!(p.max_step > 0.0) || !std::isfinite(p.max_step)) throw std::invalid_argument("encke: max_step must be > 0");
    if (static_cast<int>(p.y_linear.size()) != n_)
      throw std::invalid_argument("encke: the linearisation point must have n values");
    if (m_ < 0 || (m_ > 0 && (!p.input || !p.input_matrix)))
      throw std::invalid_argument("encke: the known inputs need their values and their response");
    // the macro step in whole substeps; at most kMaxSubsteps (their x is kept
    // for the samples inside: n doubles each)
    K_ = std::min(kMaxSubsteps, std::max(1L, std::lround(p.max_step / h_)));
    H_ = K_ * h_;
    auto f = [this](double t, const Eigen::VectorXd& y, Eigen::VectorXd& dy) { eval(t, y, dy); };
    A_ = state_jacobian(f, p.t_linear, p.y_linear, p.atol, p.rtol);
    for (int j : p.input_states) A_.col(j).setZero();  // what the inputs carry
    As_ = A_.sparseView();
    B_ = m_ > 0 ? p.input_matrix(evaluations_) : Eigen::MatrixXd(n_, 0);
    if (B_.rows() != n_ || B_.cols() != m_ || !B_.allFinite())
      throw RunError("integrator failed: encke: the response to the known inputs is not an n x inputs matrix of finite values");
    for (Eigen::VectorXd* v : {&x_, &d_, &Mn_, &Mprev_, &f_, &dp_, &a1_, &a2_, &M1_, &tmp_, &d0_, &dd0_,
                               &d1_, &dd1_, &y_, &dy_, &poly0_, &dd_prev_})
      v->setZero(n_);
    for (Eigen::VectorXd* v : {&w_t_, &w_end_}) v->setZero(m_);
    out_.assign(n_, 0.0);
    z_.setZero(n_ + kNodes * m_);
    sub_x_.assign(K_ + 1, Eigen::VectorXd::Zero(n_));
    sub_w_.assign(K_ + 1, Eigen::VectorXd::Zero(m_));
    sub_t_.assign(K_ + 1, 0.0);
  }

  void restart(double t, const std::vector<double>& y) override {
    t_ = t;
    x_ = Eigen::Map<const Eigen::VectorXd>(y.data(), n_);
    d_.setZero();
    input(t_, w_t_);
    rest(t_, x_, w_t_, Mn_);
    have_prev_ = false;
    stop_ = 1e300;
    // the "last macro step" is the point t: outputs there are y itself
    T0_ = t_;
    Hm_ = 0.0;
    keep_substep(0, t_, x_, w_t_);
    d0_.setZero();
    d1_.setZero();
    dd0_ = Mn_;
    dd1_ = Mn_;
    a1_.setZero();
    a2_.setZero();
    poly0_ = Mn_;
  }
  void set_stop_time(double t) override { stop_ = t; }
  const std::vector<double>& advance_to(double t) override {
    t = std::min(t, stop_);
    while (t > t_ + tol(t)) macro_step();
    state_at(t);
    Eigen::Map<Eigen::VectorXd>(out_.data(), n_) = y_;
    return out_;
  }
  bool has_derivative() const override { return true; }
  // y' = A y + B w + M(s) at the time of the last advance_to (the run loop asks no other)
  void derivative(double t, std::vector<double>& dy) const override {
    if (std::abs(t - out_time_) > tol(t))
      throw RunError("encke: the derivative is asked at t = " + std::to_string(t) + " s, not at the last output time");
    dy.assign(dy_.data(), dy_.data() + n_);
  }
  const std::vector<double>& finish() override { return advance_to(stop_); }
  double time() const override { return t_; }
  StepperCounters counters() const override { return {steps_, 0, evaluations_}; }
  std::string counters_text() const override {
    char est[32];
    std::snprintf(est, sizeof est, "%.3g", max_estimate_);
    return "encke: macro_steps=" + std::to_string(steps_) + " substeps=" + std::to_string(substeps_) +
           " rhs_evals=" + std::to_string(evaluations_) + " (jacobian " + std::to_string(2 * n_) +
           ") macro_step=" + std::to_string(H_) + " s substep=" + std::to_string(h_) +
           " s inputs=" + std::to_string(m_) + " max_predictor_corrector=" + est +
           " (weighted by the tolerances) n=" + std::to_string(n_) + " nnz(A)=" + std::to_string(As_.nonZeros());
  }

 private:
  static double tol(double t) { return 1e-9 * std::max(1.0, std::abs(t)); }
  void eval(double t, const Eigen::VectorXd& y, Eigen::VectorXd& f) {
    ++evaluations_;
    rhs_(t, y.data(), f.data());
    if (!f.allFinite()) throw RunError("integrator failed: encke: a non-finite derivative at t = " + std::to_string(t) + " s");
  }
  // M = f(t, y) - A y - B w, w the inputs at t: the rest the macro step samples
  void rest(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& w, Eigen::VectorXd& M) {
    eval(t, y, f_);
    M = f_ - As_ * y - B_ * w;
  }
  void input(double t, Eigen::VectorXd& w) const { input(t, w.data()); }
  void input(double t, double* w) const {
    if (m_ > 0) input_(t, w);
  }
  const SubstepMatrices& substep(double h) {
    return sub_cache_.get(h, h_, [this](double len) { return substep_matrices(A_, B_, len); });
  }
  const MacroMatrices& macro(double H) {
    return macro_cache_.get(H, H_, [this](double len) { return macro_matrices(A_, len); });
  }
  // x over [a, b] exactly (w the polynomial through its nodes), wa = w(a); w_end_ gets w(b)
  void substep_x(double a, double b, const Eigen::VectorXd& wa, Eigen::VectorXd& x) {
    const double len = b - a;
    const SubstepMatrices& s = substep(len);
    z_.head(n_) = x;
    if (m_ > 0) {
      z_.segment(n_, m_) = wa;
      for (int i = 1; i < kNodes; ++i) {
        auto w = z_.segment(n_ + i * m_, m_);
        input(i < kDegree ? a + len * i / kDegree : b, w.data());
      }
      w_end_ = z_.tail(m_);
    }
    x.noalias() = s.PG * z_;
    ++substeps_;
  }
  // One macro step from t_: K substeps of x (the last cut at the stop), then d.
  void macro_step() {
    const double T0 = t_;
    const long k0 = static_cast<long>(std::floor(T0 / h_ + 1e-9));
    keep_substep(0, T0, x_, w_t_);
    double a = T0;
    for (long i = 1; i <= K_; ++i) {
      double b = static_cast<double>(k0 + i) * h_;
      const bool last = b >= stop_ - tol(stop_);
      if (last) b = stop_;
      if (b > a + tol(b)) {
        substep_x(a, b, sub_w_[nsub_ - 1], x_);
        keep_substep(nsub_, b, x_, m_ > 0 ? w_end_ : w_t_);
        a = b;
      }
      if (last) break;
    }
    const double T1 = a, H = T1 - T0;
    if (!(H > 0.0)) throw RunError("encke: no step left before the stop at t = " + std::to_string(stop_) + " s");
    const MacroMatrices& mm = macro(H);
    const Eigen::VectorXd& w1 = sub_w_[nsub_ - 1];
    // predictor: d's Taylor quadratic from d' at the last two macro-step ends
    // (d' = A d + M is smooth: M is), O(H^3) like the corrector's local error
    // times H; after a restart the exponential Euler step (M constant)
    const double r = have_prev_ ? (tprev_ - T0) / H : 0.0;  // the previous value's place, s < 0
    dd0_.noalias() = As_ * d_;
    dd0_ += Mn_;
    if (have_prev_) {
      dp_ = d_ + H * dd0_ + (0.5 * H * H / (T0 - tprev_)) * (dd0_ - dd_prev_);
    } else {
      dp_.noalias() = mm.E * d_;
      dp_.noalias() += mm.P1 * Mn_;
    }
    y_ = x_ + dp_;
    rest(T1, y_, w1, M1_);
    // corrector: the quadratic through the last three values (the line through two after a restart)
    tmp_ = M1_ - Mn_;
    if (have_prev_) {
      a2_ = ((Mprev_ - Mn_) - r * tmp_) / (r * r - r);
      a1_ = tmp_ - a2_;
    } else {
      a1_ = tmp_;
      a2_.setZero();
    }
    d1_.noalias() = mm.E * d_;
    d1_.noalias() += mm.P1 * Mn_;
    d1_.noalias() += mm.P2 * a1_;
    d1_.noalias() += mm.P3 * a2_;
    double est = 0.0;
    for (int i = 0; i < n_; ++i)
      est = std::max(est, std::abs(d1_[i] - dp_[i]) / (atol_[i] + rtol_ * std::abs(x_[i] + d1_[i])));
    max_estimate_ = std::max(max_estimate_, est);
    // the step's record for the outputs inside it
    d0_ = d_;
    dd_prev_ = dd0_;
    dd1_.noalias() = As_ * d1_;
    dd1_ += M1_;
    poly0_ = Mn_;
    T0_ = T0;
    Hm_ = H;
    d_ = d1_;
    Mprev_ = Mn_;
    tprev_ = T0;
    Mn_ = M1_;
    have_prev_ = true;
    t_ = T1;
    w_t_ = w1;
    ++steps_;
  }
  // substep end i of the current macro step (the record of its outputs)
  void keep_substep(int i, double t, const Eigen::VectorXd& x, const Eigen::VectorXd& w) {
    sub_t_[i] = t;
    sub_x_[i] = x;
    sub_w_[i] = w;
    nsub_ = i + 1;
  }
  // y_ and dy_ at t inside the last macro step: x at the substep end t (or,
  // off the substep grid, stepped exactly from the one before), d by the
  // cubic Hermite
  void state_at(double t) {
    int j = nsub_ - 1;
    while (j > 0 && sub_t_[j] > t + tol(t)) --j;
    const Eigen::VectorXd* w = &sub_w_[j];
    y_ = sub_x_[j];
    if (std::abs(sub_t_[j] - t) > tol(t)) {
      substep_x(sub_t_[j], t, sub_w_[j], y_);
      --substeps_;  // not a step of the run
      w = m_ > 0 ? &w_end_ : &w_t_;
    }
    const double s = Hm_ > 0.0 ? (t - T0_) / Hm_ : 0.0;
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
    const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    y_ += h00 * d0_ + (h10 * Hm_) * dd0_ + h01 * d1_ + (h11 * Hm_) * dd1_;
    dy_.noalias() = As_ * y_;
    if (m_ > 0) dy_.noalias() += B_ * *w;
    dy_ += poly0_ + s * a1_ + (s * s) * a2_;
    out_time_ = t;
  }

  int n_, m_;
  std::function<void(double, const double*, double*)> rhs_;
  std::function<void(double, double*)> input_;
  double h_, H_ = 0.0;
  long K_ = 1;
  std::vector<double> atol_;
  double rtol_;
  Eigen::MatrixXd A_, B_;
  Eigen::SparseMatrix<double> As_;
  LengthCache<SubstepMatrices> sub_cache_;
  LengthCache<MacroMatrices> macro_cache_;
  double t_ = 0.0, tprev_ = 0.0, stop_ = 1e300, T0_ = 0.0, Hm_ = 0.0, out_time_ = 0.0;
  bool have_prev_ = false;
  Eigen::VectorXd x_, d_, Mn_, Mprev_, f_, dd_prev_, dp_, a1_, a2_, M1_, tmp_, d0_, dd0_, d1_, dd1_, y_, dy_, poly0_;
  Eigen::VectorXd w_t_, w_end_;
  Eigen::VectorXd z_;  // [x; w at the substep's nodes], PG's operand
  std::vector<double> sub_t_;  // the current macro step's substep ends [0, nsub_), the first its start
  std::vector<Eigen::VectorXd> sub_x_, sub_w_;  // x and w there
  int nsub_ = 0;
  std::vector<double> out_;
  long steps_ = 0, substeps_ = 0, evaluations_ = 0;
  double max_estimate_ = 0.0;
};

}  // namespace

std::unique_ptr<Stepper> make_encke_stepper(const StepperProblem& p) { return std::make_unique<EnckeStepper>(p); }

}  // namespace arisim
