#include "arisim/linear/freqresp.hpp"

#include "arisim/error.hpp"
#include "arisim/json/json.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <map>

namespace arisim::linear {

namespace {
constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kFt = 0.3048;             // m per ft
constexpr double kLbf = 4.4482216152605;   // N per lbf

std::string prefix(const std::string& name) {
  const auto p = name.rfind('.');
  return p == std::string::npos ? name : name.substr(0, p);
}
}  // namespace

FreqRespSolver::FreqRespSolver(const aris::Lti& ss) : ss_(ss) {
  const Eigen::Index n = ss.A.rows();
  if (ss.A.cols() != n || ss.B.rows() != n || ss.C.cols() != n || ss.D.rows() != ss.C.rows() ||
      ss.D.cols() != ss.B.cols())
    throw RunError("freqresp: inconsistent state-space dimensions");
  if (n == 0) {
    H_.resize(0, 0);
    Q_.resize(0, 0);
    QtB_.resize(0, ss.B.cols());
    A_ld_.resize(0, 0);
    return;
  }
  Eigen::HessenbergDecomposition<Eigen::MatrixXd> hd(ss.A);
  const Eigen::MatrixXd Q = hd.matrixQ();
  Eigen::MatrixXd H = hd.matrixH();
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j + 2; i < n; ++i) H(i, j) = 0.0;  // exact Hessenberg
  H_ = H.cast<std::complex<double>>();
  Q_ = Q;
  QtB_ = (Q.transpose() * ss.B).cast<std::complex<double>>();
  A_ld_ = ss.A.cast<long double>();
}

Eigen::MatrixXcd FreqRespSolver::solve(std::complex<double> s, const Eigen::MatrixXcd& rhs) const {
  const Eigen::Index n = H_.rows();
  Eigen::MatrixXcd a = -H_;
  a.diagonal().array() += s;
  Eigen::MatrixXcd x = rhs;
  // Gaussian elimination of the upper Hessenberg matrix, adjacent-row pivoting.
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    if (std::abs(a(k + 1, k)) > std::abs(a(k, k))) {
      a.row(k).segment(k, n - k).swap(a.row(k + 1).segment(k, n - k));
      x.row(k).swap(x.row(k + 1));
    }
    if (a(k + 1, k) == 0.0) continue;
    const std::complex<double> l = a(k + 1, k) / a(k, k);
    a.row(k + 1).segment(k, n - k) -= l * a.row(k).segment(k, n - k);
    x.row(k + 1) -= l * x.row(k);
  }
  for (Eigen::Index k = n - 1; k >= 0; --k) {
    if (k + 1 < n) x.row(k) -= a.row(k).segment(k + 1, n - k - 1) * x.bottomRows(n - k - 1);
    x.row(k) /= a(k, k);
  }
  return x;
}

Eigen::MatrixXcd FreqRespSolver::state_response(double w, const Eigen::MatrixXd& B,
                                                const Eigen::MatrixXcd& QtB) const {
  using LdMatrix = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const std::complex<double> s(0.0, w);
  auto times = [](const Eigen::MatrixXd& M, const Eigen::MatrixXcd& Z) {  // real M times complex Z
    Eigen::MatrixXcd P(M.rows(), Z.cols());
    P.real() = M * Z.real();
    P.imag() = M * Z.imag();
    return P;
  };
  Eigen::MatrixXcd X = times(Q_, solve(s, QtB));
  // Iterative refinement (see the header): r = B - (jw I - A) X with the
  // original A, accumulated in long double, then X += Q (jw I - H)^-1 Q^T r.
  const LdMatrix Bl = B.cast<long double>();
  const long double wl = w;
  for (int step = 0; step < kRefinementSteps; ++step) {
    const LdMatrix Xr = X.real().cast<long double>(), Xi = X.imag().cast<long double>();
    const LdMatrix Rr = Bl + wl * Xi + A_ld_ * Xr;  // Re(B - jw X + A X)
    const LdMatrix Ri = A_ld_ * Xi - wl * Xr;       // Im(...)
    Eigen::MatrixXcd R(B.rows(), B.cols());
    R.real() = Rr.cast<double>();
    R.imag() = Ri.cast<double>();
    X += times(Q_, solve(s, times(Q_.transpose(), R)));
  }
  return X;
}

Eigen::MatrixXcd FreqRespSolver::evaluate(double f_hz) const {
  const Eigen::MatrixXcd X = state_response(kTwoPi * f_hz, ss_.B, QtB_);
  return ss_.C.cast<std::complex<double>>() * X + ss_.D.cast<std::complex<double>>();
}

Eigen::VectorXcd FreqRespSolver::evaluate_input(double f_hz, int input) const {
  const Eigen::MatrixXcd X = state_response(kTwoPi * f_hz, ss_.B.col(input), QtB_.col(input));
  return ss_.C.cast<std::complex<double>>() * X + ss_.D.col(input).cast<std::complex<double>>();
}

FreqResp FreqRespSolver::response(int input, int output, const std::vector<double>& f) const {
  if (input < 0 || input >= ss_.B.cols() || output < 0 || output >= ss_.C.rows())
    throw InputError("", 0, "freqresp", "input/output index out of range");
  std::vector<std::complex<double>> h;
  h.reserve(f.size());
  for (double fi : f) h.push_back(evaluate_input(fi, input)(output));
  return make_freqresp(ss_.input_names.at(input), ss_.output_names.at(output), f, h);
}

std::vector<std::vector<FreqResp>> FreqRespSolver::all(const std::vector<double>& f) const {
  const Eigen::Index nu = ss_.B.cols(), ny = ss_.C.rows();
  std::vector<std::vector<std::vector<std::complex<double>>>> h(
      nu, std::vector<std::vector<std::complex<double>>>(ny));
  for (double fi : f) {
    const Eigen::MatrixXcd g = evaluate(fi);
    for (Eigen::Index i = 0; i < nu; ++i)
      for (Eigen::Index o = 0; o < ny; ++o) h[i][o].push_back(g(o, i));
  }
  std::vector<std::vector<FreqResp>> r(nu);
  for (Eigen::Index i = 0; i < nu; ++i)
    for (Eigen::Index o = 0; o < ny; ++o)
      r[i].push_back(make_freqresp(ss_.input_names.at(i), ss_.output_names.at(o), f, h[i][o]));
  return r;
}

FreqResp freqresp(const aris::Lti& ss, int input_index, int output_index,
                  const std::vector<double>& freqs_hz) {
  return FreqRespSolver(ss).response(input_index, output_index, freqs_hz);
}

FreqResp make_freqresp(const std::string& input, const std::string& output,
                       const std::vector<double>& f, const std::vector<std::complex<double>>& h) {
  FreqResp r;
  r.input = input;
  r.output = output;
  r.frequency_hz = f;
  r.units = pair_units(input, output);
  double prev = 0.0;
  for (size_t k = 0; k < h.size(); ++k) {
    const double mag = std::abs(h[k]);
    r.magnitude.push_back(mag);
    r.magnitude_db.push_back(20.0 * std::log10(mag));
    double ph = std::arg(h[k]) * 180.0 / M_PI;
    if (k > 0) ph -= 360.0 * std::round((ph - prev) / 360.0);
    r.phase_deg.push_back(ph);
    prev = ph;
  }
  return r;
}

std::string si_unit(const std::string& name) {
  static const std::map<std::string, std::string> u = {
      {"station.accel", "m/s^2"}, {"station.angaccel", "rad/s^2"}, {"rack.force", "N"},
      {"rack.accel", "m/s^2"},    {"rack.angaccel", "rad/s^2"},    {"rack.pos", "m"},
      {"rack.rot", "rad"}};
  // a flexible station's node channels: station.node.NAME.force|accel.AXIS
  if (name.rfind("station.node.", 0) == 0) {
    const std::string kind = prefix(name).substr(prefix(prefix(name)).size());
    if (kind == ".force") return "N";
    if (kind == ".accel") return "m/s^2";
  }
  const auto it = u.find(prefix(name));
  if (it == u.end()) throw InputError("", 0, "name", "no unit known for '" + name + "'");
  return it->second;
}

std::string thesis_unit(const std::string& name) {
  static const std::map<std::string, std::string> u = {{"m/s^2", "ft/s^2"}, {"m", "ft"},
                                                       {"N", "lbf"}};
  const std::string si = si_unit(name);
  const auto it = u.find(si);
  return it == u.end() ? si : it->second;
}

namespace {
double to_thesis(const std::string& si) {  // multiply an SI value to get the thesis unit
  if (si == "m/s^2" || si == "m") return 1.0 / kFt;
  if (si == "N") return 1.0 / kLbf;
  return 1.0;
}
std::string ratio(const std::string& out, const std::string& in) {
  if (out == in) return "1";
  auto wrap = [](const std::string& s) {
    return s.find('/') == std::string::npos ? s : "(" + s + ")";
  };
  return wrap(out) + "/" + wrap(in);
}
}  // namespace

std::string pair_units(const std::string& input, const std::string& output) {
  return ratio(si_unit(output), si_unit(input));
}

double thesis_scale(const std::string& input, const std::string& output) {
  return to_thesis(si_unit(output)) / to_thesis(si_unit(input));
}

FreqResp to_thesis_units(const FreqResp& r) {
  FreqResp t = r;
  const double k = thesis_scale(r.input, r.output);
  const double kdb = 20.0 * std::log10(k);
  for (auto& m : t.magnitude) m *= k;
  for (auto& d : t.magnitude_db) d += kdb;
  t.units = ratio(thesis_unit(r.output), thesis_unit(r.input));
  return t;
}

json::Json freqresp_json(const FreqResp& r) {
  json::Json j;
  j["frequency_hz"] = json::array(r.frequency_hz);
  j["magnitude"] = json::array(r.magnitude);
  j["magnitude_db"] = json::array(r.magnitude_db);
  j["phase_deg"] = json::array(r.phase_deg);
  j["units"] = r.units;
  j["input"] = r.input;
  j["output"] = r.output;
  return j;
}

void write_freqresp_json(std::ostream& os, const FreqResp& r,
                         const std::vector<std::pair<std::string, std::string>>& fields) {
  json::Json j = freqresp_json(r);
  for (const auto& [key, value] : fields) j[key] = value;
  os << json::line(j) << "\n";
}

units::Dimension input_dimension(int input) {
  if (input < 3) return units::kAcceleration;
  if (input < 6) return units::kAngularAcceleration;
  return units::kForce;
}

std::vector<double> logspace_hz(double f0, double f1, int n) {
  std::vector<double> f;
  if (n <= 0) return f;
  if (n == 1) return {f0};
  const double l0 = std::log10(f0), l1 = std::log10(f1);
  for (int i = 0; i < n; ++i) f.push_back(std::pow(10.0, l0 + (l1 - l0) * i / (n - 1)));
  return f;
}

}  // namespace arisim::linear
