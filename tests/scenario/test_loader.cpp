// Loader: value forms, defaults, every error class (file, line, key, reason),
// --set overrides, CSV input.
#include <cmath>
#include <cstdio>
#include <fstream>

#include "test_support.hpp"
#include "common/thesis_units.hpp"

using namespace arisim;
using arisim::test::kFt;
using arisim::test::kLbf;
using arisim::test::kSlug;
using arisim::test::contains;
using arisim::test::kMinimal;
using arisim::test::load_error;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string with(const std::string& extra) { return std::string(kMinimal) + extra; }

void expect_error(const InputError& e, int line, const std::string& key, const std::string& reason_part,
                  const std::string& file = "test.yaml") {
  EXPECT_EQ(e.file, file) << e.what();
  EXPECT_EQ(e.line, line) << e.what();
  EXPECT_EQ(e.key, key) << e.what();
  EXPECT_TRUE(contains(e.reason, reason_part)) << "reason: " << e.reason << "\nwanted: " << reason_part;
}

std::string temp_dir() {
  const std::string d = std::string(ARISIM_BINARY_DIR) + "/test_scenario_tmp";
  std::system(("mkdir -p '" + d + "'").c_str());
  return d;
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

}  // namespace

TEST(Loader, MinimalDefaults) {
  const Scenario s = load_scenario_text(kMinimal, "dir/test.yaml");
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.orbit.semi_major_axis, kEarthRadius + 400e3);
  EXPECT_DOUBLE_EQ(s.duration, 100.0);  // struct default
  EXPECT_TRUE(s.terms.coriolis);
  ASSERT_EQ(s.racks.size(), 1u);
  EXPECT_DOUBLE_EQ(s.racks[0].mass, 800.0);
  EXPECT_DOUBLE_EQ(s.racks[0].inertia(1, 1), 260.0);
  EXPECT_DOUBLE_EQ(s.racks[0].position.z(), 1.5);
  EXPECT_EQ(s.source_file, "dir/test.yaml");
  EXPECT_EQ(s.source_text, kMinimal);
}

TEST(Loader, NameDefaultsToFileStem) {
  std::string text = kMinimal;
  text.erase(0, std::string("name: t\n").size());
  EXPECT_EQ(load_scenario_text(text, "a/b/my_run.yaml").name, "my_run");
}

TEST(Loader, ValueForms) {
  const Scenario s = load_scenario_text(with(
      "    attitude: {value: [1, 2, 3], unit: deg}\n"
      "    initial_velocity: [1 mm/s, 0, 2 cm/s]\n"
      "station:\n"
      "  mass: {value: 400, unit: slug}\n"
      "  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}\n"
      "umbilicals:\n"
      "  - stiffness:\n"
      "      units: thesis\n"
      "      value:\n"
      "        - [1, 0, 0, 0, 2, 0]\n"
      "        - [0, 1, 0, 0, 0, 0]\n"
      "        - [0, 0, 1, 0, 0, 0]\n"
      "        - [0, 0, 0, 9, 0, 0]\n"
      "        - [2, 0, 0, 0, 9, 0]\n"
      "        - [0, 0, 0, 0, 0, 9]\n"
      "    damping: [[1 N*s/m, 0, 0, 0, 0, 0], [0, 1 N*s/m, 0, 0, 0, 0], [0, 0, 1 N*s/m, 0, 0, 0],"
      " [0, 0, 0, 1 N*m*s/rad, 0, 0], [0, 0, 0, 0, 1 N*m*s/rad, 0], [0, 0, 0, 0, 0, 1 N*m*s/rad]]\n"),
      "test.yaml");
  EXPECT_NEAR(s.racks[0].attitude(2), 3 * kPi / 180, 1e-15);
  EXPECT_NEAR(s.racks[0].initial_velocity(0), 1e-3, 1e-18);
  EXPECT_NEAR(s.racks[0].initial_velocity(2), 0.02, 1e-17);
  EXPECT_NEAR(s.station.mass, 400 * kSlug, 1e-9);
  EXPECT_DOUBLE_EQ(s.station.inertia(2, 2), 1.64e8);
  EXPECT_DOUBLE_EQ(s.station.inertia(0, 1), 0.0);
  const Mat6& k = s.umbilicals[0].stiffness;
  EXPECT_NEAR(k(0, 0), kLbf / kFt, 1e-12);        // lbf/ft
  EXPECT_NEAR(k(0, 4), 2 * kLbf, 1e-12);          // lbf/rad (top-right)
  EXPECT_NEAR(k(4, 0), 2 * kLbf, 1e-12);          // lbf (bottom-left)
  EXPECT_NEAR(k(3, 3), 9 * kLbf * kFt, 1e-12);    // lbf*ft/rad
  EXPECT_DOUBLE_EQ(s.umbilicals[0].damping(5, 5), 1.0);
  EXPECT_FALSE(s.umbilicals[0].damping_ratio.has_value());
}

TEST(Loader, UmbilicalDiagonalForm) {
  const Scenario s = load_scenario_text(with(
      "umbilicals:\n"
      "  - k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]\n"
      "    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]\n"
      "    point: [-0.363 ft, -0.342 ft, -2.42 ft]\n"
      "    damping_ratio: 0.015\n"), "test.yaml");
  const UmbilicalSpec& u = s.umbilicals[0];
  EXPECT_EQ(u.rack, "rack");
  EXPECT_NEAR(u.stiffness(1, 1), 104.4 * kLbf / kFt, 1e-9);
  EXPECT_NEAR(u.stiffness(3, 3), 53.17 * kLbf * kFt, 1e-9);
  EXPECT_EQ(u.stiffness(0, 1), 0.0);
  EXPECT_NEAR(u.point(2), -2.42 * kFt, 1e-15);
  ASSERT_TRUE(u.damping_ratio.has_value());
  EXPECT_DOUBLE_EQ(*u.damping_ratio, 0.015);
}

TEST(Loader, DisturberAppendixCRuleAndHzSpeed) {
  const Scenario s = load_scenario_text(with(
      "disturbers:\n"
      "  - name: fan\n"
      "    rotor_mass: 2 kg\n"
      "    rotor_radius: 10 cm\n"
      "    speed: 10 Hz\n"
      "  - name: pump\n"
      "    body: station\n"
      "    imbalance_mass: 3 g\n"
      "    eccentricity: 1 mm\n"
      "    axis: [0, 0, 2]\n"
      "    speed: 1800 rpm\n"), "test.yaml");
  const DisturberSpec& fan = s.disturbers[0];
  EXPECT_DOUBLE_EQ(fan.imbalance_mass, 0.01);
  EXPECT_DOUBLE_EQ(fan.eccentricity, 0.0005);
  EXPECT_NEAR(fan.speed, 20 * kPi, 1e-12);  // 10 rev/s
  EXPECT_NEAR(fan.axial_inertia, 0.5 * 2 * 0.01, 1e-15);
  const DisturberSpec& pump = s.disturbers[1];
  EXPECT_EQ(pump.body, "station");
  EXPECT_DOUBLE_EQ(pump.imbalance_mass, 0.003);
  EXPECT_NEAR(pump.speed, 60 * kPi, 1e-12);
  EXPECT_DOUBLE_EQ(pump.axis.z(), 1.0);  // normalised
}

TEST(Loader, Disturbances) {
  const Scenario s = load_scenario_text(with(
      "disturbances:\n"
      "  station:\n"
      "    sines:\n"
      "      - {axis: [0, 2, 0], amplitude: 0.1 ug, frequency: 0.1 Hz}\n"
      "      - {kind: rotation, amplitude: 1e-6 rad/s^2, frequency: 2 Hz, phase: 90 deg}\n"
      "    random:\n"
      "      - psd_frequency: [0.01 Hz, 1 Hz, 10 Hz]\n"
      "        psd_value: {value: [1, 2, 0], unit: ug^2/Hz}\n"
      "        f_max: 5 Hz\n"
      "        seed: 7\n"
      "  forces:\n"
      "    - {name: kick, shape: impulse, amplitude: 0.5 N*s, start: 10 s, direction: [0, 0, -1]}\n"),
      "test.yaml");
  const auto& m = s.station_motion;
  ASSERT_EQ(m.sines.size(), 2u);
  EXPECT_NEAR(m.sines[0].amplitude, 9.80665e-7, 1e-21);
  EXPECT_DOUBLE_EQ(m.sines[0].axis.y(), 1.0);
  EXPECT_NEAR(m.sines[1].phase, kPi / 2, 1e-15);
  ASSERT_EQ(m.random.size(), 1u);
  EXPECT_NEAR(m.random[0].psd_value[1], 2 * 9.80665e-6 * 9.80665e-6, 1e-24);
  EXPECT_EQ(m.random[0].seed, 7u);
  EXPECT_DOUBLE_EQ(m.random[0].f_max, 5.0);
  ASSERT_EQ(s.forces.size(), 1u);
  EXPECT_DOUBLE_EQ(s.forces[0].amplitude, 0.5);
  EXPECT_DOUBLE_EQ(s.forces[0].direction.z(), -1.0);
}

// ---- errors: syntax, structure ----

TEST(LoaderErrors, EmptyFile) {
  expect_error(load_error(""), 0, "", "empty");
  expect_error(load_error("# only a comment\n\n"), 0, "", "empty");
}

TEST(LoaderErrors, TruncatedYamlReportsParserLine) {
  const InputError e = load_error("name: t\norbit:\n  altitude: [400 km\n");
  EXPECT_EQ(e.file, "test.yaml");
  EXPECT_GE(e.line, 3);
  EXPECT_TRUE(contains(e.reason, "invalid YAML")) << e.reason;
}

TEST(LoaderErrors, UnknownKeySuggestsNearest) {
  std::string text = kMinimal;
  text.replace(text.find("    mass:"), 9, "    mas:");
  expect_error(load_error(text), 6, "racks[0].mas", "unknown key 'mas'; did you mean 'mass'?");
  expect_error(load_error(with("umbilical: []\n")), 9, "umbilical", "did you mean 'umbilicals'?");
  expect_error(load_error(with("zzzzzzzz: 1\n")), 9, "zzzzzzzz", "valid keys:");
}

TEST(LoaderErrors, MissingRequiredKey) {
  std::string text = kMinimal;
  text.erase(text.find("    mass: 800 kg\n"), 17);
  expect_error(load_error(text), 5, "racks[0].mass", "missing required key 'mass'");
  expect_error(load_error("name: t\nracks: []\n"), 1, "orbit", "missing required key 'orbit'");
  expect_error(load_error("name: t\norbit: {eccentricity: 0}\nracks: []\n"), 2, "orbit.altitude",
               "semi_major_axis");
}

TEST(LoaderErrors, WrongType) {
  expect_error(load_error(with("duration: [1, 2]\n")), 9, "duration", "expected a number, got a list");
  expect_error(load_error(with("terms: {coriolis: maybe}\n")), 9, "terms.coriolis", "expected true or false");
  expect_error(load_error(with("output: {chunk: 1.5}\n")), 9, "output.chunk", "expected an integer");
  expect_error(load_error(with("station: [1, 2]\n")), 9, "station", "expected a mapping");
  expect_error(load_error(with("points: {name: x}\n")), 9, "points", "expected a list");
}

TEST(LoaderErrors, UnitErrors) {
  std::string text = kMinimal;
  text.replace(text.find("800 kg"), 6, "800 lbf");
  expect_error(load_error(text), 6, "racks[0].mass", "dimension force, expected mass");
  text = kMinimal;
  text.replace(text.find("800 kg"), 6, "800 klg");
  expect_error(load_error(text), 6, "racks[0].mass", "unknown unit 'klg'");
  expect_error(load_error(with("disturbances: {station: {sines: [{amplitude: 1 mg, frequency: 1 Hz}]}}\n")), 9,
               "disturbances.station.sines[0].amplitude", "milli_g");
  expect_error(load_error(with("disturbers: [{imbalance_mass: 1 g, eccentricity: 1 mm, speed: 3 m/s}]\n")), 9,
               "disturbers[0].speed", "Hz (revolutions per second)");
  expect_error(load_error(with("station: {attitude: {value: [1, 2, 3 deg], unit: deg}}\n")), 9,
               "station.attitude.value[2]", "plain numbers");
}

TEST(LoaderErrors, DuplicateKeys) {
  expect_error(load_error(with("    mass: 900 kg\n")), 9, "racks[0].mass", "duplicate key 'mass' (first given at line 6)");
  expect_error(load_error("name: a\nname: b\n"), 2, "name", "duplicate key 'name'");
}

TEST(LoaderErrors, NonPositiveMassAndDuration) {
  std::string text = kMinimal;
  text.replace(text.find("800 kg"), 6, "0 kg");
  expect_error(load_error(text), 6, "racks[0].mass", "must be positive");
  expect_error(load_error(with("duration: -5 s\n")), 9, "duration", "must be positive");
  expect_error(load_error(with("duration: 0\n")), 9, "duration", "must be positive");
  expect_error(load_error(with("output: {rate: 0 Hz}\n")), 9, "output.rate", "must be positive");
}

TEST(LoaderErrors, NanInfHuge) {
  expect_error(load_error(with("duration: .nan\n")), 9, "duration", "not a finite number");
  expect_error(load_error(with("duration: inf s\n")), 9, "duration", "not a finite number");
  expect_error(load_error(with("duration: 1e31\n")), 9, "duration", "too large");
  expect_error(load_error(with("station: {external_force: [0, 1e40 N, 0]}\n")), 9, "station.external_force[1]",
               "too large");
}

TEST(LoaderErrors, InertiaChecks) {
  auto inertia = [](const std::string& m) {
    std::string text = kMinimal;
    const size_t at = text.find("[[250 kg*m^2");
    text.replace(at, text.find('\n', at) - at, m);
    return load_error(text);
  };
  expect_error(inertia("{value: [[250, 1, 0], [0, 260, 0], [0, 0, 110]], unit: kg*m^2}"), 8, "racks[0].inertia", "not symmetric");
  expect_error(inertia("{value: [[250, 0, 0], [0, -260, 0], [0, 0, 110]], unit: kg*m^2}"), 8, "racks[0].inertia", "not positive definite");
  expect_error(inertia("{value: [[100, 0, 0], [0, 100, 0], [0, 0, 250]], unit: kg*m^2}"), 8, "racks[0].inertia", "triangle inequality");
  expect_error(inertia("[[1 kg*m^2, 0], [0, 1 kg*m^2]]"), 8, "racks[0].inertia", "3x3 matrix");
}

TEST(LoaderErrors, StiffnessChecks) {
  const std::string head = "umbilicals:\n  - stiffness:\n      units: si\n      value:\n";
  std::string rows;
  for (int i = 0; i < 6; ++i) rows += "        - [" + std::string(i == 0 ? "1, 0, 0, 0, 0, 3" : "0, 0, 0, 0, 0, 0") + "]\n";
  expect_error(load_error(with(head + rows)), 10, "umbilicals[0].stiffness", "not symmetric");
  std::string neg;
  for (int i = 0; i < 6; ++i) {
    std::string r = "0, 0, 0, 0, 0, 0";
    r[3 * i] = i == 2 ? '-' : '1';
    if (i == 2) r.insert(3 * i + 1, "1");
    neg += "        - [" + r + "]\n";
  }
  expect_error(load_error(with(head + neg)), 10, "umbilicals[0].stiffness", "not positive semi-definite");
  expect_error(load_error(with("umbilicals: [{k_translation: [1 N/m, 1 N/m, 1 N/m]}]\n")), 9, "umbilicals[0].k_rotation",
               "missing required key");
  expect_error(load_error(with("umbilicals: [{k_translation: [1 N/m, 1 N/m, 1 N/m], k_rotation: [1 N*m/rad, 1 N*m/rad, 1 N*m/rad], damping_ratio: 0.1,"
                               " damping: [[1]]}]\n")),
               9, "umbilicals[0].damping_ratio", "not both");
}

TEST(LoaderErrors, OrbitChecks) {
  expect_error(load_error("orbit: {altitude: -100 km}\nracks: []\n"), 1, "orbit.altitude", "inside the Earth");
  expect_error(load_error("orbit: {semi_major_axis: 7000 km, eccentricity: 0.2}\nracks: []\n"), 1,
               "orbit.semi_major_axis", "inside the Earth");
  expect_error(load_error("orbit:\n  altitude: 400 km\n  eccentricity: 1.0\nracks: []\n"), 3, "orbit.eccentricity",
               "[0, 1)");
  expect_error(load_error("orbit:\n  altitude: 400 km\n  eccentricity: -0.1\n"), 3, "orbit.eccentricity", "[0, 1)");
  expect_error(load_error("orbit:\n  altitude: 400 km\n  semi_major_axis: 7000 km\n"), 3, "orbit.semi_major_axis",
               "not both");
}

TEST(LoaderErrors, CrossReferences) {
  expect_error(load_error(with("umbilicals:\n  - rack: rak\n    k_translation: [1 N/m, 1 N/m, 1 N/m]\n    k_rotation: [1 N*m/rad, 1 N*m/rad, 1 N*m/rad]\n")),
               10, "umbilicals[0].rack", "no rack named 'rak'");
  expect_error(load_error(with("disturbers:\n  - body: shelf\n    imbalance_mass: 1 g\n    eccentricity: 1 mm\n"
                               "    speed: 10 Hz\n")),
               10, "disturbers[0].body", "no body named 'shelf'");
  expect_error(load_error(with("points: [{name: p, body: nowhere}]\n")), 9, "points[0].body", "no body named");
  expect_error(load_error(with("points: [{name: p}, {name: p}]\n")), 9, "points[1].name", "duplicate point name");
}

TEST(LoaderErrors, ZeroAxisAndPsd) {
  expect_error(load_error(with("disturbers: [{axis: [0, 0, 0], imbalance_mass: 1 g, eccentricity: 1 mm,"
                               " speed: 1 Hz}]\n")),
               9, "disturbers[0].axis", "must not be zero");
  const std::string rnd = "disturbances:\n  station:\n    random:\n      - psd_frequency: [1 Hz, 2 Hz, 2 Hz]\n"
                          "        psd_value: {value: [1, 1, 1], unit: ug^2/Hz}\n";
  expect_error(load_error(with(rnd)), 12, "disturbances.station.random[0].psd_frequency", "increase strictly");
  const std::string neg = "disturbances:\n  station:\n    random:\n      - psd_frequency: [1 Hz, 2 Hz, 3 Hz]\n"
                          "        psd_value: {value: [1, -1, 1], unit: ug^2/Hz}\n";
  expect_error(load_error(with(neg)), 13, "disturbances.station.random[0].psd_value", "negative");
}

TEST(LoaderErrors, Disturber) {
  expect_error(load_error(with("disturbers:\n  - speed: 10 Hz\n")), 10, "disturbers[0].imbalance_mass",
               "Appendix C");
  expect_error(load_error(with("disturbers:\n  - imbalance_mass: 1 g\n    eccentricity: 1 mm\n")), 10,
               "disturbers[0].speed", "missing required key 'speed'");
}

// ---- overrides ----

TEST(Overrides, SetValues) {
  const Scenario s = load_scenario_text(kMinimal, "test.yaml",
                                        {"racks[0].mass=30 slug", "terms.coriolis=false", "duration=50 s",
                                         "orbit.altitude=420 km", "racks[0].position=[1 m, 2 m, 3 m]"});
  EXPECT_NEAR(s.racks[0].mass, 30 * kSlug, 1e-12);
  EXPECT_FALSE(s.terms.coriolis);
  EXPECT_TRUE(s.terms.centripetal);
  EXPECT_DOUBLE_EQ(s.duration, 50.0);
  EXPECT_DOUBLE_EQ(s.orbit.semi_major_axis, kEarthRadius + 420e3);
  EXPECT_DOUBLE_EQ(s.racks[0].position.y(), 2.0);
  ASSERT_EQ(s.overrides.size(), 5u);
  EXPECT_EQ(s.overrides[1], "terms.coriolis=false");
}

TEST(Overrides, ExclusiveSiblingReplaced) {
  const Scenario s = load_scenario_text(
      "orbit: {semi_major_axis: 7000 km}\nracks: [{mass: 1 kg, inertia: {diagonal: [1, 1, 1], unit: kg*m^2}}]\n", "t.yaml",
      {"orbit.altitude=400 km"});
  EXPECT_DOUBLE_EQ(s.orbit.semi_major_axis, kEarthRadius + 400e3);
}

TEST(Overrides, Errors) {
  expect_error(load_error(kMinimal, {"racks[0].mas=3 kg"}), 0, "racks[0].mas", "did you mean 'mass'?", "");
  EXPECT_TRUE(contains(load_error(kMinimal, {"racks[0].mas=3 kg"}).reason, "from --set 'racks[0].mas=3 kg'"));
  expect_error(load_error(kMinimal, {"racks[3].mass=3 kg"}), 0, "racks[3]", "out of range", "");
  expect_error(load_error(kMinimal, {"duration"}), 0, "--set", "KEY=VALUE", "");
  expect_error(load_error(kMinimal, {"racks[0].mass=-3 kg"}), 0, "racks[0].mass", "must be positive", "");
  expect_error(load_error(kMinimal, {"name.x=1"}), 0, "name.x", "not a mapping", "");
  expect_error(load_error(kMinimal, {"terms.corilis=false"}), 0, "terms.corilis", "did you mean 'coriolis'", "");
  expect_error(load_error(kMinimal, {"a..b=1"}), 0, "a..b", "bad key path", "");
}

// ---- CSV ----

class CsvTest : public ::testing::Test {
 protected:
  std::string dir = temp_dir();
  std::string scenario(const std::string& csv_name, const std::string& extra = "") {
    return with("disturbances:\n  station:\n    csv:\n      file: " + csv_name +
                "\n      columns: [ax, ay, az]\n      unit: ug\n" + extra);
  }
  InputError csv_error(const std::string& csv_text) {
    write_file(dir + "/bad.csv", csv_text);
    return load_error(scenario("bad.csv"), {}, dir + "/s.yaml");
  }
};

TEST_F(CsvTest, LoadsRelativeToScenarioFolder) {
  write_file(dir + "/good.csv", "time,ax,ay,az\n# comment\n0,1,2,3\n0.5,4,5,6\n\n1.0,7,8,9\n");
  const Scenario s = load_scenario_text(scenario("good.csv"), dir + "/s.yaml");
  ASSERT_TRUE(s.station_motion.csv.has_value());
  const auto& c = *s.station_motion.csv;
  ASSERT_EQ(c.t.size(), 3u);
  EXPECT_DOUBLE_EQ(c.t[2], 1.0);
  EXPECT_NEAR(c.a[1].y(), 5 * 9.80665e-6, 1e-20);
  EXPECT_NEAR(c.scale, 9.80665e-6, 1e-20);
  EXPECT_EQ(c.file, dir + "/good.csv");
}

TEST_F(CsvTest, Errors) {
  const std::string csv = dir + "/bad.csv";
  expect_error(csv_error(""), 0, "disturbances.station.csv.file", "empty", csv);
  expect_error(csv_error("time,ax,ay,az\n0,1,2,3\n0,1,2,3\n"), 3, "disturbances.station.csv.file",
               "increase strictly", csv);
  expect_error(csv_error("time,ax,ay,az\n0,1,2,3\n1,nan,2,3\n"), 3, "disturbances.station.csv.file", "not finite",
               csv);
  expect_error(csv_error("time,ax,ay,bz\n0,1,2,3\n1,1,2,3\n"), 1, "disturbances.station.csv.file",
               "no column 'az'", csv);
  expect_error(csv_error("time,ax,ay,az\n0,1,2,3\n1,1,2\n"), 3, "disturbances.station.csv.file", "3 fields", csv);
  expect_error(csv_error("time,ax,ay,az\n0,1,2,3\n1,1,x,3\n"), 3, "disturbances.station.csv.file", "not a number",
               csv);
  EXPECT_TRUE(contains(csv_error("time,ax,ay,az\n0,1,2,3\n1,1,x,3\n").reason, "bad.csv"));
  expect_error(load_error(scenario("missing.csv"), {}, dir + "/s.yaml"), 12, "disturbances.station.csv.file",
               "cannot open CSV file", dir + "/s.yaml");
}
