// LTI toolkit: see include/arisim/aris/lti.hpp.
#include "arisim/aris/lti.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>

namespace arisim::aris {

using Eigen::MatrixXd;
using Eigen::MatrixXcd;

namespace {
constexpr double kPi = 3.14159265358979323846;

Poly trim(Poly p) {
  size_t i = 0;
  while (i + 1 < p.size() && p[i] == 0.0) ++i;
  p.erase(p.begin(), p.begin() + static_cast<long>(i));
  if (p.empty()) p.push_back(0.0);
  return p;
}

using Names = std::vector<std::string>;
Names join(const Names& a, const Names& b) {
  if (a.empty() || b.empty()) return {};
  Names r = a;
  r.insert(r.end(), b.begin(), b.end());
  return r;
}
Names pick(const Names& v, const std::vector<int>& idx) {
  if (v.empty()) return {};
  Names r;
  for (int i : idx) r.push_back(v.at(static_cast<size_t>(i)));
  return r;
}

std::string poly_str(const Poly& p) {
  std::string s = "[";
  for (size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + std::to_string(p[i]);
  return s + "]";
}
}  // namespace

// ---------------------------------------------------------------- Lti
Lti Lti::gain(const MatrixXd& G) {
  Lti g;
  g.A = MatrixXd::Zero(0, 0);
  g.B = MatrixXd::Zero(0, G.cols());
  g.C = MatrixXd::Zero(G.rows(), 0);
  g.D = G;
  return g;
}

void Lti::check() const {
  const auto n = A.rows();
  if (A.cols() != n || B.rows() != n || C.cols() != n || C.rows() != D.rows() || B.cols() != D.cols())
    throw std::invalid_argument("Lti: inconsistent sizes A " + std::to_string(A.rows()) + "x" +
                                std::to_string(A.cols()) + ", B " + std::to_string(B.rows()) + "x" +
                                std::to_string(B.cols()) + ", C " + std::to_string(C.rows()) + "x" +
                                std::to_string(C.cols()) + ", D " + std::to_string(D.rows()) + "x" +
                                std::to_string(D.cols()));
  auto names = [](const std::vector<std::string>& v, Eigen::Index size, const char* what) {
    if (!v.empty() && static_cast<Eigen::Index>(v.size()) != size)
      throw std::invalid_argument(std::string("Lti: ") + std::to_string(v.size()) + " " + what + " names for " +
                                  std::to_string(size) + " " + what + "s");
  };
  names(input_names, B.cols(), "input");
  names(output_names, C.rows(), "output");
  names(state_names, n, "state");
}

MatrixXcd Lti::eval(cplx s) const {
  MatrixXcd h = D.cast<cplx>();
  if (states() == 0) return h;
  MatrixXcd sa = -A.cast<cplx>();
  sa.diagonal().array() += s;
  h += C.cast<cplx>() * sa.partialPivLu().solve(B.cast<cplx>());
  return h;
}

// Parlett-Reinsch balancing (diagonal similarity by powers of 2): the
// interconnected controller has entries from 1e-3 to 1e9, and the unbalanced
// eigenvalue problem returns spurious unstable roots.
Eigen::VectorXd balance_scaling(const MatrixXd& M) {
  MatrixXd a = M;
  const int n = static_cast<int>(a.rows());
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  bool done = false;
  for (int it = 0; it < 200 && !done; ++it) {
    done = true;
    for (int i = 0; i < n; ++i) {
      double c = 0.0, r = 0.0;
      for (int j = 0; j < n; ++j)
        if (j != i) {
          c += std::abs(a(j, i));
          r += std::abs(a(i, j));
        }
      if (c == 0.0 || r == 0.0) continue;
      const double s = c + r;
      double f = 1.0;
      while (c < r / 2.0) f *= 2.0, c *= 4.0;
      while (c > r * 2.0) f /= 2.0, c /= 4.0;
      if ((c + r) / f < 0.95 * s) {
        done = false;
        a.row(i) /= f;
        a.col(i) *= f;
        d(i) *= f;
      }
    }
  }
  return d;
}

MatrixXd balance(const MatrixXd& M) {
  const Eigen::VectorXd d = balance_scaling(M);
  return d.cwiseInverse().asDiagonal() * M * d.asDiagonal();
}

Eigen::VectorXcd Lti::poles() const {
  if (states() == 0) return Eigen::VectorXcd(0);
  Eigen::EigenSolver<MatrixXd> es(balance(A), false);
  return es.eigenvalues();
}

// ---------------------------------------------------------------- polynomials
Poly poly_mul(const Poly& a, const Poly& b) {
  Poly r(a.size() + b.size() - 1, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) r[i + j] += a[i] * b[j];
  return r;
}

Poly poly_add(const Poly& a, const Poly& b) {
  const size_t n = std::max(a.size(), b.size());
  Poly r(n, 0.0);
  for (size_t i = 0; i < a.size(); ++i) r[n - a.size() + i] += a[i];
  for (size_t i = 0; i < b.size(); ++i) r[n - b.size() + i] += b[i];
  return trim(r);
}

Poly poly_from_roots(const std::vector<cplx>& roots) {
  std::vector<cplx> c{1.0};
  for (const cplx& r : roots) {
    std::vector<cplx> n(c.size() + 1, 0.0);
    for (size_t i = 0; i < c.size(); ++i) {
      n[i] += c[i];
      n[i + 1] -= r * c[i];
    }
    c = n;
  }
  Poly p(c.size());
  for (size_t i = 0; i < c.size(); ++i) p[i] = c[i].real();
  return p;
}

std::vector<cplx> poly_roots(const Poly& p0) {
  const Poly p = trim(p0);
  const int n = static_cast<int>(p.size()) - 1;
  std::vector<cplx> r;
  if (n < 1) return r;
  MatrixXd comp = MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) comp(0, j) = -p[j + 1] / p[0];
  for (int i = 1; i < n; ++i) comp(i, i - 1) = 1.0;
  Eigen::EigenSolver<MatrixXd> es(comp, false);
  for (int i = 0; i < n; ++i) r.push_back(es.eigenvalues()(i));
  return r;
}

cplx poly_eval(const Poly& p, cplx s) {
  cplx v = 0.0;
  for (double c : p) v = v * s + c;
  return v;
}

// ---------------------------------------------------------------- TransferFunction
TransferFunction::TransferFunction(Poly num, Poly den, std::string name)
    : num_(trim(std::move(num))), den_(trim(std::move(den))), name_(std::move(name)) {
  const std::string who = name_.empty() ? std::string("transfer function") : "transfer function '" + name_ + "'";
  if (den_.size() == 1 && den_[0] == 0.0) throw std::invalid_argument(who + ": denominator is zero");
  for (double c : num_)
    if (!std::isfinite(c)) throw std::invalid_argument(who + ": non-finite numerator coefficient");
  for (double c : den_)
    if (!std::isfinite(c)) throw std::invalid_argument(who + ": non-finite denominator coefficient");
  if (num_.size() > den_.size())
    throw std::invalid_argument(who + " is improper: deg(num) = " + std::to_string(num_.size() - 1) +
                                " > deg(den) = " + std::to_string(den_.size() - 1) + " (num " +
                                poly_str(num_) + ", den " + poly_str(den_) +
                                "); add poles (e.g. a filtered derivative) to make it proper");
}

TransferFunction TransferFunction::from_zpk(const std::vector<cplx>& z, const std::vector<cplx>& p,
                                            double k, std::string name) {
  Poly num = poly_from_roots(z);
  for (double& c : num) c *= k;
  TransferFunction t(num, poly_from_roots(p), std::move(name));
  if (k != 0.0) {
    t.zpk_ = true;
    t.z_ = z;
    t.p_ = p;
    t.k_ = k;
  }
  return t;
}

cplx TransferFunction::eval(cplx s) const {
  if (!zpk_) return poly_eval(num_, s) / poly_eval(den_, s);
  cplx v = k_;
  for (const cplx& z : z_) v *= s - z;
  for (const cplx& p : p_) v /= s - p;
  return v;
}
std::vector<cplx> TransferFunction::zeros() const { return zpk_ ? z_ : poly_roots(num_); }
std::vector<cplx> TransferFunction::poles() const { return zpk_ ? p_ : poly_roots(den_); }
double TransferFunction::gain() const { return zpk_ ? k_ : num_.front() / den_.front(); }
double TransferFunction::dc_gain() const {
  const double d = den_.back(), n = num_.back();
  if (d == 0.0) return n == 0.0 ? std::nan("") : std::copysign(INFINITY, n);
  return zpk_ ? eval(0.0).real() : n / d;
}

TransferFunction TransferFunction::minreal(double tol) const {
  std::vector<cplx> z = zeros(), p = poles();
  std::vector<cplx> zk, pk;
  std::vector<bool> used(p.size(), false);
  for (const cplx& zi : z) {
    bool cancelled = false;
    for (size_t j = 0; j < p.size(); ++j)
      if (!used[j] && std::abs(zi - p[j]) <= tol * std::max(1.0, std::abs(p[j]))) {
        used[j] = true;
        cancelled = true;
        break;
      }
    if (!cancelled) zk.push_back(zi);
  }
  for (size_t j = 0; j < p.size(); ++j)
    if (!used[j]) pk.push_back(p[j]);
  if (num_.size() == 1 && num_[0] == 0.0) return TransferFunction({0.0}, {1.0}, name_);
  return from_zpk(zk, pk, gain(), name_);
}

Lti TransferFunction::realize_canonical() const {
  const int n = order();
  const double a0 = den_.front();
  std::vector<double> a(n + 1), b(n + 1, 0.0);  // normalised, highest first
  for (int i = 0; i <= n; ++i) a[i] = den_[i] / a0;
  const int off = n + 1 - static_cast<int>(num_.size());
  for (size_t i = 0; i < num_.size(); ++i) b[off + i] = num_[i] / a0;
  Lti g;
  g.A = MatrixXd::Zero(n, n);
  g.B = MatrixXd::Zero(n, 1);
  g.C = MatrixXd::Zero(1, n);
  g.D = MatrixXd::Constant(1, 1, b[0]);
  // x1' = -a1 x1 - ... - an xn + u; xk' = x(k-1);  y = sum (b_k - b0 a_k) x_k + b0 u
  for (int j = 0; j < n; ++j) {
    g.A(0, j) = -a[j + 1];
    g.C(0, j) = b[j + 1] - b[0] * a[j + 1];
  }
  for (int i = 1; i < n; ++i) g.A(i, i - 1) = 1.0;
  if (n > 0) g.B(0, 0) = 1.0;
  return g;
}

namespace {
// One section: poles (1 real or a conjugate pair), zeros (at most as many).
struct Section {
  std::vector<cplx> poles, zeros;
};

Lti realize_section(const Section& sec) {
  const Poly den = poly_from_roots(sec.poles);
  Poly num = poly_from_roots(sec.zeros);
  const double d0 = den.back(), n0 = num.back();
  if (d0 != 0.0 && n0 != 0.0)
    for (double& c : num) c *= d0 / n0;  // unit DC gain
  Lti g;
  if (sec.poles.size() == 1) {
    const TransferFunction t(num, den);
    return t.realize_canonical();
  }
  // den = s^2 + a1 s + a0, poles sigma +- j w
  const double sigma = sec.poles[0].real(), w = std::abs(sec.poles[0].imag());
  Poly n3(3, 0.0);
  for (size_t i = 0; i < num.size(); ++i) n3[3 - num.size() + i] = num[i];
  const double dd = n3[0];
  const double r1 = n3[1] - dd * den[1], r0 = n3[2] - dd * den[2];
  const double beta = std::sqrt(std::max(std::abs(sec.poles[0]), 1e-300));
  g.A = MatrixXd(2, 2);
  g.A << sigma, w, -w, sigma;
  g.B = MatrixXd(2, 1);
  g.B << 0.0, beta;
  g.C = MatrixXd(1, 2);
  g.C << (r0 + r1 * sigma) / w / beta, r1 / beta;
  g.D = MatrixXd::Constant(1, 1, dd);
  return g;
}
}  // namespace

Lti TransferFunction::realize() const {
  if (order() <= 2) return realize_canonical();
  std::vector<cplx> p = poles(), z = zeros();
  // Group poles: conjugate pairs (imag > 0 representative) and reals.
  std::vector<Section> secs;
  const double tol = 1e-9;
  for (const cplx& pi : p) {
    if (std::abs(pi.imag()) <= tol * std::max(1.0, std::abs(pi))) secs.push_back({{cplx(pi.real(), 0.0)}, {}});
    else if (pi.imag() > 0) secs.push_back({{pi, std::conj(pi)}, {}});
  }
  size_t np = 0;
  for (const auto& s : secs) np += s.poles.size();
  if (np != p.size()) return realize_canonical();  // unpaired complex roots: give up on sections
  // Zeros: conjugate pairs to second-order sections (nearest pole first), reals anywhere.
  std::vector<cplx> zr;
  for (const cplx& zi : z) {
    if (std::abs(zi.imag()) <= tol * std::max(1.0, std::abs(zi))) {
      zr.push_back(cplx(zi.real(), 0.0));
    } else if (zi.imag() > 0) {
      int best = -1;
      double bd = INFINITY;
      for (size_t k = 0; k < secs.size(); ++k)
        if (secs[k].poles.size() == 2 && secs[k].zeros.empty() && std::abs(secs[k].poles[0] - zi) < bd)
          bd = std::abs(secs[k].poles[0] - zi), best = static_cast<int>(k);
      if (best < 0) return realize_canonical();
      secs[best].zeros = {zi, std::conj(zi)};
    }
  }
  for (const cplx& zi : zr) {
    bool placed = false;
    for (auto& s : secs)
      if (s.zeros.size() < s.poles.size()) {
        s.zeros.push_back(zi);
        placed = true;
        break;
      }
    if (!placed) return realize_canonical();
  }
  Lti g = realize_section(secs[0]);
  for (size_t k = 1; k < secs.size(); ++k) g = series(g, realize_section(secs[k]));
  // Overall gain: match H at DC when it is finite and nonzero, else far above
  // every pole and zero (never near a lightly damped pole, where the roots'
  // rounding would leak into the gain).
  double rmax = 1.0;
  for (const cplx& c : p) rmax = std::max(rmax, std::abs(c));
  for (const cplx& c : z) rmax = std::max(rmax, std::abs(c));
  const cplx h_dc = den_.back() != 0.0 ? eval(0.0) : cplx(0.0);
  const bool dc_ok = std::abs(h_dc) > 0.0 && std::isfinite(std::abs(h_dc));
  const cplx s0 = dc_ok ? cplx(0.0, 0.0) : cplx(0.0, 10.0 * rmax);
  const cplx want = eval(s0), have = g.eval(s0)(0, 0);
  const double scale = (want / have).real();
  g.C *= scale;
  g.D *= scale;
  return g;
}

TransferFunction TransferFunction::operator*(const TransferFunction& o) const {
  return TransferFunction(poly_mul(num_, o.num_), poly_mul(den_, o.den_));
}
TransferFunction TransferFunction::operator+(const TransferFunction& o) const {
  return TransferFunction(poly_add(poly_mul(num_, o.den_), poly_mul(o.num_, den_)), poly_mul(den_, o.den_));
}
TransferFunction TransferFunction::feedback(const TransferFunction& h, int sign) const {
  // G/(1 - sign G H) = nG dH / (dG dH - sign nG nH)
  Poly gh = poly_mul(num_, h.num_);
  for (double& c : gh) c *= -static_cast<double>(sign);
  return TransferFunction(poly_mul(num_, h.den_), poly_add(poly_mul(den_, h.den_), gh));
}

// ---------------------------------------------------------------- interconnection
Lti series(const Lti& g1, const Lti& g2) {
  g1.check();
  g2.check();
  if (g1.outputs() != g2.inputs())
    throw std::invalid_argument("series: " + std::to_string(g1.outputs()) + " outputs into " +
                                std::to_string(g2.inputs()) + " inputs");
  const int n1 = g1.states(), n2 = g2.states();
  Lti g;
  g.A = MatrixXd::Zero(n1 + n2, n1 + n2);
  g.A.topLeftCorner(n1, n1) = g1.A;
  g.A.bottomLeftCorner(n2, n1) = g2.B * g1.C;
  g.A.bottomRightCorner(n2, n2) = g2.A;
  g.B = MatrixXd(n1 + n2, g1.inputs());
  g.B << g1.B, g2.B * g1.D;
  g.C = MatrixXd(g2.outputs(), n1 + n2);
  g.C << g2.D * g1.C, g2.C;
  g.D = g2.D * g1.D;
  if (!g1.input_names.empty() && !g2.output_names.empty()) {
    g.input_names = g1.input_names;
    g.output_names = g2.output_names;
  }
  g.state_names = join(g1.state_names, g2.state_names);
  return g;
}

// Copies `x` into `m` at (r, c); an empty block is skipped (Eigen's block of an
// empty matrix offsets a null pointer: undefined behaviour, as UBSan reports).
static void place(MatrixXd& m, Eigen::Index r, Eigen::Index c, const MatrixXd& x) {
  if (x.size() > 0) m.block(r, c, x.rows(), x.cols()) = x;
}

Lti append(const Lti& g1, const Lti& g2) {
  g1.check();
  g2.check();
  const int n1 = g1.states(), n2 = g2.states();
  Lti g;
  g.A = MatrixXd::Zero(n1 + n2, n1 + n2);
  place(g.A, 0, 0, g1.A);
  place(g.A, n1, n1, g2.A);
  g.B = MatrixXd::Zero(n1 + n2, g1.inputs() + g2.inputs());
  place(g.B, 0, 0, g1.B);
  place(g.B, n1, g1.inputs(), g2.B);
  g.C = MatrixXd::Zero(g1.outputs() + g2.outputs(), n1 + n2);
  place(g.C, 0, 0, g1.C);
  place(g.C, g1.outputs(), n1, g2.C);
  g.D = MatrixXd::Zero(g1.outputs() + g2.outputs(), g1.inputs() + g2.inputs());
  place(g.D, 0, 0, g1.D);
  place(g.D, g1.outputs(), g1.inputs(), g2.D);
  g.input_names = join(g1.input_names, g2.input_names);
  g.output_names = join(g1.output_names, g2.output_names);
  g.state_names = join(g1.state_names, g2.state_names);
  return g;
}

Lti parallel(const Lti& g1, const Lti& g2) {
  if (g1.inputs() != g2.inputs() || g1.outputs() != g2.outputs())
    throw std::invalid_argument("parallel: blocks of different sizes");
  const int m = g1.inputs(), p = g1.outputs();
  MatrixXd split(2 * m, m), sum(p, 2 * p);
  split << MatrixXd::Identity(m, m), MatrixXd::Identity(m, m);
  sum << MatrixXd::Identity(p, p), MatrixXd::Identity(p, p);
  Lti g = series(series(Lti::gain(split), append(g1, g2)), Lti::gain(sum));
  if (g1.named()) {
    g.input_names = g1.input_names;
    g.output_names = g1.output_names;
  }
  return g;
}

Lti replicate(const Lti& g, int n) {
  if (n < 1) throw std::invalid_argument("replicate: n must be >= 1");
  Lti r = g;
  for (int i = 1; i < n; ++i) r = append(r, g);
  return r;
}
Lti replicate(const TransferFunction& tf, int n) { return replicate(tf.realize(), n); }

Lti close_loop(const Lti& P, const Lti& K, const std::vector<int>& y_idx, const std::vector<int>& u_idx,
               const std::vector<int>& k_idx) {
  P.check();
  K.check();
  if (static_cast<int>(y_idx.size()) != K.inputs())
    throw std::invalid_argument("close_loop: y_idx must list one plant output per controller input");
  if (u_idx.size() != k_idx.size()) throw std::invalid_argument("close_loop: u_idx and k_idx differ in size");
  const int np = P.states(), nk = K.states(), m = P.inputs(), p = P.outputs(), q = K.outputs();
  MatrixXd F = MatrixXd::Zero(K.inputs(), p);  // yk = F y
  for (size_t i = 0; i < y_idx.size(); ++i) {
    if (y_idx[i] < 0 || y_idx[i] >= p) throw std::invalid_argument("close_loop: bad y index");
    F(static_cast<int>(i), y_idx[i]) = 1.0;
  }
  MatrixXd E = MatrixXd::Zero(m, q);  // u_p = w + E uk
  for (size_t i = 0; i < u_idx.size(); ++i) {
    if (u_idx[i] < 0 || u_idx[i] >= m || k_idx[i] < 0 || k_idx[i] >= q)
      throw std::invalid_argument("close_loop: bad u/k index");
    E(u_idx[i], k_idx[i]) += 1.0;
  }
  // y = C x + D (w + E uk), uk = Ck xk + Dk F y  =>  (I - D E Dk F) y = C x + D E Ck xk + D w
  const MatrixXd L = MatrixXd::Identity(p, p) - P.D * E * K.D * F;
  Eigen::FullPivLU<MatrixXd> lu(L);
  if (!lu.isInvertible()) throw std::invalid_argument("close_loop: algebraic loop is singular");
  const MatrixXd Q = lu.inverse();
  // y = Yx x + Yk xk + Yw w
  const MatrixXd Yx = Q * P.C, Yk = Q * P.D * E * K.C, Yw = Q * P.D;
  // uk = Ck xk + Dk F y
  const MatrixXd Ux = K.D * F * Yx, Uk = K.C + K.D * F * Yk, Uw = K.D * F * Yw;
  Lti g;
  g.A = MatrixXd(np + nk, np + nk);
  g.A << P.A + P.B * E * Ux, P.B * E * Uk, K.B * F * Yx, K.A + K.B * F * Yk;
  g.B = MatrixXd(np + nk, m);
  g.B << P.B + P.B * E * Uw, K.B * F * Yw;
  g.C = MatrixXd(p + q, np + nk);
  g.C << Yx, Yk, Ux, Uk;
  g.D = MatrixXd(p + q, m);
  g.D << Yw, Uw;
  if (P.named() && !K.output_names.empty()) {
    g.input_names = P.input_names;
    g.output_names = join(P.output_names, K.output_names);
  }
  g.state_names = join(P.state_names, K.state_names);
  return g;
}

Lti feedback(const Lti& g, const Lti& h, int sign) {
  if (h.inputs() != g.outputs() || h.outputs() != g.inputs())
    throw std::invalid_argument("feedback: H must map the outputs of G to its inputs");
  Lti hs = h;
  hs.C *= static_cast<double>(sign);
  hs.D *= static_cast<double>(sign);
  std::vector<int> y(g.outputs()), u(g.inputs());
  for (int i = 0; i < g.outputs(); ++i) y[i] = i;
  for (int i = 0; i < g.inputs(); ++i) u[i] = i;
  Lti cl = close_loop(g, hs, y, u, u);
  std::vector<int> outs(g.outputs());
  for (int i = 0; i < g.outputs(); ++i) outs[i] = i;
  return select(cl, u, outs);
}

Lti select(const Lti& g, const std::vector<int>& inputs, const std::vector<int>& outputs) {
  Lti r;
  r.A = g.A;
  r.B = MatrixXd(g.states(), static_cast<int>(inputs.size()));
  r.D = MatrixXd(static_cast<int>(outputs.size()), static_cast<int>(inputs.size()));
  r.C = MatrixXd(static_cast<int>(outputs.size()), g.states());
  for (size_t j = 0; j < inputs.size(); ++j) r.B.col(static_cast<int>(j)) = g.B.col(inputs[j]);
  for (size_t i = 0; i < outputs.size(); ++i) {
    r.C.row(static_cast<int>(i)) = g.C.row(outputs[i]);
    for (size_t j = 0; j < inputs.size(); ++j)
      r.D(static_cast<int>(i), static_cast<int>(j)) = g.D(outputs[i], inputs[j]);
  }
  r.input_names = pick(g.input_names, inputs);
  r.output_names = pick(g.output_names, outputs);
  r.state_names = g.state_names;
  return r;
}

// ---------------------------------------------------------------- elliptic design
// Orfanidis, "Lecture notes on elliptic filter design" (2006): Landen
// sequence, sn/cd at normalised argument u (times K), their inverses.
namespace {
std::vector<double> landen(double k) {
  std::vector<double> v;
  for (int i = 0; i < 10 && k > 1e-300; ++i) {
    k = std::pow(k / (1.0 + std::sqrt(1.0 - k * k)), 2);
    v.push_back(k);
    if (k < 1e-18) break;
  }
  return v;
}
cplx ascend(cplx w, const std::vector<double>& v) {
  for (int n = static_cast<int>(v.size()) - 1; n >= 0; --n) w = (1.0 + v[n]) * w / (1.0 + v[n] * w * w);
  return w;
}
cplx sne(cplx u, double k) { return ascend(std::sin(u * kPi / 2.0), landen(k)); }
cplx cde(cplx u, double k) { return ascend(std::cos(u * kPi / 2.0), landen(k)); }
cplx asne(cplx w, double k) {
  const std::vector<double> v = landen(k);
  double kprev = k;
  for (double vn : v) {
    w = w / (1.0 + std::sqrt(1.0 - w * w * kprev * kprev)) * 2.0 / (1.0 + vn);
    kprev = vn;
  }
  return 2.0 / kPi * std::asin(w);
}
}  // namespace

TransferFunction elliptic_lowpass(int n, double fp_hz, double ripple_db, double stop_db) {
  if (n < 1 || !(fp_hz > 0) || !(ripple_db > 0) || !(stop_db > ripple_db))
    throw std::invalid_argument("elliptic_lowpass: need n >= 1, fp > 0, ripple > 0, stop > ripple");
  const double ep = std::sqrt(std::pow(10.0, ripple_db / 10.0) - 1.0);
  const double es = std::sqrt(std::pow(10.0, stop_db / 10.0) - 1.0);
  const double k1 = ep / es, k1c = std::sqrt(1.0 - k1 * k1);
  const int L = n / 2, r = n % 2;
  // Degree equation: selectivity k = Wp/Ws for this order.
  double prod = 1.0;
  for (int i = 1; i <= L; ++i) prod *= sne(double(2 * i - 1) / n, k1c).real();
  const double kc = std::pow(k1c, n) * std::pow(prod, 4);
  const double k = std::sqrt(1.0 - kc * kc);
  const double wp = 2.0 * kPi * fp_hz;
  const double v0 = (-cplx(0, 1) * asne(cplx(0, 1) / ep, k1) / double(n)).real();
  std::vector<cplx> zeros, poles;
  for (int i = 1; i <= L; ++i) {
    const double ui = double(2 * i - 1) / n;
    const double zeta = cde(ui, k).real();
    const cplx za(0.0, wp / (k * zeta));
    zeros.push_back(za);
    zeros.push_back(std::conj(za));
    const cplx pa = wp * cplx(0, 1) * cde(cplx(ui, -v0), k);
    poles.push_back(pa);
    poles.push_back(std::conj(pa));
  }
  if (r) poles.push_back(cplx((wp * cplx(0, 1) * sne(cplx(0, v0), k)).real(), 0.0));
  const double h0 = r ? 1.0 : 1.0 / std::sqrt(1.0 + ep * ep);
  const TransferFunction t = TransferFunction::from_zpk(zeros, poles, 1.0, "elliptic");
  const double g = h0 / t.eval(0.0).real();
  return TransferFunction::from_zpk(zeros, poles, g, "elliptic_n" + std::to_string(n));
}

}  // namespace arisim::aris
