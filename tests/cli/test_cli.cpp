// The command line as a user meets it: exit statuses, messages that name the
// file, line, key and reason, output files that say whether they are complete,
// and identical files from identical runs.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "arisim/io/recorder.hpp"
#include "common/cli_run.hpp"

namespace fs = std::filesystem;
using arisim::test::CommandResult;
using arisim::test::run_arisim;

namespace {
const std::string kSrc = ARISIM_SOURCE_DIR;

std::string tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("arisim_cli_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return (d / name).string();
}
}  // namespace

TEST(Cli, VersionAndHelp) {
  EXPECT_EQ(run_arisim("--version").status, 0);
  const CommandResult h = run_arisim("run --help");
  EXPECT_EQ(h.status, 0);
  EXPECT_NE(h.output().find("--set"), std::string::npos);
  EXPECT_NE(h.output().find("--duration"), std::string::npos);
}

TEST(Cli, BadScenarioNamesFileLineKeyAndExits2) {
  const std::string f = tmp("bad.yaml");
  std::ofstream(f) << "orbit:\n  altitude: 400 km\nracks:\n  - name: rack\n    mas: 10 kg\n    inertia: {diagonal: [1, 1, 1], unit: kg*m^2}\n";
  const std::string out = tmp("bad.h5");
  const CommandResult r = run_arisim("run " + f + " -o " + out + " --no-progress");
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("bad.yaml:5"), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("mas"), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("mass"), std::string::npos) << r.output();  // the suggestion
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_arisim("validate " + f).status, 2);
}

TEST(Cli, UnwritableOutputExits2) {
  const CommandResult r = run_arisim("run " + kSrc + "/scenarios/baseline_passive.yaml -o /nonexistent_dir/x.h5 --duration 1 --no-progress");
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("/nonexistent_dir/x.h5"), std::string::npos) << r.output();
}

TEST(Cli, RunWritesCompleteFileWithUnitsAndIdenticalDatasetsTwice) {
  const std::string a = tmp("a.h5"), b = tmp("b.h5");
  const std::string cmd = "run " + kSrc + "/scenarios/baseline_passive.yaml --duration 5 --no-progress --set 'output.rate=20 Hz' -o ";
  ASSERT_EQ(run_arisim(cmd + a).status, 0);
  ASSERT_EQ(run_arisim(cmd + b).status, 0);
  EXPECT_EQ(arisim::h5_read_number_attribute(a, "/", "complete").value_or(-1), 1.0);
  EXPECT_EQ(arisim::h5_read_string_attribute(a, "/rack/specific_force_cm", "units"), "m/s^2");
  EXPECT_EQ(arisim::h5_read_string_attribute(a, "/rack/specific_force_cm", "frame"), "body:rack");
  EXPECT_FALSE(arisim::h5_read_string_attribute(a, "/", "scenario_json").empty());
  for (const char* ds : {"/time", "/rack/position", "/rack/attitude", "/rack/specific_force_cm",
                         "/rack/angular_acceleration", "/points/experiment/specific_force",
                         "/elements/umbilical/force_torque", "/station/position"}) {
    const Eigen::MatrixXd x = arisim::h5_read_matrix(a, ds), y = arisim::h5_read_matrix(b, ds);
    ASSERT_EQ(x.rows(), 101) << ds;
    EXPECT_TRUE(x == y) << ds;
  }
}

TEST(Cli, SetOverrideAndDefaultScenario) {
  const std::string a = tmp("c.h5");
  const CommandResult r = run_arisim("run --duration 2 --no-progress --set terms.coriolis=false -o " + a);
  EXPECT_EQ(r.status, 0) << r.output();
  EXPECT_NE(arisim::h5_read_string_attribute(a, "/", "scenario_json").find("\"coriolis\": false"), std::string::npos);
}

TEST(Cli, IntegratorFailureExits2AndLeavesAnIncompleteFile) {
  const std::string a = tmp("fail.h5");
  const CommandResult r = run_arisim("run " + kSrc + "/scenarios/baseline_passive.yaml --duration 5 --no-progress "
                       "--integrator dopri5 --set integrator.accuracy=1e-30 -o " + a);
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("integrator"), std::string::npos) << r.output();
  EXPECT_FALSE(fs::exists(a));  // the output is only ever a complete run; the rest is in its working file
  const std::string w = arisim::working_path(a);
  ASSERT_TRUE(fs::exists(w));
  EXPECT_EQ(arisim::h5_read_number_attribute(w, "/", "complete").value_or(-1), 0.0);
  EXPECT_NE(arisim::h5_read_string_attribute(w, "/", "status").find("incomplete"), std::string::npos);
  EXPECT_GE(arisim::h5_read_matrix(w, "/time").rows(), 1);  // the samples up to the failure are there
}

// Every broken scenario of the corpus, through the binary as a user runs it:
// validate and run both exit 2 with FILE...: KEY: REASON, and run leaves no
// file that claims to be complete.
TEST(Cli, BadInputCorpusThroughTheBinary) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kSrc + "/tests/bad_inputs")) {
    if (e.path().extension() != ".yaml") continue;
    ++n;
    const std::string f = e.path().string(), name = e.path().filename().string();
    const CommandResult v = run_arisim("validate " + f);
    EXPECT_EQ(v.status, 2) << name << ": " << v.output();
    // the message names the file at fault: the scenario, or the CSV data file it points to
    const bool names_file = v.output().find(name) != std::string::npos || v.output().find(".csv") != std::string::npos;
    EXPECT_TRUE(names_file) << name << ": " << v.output();
    const std::string out = tmp("bad_" + name + ".h5");
    const CommandResult r = run_arisim("run " + f + " --no-progress -o " + out);
    EXPECT_EQ(r.status, 2) << name << ": " << r.output();
    if (fs::exists(out)) EXPECT_NE(arisim::h5_read_number_attribute(out, "/", "complete").value_or(0), 1.0) << name;
  }
  EXPECT_GE(n, 40);
}

// SIGINT and SIGTERM stop a run cleanly: status 2, and the working file keeps
// every sample written so far, flagged incomplete.
TEST(Cli, SignalStopsTheRunAndKeepsTheSamples) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string out = tmp("sig_" + std::to_string(sig) + ".h5");
    arisim::test::CommandOptions opt;
    opt.signal = sig;
    opt.send_signal_when = [](double t) { return t > 1.5; };
    const CommandResult r =
        run_arisim("run " + kSrc + "/scenarios/free_drift.yaml --duration 1e6 --no-progress -o " + out, opt);
    EXPECT_EQ(r.status, 2) << sig << ": " << r.output();
    EXPECT_FALSE(fs::exists(out)) << sig;
    const std::string w = arisim::working_path(out);
    ASSERT_TRUE(fs::exists(w)) << sig;
    EXPECT_EQ(arisim::h5_read_number_attribute(w, "/", "complete").value_or(-1), 0.0) << sig;
    EXPECT_NE(arisim::h5_read_string_attribute(w, "/", "status").find("signal"), std::string::npos) << sig;
    EXPECT_GT(arisim::h5_read_matrix(w, "/time").rows(), 100) << sig;
  }
}
