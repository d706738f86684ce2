// `arisim plot` end to end: PNG figures of a run, of a sweep over a parameter
// no shipped study sweeps (the rack mass), and of a freqresp JSON, drawn by
// python/arisim/plot.py with the interpreter CMake found
// (cmake/plot_python.cmake).  Skipped, with the reason, when CMake found none.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli/plot_python.hpp"
#include "common/cli_run.hpp"

namespace fs = std::filesystem;
using arisim::test::run_arisim;
using arisim::test::run_arisim_argv;
using arisim::test::run_shell;

namespace {

const std::string kSrc = ARISIM_SOURCE_DIR;

#define SKIP_WITHOUT_PYTHON()                                                                     \
  if (std::string(arisim::cli::kPlotPython).empty())                                              \
  GTEST_SKIP() << "no Python with numpy, h5py and matplotlib was found when the build was "       \
                  "configured (tried: "                                                           \
               << arisim::cli::kPlotPythonTried << "); `arisim plot` cannot be tested"

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("arisim_plot_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_file(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A PNG that holds a drawn figure: the 8-byte signature, an IHDR of at least
// 400 x 300 pixels, and more bytes than an empty canvas compresses to.
void expect_png(const fs::path& p) {
  ASSERT_TRUE(fs::exists(p)) << p;
  const std::string b = read_file(p);
  ASSERT_GE(b.size(), 24u) << p;
  EXPECT_EQ(b.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << p;
  EXPECT_EQ(b.substr(12, 4), "IHDR") << p;
  auto be32 = [&](size_t i) {
    return (uint32_t(uint8_t(b[i])) << 24) | (uint32_t(uint8_t(b[i + 1])) << 16) |
           (uint32_t(uint8_t(b[i + 2])) << 8) | uint32_t(uint8_t(b[i + 3]));
  };
  EXPECT_GE(be32(16), 400u) << p << ": width";
  EXPECT_GE(be32(20), 300u) << p << ": height";
  EXPECT_GT(b.size(), 20000u) << p << ": " << b.size() << " bytes, a nearly empty figure";
}

}  // namespace

// A run: time history, band RMS against the requirement, PSD; the run was not
// analysed before and is not changed by plotting.  The station sine of
// baseline_passive at 0.1 Hz is 0.1 ug (its 0.1 Hz band 0.04 ug, under the
// 1.8 ug ISS limit there); at 100 ug the same band holds tens of ug, above the
// limit, and the figure must say so for that band.
TEST(PlotCli, RunMakesTimeBandsAndPsdPngsAndMarksTheExceedance) {
  SKIP_WITHOUT_PYTHON();
  const fs::path d = fresh_dir("run");
  const std::string quiet = (d / "quiet.h5").string(), loud = (d / "loud.h5").string();
  auto r = run_arisim_argv({"run", kSrc + "/scenarios/baseline_passive.yaml", "--duration", "20", "-o", quiet});
  ASSERT_EQ(r.status, 0) << r.output();
  r = run_arisim_argv({"run", kSrc + "/scenarios/baseline_passive.yaml", "--duration", "20", "--set",
                       "disturbances.station.sines[0].amplitude=100 ug", "-o", loud});
  ASSERT_EQ(r.status, 0) << r.output();
  const std::string before = read_file(quiet);

  r = run_arisim_argv({"plot", quiet, "-o", (d / "png").string()});
  ASSERT_EQ(r.status, 0) << r.output();
  for (const char* f : {"quiet_time.png", "quiet_bands.png", "quiet_psd.png"}) expect_png(d / "png" / f);
  EXPECT_EQ(read_file(quiet), before) << "plotting changed the run file";
  EXPECT_NE(r.out.find("/station/specific_force_cm within the requirement"), std::string::npos) << r.out;

  r = run_arisim_argv({"plot", loud, "-o", (d / "png").string(), "--name", "loud"});
  ASSERT_EQ(r.status, 0) << r.output();
  expect_png(d / "png" / "loud_bands.png");
  EXPECT_NE(r.out.find("/station/specific_force_cm EXCEEDS"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("worst 0.1 Hz"), std::string::npos) << r.out;
}

// A sweep over the rack mass (no shipped study varies it): the axis comes from
// the table's own parameter column, in kg (30 and 80 slug = 437.8 and 1167.5 kg).
TEST(PlotCli, SweepOverRackMassUsesTheTablesOwnParameterColumn) {
  SKIP_WITHOUT_PYTHON();
  const fs::path d = fresh_dir("sweep");
  {
    std::ofstream y(d / "mass.yaml");
    y << "base: " << kSrc << "/scenarios/baseline_passive.yaml\n"
      << "duration: 6 s\n"
      << "overrides:\n  - output.rate=50 Hz\n"
      << "study:\n  grid:\n    racks[0].mass: [30 slug, 54.916 slug, 80 slug]\n"
      << "outputs:\n  signals: [rack, points/experiment]\n  requirement: iss\n  discard: 1 s\n";
  }
  const std::string table = (d / "mass.h5").string();
  auto r = run_arisim_argv({"sweep", (d / "mass.yaml").string(), "-o", table, "--jobs", "2", "--quiet"});
  ASSERT_EQ(r.status, 0) << r.output();
  r = run_arisim_argv({"plot", table, "-o", (d / "png").string()});
  ASSERT_EQ(r.status, 0) << r.output();
  expect_png(d / "png" / "mass_sweep.png");
  EXPECT_NE(r.out.find("x axis: racks[0].mass [kg]"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("rack/worst_band_ratio: 0 of 3 cases EXCEED"), std::string::npos) << r.out;

  // a column the table does not have: exit 2 naming it and the columns it has
  r = run_arisim_argv({"plot", table, "-o", (d / "png").string(), "--x", "disturbers[0].speed"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.err.find("no parameter column 'disturbers[0].speed' (columns: racks[0].mass)"), std::string::npos)
      << r.err;
}

// A freqresp JSON (and two overlaid, with labels, under one name).
TEST(PlotCli, FreqrespJsonMakesABodePng) {
  SKIP_WITHOUT_PYTHON();
  const fs::path d = fresh_dir("freqresp");
  auto r = run_arisim_argv({"freqresp", kSrc + "/scenarios/baseline_passive.yaml", "--input", "station.accel.x",
                            "--output", "rack.accel.x", "--json"});
  ASSERT_EQ(r.status, 0) << r.output();
  const fs::path js = d / "x_to_x.json";
  std::ofstream(js) << r.out;
  r = run_arisim_argv({"plot", js.string(), "-o", (d / "png").string()});
  ASSERT_EQ(r.status, 0) << r.output();
  expect_png(d / "png" / "x_to_x_bode.png");
  r = run_arisim_argv({"plot", js.string() + ":first", js.string() + ":second", "-o", (d / "png").string(), "--name",
                       "both", "--magnitude-only", "--fmin", "10 mHz", "--fmax", "5 Hz"});
  ASSERT_EQ(r.status, 0) << r.output();
  expect_png(d / "png" / "both.png");
}

// Without a usable interpreter the command says what to do, and exits 2.
TEST(PlotCli, MissingInterpreterIsNamedWithTheFix) {
  const fs::path d = fresh_dir("nopython");
  const fs::path js = d / "fr.json";
  std::ofstream(js) << "{\"frequency_hz\": [1], \"magnitude_db\": [0], \"phase_deg\": [0]}\n";
  auto r = run_shell("ARISIM_PYTHON=/nonexistent/python3 exec '" + arisim::test::arisim_binary() + "' plot '" +
                     js.string() + "' -o '" + d.string() + "'");
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.err.find("/nonexistent/python3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ARISIM_PYTHON"), std::string::npos) << r.err;
  r = run_arisim("plot /nonexistent/run.h5");
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.err.find("/nonexistent/run.h5: no such file"), std::string::npos) << r.err;
}
