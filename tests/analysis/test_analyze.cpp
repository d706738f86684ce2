// End to end: a small result file written with the Recorder, analysed as
// `arisim analyze` does, results read back from /analysis.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "arisim/analysis/analyze.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/scenario/scenario.hpp"
#include "common/cli_run.hpp"

using namespace arisim;
using namespace arisim::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kFs = 50.0;
constexpr int kN = 10000;  // 200 s

std::string tmp_path(const std::string& name) {
  const std::string dir = std::string(ARISIM_BINARY_DIR) + "/analysis-test-tmp";
  std::filesystem::create_directories(dir);
  const std::string p = dir + "/" + name + ".h5";
  std::filesystem::remove(p);
  return p;
}

// rack: x = 5 ug + 20 ug sin(2 pi 1 Hz t), y = 10 ug sin(2 pi 1.995 Hz t), z = 0;
// station: 1 ug constant along z; point "exp": 30 ug sin(2 pi 0.1 Hz t) along z.
void write_file(const std::string& path, bool finish, const std::string& units = "m/s^2");
// An incomplete run (finish = false) is left in the working file
// (arisim::working_path); it is moved onto `path` so that both kinds are read
// from the same name.
void write_run(const std::string& path, bool finish, const std::string& units) {
  RecorderInfo info;
  info.program_version = "test";
  info.model = "full";
  Recorder rec(path, info, 700);
  const int t_id = rec.add_series("/time", 1, "s", "");
  const int r_id = rec.add_series("/rack/specific_force_cm", 3, units, "body");
  const int s_id = rec.add_series("/station/specific_force_cm", 3, "m/s^2", "body");
  const int p_id = rec.add_series("/points/exp/specific_force", 3, "m/s^2", "body:rack");
  const int q_id = rec.add_series("/rack/position", 3, "m", "LVLH");
  const double f2 = std::pow(10.0, 0.3);
  for (int i = 0; i < kN; ++i) {
    const double t = i / kFs;
    const double row_t[1] = {t};
    const double rack[3] = {(5.0 + 20.0 * std::sin(2 * kPi * t)) * kMicroG, 10.0 * std::sin(2 * kPi * f2 * t) * kMicroG,
                            0.0};
    const double st[3] = {0.0, 0.0, 1.0 * kMicroG};
    const double pt[3] = {0.0, 0.0, 30.0 * std::sin(2 * kPi * 0.1 * t) * kMicroG};
    const double pos[3] = {0, 0, 0};
    rec.append(t_id, row_t);
    rec.append(r_id, rack);
    rec.append(s_id, st);
    rec.append(p_id, pt);
    rec.append(q_id, pos);
  }
  if (finish) rec.finish(true, "complete");
}
void write_file(const std::string& path, bool finish, const std::string& units) {
  write_run(path, finish, units);
  if (!finish) std::filesystem::rename(arisim::working_path(path), path);
}

int band_index(const SignalAnalysis& s, double f) {
  for (Eigen::Index i = 0; i < s.band_center_hz.size(); ++i)
    if (std::abs(s.band_center_hz[i] / f - 1) < 1e-6) return static_cast<int>(i);
  return -1;
}
}  // namespace

TEST(AnalyzeFile, EndToEndRecorderFileAnalysedAndWrittenBack) {
  const std::string f = tmp_path("end_to_end");
  write_file(f, true);
  AnalysisOptions opt;  // iss, default segment min(100 s, 200 s) = 100 s, overlap 0.5
  const FileReport r = analyze_file(f, {}, opt, true);
  EXPECT_TRUE(r.complete);
  EXPECT_TRUE(r.warnings.empty());
  ASSERT_EQ(r.signals.size(), 3u);
  EXPECT_EQ(r.signals[0].name, "/rack/specific_force_cm");
  EXPECT_EQ(r.signals[1].name, "/station/specific_force_cm");
  EXPECT_EQ(r.signals[2].name, "/points/exp/specific_force");
  EXPECT_EQ(r.signals[2].group, "/analysis/points_exp_specific_force");

  const SignalAnalysis& rack = r.signals[0];
  EXPECT_EQ(rack.frame, "body");
  EXPECT_EQ(rack.psd.segments, 3);
  EXPECT_NEAR(rack.psd.df, 0.01, 1e-12);
  EXPECT_EQ(rack.band_center_hz.size(), 33);  // n = -19 .. 13 (upper 22.4 Hz <= Nyquist 25 Hz)
  const int b1 = band_index(rack, 1.0), b2 = band_index(rack, std::pow(10.0, 0.3));
  ASSERT_GE(b1, 0);
  ASSERT_GE(b2, 0);
  std::printf("[ e2e ] rack 1 Hz band %.5f ug (expect %.5f), 2 Hz band y %.5f ug (expect %.5f), mean x %.15g\n",
              rack.band_rms_ug[b1], 20 / std::sqrt(2.0), rack.band_rms_axes_ug(b2, 1), 10 / std::sqrt(2.0),
              rack.mean_ug[0]);
  EXPECT_NEAR(rack.band_rms_ug[b1], 20.0 / std::sqrt(2.0), 0.01 * 20.0 / std::sqrt(2.0));
  EXPECT_NEAR(rack.band_rms_axes_ug(b1, 0), 20.0 / std::sqrt(2.0), 0.01 * 20.0 / std::sqrt(2.0));
  EXPECT_NEAR(rack.band_rms_axes_ug(b2, 1), 10.0 / std::sqrt(2.0), 0.01 * 10.0 / std::sqrt(2.0));
  EXPECT_NEAR(rack.requirement_ug[b1], 18.0, 1e-12);
  EXPECT_NEAR(rack.ratio[b1], rack.band_rms_ug[b1] / 18.0, 1e-12);
  EXPECT_EQ(rack.worst, b1);  // 14.1 ug / 18 ug = 0.79 beats 7.07 / 35.9
  EXPECT_NEAR(rack.mean_ug[0], 5.0, 1e-9);
  // y: 10 ug sine at 1.995 Hz over 200 s (not whole periods): |mean| <= A / (pi f T)
  EXPECT_NEAR(rack.mean_ug[1], 0.0, 10.0 / (kPi * std::pow(10.0, 0.3) * 200.0));
  EXPECT_EQ(rack.mean_ug[2], 0.0);
  // station: a constant reports its mean and no vibration
  EXPECT_NEAR(r.signals[1].mean_ug[2], 1.0, 1e-12);
  EXPECT_LT(r.signals[1].band_rms_ug.maxCoeff(), 1e-9);
  // point: 0.1 Hz, 30 ug, on a bin: the 0.1 Hz band is only 2.3 bins wide, so it holds
  // the Hann fraction 2/3 + (o_lo + o_hi)/6 = 0.88461 of the power (test_spectrum
  // NarrowBand...): ratio 30/sqrt2 * sqrt(0.88461) / 1.8 = 11.084, the worst band
  const SignalAnalysis& pt = r.signals[2];
  const int b01 = band_index(pt, 0.1);
  ASSERT_GE(b01, 0);
  EXPECT_EQ(pt.worst, b01);
  const Band band = pims_band(-10);
  const double frac = 2.0 / 3.0 + ((0.095 - band.lower) + (band.upper - 0.105)) / 0.01 / 6.0;
  EXPECT_NEAR(pt.ratio[b01], 30 / std::sqrt(2.0) * std::sqrt(frac) / 1.8, 1e-6);
  // all of the tone's power is in some band (the neighbours get the rest)
  EXPECT_NEAR(pt.band_rms_ug.squaredNorm(), 30 * 30 / 2.0, 1e-6 * 450);

  // read back what was written
  const std::string g = "/analysis/rack_specific_force_cm";
  for (const char* d : {"frequency_hz", "psd_g2_per_hz", "psd_m2s4_per_hz", "band_center_hz", "band_rms_ug",
                        "band_rms_axes_ug", "requirement_ug", "ratio", "mean_ug"})
    EXPECT_TRUE(h5_exists(f, g + "/" + d)) << d;
  const Eigen::MatrixXd rms = h5_read_matrix(f, g + "/band_rms_ug");
  ASSERT_EQ(rms.rows(), rack.band_rms_ug.size());
  EXPECT_EQ((rms.col(0) - rack.band_rms_ug).cwiseAbs().maxCoeff(), 0.0);
  const Eigen::MatrixXd axes = h5_read_matrix(f, g + "/band_rms_axes_ug");
  EXPECT_EQ(axes.cols(), 3);
  const Eigen::MatrixXd psd_g = h5_read_matrix(f, g + "/psd_g2_per_hz");
  const Eigen::MatrixXd psd_m = h5_read_matrix(f, g + "/psd_m2s4_per_hz");
  EXPECT_NEAR((psd_g * kG0 * kG0 - psd_m).cwiseAbs().maxCoeff(), 0.0, 1e-12 * psd_m.maxCoeff());
  EXPECT_EQ(h5_read_string_attribute(f, g + "/band_rms_ug", "units"), "ug");
  EXPECT_EQ(h5_read_string_attribute(f, g + "/psd_g2_per_hz", "units"), "g^2/Hz");
  EXPECT_EQ(h5_read_string_attribute(f, g + "/frequency_hz", "units"), "Hz");
  EXPECT_EQ(h5_read_string_attribute(f, g + "/mean_ug", "frame"), "body");
  EXPECT_NEAR(h5_read_matrix(f, g + "/mean_ug")(0, 0), 5.0, 1e-9);
  // the original data and the completeness flag are untouched
  EXPECT_EQ(h5_read_number_attribute(f, "/", "complete").value_or(-1), 1.0);
  EXPECT_EQ(h5_read_matrix(f, "/rack/specific_force_cm").rows(), kN);

  // analysing again replaces the results; /analysis is not taken for a signal
  const FileReport again = analyze_file(f, {}, opt, true);
  EXPECT_EQ(again.signals.size(), 3u);

  // JSON parses (YAML is a superset of this JSON) and carries the schema's keys
  const YAML::Node j = YAML::Load(report_json(r));
  ASSERT_TRUE(j["signals"].IsSequence());
  const YAML::Node s0 = j["signals"][0];
  EXPECT_EQ(s0["name"].as<std::string>(), "/rack/specific_force_cm");
  EXPECT_NEAR(s0["worst_band_hz"].as<double>(), 1.0, 1e-9);
  EXPECT_NEAR(s0["worst_ratio"].as<double>(), rack.ratio[b1], 1e-6);
  EXPECT_EQ(s0["mean_ug"].size(), 3u);
  EXPECT_EQ(s0["band_rms_axes_ug"].size(), 3u);
  EXPECT_EQ(s0["band_rms_axes_ug"][0].size(), static_cast<size_t>(rack.band_center_hz.size()));
  EXPECT_EQ(s0["band_rms_ug"].size(), s0["requirement_ug"].size());
  EXPECT_EQ(s0["ratio"].size(), s0["band_center_hz"].size());
  EXPECT_NE(report_table(r).find("worst band 1 Hz"), std::string::npos);
}

TEST(AnalyzeFile, ThesisCurveAndExplicitSignalAndSegment) {
  const std::string f = tmp_path("thesis");
  write_file(f, true);
  AnalysisOptions opt;
  opt.requirement = "thesis";
  opt.segment_seconds = 50;
  opt.overlap = 0.25;
  const FileReport r = analyze_file(f, {"rack/specific_force_cm"}, opt, false);
  ASSERT_EQ(r.signals.size(), 1u);
  const SignalAnalysis& s = r.signals[0];
  EXPECT_NEAR(s.psd.df, 0.02, 1e-12);
  EXPECT_EQ(s.psd.segments, 5);  // step 1875 samples: (10000 - 2500) / 1875 + 1
  EXPECT_EQ(s.band_center_hz.size(), 30);  // n = -16 (lower 0.0224 >= 0.02) .. 13
  const int b1 = band_index(s, 1.0);
  ASSERT_GE(b1, 0);
  EXPECT_NEAR(s.requirement_ug[b1], 10.0, 1e-12);
  EXPECT_FALSE(h5_exists(f, "/analysis"));  // write = false
}

TEST(AnalyzeFile, IncompleteFileIsAnalysedWithAWarning) {
  const std::string f = tmp_path("incomplete");
  write_file(f, false);
  const FileReport r = analyze_file(f, {}, AnalysisOptions{}, true);
  EXPECT_FALSE(r.complete);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("incomplete"), std::string::npos) << r.warnings[0];
  EXPECT_EQ(r.signals.size(), 3u);
}

TEST(AnalyzeFile, BadInputNamesTheFileAndTheDataset) {
  const std::string f = tmp_path("bad");
  write_file(f, true);
  try {
    analyze_file(f, {"/rack/nope"}, AnalysisOptions{}, false);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, f);
    EXPECT_EQ(e.key, "/rack/nope");
  }
  const std::string missing = tmp_path("does_not_exist");
  try {
    analyze_file(missing, {}, AnalysisOptions{}, false);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, missing);
  }
  // a dataset that is not a specific force
  try {
    analyze_file(f, {"/rack/position"}, AnalysisOptions{}, false);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key, "/rack/position");
    EXPECT_NE(e.reason.find("units"), std::string::npos);
  }
  AnalysisOptions bad;
  bad.requirement = "mcp";
  EXPECT_THROW(analyze_file(f, {}, bad, false), InputError);
  // segment too short to hold 16 samples
  AnalysisOptions shortseg;
  shortseg.segment_seconds = 0.1;
  EXPECT_THROW(analyze_file(f, {}, shortseg, false), InputError);
}

TEST(AnalyzeFile, SegmentLongerThanRecordIsClampedWithAWarning) {
  const std::string f = tmp_path("clamp");
  write_file(f, true);
  AnalysisOptions opt;
  opt.segment_seconds = 1000;
  const FileReport r = analyze_file(f, {"/rack/specific_force_cm"}, opt, false);
  ASSERT_EQ(r.signals.size(), 1u);
  EXPECT_EQ(r.signals[0].psd.segments, 1);
  EXPECT_NEAR(r.signals[0].psd.df, 0.005, 1e-12);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("longer than the record"), std::string::npos);
}

// The command line, when the binary has been built in this build tree.
TEST(AnalyzeCli, JsonOutputAndExitStatuses) {
  if (!std::filesystem::exists(arisim::test::arisim_binary())) GTEST_SKIP() << arisim::test::arisim_binary() << " not built";
  const std::string f = tmp_path("cli");
  write_file(f, false);
  const arisim::test::CommandResult r = arisim::test::run_arisim_argv({"analyze", f, "--json", "--requirement", "thesis"});
  EXPECT_EQ(r.status, 0) << r.err;
  const YAML::Node j = YAML::Load(r.out);
  EXPECT_EQ(j["signals"].size(), 3u);
  EXPECT_EQ(j["requirement"].as<std::string>(), "thesis");
  EXPECT_NE(r.err.find("incomplete"), std::string::npos) << r.err;
  EXPECT_TRUE(h5_exists(f, "/analysis/points_exp_specific_force/ratio"));
  const arisim::test::CommandResult bad = arisim::test::run_arisim_argv({"analyze", f, "--signal", "/nope/specific_force"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(f), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("/nope/specific_force"), std::string::npos) << bad.err;
}
