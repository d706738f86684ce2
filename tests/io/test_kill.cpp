// SIGKILL at random moments, in the suite (the longer count is
// scripts/kill_test.sh): runs of baseline_passive over an existing complete
// target, with small (16) and default output chunks, with and without
// checkpoints, each killed after a random wall time.  After each kill:
//  * the target is the old file byte for byte, or (the run ended first) a
//    complete run equal to the uninterrupted one;
//  * `arisim repair` makes a copy of the working file consistent: every
//    dataset the same number of rows, all finite;
//  * with a checkpoint, `arisim run --resume` either exits 0 with every
//    dataset bit-identical to the uninterrupted run, or exits 2 with the
//    working file byte for byte unchanged.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "common/cli_run.hpp"

namespace fs = std::filesystem;
using arisim::test::CommandOptions;
using arisim::test::CommandResult;
using arisim::test::run_arisim_argv;

namespace {

const std::string kPassive = std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_passive.yaml";
const fs::path kDir = fs::path(ARISIM_BINARY_DIR) / "kill-test-tmp";

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void remove_run(const std::string& out) {
  for (const char* ext : {"", ".partial", ".ckpt", ".ckpt.tmp", ".lock", ".partial.repair", ".partial.tmp"}) fs::remove(out + ext);
}

// Every dataset of a file (recursive), by path.
std::map<std::string, Eigen::MatrixXd> datasets(const std::string& file, const std::string& group = "/") {
  std::map<std::string, Eigen::MatrixXd> out;
  for (const auto& n : arisim::h5_list_group(file, group)) {
    const std::string p = (group == "/" ? "" : group) + "/" + n;
    try {
      (void)arisim::h5_list_group(file, p);
      out.merge(datasets(file, p));
    } catch (const arisim::InputError&) {
      out[p] = arisim::h5_read_matrix(file, p);
    }
  }
  return out;
}

bool bit_identical(const std::map<std::string, Eigen::MatrixXd>& a, const std::map<std::string, Eigen::MatrixXd>& b) {
  if (a.size() != b.size()) return false;
  for (const auto& [k, x] : a) {
    const auto it = b.find(k);
    if (it == b.end() || it->second.rows() != x.rows() || it->second.cols() != x.cols()) return false;
    if (x.size() > 0 && std::memcmp(x.data(), it->second.data(), sizeof(double) * static_cast<size_t>(x.size())) != 0)
      return false;
  }
  return true;
}

// rows shared by every dataset (all finite; 0 without any), or -1
long consistent_rows(const std::map<std::string, Eigen::MatrixXd>& d) {
  if (d.empty()) return 0;  // killed right after creation: no series yet
  long rows = -1;
  for (const auto& [k, x] : d) {
    if (!x.allFinite()) return -1;
    if (rows >= 0 && x.rows() != rows) return -1;
    rows = x.rows();
  }
  return rows;
}

std::vector<std::string> run_args(const std::string& out, int chunk, bool ckpt) {
  std::vector<std::string> a = {"run", kPassive, "--duration", "60", "--no-progress", "--set",
                                "output.chunk=" + std::to_string(chunk), "-o", out};
  if (ckpt) a.insert(a.end(), {"--checkpoint-interval", "2"});
  return a;
}

}  // namespace

TEST(KillTest, SigkillAtRandomMomentsLosesNothingAndCorruptsNothing) {
  fs::create_directories(kDir);
  struct Config {
    int chunk;
    bool ckpt;
    std::map<std::string, Eigen::MatrixXd> ref;
    double wall = 0;
  };
  std::vector<Config> configs = {{16, false, {}}, {16, true, {}}, {1024, false, {}}, {1024, true, {}}};
  for (auto& c : configs) {
    const std::string ref = (kDir / ("ref_" + std::to_string(c.chunk) + (c.ckpt ? "_ck" : "") + ".h5")).string();
    remove_run(ref);
    const auto t0 = std::chrono::steady_clock::now();
    const CommandResult r = run_arisim_argv(run_args(ref, c.chunk, c.ckpt));
    c.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_EQ(r.status, 0) << r.output();
    c.ref = datasets(ref);
    ASSERT_GT(consistent_rows(c.ref), 1000);
    remove_run(ref);
  }
  const std::string old = (kDir / "old.h5").string();
  remove_run(old);
  ASSERT_EQ(run_arisim_argv({"run", kPassive, "--duration", "1", "--no-progress", "-o", old}).status, 0);
  const std::string old_bytes = bytes_of(old);

  std::mt19937 rng(20261218);  // fixed: the same moments on every run of the suite
  int old_target = 0, new_target = 0, working = 0, resumed = 0, refused = 0;
  const int kills = 12;
  for (int i = 0; i < kills; ++i) {
    const Config& c = configs[static_cast<size_t>(i) % configs.size()];
    // a moment between the start and 1.1 x the uninterrupted wall time
    const double delay = std::uniform_real_distribution<double>(0.02, 1.1 * c.wall)(rng);
    const std::string out = (kDir / "out.h5").string();
    remove_run(out);
    fs::copy_file(old, out);
    CommandOptions opt;
    opt.signal = SIGKILL;
    opt.send_signal_when = [delay](double t) { return t >= delay; };
    const CommandResult k = run_arisim_argv(run_args(out, c.chunk, c.ckpt), opt);
    SCOPED_TRACE("kill " + std::to_string(i) + ": chunk " + std::to_string(c.chunk) + (c.ckpt ? ", checkpoints" : "") +
                 ", after " + std::to_string(delay) + " s; exit " + std::to_string(k.status) + ", signal " +
                 std::to_string(k.signal));
    // the target: old, or complete and equal to the uninterrupted run
    if (bytes_of(out) == old_bytes) {
      ++old_target;
    } else {
      // a changed target is a complete new run (a kill after the rename, while the
      // process exits, leaves exactly that: exit by SIGKILL, target complete)
      EXPECT_EQ(arisim::h5_read_number_attribute(out, "/", "complete").value_or(-1), 1.0)
          << "the target changed although the run did not complete";
      EXPECT_TRUE(bit_identical(datasets(out), c.ref));
      ++new_target;
    }
    const std::string work = arisim::working_path(out);
    if (!fs::exists(work)) continue;
    ++working;
    // repair a copy: consistent rows
    const std::string copy = (kDir / "copy.h5").string();
    remove_run(copy);
    fs::copy_file(work, arisim::working_path(copy));
    const CommandResult rep = run_arisim_argv({"repair", copy});
    EXPECT_EQ(rep.status, 0) << rep.output();
    EXPECT_GE(consistent_rows(datasets(arisim::working_path(copy))), 0) << "repaired file has unequal or NaN rows";
    EXPECT_EQ(arisim::h5_read_number_attribute(arisim::working_path(copy), "/", "complete").value_or(-1), 0.0);
    remove_run(copy);
    if (!fs::exists(out + ".ckpt")) continue;
    // resume: bit-identical, or refused with nothing changed
    const std::string before = bytes_of(work), ckpt_before = bytes_of(out + ".ckpt");
    const CommandResult res = run_arisim_argv({"run", "--resume", out, "--no-progress"});
    if (res.status == 0) {
      EXPECT_EQ(arisim::h5_read_number_attribute(out, "/", "complete").value_or(-1), 1.0);
      EXPECT_TRUE(bit_identical(datasets(out), c.ref)) << "the resumed run differs from the uninterrupted one";
      ++resumed;
    } else {
      EXPECT_EQ(res.status, 2) << res.output();
      EXPECT_EQ(bytes_of(work), before) << "a refused resume changed the working file";
      EXPECT_EQ(bytes_of(out + ".ckpt"), ckpt_before) << "a refused resume changed the checkpoint";
      EXPECT_EQ(bytes_of(out), old_bytes);
      ++refused;
    }
  }
  std::printf("kills %d: target old %d, complete new %d; working files %d (all repaired consistent); "
              "resumed bit-identical %d, refused unchanged %d\n",
              kills, old_target, new_target, working, resumed, refused);
  EXPECT_EQ(old_target + new_target, kills);
  EXPECT_GT(working, 0);  // the kills did land mid-run
  remove_run((kDir / "out.h5").string());
  remove_run(old);
}
