// Unit parsing: exact conversion factors, dimension checks, error reasons.
#include "arisim/units/units.hpp"
#include "common/thesis_units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace arisim::units;
using arisim::test::kFt;
using arisim::test::kLbf;
using arisim::test::kSlug;

namespace {

constexpr double kPi = 3.14159265358979323846;

// The reason std::invalid_argument carries for `text` as `dim` ("" if none).
std::string reason(const std::string& text, const Dimension& dim) {
  try {
    to_si(text, dim);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

void expect_rel(double got, double want) { EXPECT_NEAR(got, want, 1e-14 * std::abs(want)) << want; }

}  // namespace

TEST(Units, ExactBaseFactors) {
  expect_rel(to_si("1 slug", kMass), kSlug);
  expect_rel(to_si("1 ft", kLength), kFt);
  expect_rel(to_si("1 in", kLength), 0.0254);
  expect_rel(to_si("1 lbf", kForce), kLbf);
  expect_rel(to_si("1 g0", kAcceleration), 9.80665);
  // slug is defined as lbf s^2/ft
  expect_rel(to_si("1 lbf*s^2/ft", kMass), to_si("1 slug", kMass));
}

TEST(Units, ThesisValues) {
  expect_rel(to_si("54.916 slug", kMass), 54.916 * kSlug);
  expect_rel(to_si("86.4 lbf/ft", kStiffness), 86.4 * kLbf / kFt);
  expect_rel(to_si("400 km", kLength), 400e3);
  expect_rel(to_si("1.1e-3 rad/s", kAngularRate), 1.1e-3);
  expect_rel(to_si("53.17 lbf*ft/rad", kRotStiffness), 53.17 * kLbf * kFt);
  expect_rel(to_si("183 slug*ft^2", kInertia), 183 * kSlug * kFt * kFt);
  expect_rel(to_si("0.1 ug", kAcceleration), 0.1 * 9.80665e-6);
  expect_rel(to_si("10 Hz", kFrequency), 10.0);
  expect_rel(to_si("30 deg", kAngle), 30.0 * kPi / 180.0);
  expect_rel(to_si("5 min", kTime), 300.0);
  expect_rel(to_si("0.5 in", kLength), 0.0127);
  expect_rel(to_si("1 rpm", kAngularRate), 2 * kPi / 60);
  expect_rel(to_si("3000 rpm", kAngularRate), 100 * kPi);
  expect_rel(to_si("2 h", kTime), 7200.0);
  expect_rel(to_si("3 ms", kTime), 3e-3);
}

TEST(Units, ExpressionForms) {
  expect_rel(to_si("1 N s/m", kDampingTr), 1.0);
  expect_rel(to_si("2 N*m*s/rad", kDampingRot), 2.0);
  expect_rel(to_si("1 kg m^2", kInertia), 1.0);
  expect_rel(to_si("1 (m/s^2)^2/Hz", kPsdAccel), 1.0);
  expect_rel(to_si("1 ug^2/Hz", kPsdAccel), 9.80665e-6 * 9.80665e-6);
  expect_rel(to_si("1 1/s", kFrequency), 1.0);
  expect_rel(to_si("1 s^-1", kFrequency), 1.0);
  expect_rel(to_si("1 m^3/s^2", kGravParam), 1.0);
  expect_rel(to_si("3.986004418e14 m^3/s^2", kGravParam), 3.986004418e14);
  expect_rel(to_si("1 ft/s^2", kAcceleration), kFt);
  expect_rel(to_si("4 mm", kLength), 4e-3);
  expect_rel(to_si("2 um", kLength), 2e-6);
  expect_rel(to_si("-2 deg", kAngle), -2 * kPi / 180);
  expect_rel(to_si("1 micro_g", kAcceleration), 9.80665e-6);
  expect_rel(to_si("1 milli_g", kAcceleration), 9.80665e-3);
  expect_rel(to_si("1 \xC2\xB5g", kAcceleration), 9.80665e-6);  // micro sign
  expect_rel(to_si("1 rev/s", kAngularRate), 2 * kPi);
  expect_rel(to_si("10Hz", kFrequency), 10.0);
}

TEST(Units, BareNumberIsSi) {
  EXPECT_EQ(to_si("42", kMass), 42.0);
  EXPECT_EQ(to_si("  1.5e3 ", kStiffness), 1500.0);
}

TEST(Units, RotationalStiffnessAcceptsTorqueWithoutRadian) {
  expect_rel(to_si("2 N*m", kRotStiffness), 2.0);
  expect_rel(to_si("1 lbf*ft/rad", kRotStiffness), kLbf * kFt);
}

TEST(Units, AngleIsNotSilentlyDropped) {
  // Hz is cycles per second: not an angular rate.
  EXPECT_NE(reason("10 Hz", kAngularRate).find("Hz counts cycles"), std::string::npos);
  EXPECT_NE(reason("1 rad/s", kFrequency).find("expected frequency"), std::string::npos);
  EXPECT_NE(reason("1 rad", kLength).find("expected length"), std::string::npos);
}

TEST(Units, AngularSpeed) {
  expect_rel(angular_speed_to_si("10 Hz"), 20 * kPi);
  expect_rel(angular_speed_to_si("600 rpm"), 20 * kPi);
  expect_rel(angular_speed_to_si("62.5 rad/s"), 62.5);
  expect_rel(angular_speed_to_si("7"), 7.0);
  EXPECT_THROW(angular_speed_to_si("3 m/s"), std::invalid_argument);
}

TEST(Units, WrongDimensionReason) {
  const std::string r = reason("3 lbf", kLength);
  EXPECT_EQ(r.rfind("unit 'lbf' has dimension force, expected length", 0), 0u) << r;
  const std::string r2 = reason("1 ft", kAcceleration);
  EXPECT_EQ(r2.rfind("unit 'ft' has dimension length, expected acceleration", 0), 0u) << r2;
}

TEST(Units, UnknownUnitSuggests) {
  const std::string r = reason("3 slg", kMass);
  EXPECT_NE(r.find("unknown unit 'slg'"), std::string::npos) << r;
  EXPECT_NE(r.find("did you mean 'slug'"), std::string::npos) << r;
  EXPECT_NE(reason("3 furlong", kLength).find("unknown unit 'furlong'"), std::string::npos);
}

TEST(Units, AmbiguousUnitsRejected) {
  EXPECT_NE(reason("1 mg", kAcceleration).find("milli_g"), std::string::npos);
  EXPECT_NE(reason("1 mg", kMass).find("ambiguous"), std::string::npos);
  EXPECT_NE(reason("1 lb", kForce).find("lbf"), std::string::npos);
  EXPECT_NE(reason("1 g", kAcceleration).find("g0"), std::string::npos);
}

TEST(Units, MalformedText) {
  for (const char* bad : {"", "   ", "slug", "1 lbf/", "1 (m/s", "1 m^", "1 m^x", "nan",
                          "inf m", "1e999 m", "1 m)", "1 m $", "0x10 m"})
    EXPECT_THROW(to_si(bad, kLength), std::invalid_argument) << "'" << bad << "'";
  // a power too long for an int was a std::out_of_range from stoi (a fuzz finding)
  EXPECT_NE(reason("1 kg*m^4444444444444444444444", kLength).find("out of range"), std::string::npos);
  EXPECT_NE(reason("1 m^-99999", kLength).find("out of range"), std::string::npos);
}

TEST(Units, DimensionNames) {
  EXPECT_EQ(dimension_name(kForce), "force");
  EXPECT_EQ(dimension_name(kRotStiffness), "rotational stiffness (torque/angle)");
  EXPECT_EQ(si_unit_name(kRotStiffness), "kg*m^2/s^2*rad");
  EXPECT_EQ(si_unit_name(kPsdAccel), "m^2/s^3");
  EXPECT_EQ(dimension_name(Dimension{2, 0, 0, 0}), "kg^2");
}

TEST(Units, ParseUnit) {
  const UnitValue u = parse_unit("lbf*ft/rad");
  expect_rel(u.factor, kLbf * kFt);
  EXPECT_TRUE(u.dim.same(Dimension{1, 2, -2, -1}));
  expect_rel(unit_factor("ug", kAcceleration), 9.80665e-6);
  EXPECT_THROW(unit_factor("ft", kAcceleration), std::invalid_argument);
}

TEST(Units, ThesisUnitSystemBlocks) {
  const UnitSystem t = parse_unit_system("thesis");
  expect_rel(system_factor(t, kStiffness), kLbf / kFt);      // lbf/ft
  expect_rel(system_factor(t, kForcePerAngle), kLbf);        // lbf/rad
  expect_rel(system_factor(t, kForce), kLbf);                // lbf (torque/length)
  expect_rel(system_factor(t, kRotStiffness), kLbf * kFt);   // lbf*ft/rad
  expect_rel(system_factor(t, kDampingTr), kLbf / kFt);      // lbf*s/ft
  expect_rel(system_factor(t, kInertia), kSlug * kFt * kFt);
  EXPECT_EQ(system_factor(parse_unit_system("si"), kStiffness), 1.0);
  EXPECT_THROW(parse_unit_system("imperial"), std::invalid_argument);
}

TEST(Units, EditDistance) {
  EXPECT_EQ(edit_distance("mas", "mass"), 1);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
  EXPECT_EQ(edit_distance("", "abc"), 3);
}

// Suggestions for unknown names fit the wanted dimension and know common spellings.
TEST(Units, SuggestionsAreFilteredByDimension) {
  EXPECT_NE(reason("10 lbs", kForce).find("did you mean 'lbf'?"), std::string::npos) << reason("10 lbs", kForce);
  EXPECT_NE(reason("10 lbs", kMass).find("did you mean 'lbm'?"), std::string::npos) << reason("10 lbs", kMass);
  EXPECT_NE(reason("10 lb", kMass).find("did you mean 'lbm'?"), std::string::npos) << reason("10 lb", kMass);
  for (const char* s : {"meter", "metre", "meters", "Metres"})
    EXPECT_NE(reason(std::string("2 ") + s, kLength).find("did you mean 'm'?"), std::string::npos) << s;
  EXPECT_NE(reason("5 sec", kTime).find("did you mean 's'?"), std::string::npos);
  EXPECT_NE(reason("5 secs", kTime).find("did you mean 's'?"), std::string::npos);
  EXPECT_NE(reason("5 kgm2", kInertia).find("did you mean 'kg*m^2'?"), std::string::npos) << reason("5 kgm2", kInertia);
  EXPECT_NE(reason("5 M", kLength).find("did you mean 'm'?"), std::string::npos) << reason("5 M", kLength);
  EXPECT_EQ(reason("5 M", kForce).find("'m'"), std::string::npos) << reason("5 M", kForce);  // no length for a force
  EXPECT_NE(reason("86 lbs/ft", kStiffness).find("did you mean 'lbf/ft'?"), std::string::npos)
      << reason("86 lbs/ft", kStiffness);
  EXPECT_NE(reason("3 slugg", kMass).find("did you mean 'slug'?"), std::string::npos);
  // common spellings that are already units still work
  expect_rel(to_si("2 kg*m^2", kInertia), 2.0);
  EXPECT_NE(reason("10 lbf", kMass).find("'lbm'"), std::string::npos) << reason("10 lbf", kMass);
}

TEST(Units, MissingUnitReasonGivesTwoExamplesOfTheSameAmount) {
  EXPECT_EQ(missing_angular_speed_unit_reason(30).find("needs a unit of angular rate or frequency, e.g. '30 Hz' or '1800 rpm'"),
            0u);
  // 0.5 m = 1.64042 ft
  EXPECT_EQ(missing_unit_reason(0.5, kLength), "needs a unit of length, e.g. '0.5 m' or '1.64042 ft'");
  // 100 N = 22.4809 lbf
  EXPECT_EQ(missing_unit_reason(100, kForce), "needs a unit of force, e.g. '100 N' or '22.4809 lbf'");
}

TEST(Units, ListHasEveryNameOnceWithItsFactor) {
  const auto& list = unit_list();
  EXPECT_GE(list.size(), 30u);
  for (const auto& e : list) {
    expect_rel(unit_factor(e.name, e.value.dim), e.value.factor);
    int n = 0;
    for (const auto& f : list) n += f.name == e.name;
    EXPECT_EQ(n, 1) << e.name;
  }
  bool slug = false;
  for (const auto& e : list)
    if (e.name == "slug") slug = true, expect_rel(e.value.factor, kSlug);
  EXPECT_TRUE(slug);
}
