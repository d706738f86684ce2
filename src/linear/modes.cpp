#include "arisim/linear/modes.hpp"

#include "arisim/aris/lti.hpp"
#include "arisim/json/json.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>

namespace arisim::linear {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

Vec6 normalise_shape(const Vec6& v) {
  Eigen::Index imax = 0;
  v.cwiseAbs().maxCoeff(&imax);
  const double a = v(imax);
  return a != 0.0 ? Vec6(v / a) : v;  // unit max abs, largest component positive
}

}  // namespace

// Damped frequencies and ratios from the eigenvalues of a second-order
// system's first-order form, sorted by frequency.  Complex pairs give
// (|Im|/2pi, -Re/|lambda|); real roots (overdamped or rigid modes) pair up as
// lambda^2 + 2 zeta w lambda + w^2 and give (0, zeta).
void damped_modes(const std::vector<std::complex<double>>& lam, std::vector<double>& hz, std::vector<double>& zeta) {
  std::vector<std::pair<double, double>> damped;  // (Hz, zeta)
  std::vector<double> real_roots;
  for (const auto& l : lam) {
    const double scale = std::max(std::abs(l), 1e-300);
    if (std::abs(l.imag()) > 1e-12 * scale) {
      if (l.imag() > 0) damped.emplace_back(l.imag() / kTwoPi, -l.real() / std::abs(l));
    } else {
      real_roots.push_back(l.real());
    }
  }
  std::sort(real_roots.begin(), real_roots.end());
  for (size_t i = 0; i + 1 < real_roots.size(); i += 2) {
    const double l1 = real_roots[i], l2 = real_roots[i + 1];
    const double w = std::sqrt(std::max(0.0, l1 * l2));
    damped.emplace_back(0.0, w > 0 ? -(l1 + l2) / (2 * w) : 0.0);
  }
  std::sort(damped.begin(), damped.end());
  hz.clear();
  zeta.clear();
  for (auto& d : damped) {
    hz.push_back(d.first);
    zeta.push_back(d.second);
  }
}

ModalResult modes(const ThesisModel& m) {
  ModalResult r;
  const Mat6 K = m.K();
  const Mat6 Minv = m.M.inverse();

  // Undamped: eig(M^-1 K).
  std::vector<std::pair<double, Vec6>> und;
  const double ksym = (K - K.transpose()).norm();
  if (ksym <= 1e-12 * std::max(1.0, K.norm())) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Mat6> es(0.5 * (K + K.transpose()), m.M);
    for (int j = 0; j < 6; ++j) und.emplace_back(es.eigenvalues()(j), es.eigenvectors().col(j));
  } else {
    Eigen::EigenSolver<Mat6> es(Minv * K);
    for (int j = 0; j < 6; ++j)
      und.emplace_back(es.eigenvalues()(j).real(), Vec6(es.eigenvectors().col(j).real()));
  }
  for (auto& u : und) {
    const double w2 = u.first;
    u.first = (w2 >= 0 ? std::sqrt(w2) : -std::sqrt(-w2)) / kTwoPi;
  }
  std::sort(und.begin(), und.end(), [](auto& a, auto& b) { return a.first < b.first; });
  for (auto& u : und) {
    r.undamped_hz.push_back(u.first);
    r.shapes.push_back(normalise_shape(u.second));
  }

  // Damped: eig of the rack block A_zz.
  Eigen::Matrix<double, 12, 12> A = Eigen::Matrix<double, 12, 12>::Zero();
  A.block<6, 6>(0, 6) = Mat6::Identity();
  A.block<6, 6>(6, 0) = -Minv * K;
  A.block<6, 6>(6, 6) = -Minv * m.C();
  Eigen::EigenSolver<Eigen::Matrix<double, 12, 12>> es(A, false);
  std::vector<std::complex<double>> lam(es.eigenvalues().data(), es.eigenvalues().data() + 12);
  damped_modes(lam, r.damped_hz, r.damping_ratio);
  return r;
}

LoopModalResult loop_modes(const aris::Lti& ss, const std::vector<int>& keep, const std::vector<int>& group,
                           const std::vector<int>& shape, const std::vector<std::vector<int>>& parts) {
  const int n = static_cast<int>(keep.size());
  std::vector<int> pos(ss.A.rows(), -1);  // full state index -> position in keep
  for (int i = 0; i < n; ++i) pos[keep[i]] = i;
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = ss.A(keep[i], keep[j]);
  // Eigenvalues and participation from the balanced matrix (the controller's
  // entries span many decades; a diagonal similarity leaves l_jk r_kj
  // unchanged); the shape from the original A by inverse iteration, since the
  // balanced eigenvectors are rescaled state by state.
  Eigen::EigenSolver<Eigen::MatrixXd> es(aris::balance(A), true);
  const Eigen::MatrixXcd R = es.eigenvectors();
  const Eigen::MatrixXcd L = R.partialPivLu().inverse();  // rows: left eigenvectors, L R = I
  const Eigen::MatrixXcd Ac = A.cast<std::complex<double>>();
  struct Mode {
    std::complex<double> lambda;
    double participation;
    Eigen::VectorXd shape;
    std::vector<double> shares;
  };
  std::vector<Mode> modes;
  for (int j = 0; j < n; ++j) {
    const std::complex<double> l = es.eigenvalues()(j);
    if (l.imag() < -1e-12 * std::max(std::abs(l), 1e-300)) continue;  // the conjugate of another
    double total = 0.0;
    for (int k = 0; k < n; ++k) total += std::abs(L(j, k) * R(k, j));
    auto share = [&](const std::vector<int>& states) {
      double in = 0.0;
      for (int k : states) in += std::abs(L(j, pos[k]) * R(pos[k], j));
      return total > 0 ? in / total : 0.0;
    };
    std::vector<double> shares;
    for (const auto& p : parts) shares.push_back(share(p));
    const std::complex<double> mu = l * (1.0 + 1e-9) + std::complex<double>(0.0, 1e-12);
    const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(Ac - mu * Eigen::MatrixXcd::Identity(n, n));
    Eigen::VectorXcd x = Eigen::VectorXcd::Ones(n);
    for (int it = 0; it < 3; ++it) {
      x = lu.solve(x);
      x /= x.norm();
    }
    Eigen::VectorXcd v(shape.size());
    for (size_t k = 0; k < shape.size(); ++k) v(k) = x(pos[shape[k]]);
    Eigen::Index imax = 0;
    v.cwiseAbs().maxCoeff(&imax);
    const std::complex<double> ref = v(imax);
    Eigen::VectorXd sh = ref != 0.0 ? Eigen::VectorXd((v / ref).real()) : Eigen::VectorXd(v.real());
    modes.push_back({l, share(group), sh, shares});
  }
  std::sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return std::abs(a.lambda) < std::abs(b.lambda); });
  LoopModalResult r;
  r.shares.resize(parts.size());
  for (const Mode& m : modes) {
    for (size_t p = 0; p < parts.size(); ++p) r.shares[p].push_back(m.shares[p]);
    const double w = std::abs(m.lambda);
    r.poles.push_back(m.lambda);
    r.natural_hz.push_back(w / kTwoPi);
    r.damped_hz.push_back(std::abs(m.lambda.imag()) / kTwoPi);
    r.damping_ratio.push_back(w > 0 ? -m.lambda.real() / w : 0.0);
    r.participation.push_back(m.participation);
    r.shapes.push_back(m.shape);
  }
  return r;
}

json::Json modal_json(const std::vector<double>& undamped_hz, const std::vector<double>& damped_hz,
                      const std::vector<double>& damping_ratio, const std::vector<Eigen::VectorXd>& shapes) {
  json::Json j;
  j["undamped_hz"] = json::array(undamped_hz);
  j["damped_hz"] = json::array(damped_hz);
  j["damping_ratio"] = json::array(damping_ratio);
  j["shapes"] = json::Json::array();
  for (const auto& sh : shapes) j["shapes"].push_back(json::array(sh));
  return j;
}

json::Json modes_json(const ModalResult& r) {
  std::vector<Eigen::VectorXd> shapes;
  for (const auto& sh : r.shapes) shapes.push_back(Eigen::VectorXd(sh));
  return modal_json(r.undamped_hz, r.damped_hz, r.damping_ratio, shapes);
}

void write_modes_json(std::ostream& os, const ModalResult& r) { os << json::line(modes_json(r)) << "\n"; }

void write_mode_table_json(std::ostream& os, const ModeTable& t) {
  json::Json j;
  j["model"] = t.model;
  j["loop"] = t.loop;
  j["rack"] = t.rack;
  const json::Json modal = modal_json(t.undamped_hz, t.damped_hz, t.damping_ratio, t.shapes);
  for (const auto& [key, value] : modal.items()) j[key] = value;
  j["dofs"] = t.dofs;
  if (t.poles) j["participation"] = json::array(t.participation);
  if (!t.dominant.empty()) {
    j["dominant"] = t.dominant;
    json::Json share;
    for (size_t p = 0; p < t.part_names.size(); ++p) share[t.part_names[p]] = json::array(t.shares[p]);
    j["share"] = share;
  }
  os << json::line(j) << "\n";
}

}  // namespace arisim::linear
