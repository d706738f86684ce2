// Tests of the HDF5 recorder and the matrix/attribute helpers.
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"

#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using arisim::Recorder;
using arisim::RecorderInfo;

namespace {

// A file name unique to the running test (ctest may run tests in parallel).
std::string tmp_file(const std::string& tag = "") {
  fs::path dir = fs::path(ARISIM_BINARY_DIR) / "io-test-tmp";
  fs::create_directories(dir);
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name() + tag + ".h5";
  fs::path p = dir / name;
  fs::remove(p);
  fs::remove(p.string() + ".partial");
  return p.string();
}

RecorderInfo info() {
  RecorderInfo i;
  i.program_version = "0.1.0";
  i.git_commit = "abc123def456";
  i.scenario_yaml = "racks:\n  - name: ER-1\n    mass: 120 kg  # µg rack\n";
  i.scenario_json = "{\"racks\":[{\"name\":\"ER-1\",\"mass\":120}]}";
  i.model = "full";
  return i;
}

// Deterministic, non-trivial sample values (exact binary round trip expected).
double value(int series, long row, int col) {
  return std::sin(0.001 * static_cast<double>(row) + series) * 1e3 / (col + 1.0) + 1e-9 * static_cast<double>(row);
}

struct Layout {
  std::string path;
  int width;
  std::string units, frame;
};
const std::vector<Layout> kLayout = {
    {"/time", 1, "s", "-"},
    {"/rack/position", 3, "m", "ISS_body"},
    {"/rack/attitude/quaternion", 4, "1", "ISS_body->rack"},
};

// Writes kLayout with `nrows` rows each; flushes (if asked) then leaves the
// recorder to the caller.
std::vector<int> fill(Recorder& rec, long nrows, long first_row = 0) {
  std::vector<int> ids;
  for (const auto& l : kLayout) ids.push_back(rec.add_series(l.path, l.width, l.units, l.frame, "desc of " + l.path));
  for (long r = first_row; r < first_row + nrows; ++r)
    for (size_t s = 0; s < kLayout.size(); ++s) {
      double row[4];
      for (int c = 0; c < kLayout[s].width; ++c) row[c] = value(static_cast<int>(s), r, c);
      rec.append(ids[s], row);
    }
  return ids;
}

void expect_series(const std::string& file, long nrows) {
  for (size_t s = 0; s < kLayout.size(); ++s) {
    Eigen::MatrixXd m = arisim::h5_read_matrix(file, kLayout[s].path);
    ASSERT_EQ(m.rows(), nrows) << kLayout[s].path;
    ASSERT_EQ(m.cols(), kLayout[s].width) << kLayout[s].path;
    for (long r = 0; r < nrows; ++r)
      for (int c = 0; c < kLayout[s].width; ++c)
        ASSERT_EQ(m(r, c), value(static_cast<int>(s), r, c)) << kLayout[s].path << " row " << r << " col " << c;
  }
}

double complete_flag(const std::string& file) {
  auto v = arisim::h5_read_number_attribute(file, "/", "complete");
  return v ? *v : -1.0;
}

std::vector<char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A python3 that has h5py, or "" (the test then skips).
std::string python_with_h5py() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    std::string cmd = std::string(py) + " -c 'import h5py' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

}  // namespace

TEST(Recorder, ThreeSeriesRoundTripAcrossChunks) {
  const std::string file = tmp_file();
  {
    Recorder rec(file, info(), 1000);
    auto ids = fill(rec, 2500);
    for (int id : ids) EXPECT_EQ(rec.rows(id), 2500);
    EXPECT_EQ(rec.path(), file);
    rec.finish(true, "ok");
  }
  expect_series(file, 2500);
  // width 1 gives a 1-D dataset read back as one column; groups were created.
  EXPECT_EQ(arisim::h5_list_group(file, "/"), (std::vector<std::string>{"rack", "time"}));
  EXPECT_EQ(arisim::h5_list_group(file, "/rack"), (std::vector<std::string>{"attitude", "position"}));
  EXPECT_TRUE(arisim::h5_exists(file, "/rack/attitude/quaternion"));
  EXPECT_FALSE(arisim::h5_exists(file, "/rack/velocity"));
  EXPECT_FALSE(arisim::h5_exists(file, "/nope/deeper"));
}

TEST(Recorder, ExactChunkMultipleAndEmptySeries) {
  const std::string file = tmp_file();
  {
    Recorder rec(file, info(), 500);
    fill(rec, 2000);  // 4 full chunks, nothing left in the buffers
    rec.add_series("/empty", 2, "N", "rack");
    rec.finish(true, "ok");
  }
  expect_series(file, 2000);
  Eigen::MatrixXd e = arisim::h5_read_matrix(file, "/empty");
  EXPECT_EQ(e.rows(), 0);
  EXPECT_EQ(e.cols(), 2);
}

TEST(Recorder, AttributesAndCompleteFlag) {
  const std::string file = tmp_file();
  Recorder rec(file, info(), 1000);
  fill(rec, 1500);
  rec.set_attribute("/rack", "mass_kg", 120.5);
  rec.set_attribute("/rack/position", "origin", "rack CG");
  rec.set_attribute("/analysis/psd", "note", "created as a group");
  rec.flush();

  // Before finish: the working file FILE.partial is readable (same process),
  // complete = 0; FILE does not exist yet.
  const std::string final_file = file;
  EXPECT_FALSE(fs::exists(final_file));
  {
    const std::string file = arisim::working_path(final_file);
  EXPECT_EQ(complete_flag(file), 0.0);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "status"), "running");
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "complete"), "0");
  const RecorderInfo i = info();
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "program_version"), i.program_version);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "git_commit"), i.git_commit);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "scenario_yaml"), i.scenario_yaml);  // UTF-8 kept
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "scenario_json"), i.scenario_json);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "model"), "full");
  const std::string created = arisim::h5_read_string_attribute(file, "/", "created");
  EXPECT_TRUE(std::regex_match(created, std::regex(R"(\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ)"))) << created;
  for (const auto& l : kLayout) {
    EXPECT_EQ(arisim::h5_read_string_attribute(file, l.path, "units"), l.units) << l.path;
    EXPECT_EQ(arisim::h5_read_string_attribute(file, l.path, "frame"), l.frame) << l.path;
    EXPECT_EQ(arisim::h5_read_string_attribute(file, l.path, "description"), "desc of " + l.path) << l.path;
  }
  EXPECT_EQ(arisim::h5_read_number_attribute(file, "/rack", "mass_kg").value_or(0), 120.5);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/rack/position", "origin"), "rack CG");
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/analysis/psd", "note"), "created as a group");
  // Missing attribute / object give "" and nullopt.
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "no_such"), "");
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/no/such", "units"), "");
  EXPECT_FALSE(arisim::h5_read_number_attribute(file, "/", "no_such").has_value());
  EXPECT_FALSE(arisim::h5_read_number_attribute(file, "/", "status").has_value());
  }

  rec.finish(true, "completed at t = 15 s");
  rec.finish(false, "ignored: finish is idempotent");
  EXPECT_FALSE(fs::exists(arisim::working_path(file)));  // renamed onto the output
  EXPECT_EQ(complete_flag(file), 1.0);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/", "status"), "completed at t = 15 s");
  expect_series(file, 1500);
  EXPECT_THROW(rec.append(0, nullptr), arisim::RunError);  // closed
  EXPECT_EQ(rec.rows(1), 1500);
}

TEST(Recorder, FinishFalseRecordsStatus) {
  const std::string file = tmp_file();
  {
    Recorder rec(file, info(), 64);
    fill(rec, 100);
    rec.finish(false, "RunError: NaN in state at t = 1.5 s");
  }
  EXPECT_FALSE(fs::exists(file));  // an incomplete run stays in the working file
  const std::string work = arisim::working_path(file);
  EXPECT_EQ(complete_flag(work), 0.0);
  EXPECT_EQ(arisim::h5_read_string_attribute(work, "/", "status"), "RunError: NaN in state at t = 1.5 s");
  expect_series(work, 100);
}

TEST(Recorder, DestroyedWithoutFinishKeepsRowsAndIncomplete) {
  const std::string file = tmp_file();
  {
    Recorder rec(file, info(), 1000);
    fill(rec, 2200);
    rec.flush();
    // Rows after the last flush() are written by the destructor.
    for (size_t s = 0; s < kLayout.size(); ++s) {
      double row[4];
      for (int c = 0; c < kLayout[s].width; ++c) row[c] = value(static_cast<int>(s), 2200, c);
      rec.append(static_cast<int>(s), row);
    }
  }
  EXPECT_FALSE(fs::exists(file));
  const std::string work = arisim::working_path(file);
  EXPECT_EQ(complete_flag(work), 0.0);
  EXPECT_EQ(arisim::h5_read_string_attribute(work, "/", "status"), "running");
  expect_series(work, 2201);
}

// kill -9 after a flush(): every flushed sample is in the file, complete = 0,
// and h5py reads it.
TEST(Recorder, KilledProcessLeavesReadableFile) {
  const std::string file = tmp_file();
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    try {
      Recorder rec(file, info(), 1000);
      fill(rec, 2500);
      rec.flush();
      // 300 more rows stay in the buffers (never flushed), then SIGKILL.
      for (long r = 2500; r < 2800; ++r)
        for (size_t s = 0; s < kLayout.size(); ++s) {
          double row[4];
          for (int c = 0; c < kLayout[s].width; ++c) row[c] = value(static_cast<int>(s), r, c);
          rec.append(static_cast<int>(s), row);
        }
      raise(SIGKILL);
    } catch (...) {
    }
    _exit(3);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "child status " << status;

  EXPECT_FALSE(fs::exists(file));  // the output is never a killed run
  const std::string work = arisim::working_path(file);
  EXPECT_EQ(complete_flag(work), 0.0);
  EXPECT_EQ(arisim::h5_read_string_attribute(work, "/", "status"), "running");
  expect_series(work, 2500);

  const std::string py = python_with_h5py();
  if (py.empty()) GTEST_SKIP() << "python3 with h5py not available; C++ reader checks passed";
  std::string cmd = py + " " + ARISIM_SOURCE_DIR + "/scripts/h5check.py '" + work +
                    "' --complete 0 --rows time=2500 --rows rack/position=2500 --rows rack/attitude/quaternion=2500";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(Recorder, FinishedFileCheckedByH5py) {
  const std::string file = tmp_file();
  {
    Recorder rec(file, info(), 1000);
    fill(rec, 1234);
    rec.finish(true, "ok");
  }
  const std::string py = python_with_h5py();
  if (py.empty()) GTEST_SKIP() << "python3 with h5py not available";
  std::string cmd = py + " " + ARISIM_SOURCE_DIR + "/scripts/h5check.py '" + file + "' --complete 1 --rows time=1234";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
}

TEST(Recorder, UnwritablePathThrowsRunErrorNamingIt) {
  const std::string bad = "/nonexistent_dir/x.h5";
  try {
    Recorder rec(bad, info());
    FAIL() << "no exception";
  } catch (const arisim::RunError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(bad), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot create file"), std::string::npos) << msg;
    std::printf("unwritable-path message: %s\n", msg.c_str());
  }
}

TEST(Recorder, BadArgumentsThrowRunError) {
  const std::string file = tmp_file();
  EXPECT_THROW(Recorder(file, info(), 0), arisim::RunError);
  Recorder rec(file, info(), 10);
  EXPECT_THROW(rec.add_series("/x", 0, "m", "f"), arisim::RunError);
  int id = rec.add_series("/x", 2, "m", "f");
  EXPECT_THROW(rec.add_series("x/", 2, "m", "f"), arisim::RunError);  // same path, normalized
  double row[2] = {1, 2};
  EXPECT_THROW(rec.append(id + 1, row), arisim::RunError);
  EXPECT_THROW(rec.rows(-1), arisim::RunError);
  // A dataset in the way of a group.
  EXPECT_THROW(rec.add_series("/x/y", 1, "m", "f"), arisim::RunError);
}

TEST(Recorder, IdenticalRunsGiveIdenticalDatasets) {
  const std::string a = tmp_file("_a"), b = tmp_file("_b");
  for (const auto& f : {a, b}) {
    Recorder rec(f, info(), 1000);
    fill(rec, 2500);
    rec.set_attribute("/rack", "mass", 120.0);
    rec.finish(true, "ok");
  }
  for (const auto& l : kLayout) {
    Eigen::MatrixXd ma = arisim::h5_read_matrix(a, l.path), mb = arisim::h5_read_matrix(b, l.path);
    ASSERT_EQ(ma.rows(), mb.rows());
    ASSERT_EQ(ma.cols(), mb.cols());
    EXPECT_EQ(std::memcmp(ma.data(), mb.data(), sizeof(double) * static_cast<size_t>(ma.size())), 0) << l.path;
    EXPECT_EQ(arisim::h5_read_string_attribute(a, l.path, "units"),
              arisim::h5_read_string_attribute(b, l.path, "units"));
  }
  // Stronger: the files differ at most in the bytes of the "created" stamp
  // (no object time stamps, no uninitialised fill).
  std::vector<char> fa = file_bytes(a), fb = file_bytes(b);
  ASSERT_EQ(fa.size(), fb.size());
  long first = -1, last = -1;
  for (size_t i = 0; i < fa.size(); ++i)
    if (fa[i] != fb[i]) {
      if (first < 0) first = static_cast<long>(i);
      last = static_cast<long>(i);
    }
  if (first >= 0) {
    EXPECT_LT(last - first, 20) << "files differ beyond the created stamp: bytes " << first << ".." << last;
    EXPECT_NE(arisim::h5_read_string_attribute(a, "/", "created"), arisim::h5_read_string_attribute(b, "/", "created"));
  }
}

TEST(H5Matrix, WriteIntoFinishedRecorderFileAndReadBack) {
  const std::string file = tmp_file();
  {
    Recorder rec(file, info(), 100);
    fill(rec, 250);
    rec.finish(true, "ok");
  }
  Eigen::MatrixXd m(5, 3);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = r * 10.0 + c + 0.125;  // distinguishes row/col order
  arisim::h5_write_matrix(file, "/analysis/psd/rack", m, "m^2/s^4/Hz", "rack", "acceleration PSD");
  Eigen::MatrixXd back = arisim::h5_read_matrix(file, "/analysis/psd/rack");
  EXPECT_EQ(back, m);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/analysis/psd/rack", "units"), "m^2/s^4/Hz");
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/analysis/psd/rack", "frame"), "rack");
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/analysis/psd/rack", "description"), "acceleration PSD");

  // Replacing with another shape.
  Eigen::MatrixXd v = Eigen::VectorXd::LinSpaced(7, 0.0, 6.0);
  arisim::h5_write_matrix(file, "analysis/psd/rack", v, "g", "rack");
  EXPECT_EQ(arisim::h5_read_matrix(file, "/analysis/psd/rack"), v);
  EXPECT_EQ(arisim::h5_read_string_attribute(file, "/analysis/psd/rack", "description"), "");
  arisim::h5_write_matrix(file, "/analysis/empty", Eigen::MatrixXd(0, 4), "-", "-");
  EXPECT_EQ(arisim::h5_read_matrix(file, "/analysis/empty").cols(), 4);

  EXPECT_EQ(arisim::h5_list_group(file, "/analysis"), (std::vector<std::string>{"empty", "psd"}));
  EXPECT_EQ(arisim::h5_list_group(file, "/"), (std::vector<std::string>{"analysis", "rack", "time"}));
  // The recorder's data and flags are untouched.
  expect_series(file, 250);
  EXPECT_EQ(complete_flag(file), 1.0);
}

TEST(H5Matrix, CreatesMissingFile) {
  const std::string file = tmp_file();
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(2, 2);
  arisim::h5_write_matrix(file, "/a", m, "-", "-");
  EXPECT_EQ(arisim::h5_read_matrix(file, "/a"), m);
}

TEST(H5Matrix, MissingDatasetIsInputError) {
  const std::string file = tmp_file();
  arisim::h5_write_matrix(file, "/group/a", Eigen::MatrixXd::Ones(1, 1), "-", "-");
  for (const std::string p : {"/group/b", "/nope/deeper/x"}) {
    try {
      arisim::h5_read_matrix(file, p);
      FAIL() << "no exception for " << p;
    } catch (const arisim::InputError& e) {
      EXPECT_EQ(e.file, file);
      EXPECT_EQ(e.line, 0);
      EXPECT_EQ(e.key, p);
      EXPECT_EQ(e.reason, "no such dataset");
    }
  }
  EXPECT_THROW(arisim::h5_read_matrix(file, "/group"), arisim::InputError);       // a group
  EXPECT_THROW(arisim::h5_list_group(file, "/nope"), arisim::InputError);
  EXPECT_THROW(arisim::h5_read_matrix(file + ".missing", "/a"), arisim::InputError);
  EXPECT_THROW(arisim::h5_write_matrix("/nonexistent_dir/y.h5", "/a", Eigen::MatrixXd::Ones(1, 1), "-", "-"),
               arisim::RunError);
}

// Disk full, simulated with RLIMIT_FSIZE in a child process: writes past the
// limit fail (EFBIG) the way they would on a full disk.  The recorder must
// throw RunError naming the file, and its destructor must not throw.
TEST(Recorder, DiskFullThrowsRunError) {
  const std::string file = tmp_file();
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(fds[0]);
    signal(SIGXFSZ, SIG_IGN);
    struct rlimit rl;
    rl.rlim_cur = rl.rlim_max = 256 * 1024;
    setrlimit(RLIMIT_FSIZE, &rl);
    std::string msg = "no exception";
    int code = 1;
    try {
      Recorder rec(file, info(), 100);
      int id = rec.add_series("/big", 8, "m", "rack");
      double row[8] = {1, 2, 3, 4, 5, 6, 7, 8};
      for (long r = 0; r < 1000000; ++r) rec.append(id, row);
      rec.finish(true, "ok");
    } catch (const arisim::RunError& e) {
      msg = e.what();
      code = 0;
    } catch (const std::exception& e) {
      msg = std::string("other exception: ") + e.what();
      code = 2;
    }
    // (the Recorder's destructor ran here without throwing)
    ssize_t n = write(fds[1], msg.data(), msg.size());
    (void)n;
    close(fds[1]);
    _exit(code);
  }
  close(fds[1]);
  std::string msg;
  char buf[512];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) msg.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "child died: status " << status << " message: " << msg;
  EXPECT_EQ(WEXITSTATUS(status), 0) << msg;
  EXPECT_NE(msg.find(file), std::string::npos) << msg;
  EXPECT_NE(msg.find("/big"), std::string::npos) << msg;
  std::printf("disk-full message: %s\n", msg.c_str());
}

// Memory must not grow with the run length: 400k rows x 8 columns (25 MB of
// samples) through a 1000-row buffer.
TEST(Recorder, MemoryFlatInRunLength) {
  const std::string file = tmp_file();
  auto maxrss_kb = [] {
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_maxrss;
  };
  Recorder rec(file, info(), 1000);
  int id = rec.add_series("/big", 8, "m", "rack");
  double row[8] = {0};
  for (long r = 0; r < 20000; ++r) {
    row[0] = static_cast<double>(r);
    rec.append(id, row);
  }
  const long before = maxrss_kb();
  for (long r = 20000; r < 400000; ++r) {
    row[0] = static_cast<double>(r);
    rec.append(id, row);
  }
  const long after = maxrss_kb();
  rec.finish(true, "ok");
  EXPECT_LT(after - before, 8 * 1024) << "max RSS grew by " << (after - before) << " kB";
  Eigen::MatrixXd m = arisim::h5_read_matrix(file, "/big");
  ASSERT_EQ(m.rows(), 400000);
  EXPECT_EQ(m(399999, 0), 399999.0);
}

// Stress measurement, disabled by default (run with
// --gtest_also_run_disabled_tests): kill -9 at arbitrary moments of a run that
// does nothing but write (chunk 50, so most of the time is spent inside
// H5Fflush).  A kill that lands *inside* an H5Fflush can tear the file: HDF5
// 1.10 writes the superblock (end-of-allocation address) after the dataset
// metadata, so a dataset may then be unreadable ("addr overflow"), or its
// extent may be ahead of its chunk index (those rows read as the NaN fill).
// Kills between flushes -- the guarantee -- always leave a good file.  This
// test reports the counts and checks only that whatever is readable is
// correct (exact samples or NaN fill) and says complete = 0.
TEST(Recorder, DISABLED_KillStressMeasuresTornFlushes) {
  const std::string file = tmp_file();
  const int kTrials = 40;
  int clean = 0, nan_tail = 0, unreadable = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    fs::remove(file);
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      try {
        Recorder rec(file, info(), 50);
        std::vector<int> ids;
        for (const auto& l : kLayout) ids.push_back(rec.add_series(l.path, l.width, l.units, l.frame));
        if (write(fds[1], "x", 1) != 1) _exit(4);  // started
        for (long r = 0;; ++r)
          for (size_t s = 0; s < kLayout.size(); ++s) {
            double row[4];
            for (int c = 0; c < kLayout[s].width; ++c) row[c] = value(static_cast<int>(s), r, c);
            rec.append(ids[s], row);
          }
      } catch (...) {
      }
      _exit(3);
    }
    close(fds[1]);
    char c;
    ASSERT_EQ(read(fds[0], &c, 1), 1);
    close(fds[0]);
    usleep(static_cast<useconds_t>(2000 + 7919 * trial % 40000));
    kill(pid, SIGKILL);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(complete_flag(file), 0.0) << "trial " << trial;
    bool torn = false, broken = false;
    for (size_t s = 0; s < kLayout.size(); ++s) {
      Eigen::MatrixXd m;
      try {
        m = arisim::h5_read_matrix(file, kLayout[s].path);
      } catch (const arisim::RunError& e) {
        std::printf("trial %d: %s\n", trial, e.what());
        broken = true;
        continue;
      }
      for (long r = 0; r < m.rows(); ++r)
        for (int c = 0; c < kLayout[s].width; ++c) {
          if (std::isnan(m(r, c))) {
            torn = true;
            continue;
          }
          ASSERT_EQ(m(r, c), value(static_cast<int>(s), r, c)) << "trial " << trial << " " << kLayout[s].path;
        }
    }
    if (broken) ++unreadable;
    else if (torn) ++nan_tail;
    else ++clean;
  }
  std::printf("kill stress: %d trials: %d clean, %d with a NaN tail, %d with an unreadable dataset\n", kTrials, clean,
              nan_tail, unreadable);
}
