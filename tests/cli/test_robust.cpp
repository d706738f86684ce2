// Robustness through the binary: a full disk in the middle of a run,
// checkpoint and resume to the same bytes as an uninterrupted run, and
// `arisim terms` giving the same result whatever --jobs.
#include <gtest/gtest.h>

#include <cstdio>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "arisim/error.hpp"
#include "arisim/io/checkpoint.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "common/cli_run.hpp"

namespace fs = std::filesystem;

using arisim::test::CommandResult;

namespace {
const std::string kSrc = ARISIM_SOURCE_DIR;

std::string tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("arisim_robust_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return (d / name).string();
}

// build/arisim with `args`, one word each; before exec, `in_child` runs in the
// child (e.g. setrlimit).
CommandResult run_binary(const std::vector<std::string>& args, const std::function<void()>& in_child = {}) {
  arisim::test::CommandOptions opt;
  opt.in_child = in_child;
  return arisim::test::run_arisim_argv(args, opt);
}

// Every dataset of an HDF5 file, by path (groups walked recursively).
std::vector<std::string> datasets(const std::string& file, const std::string& group = "/") {
  std::vector<std::string> out;
  for (const auto& name : arisim::h5_list_group(file, group)) {
    const std::string p = (group == "/" ? "" : group) + "/" + name;
    try {
      for (const auto& d : datasets(file, p)) out.push_back(d);
    } catch (const arisim::InputError&) {  // not a group: a dataset
      out.push_back(p);
    }
  }
  return out;
}

// Bit-for-bit equality of two matrices (NaN == NaN when the bits agree).
bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}
}  // namespace

// ------------------------------------------------------------------ disk full

// The output file may not grow past 256 KiB (RLIMIT_FSIZE in the child; SIGXFSZ
// ignored, so the write fails with EFBIG as on a full disk).  The run stops
// with status 2 and a message naming the file; the file stays readable (no
// "truncated file"), flagged incomplete with the reason, and every series
// holds the same samples, up to the last chunk all of them wrote, in order.
TEST(Robust, FullDiskMidRunStopsCleanlyAndKeepsTheSamples) {
  const std::string out = tmp("full.h5");
  const rlim_t limit = 256 * 1024;
  const CommandResult r = run_binary({"run", kSrc + "/scenarios/baseline_passive.yaml", "--duration", "1e5", "--no-progress",
                               "--set", "output.chunk=256", "-o", out},
                              [&] {
                                std::signal(SIGXFSZ, SIG_IGN);
                                const rlimit rl{limit, limit};
                                ::setrlimit(RLIMIT_FSIZE, &rl);
                              });
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find(out), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("File too large"), std::string::npos) << r.output();  // EFBIG, named
  EXPECT_FALSE(fs::exists(out));  // never an incomplete output: the samples are in its working file
  const std::string work = arisim::working_path(out);
  ASSERT_TRUE(fs::exists(work));
  EXPECT_LE(fs::file_size(work), limit);
  EXPECT_EQ(arisim::h5_read_number_attribute(work, "/", "complete").value_or(-1), 0.0);
  const Eigen::MatrixXd t = arisim::h5_read_matrix(work, "/time");
  // the samples, t = k / rate, every row written (space is reserved before
  // each write, so no torn tail of fill values)
  const long valid = t.rows();
  for (long i = 0; i < valid; ++i) ASSERT_EQ(t(i, 0), static_cast<double>(i) * (1.0 / 100.0)) << i;
  EXPECT_NE(arisim::h5_read_string_attribute(work, "/", "status").find("File too large"), std::string::npos);
  EXPECT_GE(valid, 256);  // at least one chunk made it
  // every series is cut to the same rows, all of them numbers
  for (const auto& d : datasets(work)) {
    const Eigen::MatrixXd x = arisim::h5_read_matrix(work, d);
    EXPECT_EQ(x.rows(), valid) << d;
    EXPECT_TRUE(x.allFinite()) << d;
  }
}

// ------------------------------------------------------------------ resume

namespace {
// One run of baseline_aris (controller states in Y) for each integrator family.
struct ResumeCase {
  const char* method;
};
class ResumeTest : public ::testing::TestWithParam<ResumeCase> {};
}  // namespace

// A run with checkpoints every 2 s, stopped after 70 samples (t = 3.45 s) as a
// signal would stop it, then `arisim run --resume`, gives the same datasets bit
// for bit as the same run never interrupted.
TEST_P(ResumeTest, ResumedRunIsBitIdenticalToAnUninterruptedOne) {
  const std::string method = GetParam().method;
  const std::string scen = kSrc + "/scenarios/baseline_aris.yaml";
  // (a force limit the start-up transient reaches: the saturated-sample count
  // must carry over the resume too)
  const std::vector<std::string> sets = {"duration=6 s", "output.rate=20 Hz", "output.checkpoint_interval=2 s",
                                         "integrator.method=" + method, "aris.force_limit=8e-4 N"};
  const std::string whole = tmp("whole_" + method + ".h5"), part = tmp("part_" + method + ".h5");
  std::vector<std::string> args = {"run", scen, "--no-progress", "-o", whole};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const CommandResult w = run_binary(args);
  ASSERT_EQ(w.status, 0) << w.output();
  EXPECT_FALSE(fs::exists(arisim::checkpoint_path(whole)));  // a complete run leaves no checkpoint

  // interrupted run (in process, so that the stop lands at a known sample)
  const arisim::Scenario sc = arisim::load_scenario(scen, sets);
  arisim::RunOptions opt;
  opt.output_path = part;
  opt.stop_after_samples = 70;
  EXPECT_THROW(arisim::run_to_file(sc, opt), arisim::RunError);
  const std::string work = arisim::working_path(part);  // the stopped run; `part` itself is not written
  EXPECT_FALSE(fs::exists(part));
  EXPECT_EQ(arisim::h5_read_number_attribute(work, "/", "complete").value_or(-1), 0.0);
  EXPECT_EQ(arisim::h5_read_matrix(work, "/time").rows(), 70);
  const arisim::Checkpoint ck = arisim::read_checkpoint(arisim::checkpoint_path(part));
  EXPECT_EQ(ck.time, 2.0);
  EXPECT_EQ(ck.samples, 41);  // t = 0, 0.05, ..., 2.0
  EXPECT_EQ(ck.next_sample, 41);
  std::printf("%s: saturated samples before the checkpoint %ld\n", method.c_str(), ck.aris_saturated);
  EXPECT_GT(ck.aris_saturated, 0);

  // another scenario is refused, and the file is left as it was
  const CommandResult bad = run_binary({"run", kSrc + "/scenarios/baseline_passive.yaml", "--resume", part, "--no-progress"});
  EXPECT_EQ(bad.status, 2) << bad.output();
  EXPECT_NE(bad.output().find(part), std::string::npos) << bad.output();
  EXPECT_NE(bad.output().find("another scenario"), std::string::npos) << bad.output();
  EXPECT_EQ(arisim::h5_read_matrix(work, "/time").rows(), 70);

  const CommandResult res = run_binary({"run", "--resume", part, "--no-progress"});
  ASSERT_EQ(res.status, 0) << res.output();
  EXPECT_EQ(arisim::h5_read_number_attribute(part, "/", "complete").value_or(-1), 1.0);
  EXPECT_FALSE(fs::exists(arisim::checkpoint_path(part)));
  const auto names = datasets(whole);
  ASSERT_GE(names.size(), 10u);
  EXPECT_EQ(names, datasets(part));
  for (const auto& d : names) {
    const Eigen::MatrixXd a = arisim::h5_read_matrix(whole, d), b = arisim::h5_read_matrix(part, d);
    EXPECT_EQ(a.rows(), 121) << d;
    EXPECT_TRUE(same_bits(a, b)) << d << ": max |diff| " << (a - b).cwiseAbs().maxCoeff();
  }
  EXPECT_EQ(arisim::h5_read_string_attribute(whole, "/", "integrator_steps"),
            arisim::h5_read_string_attribute(part, "/", "integrator_steps"));
  const std::string sat = arisim::h5_read_string_attribute(whole, "/aris", "saturated_samples");
  std::printf("%s: saturated samples, whole run %s, resumed run %s\n", method.c_str(), sat.c_str(),
              arisim::h5_read_string_attribute(part, "/aris", "saturated_samples").c_str());
  EXPECT_EQ(sat, arisim::h5_read_string_attribute(part, "/aris", "saturated_samples"));
  // a complete file is not resumed
  const CommandResult again = run_binary({"run", "--resume", part, "--no-progress"});
  EXPECT_EQ(again.status, 2) << again.output();
  EXPECT_NE(again.output().find("complete"), std::string::npos) << again.output();
}

INSTANTIATE_TEST_SUITE_P(Methods, ResumeTest, ::testing::Values(ResumeCase{"dopri5"}, ResumeCase{"cvode_bdf"}, ResumeCase{"etdrk4"},
                                           ResumeCase{"encke"}),
                         [](const auto& info) { return std::string(info.param.method); });

// The same through the binary and a real signal: `arisim run` with
// checkpoints is stopped by SIGTERM once its first checkpoint exists, then
// resumed; the result matches the uninterrupted run bit for bit.
TEST(Robust, SigtermThenResumeMatchesTheUninterruptedRun) {
  const std::string scen = kSrc + "/scenarios/baseline_passive.yaml";
  const std::vector<std::string> common = {"--no-progress", "--duration", "60", "--checkpoint-interval", "5"};
  const std::string whole = tmp("sig_whole.h5"), part = tmp("sig_part.h5");
  std::vector<std::string> a = {"run", scen, "-o", whole};
  a.insert(a.end(), common.begin(), common.end());
  ASSERT_EQ(run_binary(a).status, 0);

  std::vector<std::string> b = {"run", scen, "-o", part};
  b.insert(b.end(), common.begin(), common.end());
  fs::remove(arisim::checkpoint_path(part));
  arisim::test::CommandOptions opt;
  opt.signal = SIGTERM;
  opt.send_signal_when = [&](double) { return fs::exists(arisim::checkpoint_path(part)); };
  const CommandResult stopped = arisim::test::run_arisim_argv(b, opt);
  if (stopped.status == 0) GTEST_SKIP() << "the run finished before the signal (machine too fast)";
  EXPECT_EQ(stopped.status, 2) << stopped.output();
  const std::string work = arisim::working_path(part);
  EXPECT_EQ(arisim::h5_read_number_attribute(work, "/", "complete").value_or(-1), 0.0);
  EXPECT_NE(arisim::h5_read_string_attribute(work, "/", "status").find("signal"), std::string::npos);

  const CommandResult res = run_binary({"run", scen, "--resume", part, "--no-progress", "--duration", "60",
                                 "--checkpoint-interval", "5"});  // the same scenario named again: accepted
  ASSERT_EQ(res.status, 0) << res.output();
  for (const auto& d : datasets(whole))
    EXPECT_TRUE(same_bits(arisim::h5_read_matrix(whole, d), arisim::h5_read_matrix(part, d))) << d;
}

// The checkpoints must be part of every run with the interval, or the resumed
// run would not match: a run with checkpoints at 2 s differs from one without
// only by the integrator restarts (same samples to well within the tolerance).
TEST(Robust, CheckpointsOnlyRestartTheIntegrator) {
  const std::string scen = kSrc + "/scenarios/baseline_aris.yaml";
  const std::string a = tmp("plain.h5"), b = tmp("ckpt.h5");
  const CommandResult ra = run_binary({"run", scen, "--no-progress", "--duration", "6", "--set", "output.rate=20 Hz", "-o", a});
  const CommandResult rb = run_binary({"run", scen, "--no-progress", "--duration", "6", "--set", "output.rate=20 Hz",
                                "--checkpoint-interval", "2", "-o", b});
  ASSERT_EQ(ra.status, 0) << ra.output();
  ASSERT_EQ(rb.status, 0) << rb.output();
  const Eigen::MatrixXd xa = arisim::h5_read_matrix(a, "/rack/position"), xb = arisim::h5_read_matrix(b, "/rack/position");
  ASSERT_EQ(xa.rows(), xb.rows());
  // rack excursions are ~1e-4..1e-3 m; the integrator's length scale is 1e-3 m x accuracy 1e-9
  EXPECT_LT((xa - xb).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NE(arisim::h5_read_string_attribute(b, "/", "scenario_json").find("\"checkpoint_interval\": 2"),
            std::string::npos);
}

// A checkpoint interval needs an integrator that can restart from a state.
TEST(Robust, CheckpointWithSimbodyIntegratorIsBadInput) {
  const CommandResult r = run_binary({"run", kSrc + "/scenarios/baseline_passive.yaml", "--no-progress", "--duration", "1",
                               "--set", "integrator.method=rkm", "--checkpoint-interval", "0.5", "-o", tmp("rkm.h5")});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("output.checkpoint_interval"), std::string::npos) << r.output();
}

// ------------------------------------------------------------------ terms --jobs

// The term study's runs are independent; whatever the number of threads, the
// table (stdout JSON and the HDF5 file) is the same to the bit.
TEST(Robust, TermsGivesIdenticalResultsForAnyJobs) {
  std::vector<std::string> js, tables;
  for (const char* jobs : {"1", "2"}) {
    const std::string h5 = tmp(std::string("terms_") + jobs + ".h5");
    fs::remove(h5);
    const CommandResult r = run_binary({"terms", kSrc + "/scenarios/baseline_passive.yaml", "--duration", "4", "--set",
                                 "output.rate=20 Hz", "--jobs", jobs, "--json", "-o", h5});
    ASSERT_EQ(r.status, 0) << r.err;
    js.push_back(r.out);
    tables.push_back(h5);
  }
  EXPECT_GT(js[0].size(), 100u);
  EXPECT_EQ(js[0], js[1]);
  const auto names = datasets(tables[0]);
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names, datasets(tables[1]));
  for (const auto& d : names)
    EXPECT_TRUE(same_bits(arisim::h5_read_matrix(tables[0], d), arisim::h5_read_matrix(tables[1], d))) << d;
}
