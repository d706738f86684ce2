// `arisim terms` in plain words: the verdict rule, the quasi-steady verdict
// against the 1 ug requirement, per-axis values beside the norms, the window
// in the header, the thesis estimate in the table, and the progress line that
// appears only on a terminal.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>

#include "arisim/analysis/term_study.hpp"
#include "arisim/json/json.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/scenario/scenario.hpp"
#include "common/cli_run.hpp"

using namespace arisim;
using namespace arisim::analysis;

namespace {
constexpr double kPi = 3.14159265358979323846;

TermRow row(double worst_ratio, double worst_hz, double qs_ug, double vib_peak_ug, double thesis_ug) {
  TermRow r;
  r.worst_band_ratio = worst_ratio;
  r.worst_band_hz = worst_hz;
  r.quasi_steady_ug = qs_ug;
  r.vibratory_peak_ug = vib_peak_ug;
  r.thesis_estimate_ug = thesis_ug;
  return r;
}

std::string repo(const std::string& rel) { return std::string(ARISIM_SOURCE_DIR) + "/" + rel; }
}  // namespace

TEST(TermVerdict, PlainWordsFollowTheStatedRule) {
  EXPECT_EQ(vibratory_verdict(row(0.0099, 0.1, 0, 1e-6, -1)), "negligible");
  EXPECT_EQ(vibratory_verdict(row(0.05, 0.1, 0, 1e-3, -1)), "not negligible (5% of the requirement at 0.1 Hz)");
  // the thesis gives 1e-3 ug; the vibratory peak is 25 times it
  EXPECT_EQ(vibratory_verdict(row(1e-4, 0.0631, 0, 0.025, 1e-3)), "negligible but above the thesis estimate x25");
  EXPECT_EQ(vibratory_verdict(row(0.2, 10, 0, 0.5, 4e-3)),
            "not negligible (20% of the requirement at 10 Hz), and above the thesis estimate x125");
  // within 10x of the thesis's number: nothing added
  EXPECT_EQ(vibratory_verdict(row(1e-4, 0.1, 0, 9e-3, 1e-3)), "negligible");
  // quasi-steady: tidal gravity's 0.87 ug is 87% of the 1 ug requirement
  TermRow t = row(1e-6, 0.1, 0.87, 1e-6, -1);
  EXPECT_EQ(quasi_steady_verdict(t), "not negligible (87% of the 1 ug quasi-steady requirement)");
  t.quasi_steady_ug = 0.0099;
  EXPECT_EQ(quasi_steady_verdict(t), "negligible");
  // the rule names both thresholds
  const std::string rule = term_study_rule();
  EXPECT_NE(rule.find("1%"), std::string::npos) << rule;
  EXPECT_NE(rule.find("1 ug quasi-steady requirement"), std::string::npos) << rule;
  EXPECT_NE(rule.find("10 times"), std::string::npos) << rule;
}

TEST(TermVerdict, CompareGivesPerAxisValuesBesideTheNorms) {
  // reference zero; the case differs by a constant (0.3, -0.4, 0) ug and a 1 ug
  // cosine at 1 Hz on z (a sample on each crest): quasi-steady 0.5 ug (50% of 1 ug), vibratory RMS on z 1/sqrt2,
  // worst band 1 Hz at (1/sqrt2)/18 = 3.93% of the ISS limit
  const double fs = 50.0;
  const int n = 5000;  // 100 s
  Eigen::MatrixXd ref = Eigen::MatrixXd::Zero(n, 3), other(n, 3);
  for (int i = 0; i < n; ++i) other.row(i) << 0.3, -0.4, std::cos(2 * kPi * i / fs);
  other *= kMicroG;
  const TermRow r = compare_term_case("coriolis", "/rack/specific_force_cm", ref, other, fs, 0, "iss");
  EXPECT_NEAR(r.quasi_steady_ug, 0.5, 1e-9);
  EXPECT_NEAR(r.quasi_steady_axes_ug[0], 0.3, 1e-9);
  EXPECT_NEAR(r.quasi_steady_axes_ug[1], -0.4, 1e-9);
  EXPECT_NEAR(r.quasi_steady_axes_ug[2], 0.0, 1e-9);
  EXPECT_NEAR(r.vibratory_rms_axes_ug[2], 1.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(r.vibratory_rms_axes_ug[0], 0.0, 1e-9);
  EXPECT_NEAR(r.vibratory_peak_axes_ug[2], 1.0, 1e-6);
  EXPECT_NEAR(r.peak_axes_ug[0], 0.3, 1e-9);
  EXPECT_NEAR(r.peak_axes_ug[1], 0.4, 1e-9);
  EXPECT_NEAR(r.rms_axes_ug[1], 0.4, 1e-9);
  EXPECT_NEAR(r.vibratory_rms_ug, r.vibratory_rms_axes_ug.norm(), 1e-12);
  EXPECT_NEAR(r.quasi_steady_ratio, 0.5, 1e-9);
  EXPECT_NEAR(r.worst_band_hz, 1.0, 1e-12);
  EXPECT_NEAR(r.worst_band_ratio, 1.0 / std::sqrt(2.0) / 18.0, 1e-9);
  EXPECT_EQ(r.verdict, "not negligible (3.93% of the requirement at 1 Hz)");
  EXPECT_EQ(r.quasi_steady_verdict, "not negligible (50% of the 1 ug quasi-steady requirement)");
  EXPECT_LT(r.thesis_ratio, 0);  // the thesis gives no number for Coriolis

  // the JSON: the new fields beside the old ones, and the table's header, columns and rule
  TermStudy st;
  st.discard = 20.0;
  st.to_s = 100.0;
  st.requirement = "iss";
  st.rows = {r};
  TermRow tang = compare_term_case("tangential", "/rack/specific_force_cm", ref, other, fs, 0, "iss");
  st.rows.push_back(tang);
  const json::Json j = json::Json::parse(term_study_json(st));
  EXPECT_EQ(j["discard_s"], 20.0);
  EXPECT_EQ(j["window"]["from_s"], 20.0);
  EXPECT_EQ(j["window"]["to_s"], 100.0);
  EXPECT_EQ(j["rule"], term_study_rule());
  EXPECT_EQ(j["quasi_steady_limit_ug"], 1.0);
  const json::Json& t0 = j["terms"][0];
  for (const char* k : {"name", "signal", "peak_ug", "rms_ug", "quasi_steady_ug", "vibratory_peak_ug",
                        "vibratory_rms_ug", "worst_band_hz", "worst_band_ratio", "thesis_estimate", "verdict",
                        "band_center_hz", "band_ratio"})
    EXPECT_TRUE(t0.contains(k)) << k;
  EXPECT_EQ(t0["quasi_steady_axes_ug"].size(), 3u);
  EXPECT_NEAR(t0["quasi_steady_axes_ug"][1].get<double>(), -0.4, 1e-9);
  EXPECT_NEAR(t0["vibratory_rms_axes_ug"][2].get<double>(), 1.0 / std::sqrt(2.0), 1e-9);
  EXPECT_EQ(t0["quasi_steady_verdict"], r.quasi_steady_verdict);
  EXPECT_TRUE(t0["thesis_estimate_ug"].is_null());
  EXPECT_NEAR(j["terms"][1]["thesis_estimate_ug"].get<double>(), 1e-3, 1e-15);  // tangential: 1e-3 ug
  EXPECT_NEAR(j["terms"][1]["thesis_ratio"].get<double>(), 1000.0, 1e-3);    // peak 1 ug over 1e-3 ug
  EXPECT_EQ(j["terms"][1]["verdict"], "not negligible (3.93% of the requirement at 1 Hz), and above the thesis estimate x1000");
  const std::string table = term_study_table(st);
  EXPECT_NE(table.find("window: t = 20 s to 100 s (--discard 20 s"), std::string::npos) << table;
  EXPECT_NE(table.find("thesis_ug"), std::string::npos);
  EXPECT_NE(table.find("    0.001"), std::string::npos) << table;  // tangential's number in its row
  EXPECT_NE(table.find(term_study_rule()), std::string::npos);
  EXPECT_NE(table.find("quasi-steady verdict"), std::string::npos);
  EXPECT_NE(table.find("  tangential: 7.1(b)"), std::string::npos) << table;
}

// The command on a short run of the shipped passive scenario: a progress line
// only on a terminal, the window in the header, tidal gravity's quasi-steady
// verdict against 1 ug.
TEST(TermsCli, ProgressOnlyOnATerminalAndTheWindowInTheHeader) {
  if (!std::filesystem::exists(test::arisim_binary())) GTEST_SKIP() << "arisim not built";
  const std::string sc = repo("scenarios/baseline_passive.yaml");
  const auto r = test::run_arisim_argv({"terms", sc, "--duration", "4", "--discard", "1", "--jobs", "2"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("runs done"), std::string::npos) << r.err;  // stderr is a pipe here
  EXPECT_NE(r.out.find("window: t = 1 s to 4 s (--discard 1 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("verdicts: vibratory"), std::string::npos);
  const auto js = test::run_arisim_argv({"terms", sc, "--duration", "4", "--discard", "1", "--jobs", "2", "--json"});
  ASSERT_EQ(js.status, 0) << js.err;
  const YAML::Node j = YAML::Load(js.out);
  bool tidal = false;
  for (const auto& t : j["terms"]) {
    const double q = t["quasi_steady_ug"].as<double>();
    const YAML::Node ax = t["quasi_steady_axes_ug"];
    ASSERT_EQ(ax.size(), 3u);
    EXPECT_NEAR(std::hypot(ax[0].as<double>(), ax[1].as<double>(), ax[2].as<double>()), q, 1e-9 * q + 1e-15);
    if (t["name"].as<std::string>() == "tidal_gravity" && t["signal"].as<std::string>() == "/rack/specific_force_cm") {
      tidal = true;
      // the tidal acceleration of the rack's offset from the station CM: ~0.5 ug
      EXPECT_GT(q, 0.1);
      EXPECT_LT(q, 1.0);
      EXPECT_EQ(t["quasi_steady_verdict"].as<std::string>().rfind("not negligible (", 0), 0u);
    }
  }
  EXPECT_TRUE(tidal);
  // on a pseudo-terminal (script(1)), the progress line goes to stderr
  if (!std::filesystem::exists("/usr/bin/script")) GTEST_SKIP() << "no script(1) for a pseudo-terminal";
  const std::string cmd = test::arisim_binary() + " terms " + sc + " --duration 2 --jobs 2 >/dev/null";
  const test::CommandResult tty = test::run_shell("/usr/bin/script -qec '" + cmd + "' /dev/null");
  EXPECT_EQ(tty.status, 0) << tty.output();
  EXPECT_NE(tty.out.find("9/9 runs done"), std::string::npos) << tty.output();
}
