// The command line never guesses a unit: bare dimensional values in files and
// --set exit 2 naming the key and the fix; options take units; `arisim units`,
// `keys` and `template` print what a scenario may say.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "common/cli_run.hpp"

namespace fs = std::filesystem;
using arisim::test::CommandResult;
using arisim::test::run_arisim_argv;

namespace {
const std::string kSrc = ARISIM_SOURCE_DIR;

std::string tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("arisim_units_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return (d / name).string();
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

const char* kFan = R"(name: fan
orbit: {altitude: 400 km}
racks:
  - name: rack
    mass: 800 kg
    inertia: {diagonal: [250, 260, 110], unit: kg*m^2}
disturbers:
  - name: fan
    rotor_mass: 2 kg
    rotor_radius: 0.1 m
    speed: 30
)";
}  // namespace

TEST(UnitsCli, BareSpeedExits2NamingKeyAndFix) {
  const std::string f = tmp("fan.yaml");
  std::ofstream(f) << kFan;
  const CommandResult r = run_arisim_argv({"validate", f});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_TRUE(has(r.err, f + ":11: disturbers[0].speed: needs a unit of angular rate or frequency, e.g. '30 Hz' or "
                          "'1800 rpm'"))
      << r.err;
  // the opt-in: 30 rad/s
  const std::string g = tmp("fan_si.yaml");
  std::ofstream(g) << "bare_numbers: si\n" << kFan;
  const CommandResult ok = run_arisim_argv({"validate", g});
  EXPECT_EQ(ok.status, 0) << ok.output();
  EXPECT_TRUE(has(ok.out, "\"speed\": 30")) << ok.out;
}

TEST(UnitsCli, BareSetValueExits2) {
  const CommandResult r = run_arisim_argv({"validate", kSrc + "/scenarios/baseline_passive.yaml", "--set", "racks[0].mass=30"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_TRUE(has(r.err, "racks[0].mass: needs a unit of mass, e.g. '30 kg'")) << r.err;
  EXPECT_TRUE(has(r.err, "from --set 'racks[0].mass=30'")) << r.err;
  EXPECT_EQ(run_arisim_argv({"validate", kSrc + "/scenarios/baseline_passive.yaml", "--set", "racks[0].mass=30 slug"}).status, 0);
}

TEST(UnitsCli, CsvWithoutUnitExits2) {
  const std::string csv = tmp("accel.csv");
  std::ofstream(csv) << "time,ax,ay,az\n0,1,0,0\n1,2,0,0\n";
  const std::string f = tmp("csv.yaml");
  std::ofstream(f) << "orbit: {altitude: 400 km}\nracks: [{mass: 800 kg, inertia: {diagonal: [250, 260, 110], unit: "
                      "kg*m^2}}]\ndisturbances:\n  station:\n    csv:\n      file: accel.csv\n      columns: [ax, ay, az]\n";
  const CommandResult r = run_arisim_argv({"validate", f});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_TRUE(has(r.err, "disturbances.station.csv.unit: missing required key 'unit'")) << r.err;
}

TEST(UnitsCli, OptionsTakeUnits) {
  const std::string out = tmp("short.h5");
  const CommandResult r = run_arisim_argv({"run", kSrc + "/scenarios/baseline_passive.yaml", "--duration", "0.5 s", "-o", out,
                                      "--no-progress"});
  EXPECT_EQ(r.status, 0) << r.output();
  EXPECT_TRUE(has(r.out, "over 0.5 s simulated")) << r.out;
  const CommandResult m = run_arisim_argv({"run", kSrc + "/scenarios/baseline_passive.yaml", "--duration", "0.01 min", "-o",
                                      out, "--no-progress"});
  EXPECT_EQ(m.status, 0) << m.output();
  EXPECT_TRUE(has(m.out, "over 0.6 s simulated")) << m.out;
  const CommandResult bad = run_arisim_argv({"run", kSrc + "/scenarios/baseline_passive.yaml", "--duration", "10 m", "-o", out});
  EXPECT_EQ(bad.status, 2) << bad.output();
  EXPECT_TRUE(has(bad.output(), "--duration")) << bad.output();
  EXPECT_TRUE(has(bad.output(), "expected time")) << bad.output();
  // freqresp: --fmin/--fmax in mHz and Hz, the file written and a summary printed
  const std::string csv = tmp("fr.csv");
  const CommandResult f = run_arisim_argv({"freqresp", kSrc + "/scenarios/baseline_passive.yaml", "--input", "station.accel.x",
                                      "--output", "rack.accel.x", "--fmin", "10 mHz", "--fmax", "1 Hz", "--points", "5",
                                      "-o", csv});
  EXPECT_EQ(f.status, 0) << f.output();
  EXPECT_TRUE(has(f.out, "wrote " + csv + ": 5 frequencies, 0.01-1 Hz")) << f.out;
  EXPECT_FALSE(has(f.out, "frequency_hz")) << f.out;  // no table on stdout
  std::ifstream in(csv);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_TRUE(has(text, "frequency [Hz]")) << text;
  // --help says a bare number is SI
  EXPECT_TRUE(has(run_arisim_argv({"run", "--help"}).out, "a bare number is in s"));
  EXPECT_TRUE(has(run_arisim_argv({"freqresp", "--help"}).out, "a bare number is in Hz"));
  EXPECT_TRUE(has(run_arisim_argv({"terms", "--help"}).out, "--discard"));
}

TEST(UnitsCli, UnknownCommandIsNamed) {
  const CommandResult r = run_arisim_argv({"rnu"});
  EXPECT_EQ(r.status, 2);
  EXPECT_TRUE(has(r.err, "unknown command 'rnu' (did you mean 'run'?)")) << r.err;
}

TEST(UnitsCli, UnitsListsEveryUnit) {
  const CommandResult r = run_arisim_argv({"units"});
  EXPECT_EQ(r.status, 0) << r.output();
  for (const char* line : {"slug       mass", "lbf        force", "rpm        angular rate", "ug         acceleration"})
    EXPECT_TRUE(has(r.out, line)) << line << "\n" << r.out;
  EXPECT_TRUE(has(r.out, "14.5939029372 kg")) << r.out;  // slug = lbf s^2/ft
}

TEST(UnitsCli, KeysPrintsTheReference) {
  const CommandResult all = run_arisim_argv({"keys"});
  EXPECT_EQ(all.status, 0);
  EXPECT_TRUE(has(all.out, "racks[].mass  (number; mass: kg, slug")) << all.out.substr(0, 2000);
  const CommandResult d = run_arisim_argv({"keys", "disturbers"});
  EXPECT_EQ(d.status, 0);
  EXPECT_TRUE(has(d.out, "disturbers[].speed")) << d.out;
  EXPECT_FALSE(has(d.out, "racks[].mass")) << d.out;
  EXPECT_EQ(run_arisim_argv({"keys", "no_such_key"}).status, 2);
}

TEST(UnitsCli, EveryTemplateValidates) {
  for (const char* name : {"passive", "aris", "disturber"}) {
    const CommandResult t = run_arisim_argv({"template", name});
    ASSERT_EQ(t.status, 0) << name;
    EXPECT_TRUE(has(t.out, "# ")) << name;  // commented
    const std::string f = tmp(std::string(name) + ".yaml");
    std::ofstream(f) << t.out;
    const CommandResult v = run_arisim_argv({"validate", f});
    EXPECT_EQ(v.status, 0) << name << ": " << v.output();
    EXPECT_TRUE(has(v.out, std::string("\"name\": \"") + name + "\"")) << v.out.substr(0, 300);
  }
  EXPECT_EQ(run_arisim_argv({"template", "nonsense"}).status, 2);
}
