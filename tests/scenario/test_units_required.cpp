// Units are never guessed: a dimensional value without a unit is an error
// naming the key, the dimension and two examples, in the file and in --set,
// unless the file says bare_numbers: si.
#include "arisim/units/units.hpp"
#include "common/thesis_units.hpp"
#include "test_support.hpp"

using namespace arisim;
using arisim::test::contains;
using arisim::test::kMinimal;
using arisim::test::kSlug;
using arisim::test::load_error;

namespace {
constexpr double kPi = 3.14159265358979323846;
const std::string kFan = "disturbers:\n  - {name: fan, rotor_mass: 2 kg, rotor_radius: 0.1 m, speed: 30}\n";  // line 9
}  // namespace

TEST(UnitsRequired, BareSpeedNamesKeyDimensionAndTwoExamples) {
  const InputError e = load_error(std::string(kMinimal) + kFan);
  EXPECT_EQ(e.file, "test.yaml");
  EXPECT_EQ(e.line, 10);
  EXPECT_EQ(e.key, "disturbers[0].speed");
  EXPECT_TRUE(contains(e.reason, "needs a unit of angular rate or frequency, e.g. '30 Hz' or '1800 rpm'")) << e.reason;
  EXPECT_TRUE(contains(e.reason, "bare_numbers: si")) << e.reason;  // the opt-in is named
}

TEST(UnitsRequired, BareMassFromSetIsRefused) {
  const InputError e = load_error(kMinimal, {"racks[0].mass=30"});
  EXPECT_EQ(e.key, "racks[0].mass");
  EXPECT_TRUE(contains(e.reason, "needs a unit of mass, e.g. '30 kg'")) << e.reason;
  EXPECT_TRUE(contains(e.reason, "from --set 'racks[0].mass=30'")) << e.reason;
  // with a unit it is read: 30 slug = 437.8 kg
  EXPECT_NEAR(load_scenario_text(kMinimal, "t.yaml", {"racks[0].mass=30 slug"}).racks[0].mass, 30 * kSlug, 1e-9);
}

TEST(UnitsRequired, EveryKindOfValue) {
  const std::string m = kMinimal;
  EXPECT_EQ(load_error(m + "duration: 10\n").key, "duration");
  EXPECT_TRUE(contains(load_error(m + "duration: 10\n").reason, "needs a unit of time, e.g. '10 s' or '0.166667 min'"));
  EXPECT_EQ(load_error(m + "output: {rate: 100}\n").key, "output.rate");
  EXPECT_EQ(load_error(m + "station: {attitude: [1 deg, 2, 0]}\n").key, "station.attitude[1]");
  EXPECT_EQ(load_error(m + "station: {inertia: {diagonal: [1, 1, 1]}}\n").key, "station.inertia.diagonal[0]");
  EXPECT_EQ(load_error(m + "aris: {rack: rack, controller: {sample_rate: 1000}}\n").key, "aris.controller.sample_rate");
  // dimensionless keys and zero need no unit
  const Scenario s = load_scenario_text(m, "t.yaml", {"orbit.eccentricity=0.001", "racks[0].position=[0, 0, 0]"});
  EXPECT_DOUBLE_EQ(s.orbit.eccentricity, 0.001);
  EXPECT_DOUBLE_EQ(s.racks[0].position.norm(), 0.0);
}

TEST(UnitsRequired, BareNumbersSiOptIn) {
  // the bare numbers of the file and of --set are SI: speed in rad/s, mass in kg
  const Scenario s = load_scenario_text(std::string("bare_numbers: si\n") + kMinimal + kFan, "t.yaml",
                                        {"racks[0].mass=30", "duration=12"});
  EXPECT_DOUBLE_EQ(s.disturbers[0].speed, 30.0);  // rad/s (4.77 Hz), not 30 Hz
  EXPECT_DOUBLE_EQ(s.racks[0].mass, 30.0);
  EXPECT_DOUBLE_EQ(s.duration, 12.0);
  // units still convert in an opted-in file
  const Scenario u = load_scenario_text(std::string("bare_numbers: si\n") + kMinimal, "t.yaml", {"racks[0].mass=1 slug"});
  EXPECT_NEAR(u.racks[0].mass, kSlug, 1e-12);
  // "none" is the default, spelled out
  EXPECT_EQ(load_error(std::string("bare_numbers: none\n") + kMinimal + kFan).key, "disturbers[0].speed");
  const InputError bad = load_error(std::string("bare_numbers: imperial\n") + kMinimal);
  EXPECT_EQ(bad.key, "bare_numbers");
  EXPECT_EQ(bad.line, 1);
}

TEST(UnitsRequired, SpeedInHzIsRevolutionsPerSecond) {
  std::string text = std::string(kMinimal) + kFan;
  text.replace(text.find("speed: 30"), 9, "speed: 30 Hz");
  EXPECT_NEAR(load_scenario_text(text, "t.yaml").disturbers[0].speed, 60 * kPi, 1e-9);
}

TEST(UnitsRequired, SuggestionsFitTheKeysDimension) {
  const std::string m = kMinimal;
  std::string lbs = m;
  lbs.replace(lbs.find("800 kg"), 6, "1764 lbs");
  EXPECT_TRUE(contains(load_error(lbs).reason, "did you mean 'lbm'?")) << load_error(lbs).reason;  // a mass
  const InputError f = load_error(m + "station: {external_force: [1 lbs, 0, 0]}\n");
  EXPECT_TRUE(contains(f.reason, "did you mean 'lbf'?")) << f.reason;  // a force
  std::string metre = m;
  metre.replace(metre.find("3 m,"), 4, "3 metre,");
  EXPECT_TRUE(contains(load_error(metre).reason, "did you mean 'm'?")) << load_error(metre).reason;
  const InputError M = load_error(m + "station: {external_force: [5 M, 0, 0]}\n");
  EXPECT_FALSE(contains(M.reason, "did you mean 'm'")) << M.reason;  // 'm' is no force
}
