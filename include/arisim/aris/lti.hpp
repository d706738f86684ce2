// The LTI toolkit every linear view uses: the one state-space type (Lti, with
// optional input, output and state names), SISO transfer functions, series /
// parallel / feedback / append interconnection, frequency response, balancing
// and poles.  Real coefficients; continuous time unless a block comes from
// aris/discretize.hpp (zoh, foh).  docs/aris.md, docs/model.md.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <vector>

namespace arisim::aris {

using cplx = std::complex<double>;

// MIMO state-space block  x' = A x + B u,  y = C x + D u  (SI units).  The
// names are optional: empty, or one per input (B.cols()), output (C.rows()),
// state (A.rows()); the interconnections below carry them when every block
// they join has them.
struct Lti {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> input_names, output_names, state_names;
  int states() const { return static_cast<int>(A.rows()); }
  int inputs() const { return static_cast<int>(D.cols()); }
  int outputs() const { return static_cast<int>(D.rows()); }
  // A static gain y = G u (no states).
  static Lti gain(const Eigen::MatrixXd& G);
  // H(s) = C (sI - A)^-1 B + D, outputs x inputs.
  Eigen::MatrixXcd eval(cplx s) const;
  Eigen::MatrixXcd freq_hz(double f_hz) const { return eval(cplx(0.0, 6.283185307179586 * f_hz)); }
  // eig(A), after Parlett-Reinsch balancing (for a discrete block: the z-plane poles)
  Eigen::VectorXcd poles() const;
  // (which the interconnected controller needs: entries span 1e-3..1e9)
  // Throws std::invalid_argument when A, B, C, D (or non-empty names) have
  // inconsistent sizes.
  void check() const;
  bool named() const { return !input_names.empty() && !output_names.empty(); }
};

// Polynomials are coefficient vectors, highest power first (MATLAB order).
using Poly = std::vector<double>;
Poly poly_mul(const Poly& a, const Poly& b);
Poly poly_add(const Poly& a, const Poly& b);
Poly poly_from_roots(const std::vector<cplx>& roots);  // monic, real coefficients (conjugate roots)
std::vector<cplx> poly_roots(const Poly& p);            // companion-matrix eigenvalues
cplx poly_eval(const Poly& p, cplx s);

// SISO transfer function num(s)/den(s).  One made by from_zpk() also keeps its
// roots and gain, and then evaluates, reports and realizes from them: the
// polynomial form of an 8th-order filter at 250 Hz spans 25 decades and loses
// ~1e-4 near its poles.  Arithmetic (*, +, feedback) returns polynomial form.
class TransferFunction {
 public:
  // Throws std::invalid_argument if den is zero, or deg(num) > deg(den)
  // ("improper transfer function: deg(num) = 3 > deg(den) = 2 ...").
  TransferFunction(Poly num, Poly den, std::string name = "");
  static TransferFunction from_zpk(const std::vector<cplx>& zeros, const std::vector<cplx>& poles,
                                   double k, std::string name = "");
  static TransferFunction constant(double k) { return TransferFunction({k}, {1.0}); }

  const Poly& num() const { return num_; }
  const Poly& den() const { return den_; }
  const std::string& name() const { return name_; }
  int order() const { return static_cast<int>(den_.size()) - 1; }
  cplx eval(cplx s) const;
  cplx freq_hz(double f_hz) const { return eval(cplx(0.0, 6.283185307179586 * f_hz)); }
  std::vector<cplx> zeros() const;
  std::vector<cplx> poles() const;
  // zpk gain: H = k prod(s - z) / prod(s - p), k = num lead / den lead.
  double gain() const;
  double dc_gain() const;  // H(0); +-inf for a pole at the origin
  // Cancels pole-zero pairs closer than tol (relative to max(1, |p|)).
  TransferFunction minreal(double tol = 1e-8) const;
  // Minimal realization (when num and den are coprime: call minreal() first if
  // they may share a root).  Order <= 2: controllable canonical form.  Higher
  // orders: a cascade of first/second-order sections in real modal form
  // ([sigma, w; -w, sigma] blocks), each with unit DC gain where defined; this
  // stays well conditioned where the companion form of an 8th-order filter at
  // 25 Hz (coefficients ~ 1e17) does not.
  Lti realize() const;
  // Controllable canonical form at any order (ill-conditioned at high order).
  Lti realize_canonical() const;

  TransferFunction operator*(const TransferFunction& o) const;
  TransferFunction operator+(const TransferFunction& o) const;
  // Closed loop G / (1 - sign G H) with u = r + sign H y (sign = -1: negative).
  TransferFunction feedback(const TransferFunction& h, int sign = -1) const;

 private:
  Poly num_, den_;
  std::string name_;
  bool zpk_ = false;  // z_, p_, k_ valid
  std::vector<cplx> z_, p_;
  double k_ = 0.0;
};

// y = G2 (G1 u): the signal goes through g1 first.
Lti series(const Lti& g1, const Lti& g2);
// y = G1 u + G2 u (same input, summed outputs).
Lti parallel(const Lti& g1, const Lti& g2);
// [y1; y2] = blkdiag(G1, G2) [u1; u2].
Lti append(const Lti& g1, const Lti& g2);
// n identical SISO (or MIMO) branches: blkdiag(G, ..., G).
Lti replicate(const Lti& g, int n);
Lti replicate(const TransferFunction& tf, int n);
// y = G e, e = r + sign H y  (sign = -1: negative feedback).  Throws
// std::invalid_argument on an algebraic loop that cannot be solved.
Lti feedback(const Lti& g, const Lti& h, int sign = -1);

// Close a loop: plant P, controller K.  Controller input i = P output y_idx[i];
// P input u_idx[k] += K output k_idx[k].  External inputs are all P inputs;
// outputs are [P outputs; K outputs].  States [P states; K states].  The
// connection is additive (put any feedback sign inside K).
Lti close_loop(const Lti& P, const Lti& K, const std::vector<int>& y_idx,
               const std::vector<int>& u_idx, const std::vector<int>& k_idx);

// Parlett-Reinsch balancing: the diagonal similarity scaling d (powers of 2)
// such that diag(d)^-1 M diag(d) has equalised off-diagonal row and column
// norms, and that balanced matrix (exact: powers of 2 only).
Eigen::VectorXd balance_scaling(const Eigen::MatrixXd& M);
Eigen::MatrixXd balance(const Eigen::MatrixXd& M);

// Submatrix of a block: the given inputs and outputs (all states kept).
Lti select(const Lti& g, const std::vector<int>& inputs, const std::vector<int>& outputs);

// Elliptic (Cauer) low-pass of order n: passband edge fp_hz (|H| = 10^(-ripple/20)
// at fp), equiripple passband ripple_db, stopband attenuation >= stop_db.  The DC
// gain is 1 for odd n and 10^(-ripple/20) for even n (standard convention).  A
// classical analog prototype (Orfanidis' Landen-sequence design).
TransferFunction elliptic_lowpass(int n, double fp_hz, double ripple_db, double stop_db);

}  // namespace arisim::aris
