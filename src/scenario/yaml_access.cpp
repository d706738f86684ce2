// Located, typed reading of YAML values with units (see yaml_access.hpp).
#include "yaml_access.hpp"
#include "magnitude_checks.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "arisim/error.hpp"

namespace arisim::scen {
namespace {

constexpr double kHuge = 1e30;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return s;
}

// The override (if any) that produced the value at `path`.
const std::pair<std::string, std::string>* override_for(const Source& src, const std::string& path) {
  for (const auto& o : src.overrides) {
    const std::string& p = o.first;
    if (path == p) return &o;
    if (path.size() > p.size() && path.compare(0, p.size(), p) == 0 &&
        (path[p.size()] == '.' || path[p.size()] == '['))
      return &o;
  }
  return nullptr;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

std::string suggestion(const std::string& key, const std::vector<std::string>& allowed) {
  std::string best;
  int best_d = 1 << 20;
  for (const auto& a : allowed) {
    const int d = units::edit_distance(key, a);
    if (d < best_d) best_d = d, best = a;
  }
  const int limit = std::max(2, static_cast<int>(key.size()) / 2);
  if (!best.empty() && best_d <= limit) return "; did you mean '" + best + "'?";
  return "; valid keys: " + join(allowed);
}

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "nothing (null)";
    default: return "undefined";
  }
}

void require_scalar(const Ctx& c, const std::string& expected) {
  if (!c.node().IsScalar())
    c.fail(std::string("expected ") + expected + ", got " + type_name(c.node()));
}

// A number's final checks: finite, not absurdly large, not denormal.
double checked(const Ctx& c, double v) {
  if (!std::isfinite(v)) c.fail("value is not a finite number");
  if (std::abs(v) > kHuge) c.fail("value " + fmt(v) + " is too large (|x| > 1e30 in SI)");
  check_not_denormal(c, v);
  return v;
}

// A dimensional value given as a bare number: refused unless the file opts in
// with bare_numbers: si.  Zero is zero in every unit and needs none.
void check_has_unit(const Ctx& c, const units::Quantity& q, const units::Dimension& d, const char* hint = "") {
  if (q.has_unit || c.source().bare_si || q.value == 0.0 || d.same(units::kDimensionless)) return;
  c.fail(units::missing_unit_reason(q.value, d) + hint + " (or put 'bare_numbers: si' at the top of the file to take bare numbers as SI)");
}

// One leaf number: with `factor`, a plain number times factor; else text with units.
double read_leaf(const Ctx& c, const units::Dimension& d, std::optional<double> factor, const char* hint = "") {
  require_scalar(c, "a number");
  const std::string text = c.node().Scalar();
  const std::string l = lower(text);
  if (l == ".nan" || l == ".inf" || l == "-.inf" || l == "+.inf")
    c.fail("value '" + text + "' is not a finite number");
  try {
    if (factor) {
      const units::Quantity q = units::parse_quantity(text);
      if (q.has_unit) c.fail("'" + text + "': give plain numbers when 'unit' is given");
      return checked(c, q.value * *factor);
    }
    const double v = checked(c, units::to_si(text, d));
    check_has_unit(c, units::parse_quantity(text), d, hint);
    return v;
  } catch (const std::invalid_argument& e) {
    c.fail(e.what());
  }
}

// {value: X, unit: U} (or {diagonal: X, unit: U}): the inner node and the factor.
struct Unwrapped {
  Ctx value;
  std::optional<double> factor;
  bool diagonal = false;
};

Unwrapped unwrap(const Ctx& c, const units::Dimension& d, bool allow_diagonal) {
  if (!c.node().IsMap()) return {c, std::nullopt, false};
  std::vector<std::string> keys = {"value", "unit"};
  if (allow_diagonal) keys.push_back("diagonal");
  MapView m(c, keys);
  if (m.has("value") && m.has("diagonal"))
    c.fail_key("diagonal", "give either 'value' or 'diagonal', not both");
  const bool diag = m.has("diagonal");
  Ctx inner = diag ? m.require("diagonal") : m.require("value");
  std::optional<double> factor;
  if (auto u = m.get("unit")) {
    require_scalar(*u, "a unit name");
    try {
      factor = units::unit_factor(u->node().Scalar(), d);
    } catch (const std::invalid_argument& e) {
      u->fail(e.what());
    }
  }
  return {inner, factor, diag};
}

std::vector<double> read_numbers(const Ctx& c, const units::Dimension& d, std::optional<double> f) {
  if (!c.node().IsSequence()) c.fail(std::string("expected a list of numbers, got ") + type_name(c.node()));
  std::vector<double> out;
  for (size_t i = 0; i < c.node().size(); ++i)
    out.push_back(read_leaf(c.element(c.node()[i], i), d, f, "; or give the list as {value: [...], unit: U}"));
  return out;
}

Vec3 to_vec3(const Ctx& c, const std::vector<double>& v) {
  if (v.size() != 3) c.fail("expected 3 components, got " + std::to_string(v.size()));
  return Vec3(v[0], v[1], v[2]);
}

std::vector<Ctx> rows_of(const Ctx& c, size_t n) {
  if (!c.node().IsSequence() || c.node().size() != n)
    c.fail("expected a " + std::to_string(n) + "x" + std::to_string(n) + " matrix (a list of " +
           std::to_string(n) + " lists)");
  std::vector<Ctx> rows;
  for (size_t i = 0; i < n; ++i) {
    Ctx r = c.element(c.node()[i], i);
    if (!r.node().IsSequence() || r.node().size() != n)
      r.fail("matrix row must be a list of " + std::to_string(n) + " numbers");
    rows.push_back(r);
  }
  return rows;
}

double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

void check_symmetric(const Ctx& c, const Eigen::MatrixXd& m, const std::string& what) {
  const double scale = max_abs(m);
  const double asym = max_abs(m - m.transpose());
  if (asym > 1e-9 * scale) {
    Eigen::Index r = 0, k = 0;
    (m - m.transpose()).cwiseAbs().maxCoeff(&r, &k);
    c.fail(what + " is not symmetric: element (" + std::to_string(r + 1) + "," + std::to_string(k + 1) +
           ") = " + fmt(m(r, k)) + " but (" + std::to_string(k + 1) + "," + std::to_string(r + 1) +
           ") = " + fmt(m(k, r)));
  }
}

}  // namespace

// ---- Ctx ----

int Ctx::line() const {
  if (key_line_ > 0) return key_line_;
  if (!node_.IsDefined()) return 0;
  const YAML::Mark m = node_.Mark();
  return m.line >= 0 ? m.line + 1 : 0;
}

std::string Ctx::child_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

Ctx Ctx::element(const YAML::Node& n, size_t i) const {
  return {n, path_ + "[" + std::to_string(i) + "]", src_};
}

void Ctx::fail(const std::string& reason) const { fail_at(*src_, path_, line(), reason); }

void Ctx::fail_key(const std::string& key, const std::string& reason) const {
  fail_at(*src_, child_path(key), line(), reason);
}

void fail_at(const Source& src, const std::string& path, int line, const std::string& reason) {
  if (const auto* o = override_for(src, path))
    throw InputError("", 0, path, reason + " (from --set '" + o->second + "')");
  throw InputError(src.file, line, path, reason);
}

// ---- MapView ----

MapView::MapView(const Ctx& ctx, std::vector<std::string> allowed) : ctx_(ctx) {
  if (ctx.node().IsNull()) return;  // an empty mapping
  if (!ctx.node().IsMap()) ctx.fail(std::string("expected a mapping, got ") + type_name(ctx.node()));
  for (auto it = ctx.node().begin(); it != ctx.node().end(); ++it) {
    const YAML::Node k = it->first;
    const Ctx kc(k, ctx.path(), &ctx.source());
    if (!k.IsScalar()) kc.fail("keys must be plain names");
    const std::string key = k.Scalar();
    const int line = kc.line();
    for (const auto& e : entries_)
      if (e.key == key) {
        const int first = Ctx(e.key_node, "", &ctx.source()).line();
        fail_at(ctx.source(), ctx.child_path(key), line,
                "duplicate key '" + key + "'" + (first > 0 ? " (first given at line " + std::to_string(first) + ")" : ""));
      }
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end())
      fail_at(ctx.source(), ctx.child_path(key), line, "unknown key '" + key + "'" + suggestion(key, allowed));
    entries_.push_back({key, k, it->second});
  }
}

const MapView::Entry* MapView::find(const std::string& key) const {
  for (const auto& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

std::optional<Ctx> MapView::get(const std::string& key) const {
  const Entry* e = find(key);
  if (!e) return std::nullopt;
  const int key_line = Ctx(e->key_node, "", &ctx_.source()).line();
  Ctx c = ctx_.child(e->value, key, key_line);
  if (e->value.IsNull()) fail_at(ctx_.source(), c.path(), key_line, "key '" + key + "' has no value");
  return c;
}

Ctx MapView::require(const std::string& key, const std::string& hint) const {
  if (auto c = get(key)) return *c;
  fail_missing(key, hint);
}

void MapView::fail_missing(const std::string& key, const std::string& hint) const {
  ctx_.fail_key(key, "missing required key '" + key + "'" + (hint.empty() ? "" : " (" + hint + ")"));
}

// ---- readers ----

std::vector<Ctx> read_seq(const Ctx& c) {
  std::vector<Ctx> out;
  if (c.node().IsNull()) return out;
  if (!c.node().IsSequence()) c.fail(std::string("expected a list, got ") + type_name(c.node()));
  for (size_t i = 0; i < c.node().size(); ++i) out.push_back(c.element(c.node()[i], i));
  return out;
}

std::string read_string(const Ctx& c) {
  require_scalar(c, "a string");
  return c.node().Scalar();
}

std::string read_name(const Ctx& c) {
  const std::string s = read_string(c);
  const bool ok = !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char ch) {
    return std::isalnum(ch) || ch == '_' || ch == '-';
  });
  if (!ok) c.fail("name '" + s + "' must be non-empty letters, digits, '_' or '-'");
  return s;
}

bool read_bool(const Ctx& c) {
  require_scalar(c, "true or false");
  const std::string l = lower(c.node().Scalar());
  if (l == "true" || l == "yes" || l == "on") return true;
  if (l == "false" || l == "no" || l == "off") return false;
  c.fail("expected true or false, got '" + c.node().Scalar() + "'");
}

long read_int(const Ctx& c, long min, long max) {
  require_scalar(c, "an integer");
  const std::string s = c.node().Scalar();
  size_t used = 0;
  long v = 0;
  try {
    v = std::stol(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size()) c.fail("expected an integer, got '" + s + "'");
  if (v < min || v > max)
    c.fail("value " + s + " is out of range [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return v;
}

std::string read_choice(const Ctx& c, const std::vector<std::string>& choices) {
  const std::string s = read_string(c);
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  c.fail("'" + s + "' is not one of: " + join(choices));
}

double read_scalar(const Ctx& c, const units::Dimension& d) {
  const Unwrapped u = unwrap(c, d, false);
  return read_leaf(u.value, d, u.factor);
}

double read_positive(const Ctx& c, const units::Dimension& d) {
  const double v = read_scalar(c, d);
  if (!(v > 0)) c.fail("must be positive, got " + fmt(v));
  return v;
}

double read_nonnegative(const Ctx& c, const units::Dimension& d) {
  const double v = read_scalar(c, d);
  if (v < 0) c.fail("must not be negative, got " + fmt(v));
  return v;
}

double read_angular_speed(const Ctx& c) {
  std::string text;
  if (c.node().IsMap()) {
    MapView m(c, {"value", "unit"});
    text = read_string(m.require("value"));
    if (auto u = m.get("unit")) text += " " + read_string(*u);
  } else {
    text = read_string(c);
  }
  double v = 0.0;
  units::Quantity q;
  try {
    v = checked(c, units::angular_speed_to_si(text));
    q = units::parse_quantity(text);
  } catch (const std::invalid_argument& e) {
    c.fail(e.what());
  }
  if (!q.has_unit && !c.source().bare_si && q.value != 0.0)
    c.fail(units::missing_angular_speed_unit_reason(q.value) +
           " (or put 'bare_numbers: si' at the top of the file to take bare numbers as SI: rad/s)");
  return v;
}

bool read_bare_numbers(const Ctx& root) {
  if (!root.node().IsMap()) return false;
  const YAML::Node v = root.node()["bare_numbers"];
  if (!v.IsDefined()) return false;
  const int line = v.Mark().line >= 0 ? v.Mark().line + 1 : 0;
  const Ctx c(v, "bare_numbers", &root.source(), line);
  if (v.IsNull()) c.fail("key 'bare_numbers' has no value");
  return read_choice(c, {"none", "si"}) == "si";
}

std::vector<double> read_list(const Ctx& c, const units::Dimension& d) {
  const Unwrapped u = unwrap(c, d, false);
  return read_numbers(u.value, d, u.factor);
}

Vec3 read_vec3(const Ctx& c, const units::Dimension& d) {
  const Unwrapped u = unwrap(c, d, false);
  return to_vec3(u.value, read_numbers(u.value, d, u.factor));
}

Vec3 read_axis(const Ctx& c) {
  const Vec3 v = read_vec3(c, units::kDimensionless);
  if (!(v.norm() > 1e-12)) c.fail("axis vector must not be zero");
  return v.normalized();
}

Mat3 read_mat3(const Ctx& c, const units::Dimension& d) {
  const Unwrapped u = unwrap(c, d, true);
  if (u.diagonal) return to_vec3(u.value, read_numbers(u.value, d, u.factor)).asDiagonal();
  Mat3 m;
  const auto rows = rows_of(u.value, 3);
  for (int i = 0; i < 3; ++i) {
    const auto r = read_numbers(rows[i], d, u.factor);
    for (int j = 0; j < 3; ++j) m(i, j) = r[j];
  }
  return m;
}

Mat6 read_mat6(const Ctx& c, const std::array<units::Dimension, 4>& blocks) {
  Ctx value = c;
  std::optional<units::UnitSystem> sys;
  if (c.node().IsMap()) {
    MapView m(c, {"value", "units"});
    value = m.require("value");
    if (auto u = m.get("units")) {
      try {
        sys = units::parse_unit_system(read_string(*u));
      } catch (const std::invalid_argument& e) {
        u->fail(e.what());
      }
    }
  }
  Mat6 out;
  const auto rows = rows_of(value, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const units::Dimension& d = blocks[(i < 3 ? 0 : 2) + (j < 3 ? 0 : 1)];
      std::optional<double> f;
      if (sys) f = units::system_factor(*sys, d);
      out(i, j) = read_leaf(rows[i].element(rows[i].node()[j], j), d, f,
                            "; or give the matrix as {value: [[...], ...], units: si} or units: thesis");
    }
  return out;
}

void check_inertia(const Ctx& c, Mat3& inertia) {
  check_symmetric(c, inertia, "inertia matrix");
  // Within the tolerance above (1e-9 of the largest element) the matrix is
  // made exactly symmetric: the model's Inertia(Mat33) accepts only
  // elementwise equality to about 1e-14, so an input differing in the 12th
  // digit would pass here and fail there.
  inertia = 0.5 * (inertia + inertia.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Mat3> es(inertia);
  const Vec3 p = es.eigenvalues();  // ascending
  if (!(p(0) > 1e-12 * std::max(1.0, p(2))))
    c.fail("inertia matrix is not positive definite (principal moments " + fmt(p(0)) + ", " + fmt(p(1)) +
           ", " + fmt(p(2)) + " kg m^2)");
  if (p(2) > (p(0) + p(1)) * (1 + 1e-9))
    c.fail("inertia violates the triangle inequality: principal moment " + fmt(p(2)) + " > " + fmt(p(0)) +
           " + " + fmt(p(1)) + " kg m^2 (no rigid body has these)");
}

void check_sym_psd(const Ctx& c, const Mat6& m, const std::string& what) {
  check_symmetric(c, m, what);
  Eigen::SelfAdjointEigenSolver<Mat6> es(0.5 * (m + m.transpose()));
  const double lo = es.eigenvalues()(0);
  if (lo < -1e-9 * std::max(max_abs(m), 1e-300))
    c.fail(what + " is not positive semi-definite (smallest eigenvalue " + fmt(lo) + ")");
}

}  // namespace arisim::scen
