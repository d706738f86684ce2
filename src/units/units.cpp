// Unit table and a small recursive-descent parser for unit expressions
// (see include/arisim/units/units.hpp for the grammar and the unit names).
#include "arisim/units/units.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <vector>

namespace arisim::units {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFt = 0.3048;
constexpr double kIn = 0.0254;
constexpr double kLbf = 4.4482216152605;
constexpr double kSlug = kLbf / kFt;  // lbf s^2 / ft = 14.593902937206364 kg
constexpr double kG0 = 9.80665;

const std::map<std::string, UnitValue>& unit_table() {
  static const std::map<std::string, UnitValue> t = {
      {"kg", {1.0, kMass}}, {"g", {1e-3, kMass}}, {"slug", {kSlug, kMass}},
      {"lbm", {0.45359237, kMass}},
      {"m", {1.0, kLength}}, {"km", {1e3, kLength}}, {"cm", {1e-2, kLength}},
      {"mm", {1e-3, kLength}}, {"um", {1e-6, kLength}}, {"nm", {1e-9, kLength}},
      {"ft", {kFt, kLength}}, {"in", {kIn, kLength}},
      {"s", {1.0, kTime}}, {"ms", {1e-3, kTime}}, {"us", {1e-6, kTime}},
      {"min", {60.0, kTime}}, {"h", {3600.0, kTime}},
      {"rad", {1.0, kAngle}}, {"mrad", {1e-3, kAngle}}, {"urad", {1e-6, kAngle}},
      {"deg", {kPi / 180.0, kAngle}}, {"rev", {2.0 * kPi, kAngle}},
      {"N", {1.0, kForce}}, {"mN", {1e-3, kForce}}, {"uN", {1e-6, kForce}},
      {"kN", {1e3, kForce}}, {"lbf", {kLbf, kForce}},
      {"Hz", {1.0, kFrequency}}, {"mHz", {1e-3, kFrequency}}, {"kHz", {1e3, kFrequency}},
      {"rpm", {2.0 * kPi / 60.0, kAngularRate}},
      {"g0", {kG0, kAcceleration}}, {"ug", {kG0 * 1e-6, kAcceleration}},
      {"micro_g", {kG0 * 1e-6, kAcceleration}}, {"milli_g", {kG0 * 1e-3, kAcceleration}},
  };
  return t;
}

// Names that are refused with a specific explanation.
const std::map<std::string, std::string>& refused_units() {
  static const std::map<std::string, std::string> t = {
      {"mg", "unit 'mg' is ambiguous (milligram or milli-g): write 'milli_g' for 1e-3 g0, "
             "or '1e-6 kg' for a milligram"},
      {"lb", "unit 'lb' is ambiguous: write 'lbf' (pound-force) or 'lbm' (pound-mass)"},
      {"Nm", "unknown unit 'Nm': write 'N*m' (newton metre)"},
      {"G", "unit 'G' is ambiguous: write 'g0' for standard gravity"},
  };
  return t;
}

[[noreturn]] void fail(const std::string& reason) { throw std::invalid_argument(reason); }

// A unit name that is not in the table (or is refused): the caller that knows
// the wanted dimension replaces the reason with a suggestion of that dimension.
struct UnknownUnit : std::invalid_argument {
  UnknownUnit(std::string n, const std::string& reason) : std::invalid_argument(reason), name(std::move(n)) {}
  std::string name;
};

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Common spellings that are not unit names here, and what they may mean
// (the wanted dimension picks one).
const std::map<std::string, std::vector<std::string>>& spellings() {
  static const std::map<std::string, std::vector<std::string>> t = {
      {"meter", {"m"}}, {"meters", {"m"}}, {"metre", {"m"}}, {"metres", {"m"}},
      {"kilometer", {"km"}}, {"kilometers", {"km"}}, {"kilometre", {"km"}}, {"kilometres", {"km"}},
      {"centimeter", {"cm"}}, {"centimetre", {"cm"}}, {"millimeter", {"mm"}}, {"millimetre", {"mm"}},
      {"millimeters", {"mm"}}, {"millimetres", {"mm"}}, {"micron", {"um"}}, {"microns", {"um"}},
      {"foot", {"ft"}}, {"feet", {"ft"}}, {"inch", {"in"}}, {"inches", {"in"}},
      {"sec", {"s"}}, {"secs", {"s"}}, {"second", {"s"}}, {"seconds", {"s"}}, {"msec", {"ms"}},
      {"minute", {"min"}}, {"minutes", {"min"}}, {"mins", {"min"}},
      {"hour", {"h"}}, {"hours", {"h"}}, {"hr", {"h"}}, {"hrs", {"h"}},
      {"kilogram", {"kg"}}, {"kilograms", {"kg"}}, {"kgs", {"kg"}}, {"gram", {"g"}}, {"grams", {"g"}},
      {"slugs", {"slug"}},
      {"lb", {"lbf", "lbm"}}, {"lbs", {"lbf", "lbm"}}, {"pound", {"lbf", "lbm"}}, {"pounds", {"lbf", "lbm"}},
      {"lbsf", {"lbf"}}, {"lbfs", {"lbf"}}, {"lbms", {"lbm"}},
      {"newton", {"N"}}, {"newtons", {"N"}}, {"hertz", {"Hz"}},
      {"radian", {"rad"}}, {"radians", {"rad"}}, {"degree", {"deg"}}, {"degrees", {"deg"}}, {"degs", {"deg"}},
      {"revs", {"rev"}}, {"revolution", {"rev"}}, {"revolutions", {"rev"}},
      {"kgm2", {"kg*m^2"}}, {"kgm", {"kg*m"}}, {"slugft2", {"slug*ft^2"}},
      {"nm", {"N*m"}}, {"lbfft", {"lbf*ft"}}, {"ftlbf", {"ft*lbf"}},
      {"micro_gs", {"micro_g"}}, {"microg", {"ug"}}, {"mug", {"ug"}}, {"g0s", {"g0"}},
  };
  return t;
}

UnitValue lookup_unit(const std::string& name) {
  const auto& refused = refused_units();
  if (auto it = refused.find(name); it != refused.end()) throw UnknownUnit(name, it->second);
  const auto& t = unit_table();
  if (auto it = t.find(name); it != t.end()) return it->second;
  throw UnknownUnit(name, "unknown unit '" + name + "'");
}

// Replace the UTF-8 micro sign and middle dot by 'u' and '*'.
std::string normalise(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xB5) {
      out += 'u', ++i;
    } else if (c == 0xCE && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xBC) {
      out += 'u', ++i;  // Greek small mu
    } else if (c == 0xC2 && i + 1 < s.size() && static_cast<unsigned char>(s[i + 1]) == 0xB7) {
      out += '*', ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

// expr := term { ('*' | '/' | whitespace) term };  term := primary ['^' int];
// primary := name | '1' | '(' expr ')'
class UnitParser {
 public:
  explicit UnitParser(std::string text) : s_(std::move(text)) {}

  UnitValue parse_all() {
    skip_space();
    if (at_end()) fail("empty unit");
    UnitValue u = expr();
    skip_space();
    if (!at_end()) fail("unexpected '" + s_.substr(i_) + "' in unit '" + s_ + "'");
    return u;
  }

 private:
  std::string s_;
  size_t i_ = 0;

  bool at_end() const { return i_ >= s_.size(); }
  char peek() const { return at_end() ? '\0' : s_[i_]; }
  void skip_space() {
    while (!at_end() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  static bool name_start(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
  static bool name_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

  UnitValue expr() {
    UnitValue acc = term();
    for (;;) {
      const size_t before = i_;
      skip_space();
      const char c = peek();
      if (c == '*' || c == '/') {
        ++i_;
        skip_space();
        const UnitValue rhs = term();
        acc = c == '*' ? UnitValue{acc.factor * rhs.factor, acc.dim * rhs.dim}
                       : UnitValue{acc.factor / rhs.factor, acc.dim / rhs.dim};
      } else if (i_ > before && (name_start(c) || c == '(' || c == '1')) {
        const UnitValue rhs = term();  // juxtaposition: product
        acc = {acc.factor * rhs.factor, acc.dim * rhs.dim};
      } else {
        i_ = before;
        return acc;
      }
    }
  }

  UnitValue term() {
    UnitValue u = primary();
    const size_t after = i_;
    skip_space();
    if (peek() != '^') {
      i_ = after;  // leave the space: it may mean a product
      return u;
    }
    ++i_;
    skip_space();
    const int n = exponent();
    return {std::pow(u.factor, n), u.dim.pow(n)};
  }

  int exponent() {
    size_t start = i_;
    if (peek() == '-' || peek() == '+') ++i_;
    while (std::isdigit(static_cast<unsigned char>(peek()))) ++i_;
    const std::string digits = s_.substr(start, i_ - start);
    if (digits.empty() || digits == "-" || digits == "+")
      fail("expected an integer power after '^' in unit '" + s_ + "'");
    const size_t sign = digits[0] == '-' || digits[0] == '+' ? 1 : 0;
    if (digits.size() - sign > 3) fail("power '" + digits + "' in unit '" + s_ + "' is out of range (at most 3 digits)");
    return std::stoi(digits);
  }

  UnitValue primary() {
    const char c = peek();
    if (c == '(') {
      ++i_;
      skip_space();
      UnitValue u = expr();
      skip_space();
      if (peek() != ')') fail("missing ')' in unit '" + s_ + "'");
      ++i_;
      return u;
    }
    if (c == '1') {
      ++i_;
      return {1.0, kDimensionless};
    }
    if (!name_start(c)) {
      if (at_end()) fail("unit '" + s_ + "' ends with an operator");
      fail("unexpected '" + std::string(1, c) + "' in unit '" + s_ + "'");
    }
    const size_t start = i_;
    while (name_char(peek())) ++i_;
    return lookup_unit(s_.substr(start, i_ - start));
  }
};

struct NamedDim {
  Dimension dim;
  const char* name;
};

const std::vector<NamedDim>& named_dims() {
  static const std::vector<NamedDim> t = {
      {kDimensionless, "dimensionless"}, {kMass, "mass"}, {kLength, "length"},
      {kTime, "time"}, {kAngle, "angle"}, {kFrequency, "frequency (1/s)"},
      {kAngularRate, "angular rate (angle/time)"}, {kVelocity, "velocity"},
      {kAcceleration, "acceleration"}, {kAngularAcceleration, "angular acceleration"},
      {kForce, "force"}, {kTorque, "torque"}, {kImpulse, "impulse (force*time)"},
      {kStiffness, "stiffness (force/length)"}, {kForcePerAngle, "force/angle"},
      {kRotStiffness, "rotational stiffness (torque/angle)"}, {kDampingTr, "damping (force*time/length)"},
      {kDampingCross, "force*time/angle"}, {kDampingRot, "rotational damping (torque*time/angle)"},
      {kInertia, "inertia (mass*length^2)"}, {kGravParam, "gravitational parameter (length^3/time^2)"},
      {kPsdAccel, "acceleration PSD ((m/s^2)^2/Hz)"}, {kPsdAngAccel, "angular acceleration PSD ((rad/s^2)^2/Hz)"},
  };
  return t;
}

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

void check_dimension(const Quantity& q, const Dimension& expected) {
  if (!q.has_unit || expected.accepts(q.dim)) return;
  std::string msg = "unit '" + q.unit + "' has dimension " + dimension_name(q.dim) + ", expected " +
                    dimension_name(expected) + " (SI unit " + si_unit_name(expected) + ")";
  if (expected.same(kAngularRate) && q.dim.same(kFrequency))
    msg += "; Hz counts cycles, not radians: write rad/s or rpm";
  if (expected.same(kFrequency) && q.dim.same(kAngularRate))
    msg += "; a frequency is in Hz (cycles per second), not rad/s";
  if (expected.same(kAcceleration) && q.dim.same(kMass))
    msg += "; 'g' is the gram: write 'g0' for standard gravity or 'ug' for micro-g";
  if (expected.same(kMass) && q.dim.same(kForce))
    msg += "; 'lbf' is the pound-force: write 'lbm' for the pound-mass (or 'slug')";
  if (expected.same(kForce) && q.dim.same(kMass))
    msg += "; for the pound-force write 'lbf'";
  fail(msg);
}


// The leading number of a trimmed quantity text ("" when there is none).
std::string number_part(const std::string& t) {
  const char* begin = t.c_str();
  char* end = nullptr;
  (void)std::strtod(begin, &end);
  return t.substr(0, static_cast<size_t>(end - begin));
}

// `expr` with every whole name `from` replaced by `to`.
std::string replace_name(const std::string& expr, const std::string& from, const std::string& to) {
  std::string out;
  size_t i = 0;
  while (i < expr.size()) {
    const auto c = static_cast<unsigned char>(expr[i]);
    if (std::isalpha(c) || c == '_') {
      size_t j = i;
      while (j < expr.size() && (std::isalnum(static_cast<unsigned char>(expr[j])) || expr[j] == '_')) ++j;
      const std::string word = expr.substr(i, j - i);
      out += word == from ? to : word;
      i = j;
    } else {
      out += expr[i++];
    }
  }
  return out;
}

// The unit expression `expr` with its unknown name `name` replaced so that it
// has one of the `wanted` dimensions: a known spelling first, then the same
// name in other letter case, then the nearest name (edit distance <= 2).  ""
// when none fits.
std::string suggest_unit(const std::string& expr, const std::string& name, const std::vector<Dimension>& wanted) {
  auto fits = [&](const std::string& candidate) {
    try {
      const UnitValue u = UnitParser(replace_name(expr, name, candidate)).parse_all();
      if (wanted.empty()) return true;
      for (const auto& w : wanted)
        if (w.accepts(u.dim)) return true;
    } catch (const std::invalid_argument&) {
    }
    return false;
  };
  const auto finish = [&](const std::string& c) { return replace_name(expr, name, c); };
  const std::string l = lower(name);
  if (auto it = spellings().find(l); it != spellings().end())
    for (const auto& c : it->second)
      if (fits(c)) return finish(c);
  for (const auto& [n, u] : unit_table())
    if (lower(n) == l && fits(n)) return finish(n);
  std::string best;
  int best_d = 3;
  for (const auto& [n, u] : unit_table()) {
    const int d = edit_distance(name, n);
    if (d < best_d && d < static_cast<int>(std::max(name.size(), n.size())) && fits(n)) best_d = d, best = n;
  }
  return best.empty() ? "" : finish(best);
}

// parse_quantity, with an unknown unit name answered by a suggestion of one of
// the wanted dimensions.
Quantity parse_quantity_for(const std::string& text, const std::vector<Dimension>& wanted) {
  try {
    return parse_quantity(text);
  } catch (const UnknownUnit& e) {
    const std::string t = trim(text);
    const std::string expr = normalise(trim(t.substr(number_part(t).size())));
    const std::string near = suggest_unit(expr, e.name, wanted);
    std::string msg = e.what();
    if (!near.empty()) msg += " (did you mean '" + near + "'?)";
    fail(msg);
  }
}

}  // namespace

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string si_unit_name(const Dimension& d) {
  std::string num, den;
  auto add = [&](const char* name, int e) {
    if (e == 0) return;
    std::string& side = e > 0 ? num : den;
    const int a = std::abs(e);
    if (!side.empty()) side += "*";
    side += name;
    if (a != 1) side += "^" + std::to_string(a);
  };
  add("kg", d.mass), add("m", d.length), add("s", d.time), add("rad", d.angle);
  if (num.empty()) num = "1";
  return den.empty() ? num : num + "/" + den;
}

std::string dimension_name(const Dimension& d) {
  for (const auto& nd : named_dims())
    if (nd.dim.same(d)) return nd.name;
  return si_unit_name(d);
}

UnitValue parse_unit(const std::string& expr) {
  const std::string e = normalise(expr);
  try {
    return UnitParser(e).parse_all();
  } catch (const UnknownUnit& u) {
    const std::string near = suggest_unit(trim(e), u.name, {});
    fail(std::string(u.what()) + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
}

Quantity parse_quantity(const std::string& text_in) {
  // (the unit's reason without a suggestion: parse_quantity_for adds one of the wanted dimension)
  const std::string text = trim(text_in);
  if (text.empty()) fail("empty value (expected a number, optionally with a unit)");
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin) fail("'" + text + "' does not start with a number");
  const std::string number = text.substr(0, static_cast<size_t>(end - begin));
  if (!std::isfinite(v)) fail("'" + number + "' is not a finite number");
  if (number.find_first_of("xXpP") != std::string::npos)
    fail("'" + number + "' is not a decimal number");
  const std::string rest = trim(text.substr(number.size()));
  Quantity q;
  q.value = v;
  if (rest.empty()) return q;
  const UnitValue u = UnitParser(normalise(rest)).parse_all();
  q.value = v * u.factor;
  q.dim = u.dim;
  q.has_unit = true;
  q.unit = rest;
  if (!std::isfinite(q.value)) fail("'" + text + "' overflows in SI units");
  return q;
}

double to_si(const std::string& text, const Dimension& expected) {
  const Quantity q = parse_quantity_for(text, {expected});
  check_dimension(q, expected);
  return q.value;
}

double unit_factor(const std::string& unit, const Dimension& expected) {
  return to_si("1 " + unit, expected);
}

double angular_speed_to_si(const std::string& text) {
  const Quantity q = parse_quantity_for(text, {kAngularRate, kFrequency});
  if (q.has_unit && q.dim.same(kFrequency)) return 2.0 * kPi * q.value;  // rev/s
  if (q.has_unit && !q.dim.same(kAngularRate))
    fail("unit '" + q.unit + "' has dimension " + dimension_name(q.dim) +
         ", expected an angular speed: rad/s, rpm, or Hz (revolutions per second)");
  return q.value;
}

const std::vector<UnitEntry>& unit_list() {
  static const std::vector<UnitEntry> list = [] {
    std::vector<UnitEntry> v;
    for (const auto& nd : named_dims()) {
      const size_t first = v.size();
      for (const auto& [n, u] : unit_table())
        if (u.dim.same(nd.dim)) v.push_back({n, u, ""});
      std::stable_sort(v.begin() + static_cast<long>(first), v.end(),
                       [](const UnitEntry& a, const UnitEntry& b) { return a.value.factor < b.value.factor; });
    }
    for (auto& e : v) {
      if (e.name == "g") e.note = "gram (not standard gravity: g0)";
      if (e.name == "g0") e.note = "standard gravity";
      if (e.name == "ug" || e.name == "micro_g") e.note = "micro-g, 1e-6 g0 (not the microgram)";
      if (e.name == "milli_g") e.note = "milli-g, 1e-3 g0";
      if (e.name == "rpm") e.note = "revolutions per minute";
      if (e.name == "rev") e.note = "one revolution, 2 pi rad";
      if (e.name == "Hz") e.note = "cycles per second (a rotor speed in Hz is revolutions per second)";
      if (e.name == "slug") e.note = "lbf s^2/ft";
      if (e.name == "lbm") e.note = "pound-mass";
      if (e.name == "lbf") e.note = "pound-force";
    }
    return v;
  }();
  return list;
}

namespace {

struct Example {
  Dimension dim;
  const char* first;   // the bare number is shown in this unit
  const char* second;  // and converted to this one
};

const std::vector<Example>& examples() {
  static const std::vector<Example> t = {
      {kMass, "kg", "slug"},           {kLength, "m", "ft"},
      {kTime, "s", "min"},             {kAngle, "deg", "rad"},
      {kFrequency, "Hz", "mHz"},       {kAngularRate, "rad/s", "rpm"},
      {kVelocity, "m/s", "ft/s"},      {kAcceleration, "m/s^2", "ug"},
      {kAngularAcceleration, "rad/s^2", "urad/s^2"},
      {kForce, "N", "lbf"},            {kTorque, "N*m", "lbf*ft"},
      {kImpulse, "N*s", "lbf*s"},      {kStiffness, "N/m", "lbf/ft"},
      {kForcePerAngle, "N/rad", "lbf/rad"},
      {kRotStiffness, "N*m/rad", "lbf*ft/rad"},
      {kDampingTr, "N*s/m", "lbf*s/ft"}, {kDampingCross, "N*s/rad", "lbf*s/rad"},
      {kDampingRot, "N*m*s/rad", "lbf*ft*s/rad"},
      {kInertia, "kg*m^2", "slug*ft^2"}, {kGravParam, "m^3/s^2", "km^3/s^2"},
      {kPsdAccel, "(m/s^2)^2/Hz", "ug^2/Hz"},
      {kPsdAngAccel, "(rad/s^2)^2/Hz", "(urad/s^2)^2/Hz"},
  };
  return t;
}

std::string short_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string two_examples(double v, const char* first, const char* second) {
  const double si = v * parse_unit(first).factor;
  return "e.g. '" + short_num(v) + " " + first + "' or '" + short_num(si / parse_unit(second).factor) + " " +
         second + "'";
}

}  // namespace

std::vector<std::string> unit_names_of(const Dimension& d) {
  std::vector<std::string> out;
  for (const auto& e : unit_list())
    if (e.value.dim.same(d)) out.push_back(e.name);
  return out;
}

std::pair<std::string, std::string> example_units(const Dimension& d) {
  for (const auto& e : examples())
    if (e.dim.same(d)) return {e.first, e.second};
  return {si_unit_name(d), si_unit_name(d)};
}

std::string missing_unit_reason(double v, const Dimension& d) {
  for (const auto& e : examples())
    if (e.dim.same(d)) return "needs a unit of " + dimension_name(d) + ", " + two_examples(v, e.first, e.second);
  return "needs a unit of " + dimension_name(d) + ", e.g. '" + short_num(v) + " " + si_unit_name(d) + "'";
}

std::string missing_angular_speed_unit_reason(double v) {
  return "needs a unit of angular rate or frequency, e.g. '" + short_num(v) + " Hz' or '" + short_num(60.0 * v) +
         " rpm' (Hz counts revolutions per second)";
}

UnitSystem parse_unit_system(const std::string& name) {
  if (name == "si" || name == "SI") return UnitSystem::si;
  if (name == "thesis") return UnitSystem::thesis;
  fail("unknown unit system '" + name + "' (use 'thesis' = slug, ft, lbf, s, rad; or 'si')");
}

double system_factor(UnitSystem sys, const Dimension& d) {
  if (sys == UnitSystem::si) return 1.0;
  return std::pow(kSlug, d.mass) * std::pow(kFt, d.length);  // s and rad are 1
}

}  // namespace arisim::units
