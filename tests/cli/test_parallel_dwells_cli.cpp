// `arisim rme --jobs N` and `arisim freqresp --method sine --jobs N` as a user
// runs them: the printed JSON, the JSON file and the HDF5 datasets of --jobs 2
// are those of --jobs 1 bit for bit; Ctrl-C stops every running dwell.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "arisim/io/recorder.hpp"
#include "common/cli_run.hpp"

namespace fs = std::filesystem;

using arisim::test::CommandOptions;
using arisim::test::CommandResult;
using arisim::test::run_arisim;

namespace {
const std::string kSrc = ARISIM_SOURCE_DIR;

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size())) == 0;
}
}  // namespace

TEST(ParallelDwellsCli, FreqrespSineJobsTwoIsJobsOneBitForBit) {
  const fs::path dir = fs::temp_directory_path() / ("arisim_jobs_fr_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = "freqresp " + kSrc + "/scenarios/baseline_aris.yaml --method sine --input station.accel.x "
                           "--output rack.accel.x --fmin 0.05 --fmax 2 --points 4 --periods 3";
  std::string json[2];
  for (int j : {1, 2}) {
    const CommandResult r = run_arisim(base + " --jobs " + std::to_string(j) + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    json[j - 1] = r.out;
    const std::string h5 = (dir / ("j" + std::to_string(j) + ".h5")).string();
    const CommandResult w = run_arisim(base + " --jobs " + std::to_string(j) + " -o " + h5);
    ASSERT_EQ(w.status, 0) << w.err;
  }
  EXPECT_EQ(json[0], json[1]);
  EXPECT_NE(json[0].find("\"magnitude\""), std::string::npos);
  for (const char* ds : {"/frequency_hz", "/magnitude", "/magnitude_db", "/phase_deg"}) {
    const Eigen::MatrixXd a = arisim::h5_read_matrix((dir / "j1.h5").string(), ds);
    const Eigen::MatrixXd b = arisim::h5_read_matrix((dir / "j2.h5").string(), ds);
    EXPECT_EQ(a.size(), 4);
    EXPECT_TRUE(same_bits(a, b)) << ds;
  }
  fs::remove_all(dir);
}

TEST(ParallelDwellsCli, RmeJobsTwoIsJobsOneBitForBit) {
  const fs::path dir = fs::temp_directory_path() / ("arisim_jobs_rme_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string base = "rme " + kSrc + "/tests/analysis/rme_fixture.yaml --bands 17 --axes xz "
                           "--settle '10 s' --fit '20 s' --small-motion-factor 2 --transition '1 mm' --json";
  std::string out[2], file[2];
  for (int j : {1, 2}) {
    const std::string f = (dir / ("j" + std::to_string(j) + ".json")).string();
    const CommandResult r = run_arisim(base + " --jobs " + std::to_string(j) + " -o " + f);
    ASSERT_EQ(r.status, 0) << r.err;
    out[j - 1] = r.out;
    file[j - 1] = slurp(f);
    // one progress line per dwell: 2 axes x 2 umbilical cases x the grid points of band 17
    int lines = 0;
    for (size_t p = r.err.find("sine dwell axis"); p != std::string::npos; p = r.err.find("sine dwell axis", p + 1))
      ++lines;
    EXPECT_GT(lines, 4) << r.err;
    EXPECT_EQ(lines % 4, 0) << r.err;
  }
  EXPECT_EQ(out[0], out[1]);
  EXPECT_EQ(file[0], file[1]);
  EXPECT_NE(out[0].find("amplitude_full_db"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ParallelDwellsCli, JobsMustBePositiveAndHelpSaysTheDefault) {
  const CommandResult z = run_arisim("rme " + kSrc + "/scenarios/baseline_aris.yaml --no-full --jobs 0");
  EXPECT_EQ(z.status, 2) << z.output();
  EXPECT_NE(z.output().find("--jobs"), std::string::npos) << z.output();
  for (const char* cmd : {"rme", "freqresp"}) {
    const CommandResult h = run_arisim(std::string(cmd) + " --help");
    EXPECT_EQ(h.status, 0);
    EXPECT_NE(h.out.find("--jobs"), std::string::npos) << cmd;
    EXPECT_NE(h.out.find("the machine's cores"), std::string::npos) << cmd;
  }
}

// Ctrl-C during `rme --jobs 2` (every band, both axes: minutes of dwells): the
// command stops within seconds with the serial path's "interrupted" error and
// status 2; the dwells finished before it are on stderr.
TEST(ParallelDwellsCli, CtrlCStopsEveryDwell) {
  CommandOptions o;
  o.signal = SIGINT;
  o.send_signal_when = [](double t) { return t > 4.0; };
  o.timeout_s = 120.0;
  const auto t0 = std::chrono::steady_clock::now();
  const CommandResult r =
      run_arisim("rme " + kSrc + "/tests/analysis/rme_fixture.yaml --axes xy --jobs 2 --json", o);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("interrupted"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("\"bands\""), std::string::npos) << "a result was printed after an interrupt";
  EXPECT_LT(wall, 40.0);
}
