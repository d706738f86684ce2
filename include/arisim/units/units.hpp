// Physical units: parse "54.916 slug", "86.4 lbf/ft", "(m/s^2)^2/Hz" into SI.
//
// A quantity is a number followed by a unit expression: unit names joined by
// '*', '/' or spaces (a product), with integer powers '^N' and optional
// parentheses.  '/' divides by the next factor only, left to right:
// "N s/m" = (N*s)/m, "W/m^2/Hz" = W/(m^2*Hz).  A bare number is taken as SI
// here; the scenario loader refuses one for a dimensional key unless the file
// opts in (bare_numbers: si).
//
// Dimensions are exponent vectors over (mass, length, time, angle).  Angle is a
// dimension of its own, so "Hz" (cycles per second, 1/s) is never silently
// taken as "rad/s"; a target may declare its angle exponent optional (a
// rotational stiffness accepts "lbf*ft/rad" and "N*m").
//
// Names: kg g slug lbm | m km cm mm um nm ft in | s ms min h | rad mrad urad deg
// rev | N mN kN lbf | Hz mHz kHz rpm | g0 ug (= micro_g, 9.80665e-6 m/s^2, NOT
// microgram) milli_g.  "mg" (milligram or milli-g?) and "lb" (lbf or lbm?) are
// rejected as ambiguous.  `arisim units` prints the whole table (unit_list()).
// An unknown name is answered with a suggestion of the wanted dimension, which
// knows common spellings ("metre" -> m, "lbs" -> lbf for a force, lbm for a
// mass, "sec" -> s, "kgm2" -> kg*m^2).  Exact factors: ft = 0.3048 m, in = 0.0254 m,
// lbf = 4.4482216152605 N, slug = lbf s^2/ft, g0 = 9.80665 m/s^2.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace arisim::units {

struct Dimension {
  int mass = 0, length = 0, time = 0, angle = 0;
  bool angle_optional = false;  // as a target: also accept angle exponent 0

  constexpr Dimension operator*(const Dimension& o) const {
    return {mass + o.mass, length + o.length, time + o.time, angle + o.angle, false};
  }
  constexpr Dimension operator/(const Dimension& o) const {
    return {mass - o.mass, length - o.length, time - o.time, angle - o.angle, false};
  }
  constexpr Dimension pow(int n) const { return {mass * n, length * n, time * n, angle * n, false}; }
  constexpr Dimension with_optional_angle() const { return {mass, length, time, angle, true}; }
  // Exponents equal (the angle_optional flag is ignored).
  constexpr bool same(const Dimension& o) const {
    return mass == o.mass && length == o.length && time == o.time && angle == o.angle;
  }
  // Whether a quantity of dimension `got` may be used where *this is expected.
  constexpr bool accepts(const Dimension& got) const {
    return mass == got.mass && length == got.length && time == got.time &&
           (angle == got.angle || (angle_optional && got.angle == 0));
  }
};

// Named dimensions (exponents of kg, m, s, rad).
constexpr Dimension kDimensionless{0, 0, 0, 0};
constexpr Dimension kMass{1, 0, 0, 0};
constexpr Dimension kLength{0, 1, 0, 0};
constexpr Dimension kTime{0, 0, 1, 0};
constexpr Dimension kAngle{0, 0, 0, 1};
constexpr Dimension kFrequency{0, 0, -1, 0};             // Hz = 1/s (cycles per second)
constexpr Dimension kAngularRate{0, 0, -1, 1};           // rad/s
constexpr Dimension kVelocity{0, 1, -1, 0};              // m/s
constexpr Dimension kAcceleration{0, 1, -2, 0};          // m/s^2
constexpr Dimension kAngularAcceleration{0, 0, -2, 1};   // rad/s^2
constexpr Dimension kForce{1, 1, -2, 0};                 // N
constexpr Dimension kTorque{1, 2, -2, 0};                // N m
constexpr Dimension kImpulse{1, 1, -1, 0};               // N s
constexpr Dimension kStiffness{1, 0, -2, 0};             // N/m
constexpr Dimension kForcePerAngle{1, 1, -2, -1};        // N/rad (6x6 top-right block)
constexpr Dimension kRotStiffness{1, 2, -2, -1, true};   // N m/rad (also accepts N m)
constexpr Dimension kDampingTr{1, 0, -1, 0};             // N s/m
constexpr Dimension kDampingCross{1, 1, -1, -1};         // N s/rad (6x6 top-right block)
constexpr Dimension kDampingRot{1, 2, -1, -1, true};     // N m s/rad (also accepts N m s)
constexpr Dimension kInertia{1, 2, 0, 0};                // kg m^2
constexpr Dimension kGravParam{0, 3, -2, 0};             // m^3/s^2
constexpr Dimension kPsdAccel{0, 2, -3, 0};              // (m/s^2)^2/Hz
constexpr Dimension kPsdAngAccel{0, 0, -3, 2};           // (rad/s^2)^2/Hz

// "length", "rotational stiffness (torque/angle)", or "kg^1 m^2 s^-2 rad^-1".
std::string dimension_name(const Dimension& d);
// "kg*m^2/s^2" style SI spelling of a dimension.
std::string si_unit_name(const Dimension& d);

struct UnitValue {
  double factor = 1.0;  // SI value of one of this unit
  Dimension dim;
};

// Parse a unit expression ("lbf*ft/rad").  Throws std::invalid_argument.
UnitValue parse_unit(const std::string& expr);

struct Quantity {
  double value = 0.0;  // in SI
  Dimension dim;
  bool has_unit = false;  // false for a bare number
  std::string unit;       // the unit expression as written ("" for a bare number)
};

// Parse "number [unit expression]".  Throws std::invalid_argument for an
// empty text, a missing or non-finite number, or a bad unit.
Quantity parse_quantity(const std::string& text);

// The SI value of `text`, which must have the dimension `expected` (a bare
// number is taken as SI).  Throws std::invalid_argument with the reason, e.g.
//   unknown unit 'slg' (did you mean 'slug'?)
//   unit 'lbf' has dimension force, expected length
double to_si(const std::string& text, const Dimension& expected);

// SI factor of a unit expression that must have dimension `expected`
// ("ug" as an acceleration -> 9.80665e-6).
double unit_factor(const std::string& unit, const Dimension& expected);

// A rotor speed: "600 rpm", "62.8 rad/s", or "10 Hz".  Hz is read as
// revolutions per second and multiplied by 2 pi (10 Hz -> 62.83 rad/s); a bare
// number is rad/s.  Returns rad/s.
double angular_speed_to_si(const std::string& text);

// A unit system for blocks of plain numbers: thesis = slug, ft, lbf, s, rad;
// si = kg, m, N, s, rad.
enum class UnitSystem { si, thesis };

// "si" | "thesis"; throws std::invalid_argument otherwise.
UnitSystem parse_unit_system(const std::string& name);
// SI value of one unit of dimension d in the system (thesis: slug^M ft^L s^T).
double system_factor(UnitSystem sys, const Dimension& d);

// One accepted unit name: its dimension and the SI value of one of it.
struct UnitEntry {
  std::string name;
  UnitValue value;
  std::string note;  // "" or a word on what it is ("micro-g: 9.80665e-6 m/s^2")
};
// Every accepted unit name, in table order.
const std::vector<UnitEntry>& unit_list();

// The reason a dimensional value given as a bare number is refused, with two
// examples of the wanted dimension, the second the same amount as the first:
//   missing_unit_reason(0.5, kLength) = "needs a unit of length, e.g. '0.5 m' or '1.64 ft'"
std::string missing_unit_reason(double bare_value, const Dimension& d);
// Same for a rotor speed (angular rate or frequency): "e.g. '30 Hz' or '1800 rpm'".
std::string missing_angular_speed_unit_reason(double bare_value);

// The unit names of the table with dimension exactly d ("kg, g, slug, lbm").
std::vector<std::string> unit_names_of(const Dimension& d);
// Two unit expressions of dimension d, SI first ("N/m", "lbf/ft"); for an
// unlisted dimension its SI spelling twice.
std::pair<std::string, std::string> example_units(const Dimension& d);

// Levenshtein distance (for "did you mean" suggestions; the loader uses it too).
int edit_distance(const std::string& a, const std::string& b);

}  // namespace arisim::units
