// Sweep files never guess a unit: a bare dimensional value is refused at its
// line in the sweep file, unless the sweep file says bare_numbers: si (then it
// reaches the scenario with its SI unit).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "arisim/error.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/study/sweep_spec.hpp"

namespace fs = std::filesystem;
using namespace arisim;

namespace {
const std::string kSrc = ARISIM_SOURCE_DIR;
const std::string kHead = "base: " + kSrc + "/scenarios/baseline_passive.yaml\nduration: 5 s\n";

std::string write(const std::string& name, const std::string& text) {
  const fs::path d = fs::temp_directory_path() / ("arisim_sweep_units_" + std::to_string(::getpid()));
  fs::create_directories(d);
  std::ofstream((d / name).string()) << text;
  return (d / name).string();
}

InputError sweep_error(const std::string& name, const std::string& text) {
  try {
    study::load_sweep(write(name, text));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for\n" << text;
  return InputError("", 0, "", "");
}
}  // namespace

TEST(SweepUnits, BareGridValueIsRefusedAtItsLine) {
  const InputError e = sweep_error("g.yaml", kHead + "study:\n  grid:\n    racks[0].mass: [700, 800]\n");
  EXPECT_EQ(e.line, 5) << e.what();
  EXPECT_EQ(e.key, "study.grid.racks[0].mass") << e.what();
  EXPECT_NE(e.reason.find("needs a unit of mass, e.g. '700 kg'"), std::string::npos) << e.what();
}

TEST(SweepUnits, BareCaseValueAndRandomWithoutUnit) {
  const InputError c = sweep_error("c.yaml", kHead + "study:\n  cases:\n    - set: [\"racks[0].mass=30\"]\n");
  EXPECT_EQ(c.line, 5) << c.what();
  EXPECT_NE(c.reason.find("needs a unit of mass"), std::string::npos) << c.what();
  const InputError r = sweep_error(
      "r.yaml", kHead + "study:\n  random:\n    samples: 2\n    seed: 1\n    parameters:\n"
                        "      racks[0].mass: {distribution: uniform, min: 700, max: 900}\n");
  EXPECT_NE(r.reason.find("add 'unit:'"), std::string::npos) << r.what();
  const InputError d = sweep_error("d.yaml", "base: " + kSrc + "/scenarios/baseline_passive.yaml\nduration: 5\n"
                                             "study:\n  grid:\n    racks[0].mass: [700 kg]\n");
  EXPECT_EQ(d.key, "duration") << d.what();
}

TEST(SweepUnits, BareNumbersSiOptIn) {
  const study::SweepSpec sp = study::load_sweep(
      write("si.yaml", "bare_numbers: si\n" + kHead + "study:\n  grid:\n    racks[0].mass: [700, 800]\n"
                       "    racks[0].position: [[0, 3, 1.5]]\n"));
  ASSERT_EQ(sp.cases.size(), 2u);
  EXPECT_EQ(sp.cases[1].overrides[0], "racks[0].mass=800 kg");
  EXPECT_EQ(sp.cases[1].overrides[1], "racks[0].position=[0, 3 m, 1.5 m]");
  const Scenario s = load_scenario(sp.base_path, sp.case_overrides(1));
  EXPECT_DOUBLE_EQ(s.racks[0].mass, 800.0);
  EXPECT_DOUBLE_EQ(s.racks[0].position.z(), 1.5);
  // dimensionless keys need nothing
  const study::SweepSpec z = study::load_sweep(
      write("z.yaml", kHead + "study:\n  grid:\n    umbilicals[0].damping_ratio: [0.01, 0.02]\n"));
  EXPECT_EQ(z.cases.size(), 2u);
}
