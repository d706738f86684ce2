// `arisim analyze` windows (--from/--to), requirement files, exceedance flags
// and --check, the cumulative RMS over frequency and the spectrogram, checked
// against closed forms: a tone's band RMS A/sqrt2, Parseval's identity, the
// Hann periodogram of an on-bin tone (peak A^2/(3 df), neighbours A^2/(12 df)).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "arisim/analysis/analyze.hpp"
#include "arisim/analysis/requirement.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/scenario/scenario.hpp"
#include "common/cli_run.hpp"

using namespace arisim;
using namespace arisim::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;

std::string tmp(const std::string& name) {
  const std::string dir = std::string(ARISIM_BINARY_DIR) + "/analysis-test-tmp";
  std::filesystem::create_directories(dir);
  const std::string p = dir + "/" + name;
  std::filesystem::remove(p);
  return p;
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream o(path);
  o << text;
}

// A result file: /time at fs for `seconds`, /rack/specific_force_cm = rack(t)
// and /points/exp/specific_force = point(t), both in ug (written in m/s^2).
template <class F, class G>
void write_run(const std::string& path, double fs, double seconds, F rack, G point) {
  RecorderInfo info;
  info.program_version = "test";
  info.model = "full";
  Recorder rec(path, info, 1000);
  const int t_id = rec.add_series("/time", 1, "s", "");
  const int r_id = rec.add_series("/rack/specific_force_cm", 3, "m/s^2", "body:rack");
  const int p_id = rec.add_series("/points/exp/specific_force", 3, "m/s^2", "body:rack");
  const long n = std::lround(seconds * fs) + 1;
  for (long i = 0; i < n; ++i) {
    const double t = i / fs;
    const Eigen::Vector3d a = rack(t) * kMicroG, b = point(t) * kMicroG;
    rec.append(t_id, &t);
    rec.append(r_id, a.data());
    rec.append(p_id, b.data());
  }
  rec.finish(true, "complete");
}

int band_at(const SignalAnalysis& s, double f) {
  for (Eigen::Index i = 0; i < s.band_center_hz.size(); ++i)
    if (std::abs(s.band_center_hz[i] / f - 1) < 1e-6) return static_cast<int>(i);
  return -1;
}

// rack x: 100 ug at 1 Hz before t = 50 s, 2 ug after; point: quiet (0.5 ug z mean);
// in a file of each test's own name (ctest runs the tests in parallel processes)
std::string transient_run(const std::string& name) {
  const std::string f = tmp(name + ".h5");
  write_run(
      f, 50.0, 200.0,
      [](double t) { return Eigen::Vector3d((t < 50.0 ? 100.0 : 2.0) * std::sin(2 * kPi * t), 0, 0); },
      [](double) { return Eigen::Vector3d(0, 0, 0.5); });
  return f;
}
}  // namespace

// ------------------------------------------------------------------ windows

TEST(AnalysisWindow, FromExcludesTheTransientAndTheBandRmsIsTheSteadyTone) {
  const std::string f = transient_run("transient_from");
  AnalysisOptions full;
  const FileReport a = analyze_file(f, {"/rack/specific_force_cm"}, full, false);
  AnalysisOptions late;
  late.from_s = 50.0;
  const FileReport b = analyze_file(f, {"/rack/specific_force_cm"}, late, false);
  const SignalAnalysis& sa = a.signals[0];
  const SignalAnalysis& sb = b.signals[0];
  EXPECT_DOUBLE_EQ(sb.window_from_s, 50.0);
  EXPECT_DOUBLE_EQ(sb.window_to_s, 200.0);
  EXPECT_EQ(sb.window_samples, 7501);
  EXPECT_EQ(sb.window_first_row, 2500);
  // 100 s Hann segments (df 0.01 Hz) over 50..200 s: the 1 Hz tone is on a bin and
  // wholly inside the 1 Hz band, so its band RMS is A/sqrt2 = 1.41421 ug
  const int k = band_at(sb, 1.0);
  ASSERT_GE(k, 0);
  EXPECT_NEAR(sb.band_rms_ug[k], 2.0 / std::sqrt(2.0), 1e-6);
  EXPECT_FALSE(sb.band_exceeds[k]);  // 1.414 < 18 ug
  // the whole record carries the 100 ug start: that band is far above 1.414 ug
  const int ka = band_at(sa, 1.0);
  ASSERT_GE(ka, 0);
  EXPECT_GT(sa.band_rms_ug[ka], 20.0);
  EXPECT_TRUE(sa.band_exceeds[ka]);
  // --to alone: 0..50 s analysed as one 50 s segment, the 100 ug tone: 70.71 ug
  AnalysisOptions early;
  early.to_s = 49.99;
  const SignalAnalysis se = analyze_file(f, {"/rack/specific_force_cm"}, early, false).signals[0];
  EXPECT_DOUBLE_EQ(se.window_to_s, 49.98);
  EXPECT_EQ(se.window_samples, 2500);
  EXPECT_NEAR(se.band_rms_ug[band_at(se, 1.0)], 100.0 / std::sqrt(2.0), 1e-6);
}

TEST(AnalysisWindow, WindowsOutsideTheRecordAreRejected) {
  const std::string f = transient_run("transient_outside");
  auto expect_error = [&](std::optional<double> from, std::optional<double> to, const std::string& key) {
    AnalysisOptions o;
    o.from_s = from;
    o.to_s = to;
    try {
      analyze_file(f, {}, o, false);
      ADD_FAILURE() << "no error for the window";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key, key) << e.what();
      EXPECT_EQ(e.file, f);
    }
  };
  expect_error(300.0, std::nullopt, "--from");  // after the end
  expect_error(std::nullopt, -5.0, "--to");     // before the start
  expect_error(120.0, 80.0, "--from");          // empty
  expect_error(100.0, 100.1, "--from");         // 6 samples
}

TEST(AnalysisWindow, CliFromWithUnitsDiffersFromTheFullWindowAndIsRecorded) {
  if (!std::filesystem::exists(test::arisim_binary())) GTEST_SKIP() << "arisim not built";
  const std::string f = transient_run("transient_cli");
  const auto full = test::run_arisim_argv({"analyze", f, "--json"});
  ASSERT_EQ(full.status, 0) << full.err;
  const auto late = test::run_arisim_argv({"analyze", f, "--from", "50 s", "--json"});
  ASSERT_EQ(late.status, 0) << late.err;
  const YAML::Node jf = YAML::Load(full.out), jl = YAML::Load(late.out);
  const YAML::Node rf = jf["signals"][0], rl = jl["signals"][0];
  EXPECT_EQ(rl["name"].as<std::string>(), "/rack/specific_force_cm");
  EXPECT_DOUBLE_EQ(rl["window"]["from_s"].as<double>(), 50.0);
  EXPECT_DOUBLE_EQ(rl["window"]["requested_from_s"].as<double>(), 50.0);
  EXPECT_TRUE(rl["window"]["requested_to_s"].IsNull());
  EXPECT_DOUBLE_EQ(rf["window"]["from_s"].as<double>(), 0.0);
  EXPECT_NE(rf["worst_ratio"].as<double>(), rl["worst_ratio"].as<double>());
  EXPECT_GT(rf["worst_ratio"].as<double>(), 1.0);  // the start-up tone exceeds
  EXPECT_LT(rl["worst_ratio"].as<double>(), 1.0);  // the steady tone does not
  EXPECT_TRUE(jf["exceeds"].as<bool>());
  // the window as numeric attributes on the group (written by the last run)
  const std::string g = "/analysis/rack_specific_force_cm";
  EXPECT_EQ(h5_read_number_attribute(f, g, "window_from_s").value_or(-1), 50.0);
  EXPECT_EQ(h5_read_number_attribute(f, g, "window_to_s").value_or(-1), 200.0);
  EXPECT_EQ(h5_read_number_attribute(f, g, "window_samples").value_or(-1), 7501.0);
  EXPECT_EQ(h5_read_string_attribute(f, g, "requirement"), "iss");
  EXPECT_NE(h5_read_string_attribute(f, g, "requirement_description").find("SSP 50036"), std::string::npos);
  // "2 min" is 120 s; a length is refused naming the option
  const auto min = test::run_arisim_argv({"analyze", f, "--from", "2 min", "--json", "--no-write"});
  ASSERT_EQ(min.status, 0) << min.err;
  EXPECT_DOUBLE_EQ(YAML::Load(min.out)["signals"][0]["window"]["from_s"].as<double>(), 120.0);
  const auto bad = test::run_arisim_argv({"analyze", f, "--from", "50 m"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--from"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("length"), std::string::npos) << bad.err;
}

// ------------------------------------------------------------- requirements

TEST(RequirementFile, IssCurveWrittenAsCsvReadsBackWithTheSameVerdicts) {
  const Requirement iss = load_requirement("iss");
  EXPECT_EQ(iss.kind, Requirement::Kind::builtin);
  EXPECT_TRUE(iss.path.empty());
  const std::string bands = tmp("iss_bands.csv"), points = tmp("iss_points.csv");
  write_text(bands, requirement_csv(iss, Requirement::Kind::bands));
  write_text(points, requirement_csv(iss, Requirement::Kind::breakpoints));
  const Requirement rb = load_requirement(bands), rp = load_requirement(points);
  EXPECT_EQ(rb.kind, Requirement::Kind::bands);
  EXPECT_EQ(rb.limit_ug.size(), 45u);
  EXPECT_EQ(rp.kind, Requirement::Kind::breakpoints);
  EXPECT_EQ(rb.path, std::filesystem::absolute(bands).lexically_normal().string());
  EXPECT_EQ(rb.description, iss.description);  // provenance travels with the file
  for (const Band& b : requirement_bands()) {
    EXPECT_NEAR(rb.limit_at(b.center), iss.limit_at(b.center), 1e-12 * iss.limit_at(b.center)) << b.center;
    EXPECT_NEAR(rp.limit_at(b.center), iss.limit_at(b.center), 1e-12 * iss.limit_at(b.center)) << b.center;
  }
  // closed form at three centres: 1.8 ug flat, 18 ug x f, 1800 ug flat
  EXPECT_NEAR(rp.limit_at(0.05011872336272722), 1.8, 1e-12);
  EXPECT_NEAR(rp.limit_at(pims_band(3).center), 18.0 * pims_band(3).center, 1e-11);
  EXPECT_NEAR(rp.limit_at(pims_band(23).center), 1800.0, 1e-9);

  // the same verdicts on a run: a 2 Hz tone of 50 ug (ratio 35.4/36 = 0.98) and a
  // 5 Hz tone of 150 ug (106/90 = 1.18, exceeds), and |mean| 1.2 ug (exceeds)
  const std::string f = tmp("verdicts.h5");
  write_run(
      f, 50.0, 100.0,
      [](double t) {
        return Eigen::Vector3d(50.0 * std::sin(2 * kPi * 2 * t), 150.0 * std::sin(2 * kPi * 5.011872336272722 * t), 1.2);
      },
      [](double) { return Eigen::Vector3d(0, 0, 0.5); });
  for (const std::string& req : {bands, points}) {
    AnalysisOptions o0, o1;
    o1.requirement = req;
    const FileReport r0 = analyze_file(f, {}, o0, false), r1 = analyze_file(f, {}, o1, false);
    ASSERT_EQ(r0.signals.size(), r1.signals.size());
    EXPECT_EQ(r1.curve.path, std::filesystem::absolute(req).lexically_normal().string());
    for (size_t i = 0; i < r0.signals.size(); ++i) {
      EXPECT_EQ(r0.signals[i].band_exceeds, r1.signals[i].band_exceeds) << req;
      EXPECT_EQ(r0.signals[i].mean_exceeds, r1.signals[i].mean_exceeds);
      for (Eigen::Index k = 0; k < r0.signals[i].ratio.size(); ++k)
        EXPECT_NEAR(r1.signals[i].ratio[k], r0.signals[i].ratio[k], 1e-12 * r0.signals[i].ratio[k]);
    }
    EXPECT_EQ(r0.exceedances(), 2);  // the 5 Hz band and the rack's mean
    EXPECT_EQ(r1.exceedances(), 2);
    const SignalAnalysis& rack = r1.signals[0];
    EXPECT_TRUE(rack.band_exceeds[band_at(rack, 5.011872336272722)]);
    EXPECT_FALSE(rack.band_exceeds[band_at(rack, 1.9952623149688795)]);
    EXPECT_TRUE(rack.mean_exceeds);
    EXPECT_DOUBLE_EQ(rack.mean_ug[2], 1.2);
    EXPECT_FALSE(r1.signals[1].mean_exceeds);  // 0.5 ug
  }
}

TEST(RequirementFile, OtherUnitsNominalCentresAndMissingBands) {
  // breakpoints in mHz and milli_g: the ISS curve again
  const std::string p = tmp("iss_mhz.csv");
  write_text(p,
             "# ISS curve typed in other units\n"
             "frequency [mHz], limit [milli_g]\n10, 0.0018\n100, 0.0018\n100000, 1.8\n300000, 1.8\n");
  const Requirement r = load_requirement(p);
  EXPECT_EQ(r.description, "ISS curve typed in other units");
  for (const Band& b : requirement_bands())
    EXPECT_NEAR(r.limit_at(b.center), requirement_ug("iss", b.center), 1e-9 * requirement_ug("iss", b.center));
  EXPECT_TRUE(std::isnan(r.limit_at(400.0)));  // beyond the last breakpoint
  // nominal band centres (1.25, 1.6 Hz) name the bands 10^0.1, 10^0.2 Hz; unlisted bands have no limit
  const std::string b = tmp("nominal.csv");
  write_text(b, "band_center [Hz], limit [ug]\n1, 18\n1.25, 22.5\n1.6, 28.8\n");
  const Requirement rb = load_requirement(b);
  EXPECT_DOUBLE_EQ(rb.limit_at(pims_band(1).center), 22.5);
  EXPECT_DOUBLE_EQ(rb.limit_at(pims_band(2).center), 28.8);
  EXPECT_TRUE(std::isnan(rb.limit_at(pims_band(3).center)));
}

TEST(RequirementFile, MalformedFilesNameTheLineAndColumn) {
  auto error_of = [](const std::string& text) -> InputError {
    const std::string p = tmp("bad.csv");
    write_text(p, text);
    try {
      load_requirement(p);
    } catch (const InputError& e) {
      return e;
    }
    return InputError("", 0, "", "no error");
  };
  InputError e = error_of("band_center, limit\n1, 2\n");
  EXPECT_EQ(e.line, 1);
  EXPECT_NE(e.reason.find("NAME [UNIT]"), std::string::npos) << e.what();
  e = error_of("frequency [Hz], limit [ug]\n1, 2\n0.5, 2\n");
  EXPECT_EQ(e.line, 3);
  EXPECT_NE(e.reason.find("increase"), std::string::npos) << e.what();
  e = error_of("frequency [Hz], limit [m]\n1, 2\n");
  EXPECT_EQ(e.key, "column 2");
  EXPECT_NE(e.reason.find("acceleration"), std::string::npos) << e.what();
  e = error_of("freq [Hz], limit [ug]\n1, 2\n");
  EXPECT_NE(e.reason.find("band_center"), std::string::npos) << e.what();
  e = error_of("band_center [Hz], limit [ug]\n1.1, 2\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_NE(e.reason.find("not near a 1/3-octave band centre"), std::string::npos) << e.what();
  e = error_of("band_center [Hz], limit [ug]\n1, 2 ug\n");
  EXPECT_NE(e.reason.find("not a number"), std::string::npos) << e.what();
  try {
    load_requirement("no_such_curve");
    ADD_FAILURE();
  } catch (const InputError& x) {
    EXPECT_EQ(x.key, "--requirement");
  }
}

// ------------------------------------------------------------ --check and flags

TEST(AnalyzeCheck, ExitsOneOnAnExceedingRunAndZeroOnAQuietOne) {
  if (!std::filesystem::exists(test::arisim_binary())) GTEST_SKIP() << "arisim not built";
  const std::string loud = tmp("loud.h5"), quiet = tmp("quiet.h5"), qs = tmp("qs.h5");
  // 30 ug at 1 Hz: band RMS 21.2 ug > 18 ug
  write_run(
      loud, 50.0, 100.0, [](double t) { return Eigen::Vector3d(30.0 * std::sin(2 * kPi * t), 0, 0.2); },
      [](double) { return Eigen::Vector3d(0, 0, 0.5); });
  // 1 ug at 1 Hz, means 0.2 and 0.5 ug: nothing exceeds
  write_run(
      quiet, 50.0, 100.0, [](double t) { return Eigen::Vector3d(1.0 * std::sin(2 * kPi * t), 0, 0.2); },
      [](double) { return Eigen::Vector3d(0, 0, 0.5); });
  // only the science point's quasi-steady mean exceeds: 1.087 ug > 1 ug
  write_run(
      qs, 50.0, 100.0, [](double t) { return Eigen::Vector3d(0.1 * std::sin(2 * kPi * t), 0, 0.2); },
      [](double) { return Eigen::Vector3d(0.3, 0.4, std::sqrt(1.087 * 1.087 - 0.25)); });
  const auto a = test::run_arisim_argv({"analyze", loud, "--check"});
  EXPECT_EQ(a.status, 1) << a.err;
  EXPECT_NE(a.out.find("EXCEEDS"), std::string::npos);
  EXPECT_NE(a.err.find("exceedance"), std::string::npos) << a.err;
  const auto b = test::run_arisim_argv({"analyze", quiet, "--check"});
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(b.out.find("EXCEEDS"), std::string::npos);
  EXPECT_NE(b.out.find("no exceedance"), std::string::npos);
  const auto c = test::run_arisim_argv({"analyze", qs, "--check", "--json"});
  EXPECT_EQ(c.status, 1) << c.err;
  const YAML::Node j = YAML::Load(c.out);
  EXPECT_EQ(j["exceedances"].as<int>(), 1);
  EXPECT_FALSE(j["signals"][0]["quasi_steady"]["exceeds"].as<bool>());
  EXPECT_TRUE(j["signals"][1]["quasi_steady"]["exceeds"].as<bool>());
  EXPECT_NEAR(j["signals"][1]["quasi_steady"]["magnitude_ug"].as<double>(), 1.087, 1e-9);
  EXPECT_DOUBLE_EQ(j["signals"][1]["quasi_steady"]["limit_ug"].as<double>(), 1.0);
  for (const auto& band : j["signals"][1]["bands"]) EXPECT_FALSE(band["exceeds"].as<bool>());
  const auto ct = test::run_arisim_argv({"analyze", qs, "--no-write"});
  EXPECT_EQ(ct.status, 0);  // without --check
  EXPECT_NE(ct.out.find("|mean| 1.087 ug (quasi-steady requirement 1 ug) EXCEEDS"), std::string::npos) << ct.out;
  // the loud run's JSON flags the 1 Hz band
  const YAML::Node jl = YAML::Load(test::run_arisim_argv({"analyze", loud, "--json", "--no-write"}).out);
  bool found = false;
  for (const auto& band : jl["signals"][0]["bands"])
    if (std::abs(band["center_hz"].as<double>() - 1.0) < 1e-9) {
      found = true;
      EXPECT_TRUE(band["exceeds"].as<bool>());
      EXPECT_NEAR(band["rms_ug"].as<double>(), 30.0 / std::sqrt(2.0), 1e-6);
    }
  EXPECT_TRUE(found);
  // a requirement file on the command line, its provenance in the JSON
  const std::string csv = tmp("cli_req.csv");
  write_text(csv, "# description: a strict test curve, 10 ug everywhere\nfrequency [Hz], limit [ug]\n0.01, 10\n300, 10\n");
  const auto d = test::run_arisim_argv({"analyze", quiet, "--requirement", csv, "--json", "--check", "--no-write"});
  EXPECT_EQ(d.status, 0) << d.err;  // 0.707 ug < 10 ug
  const YAML::Node jd = YAML::Load(d.out);
  EXPECT_EQ(jd["requirement_source"]["description"].as<std::string>(), "a strict test curve, 10 ug everywhere");
  EXPECT_EQ(jd["requirement_source"]["kind"].as<std::string>(), "breakpoints");
  EXPECT_EQ(jd["requirement_source"]["path"].as<std::string>(), std::filesystem::absolute(csv).lexically_normal().string());
  const auto e = test::run_arisim_argv({"analyze", loud, "--requirement", "/no/such/curve.csv"});
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("--requirement"), std::string::npos) << e.err;
}

// ------------------------------------------- cumulative RMS and spectrogram

TEST(CumulativeRms, TopFrequencyEqualsTheTotalRmsFromParseval) {
  std::mt19937 gen(7);
  std::normal_distribution<double> n01(0.0, 1.0);
  const int N = 10000, L = 2000, step = 1000;
  const double fs = 50.0;
  Eigen::MatrixXd x(N, 3);
  for (int i = 0; i < N; ++i)
    x.row(i) << 3.0 * n01(gen) + 1.5, n01(gen) + std::sin(0.37 * i), 0.01 * n01(gen) - 40.0;
  WelchOptions w;
  w.segment_samples = L;
  w.overlap = 0.5;
  const Psd p = welch_psd(x, fs, w);
  ASSERT_EQ(p.segments, (N - L) / step + 1);
  const Eigen::MatrixXd c = cumulative_rms(p);
  ASSERT_EQ(c.rows(), p.frequency.size());
  ASSERT_EQ(c.cols(), 4);
  // Parseval in the time domain: mean over segments of sum (w (x - mean))^2 / sum w^2
  const Eigen::VectorXd win = hann_window(L);
  double total = 0;
  for (int col = 0; col < 3; ++col) {
    double ms = 0;
    for (int s = 0; s < p.segments; ++s) {
      const Eigen::VectorXd seg = x.col(col).segment(s * step, L);
      ms += ((seg.array() - seg.mean()) * win.array()).square().sum() / win.squaredNorm();
    }
    ms /= p.segments;
    EXPECT_NEAR(c(c.rows() - 1, col), std::sqrt(ms), 1e-9 * std::sqrt(ms)) << col;
    total += ms;
  }
  EXPECT_NEAR(c(c.rows() - 1, 3), std::sqrt(total), 1e-9 * std::sqrt(total));
  // non-decreasing in frequency
  for (Eigen::Index k = 1; k < c.rows(); ++k) EXPECT_GE(c(k, 3), c(k - 1, 3));
}

TEST(CumulativeRms, ATonesStepIsItsRmsAndSitsAtItsFrequency) {
  // 4 ug at 2 Hz on a bin (10 s segments, df 0.1 Hz): the cumulative RMS jumps
  // from 0 to 4/sqrt2 across bins 19..21 (the Hann main lobe) and stays there.
  const std::string f = tmp("cumrms.h5");
  write_run(
      f, 100.0, 60.0, [](double t) { return Eigen::Vector3d(0, 4.0 * std::sin(2 * kPi * 2.0 * t), 0); },
      [](double) { return Eigen::Vector3d(0, 0, 0); });
  AnalysisOptions o;
  o.segment_seconds = 10.0;
  const SignalAnalysis s = analyze_file(f, {"/rack/specific_force_cm"}, o, true).signals[0];
  const Eigen::MatrixXd& c = s.cumulative_rms_ug;
  EXPECT_LT(c(18, 3), 1e-9);
  EXPECT_NEAR(c(21, 3), 4.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(c(c.rows() - 1, 3), 4.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(c(c.rows() - 1, 1), 4.0 / std::sqrt(2.0), 1e-9);  // all on y
  EXPECT_LT(c(c.rows() - 1, 0), 1e-12);
  const Eigen::MatrixXd h = h5_read_matrix(f, "/analysis/rack_specific_force_cm/cumulative_rms_ug");
  EXPECT_EQ(h.rows(), c.rows());
  EXPECT_EQ(h.cols(), 4);
  EXPECT_EQ(h5_read_string_attribute(f, "/analysis/rack_specific_force_cm/cumulative_rms_ug", "units"), "ug");
}

TEST(Spectrogram, ASineShowsAtItsFrequencyWithTheHannLevelInEverySegment) {
  // A = 3 m/s^2 at 2 Hz, fs = 100 Hz, 10 s segments (df = 0.1 Hz, bin 20), half
  // overlap.  An on-bin tone's one-sided Hann periodogram is A^2/(3 df) at its
  // bin and A^2/(12 df) at the two neighbours (together A^2/2 = its variance).
  const double fs = 100.0, A = 3.0, f0 = 2.0;
  const int N = 6001;
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(N, 3);
  for (int i = 0; i < N; ++i) x(i, 2) = A * std::sin(2 * kPi * f0 * i / fs + 0.3);
  WelchOptions w;
  w.segment_samples = 1000;
  w.overlap = 0.5;
  const Spectrogram sg = welch_spectrogram(x, fs, w);
  ASSERT_EQ(sg.density.rows(), 11);
  ASSERT_EQ(sg.density.cols(), 501);
  const double df = 0.1;
  for (Eigen::Index s = 0; s < sg.density.rows(); ++s) {
    Eigen::Index k = 0;
    sg.density.row(s).maxCoeff(&k);
    EXPECT_EQ(k, 20) << "segment " << s;
    EXPECT_NEAR(sg.frequency[k], f0, 1e-12);
    EXPECT_NEAR(sg.density(s, 20), A * A / (3 * df), 1e-9 * A * A / (3 * df)) << s;
    EXPECT_NEAR(sg.density(s, 19), A * A / (12 * df), 1e-9 * A * A / (3 * df)) << s;
    EXPECT_NEAR(sg.density(s, 21), A * A / (12 * df), 1e-9 * A * A / (3 * df)) << s;
    EXPECT_NEAR(sg.start_s[s], 5.0 * s, 1e-12);
  }
  // a tone that starts at t = 30 s shows only in the segments that hold it
  Eigen::MatrixXd y = Eigen::MatrixXd::Zero(N, 3);
  for (int i = 3000; i < N; ++i) y(i, 0) = A * std::sin(2 * kPi * f0 * i / fs);
  const Spectrogram sy = welch_spectrogram(y, fs, w);
  for (Eigen::Index s = 0; s < sy.density.rows(); ++s) {
    if (sy.start_s[s] + 10.0 <= 30.0) {
      EXPECT_EQ(sy.density(s, 20), 0.0) << s;
    }
    if (sy.start_s[s] >= 30.0) {
      EXPECT_NEAR(sy.density(s, 20), A * A / (3 * df), 1e-9 * A * A / (3 * df)) << s;
    }
  }
}

TEST(Spectrogram, WrittenToTheFileInGSquaredPerHzAndCompactInTheJson) {
  const std::string f = tmp("spectrogram.h5");
  const double A = 20.0;  // ug at 1 Hz on x, from t = 0
  write_run(
      f, 50.0, 200.0, [&](double t) { return Eigen::Vector3d(A * std::sin(2 * kPi * t), 0, 0); },
      [](double) { return Eigen::Vector3d(0, 0, 0); });
  AnalysisOptions o;
  o.from_s = 50.0;
  const FileReport r = analyze_file(f, {"/rack/specific_force_cm"}, o, true);
  const std::string g = "/analysis/rack_specific_force_cm";
  const Eigen::MatrixXd sg = h5_read_matrix(f, g + "/spectrogram_g2_per_hz");
  const Eigen::MatrixXd tc = h5_read_matrix(f, g + "/spectrogram_time_s");
  ASSERT_EQ(sg.rows(), 2);  // 7501 samples, 5000-sample segments every 2500
  EXPECT_NEAR(tc(0, 0), 50.0 + 50.0, 1e-9);  // centre of 50..150 s
  EXPECT_NEAR(tc(1, 0), 100.0 + 50.0, 1e-9);
  const double df = 0.01, a_g = A * kMicroG / kG0;
  for (int s = 0; s < 2; ++s) EXPECT_NEAR(sg(s, 100), a_g * a_g / (3 * df), 1e-9 * a_g * a_g / (3 * df));
  EXPECT_EQ(h5_read_string_attribute(f, g + "/spectrogram_g2_per_hz", "units"), "g^2/Hz");
  EXPECT_EQ(h5_read_string_attribute(f, g + "/spectrogram_time_s", "units"), "s");
  const YAML::Node j = YAML::Load(report_json(r));
  const YAML::Node js = j["signals"][0]["spectrogram"];
  ASSERT_EQ(js["time_s"].size(), 2u);
  for (int s = 0; s < 2; ++s) {
    EXPECT_NEAR(js["peak_frequency_hz"][s].as<double>(), 1.0, 1e-12);
    EXPECT_NEAR(js["rms_ug"][s].as<double>(), A / std::sqrt(2.0), 1e-6);
  }
  const YAML::Node jc = j["signals"][0]["cumulative_rms_ug"];
  EXPECT_NEAR(jc["total_ug"].as<double>(), A / std::sqrt(2.0), 1e-6);
  EXPECT_EQ(jc["frequency_hz"].size(), j["signals"][0]["band_center_hz"].size());
}
