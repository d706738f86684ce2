// Output integrity: one owner per output (FILE.lock), atomic completion
// (FILE.partial renamed onto FILE), `arisim repair`, a resume that verifies
// what it continues and changes nothing when it refuses, and write failures on
// a real full filesystem (a small tmpfs, when this process may mount one).
#include <gtest/gtest.h>

#include <hdf5.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "arisim/error.hpp"
#include "arisim/io/checkpoint.hpp"
#include "arisim/io/output_lock.hpp"
#include "arisim/io/output_name.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/io/stored_json.hpp"
#include "common/cli_run.hpp"

namespace fs = std::filesystem;
using arisim::test::CommandOptions;
using arisim::test::CommandResult;
using arisim::test::run_arisim_argv;

namespace {

const std::string kSrc = ARISIM_SOURCE_DIR;
const std::string kPassive = kSrc + "/scenarios/baseline_passive.yaml";

std::string tmp(const std::string& name) {
  const fs::path dir = fs::path(ARISIM_BINARY_DIR) / "integrity-test-tmp";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  for (const char* ext : {"", ".partial", ".ckpt", ".lock", ".ckpt.tmp", ".tmp", ".partial.tmp"}) fs::remove(p.string() + ext);
  return p.string();
}

std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A passive rack under a measured station acceleration from the CSV `csv` (columns ax, ay, az in ug).
std::string csv_scenario(const std::string& name, const std::string& duration, const std::string& csv) {
  return "name: " + name + "\n"
         "duration: " + duration + "\n"
         "orbit: {altitude: 400 km, eccentricity: 0}\n"
         "station: {mode: prescribed, mass: 4.0e5 kg, inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}}\n"
         "racks:\n"
         "  - {name: rack, mass: 800 kg, inertia: {diagonal: [250, 260, 110], unit: kg*m^2}, position: [0 m, 3 m, 1.5 m]}\n"
         "umbilicals:\n"
         "  - {name: umbilical, rack: rack, k_translation: [1200 N/m, 1500 N/m, 1500 N/m],\n"
         "     k_rotation: [70 N*m/rad, 150 N*m/rad, 100 N*m/rad], point: [0 m, 0 m, -0.7 m], damping_ratio: 0.015}\n"
         "disturbances:\n"
         "  station:\n"
         "    csv: {file: " + csv + ", columns: [ax, ay, az], unit: ug}\n";
}

// Every dataset of a run file (recursive).
std::vector<std::string> datasets(const std::string& file, const std::string& group = "/") {
  std::vector<std::string> out;
  for (const auto& n : arisim::h5_list_group(file, group)) {
    const std::string p = (group == "/" ? "" : group) + "/" + n;
    try {
      (void)arisim::h5_list_group(file, p);
      const auto sub = datasets(file, p);
      out.insert(out.end(), sub.begin(), sub.end());
    } catch (const arisim::InputError&) {
      out.push_back(p);
    }
  }
  return out;
}

// A file is a whole run: complete = 1, every series `rows` rows of numbers.
void expect_complete_run(const std::string& file, long rows) {
  ASSERT_TRUE(fs::exists(file)) << file;
  EXPECT_EQ(arisim::h5_read_number_attribute(file, "/", "complete").value_or(-1), 1.0) << file;
  const auto names = datasets(file);
  EXPECT_GE(names.size(), 6u);
  for (const auto& d : names) {
    const Eigen::MatrixXd x = arisim::h5_read_matrix(file, d);
    EXPECT_EQ(x.rows(), rows) << file << d;
    EXPECT_TRUE(x.allFinite()) << file << d;
  }
  const Eigen::MatrixXd t = arisim::h5_read_matrix(file, "/time");
  for (long i = 0; i < t.rows(); i += 97) EXPECT_NEAR(t(i, 0), 0.01 * static_cast<double>(i), 1e-9) << i;
}

// Waits (up to 60 s) until `path` exists.
bool wait_for(const std::string& path) {
  for (int i = 0; i < 60000 && !fs::exists(path); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return fs::exists(path);
}

// Starts build/arisim in the background; join() gives its result.
struct Background {
  CommandResult result;
  std::thread thread;
  explicit Background(std::vector<std::string> args) {
    thread = std::thread([this, args]() { result = run_arisim_argv(args); });
  }
  const CommandResult& join() {
    thread.join();
    return result;
  }
};

std::string pid_in(const std::string& lock) {
  std::string s = bytes_of(lock);
  while (!s.empty() && s.back() == '\n') s.pop_back();
  return s;
}

// Edits a series of a closed run file in place, as damage after the run would:
// its row count set to `rows` (rows >= 0), and/or row `row` (>= 0) of its
// `width` columns read, handed to `change`, and written back.
void edit_series(const std::string& file, const std::string& dataset, long rows, long row = -1, int width = 1,
                 const std::function<void(double*)>& change = nullptr) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0) << file;
  const hid_t d = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  ASSERT_GE(d, 0) << file << dataset;
  if (rows >= 0) {
    hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(width)};
    EXPECT_GE(H5Dset_extent(d, dims), 0) << dataset;
  }
  if (row >= 0) {
    const int rank = width == 1 ? 1 : 2;
    const hid_t fsp = H5Dget_space(d);
    hsize_t start[2] = {static_cast<hsize_t>(row), 0}, count[2] = {1, static_cast<hsize_t>(width)};
    H5Sselect_hyperslab(fsp, H5S_SELECT_SET, start, nullptr, count, nullptr);
    const hid_t msp = H5Screate_simple(rank, count, nullptr);
    std::vector<double> v(static_cast<size_t>(width));
    EXPECT_GE(H5Dread(d, H5T_NATIVE_DOUBLE, msp, fsp, H5P_DEFAULT, v.data()), 0) << dataset;
    change(v.data());
    EXPECT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, msp, fsp, H5P_DEFAULT, v.data()), 0) << dataset;
    H5Sclose(msp);
    H5Sclose(fsp);
  }
  H5Dclose(d);
  H5Fclose(f);
}

}  // namespace

// ------------------------------------------------------------------ names

TEST(Integrity, DefaultOutputNameStaysInTheCurrentDirectory) {
  EXPECT_EQ(arisim::safe_file_name("../../escaped"), ".._.._escaped");
  EXPECT_EQ(arisim::safe_file_name("/abs/x"), "_abs_x");
  EXPECT_EQ(arisim::safe_file_name(std::string("a\0b\nc", 5)), "a_b_c");
  EXPECT_EQ(arisim::safe_file_name(".."), "arisim_..");
  EXPECT_EQ(arisim::safe_file_name("-rf"), "arisim_-rf");
  EXPECT_EQ(arisim::safe_file_name("baseline passive"), "baseline passive");
  // through the binary, in a scratch working directory
  const fs::path dir = fs::path(ARISIM_BINARY_DIR) / "integrity-test-tmp" / "names_dir";
  fs::remove_all(dir);
  fs::create_directories(dir / "a" / "b");
  const CommandResult r = arisim::test::run_shell("cd '" + (dir / "a" / "b").string() + "' && exec '" +
                                                  arisim::test::arisim_binary() + "' run '" + kPassive +
                                                  "' --duration 0.5 --no-progress --set name=../../escaped");
  EXPECT_EQ(r.status, 0) << r.output();
  EXPECT_TRUE(fs::exists(dir / "a" / "b" / ".._.._escaped.h5")) << r.output();
  EXPECT_FALSE(fs::exists(dir / "escaped.h5"));
  const CommandResult e = run_arisim_argv({"run", kPassive, "--duration", "0.5", "--no-progress", "-o", ""});
  EXPECT_EQ(e.status, 2) << e.output();
  EXPECT_NE(e.output().find("--output: empty file name"), std::string::npos) << e.output();
}

// ------------------------------------------------------------------ ownership

TEST(OutputLock, ASecondOwnerIsRefusedWithTheHoldersPid) {
  const std::string f = tmp("lock.h5");
  {
    const arisim::OutputLock a(f);
    EXPECT_EQ(pid_in(arisim::lock_path(f)), std::to_string(::getpid()));
    try {
      const arisim::OutputLock b(f);  // flock: a second open file description conflicts, even in one process
      ADD_FAILURE() << "second lock taken";
    } catch (const arisim::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("locked by PID " + std::to_string(::getpid())), std::string::npos)
          << e.what();
    }
  }
  EXPECT_FALSE(fs::exists(arisim::lock_path(f)));  // removed by its owner
  const arisim::OutputLock again(f);                // and free again
}

TEST(OutputLock, TwoConcurrentRunsOnOneOutput) {
  const std::string out = tmp("same.h5");
  Background first({"run", kPassive, "--duration", "200", "--no-progress", "-o", out});
  ASSERT_TRUE(wait_for(arisim::lock_path(out)));
  ASSERT_TRUE(wait_for(arisim::working_path(out)));
  const std::string pid = pid_in(arisim::lock_path(out));
  const CommandResult second = run_arisim_argv({"run", kPassive, "--duration", "10", "--no-progress", "-o", out});
  const CommandResult& a = first.join();
  EXPECT_EQ(second.status, 2) << second.output();
  EXPECT_NE(second.output().find("locked by PID " + pid), std::string::npos) << second.output();
  ASSERT_EQ(a.status, 0) << a.output();
  expect_complete_run(out, 20001);
  EXPECT_FALSE(fs::exists(arisim::working_path(out)));
  EXPECT_FALSE(fs::exists(arisim::lock_path(out)));
}

TEST(OutputLock, ARunPlusAResumeOfItsOutput) {
  const std::string out = tmp("run_resume.h5");
  Background first({"run", kPassive, "--duration", "200", "--no-progress", "--checkpoint-interval", "20", "-o", out});
  ASSERT_TRUE(wait_for(arisim::lock_path(out)));
  ASSERT_TRUE(wait_for(arisim::working_path(out)));
  const std::string pid = pid_in(arisim::lock_path(out));
  const CommandResult second = run_arisim_argv({"run", "--resume", out, "--no-progress"});
  const CommandResult& a = first.join();
  EXPECT_EQ(second.status, 2) << second.output();
  EXPECT_NE(second.output().find("locked by PID " + pid), std::string::npos) << second.output();
  ASSERT_EQ(a.status, 0) << a.output();
  expect_complete_run(out, 20001);
}

TEST(OutputLock, TwoConcurrentSweepsOnOneTable) {
  const std::string table = tmp("sweep_table.h5");
  const std::string sweep = tmp("sweep.yaml");
  write_text(sweep, "base: " + kPassive + "\nduration: 20 s\noverrides:\n  - output.rate=20 Hz\nstudy:\n  grid:\n"
                    "    racks[0].mass: [600 kg, 700 kg, 800 kg, 900 kg]\n");
  Background first({"sweep", sweep, "-o", table, "--jobs", "1", "--quiet"});
  ASSERT_TRUE(wait_for(arisim::lock_path(table)));
  const std::string pid = pid_in(arisim::lock_path(table));
  const CommandResult second = run_arisim_argv({"sweep", sweep, "-o", table, "--jobs", "1", "--quiet"});
  const CommandResult& a = first.join();
  EXPECT_EQ(second.status, 2) << second.output();
  EXPECT_NE(second.output().find("locked by PID " + pid), std::string::npos) << second.output();
  ASSERT_EQ(a.status, 0) << a.output();
  EXPECT_NE(a.output().find("4 cases, 0 already in the table, 4 run (0 failed), complete"), std::string::npos)
      << a.output();
  EXPECT_EQ(arisim::h5_read_string_attribute(table, "/cases", "n_done"), "4");
  const Eigen::MatrixXd wall = arisim::h5_read_matrix(table, "/cases/wall_time_s");
  EXPECT_TRUE(wall.allFinite());
}

// ------------------------------------------------------------------ atomic completion

// A run killed (SIGKILL) mid-way leaves the old target byte for byte; the
// working file it leaves is brought back by `arisim repair`.
TEST(AtomicCompletion, SigkillMidRunLeavesTheOldTargetAndARepairableWorkingFile) {
  const std::string out = tmp("killed.h5");
  ASSERT_EQ(run_arisim_argv({"run", kPassive, "--duration", "1", "--no-progress", "-o", out}).status, 0);
  const std::string before = bytes_of(out);
  ASSERT_FALSE(before.empty());
  CommandOptions opt;
  opt.signal = SIGKILL;
  const std::string work = arisim::working_path(out);
  opt.send_signal_when = [&](double) { return fs::exists(work) && fs::file_size(work) > 300 * 1024; };
  const CommandResult k =
      run_arisim_argv({"run", kPassive, "--duration", "500", "--no-progress", "--set", "output.chunk=16", "-o", out}, opt);
  EXPECT_EQ(k.signal, SIGKILL) << k.output();
  EXPECT_EQ(bytes_of(out), before);  // the old, complete file
  ASSERT_TRUE(fs::exists(work));
  const CommandResult rep = run_arisim_argv({"repair", out});
  ASSERT_EQ(rep.status, 0) << rep.output();
  EXPECT_EQ(arisim::h5_read_number_attribute(work, "/", "complete").value_or(-1), 0.0);
  EXPECT_NE(arisim::h5_read_string_attribute(work, "/", "status").find("repaired"), std::string::npos);
  const long rows = arisim::h5_read_matrix(work, "/time").rows();
  EXPECT_GT(rows, 100);
  for (const auto& d : datasets(work)) {
    const Eigen::MatrixXd x = arisim::h5_read_matrix(work, d);
    EXPECT_EQ(x.rows(), rows) << d;
    EXPECT_TRUE(x.allFinite()) << d;
  }
  EXPECT_EQ(bytes_of(out), before);
}

// ------------------------------------------------------------------ repair (in process)

// A series whose extent was grown without its rows being written (a kill
// between the two) reads NaN past its valid rows; repair cuts every series to
// the rows all of them hold valid.
TEST(Repair, CutsEverySeriesToTheRowsAllOfThemHoldValid) {
  const std::string out = tmp("repair_unit.h5");
  arisim::RecorderInfo info;
  info.scenario_json = "{}";
  {
    arisim::Recorder rec(out, info, 8);
    const int a = rec.add_series("/time", 1, "s", "");
    const int b = rec.add_series("/g/x", 3, "m", "LVLH");
    rec.set_attribute("/g", "note", std::string("kept"));
    for (int k = 0; k < 40; ++k) {
      const double t = k, x[3] = {1.0 * k, 2.0 * k, 3.0 * k};
      rec.append(a, &t);
      if (k < 37) rec.append(b, x);
    }
    rec.flush();
  }  // destroyed unfinished: the working file stays
  const std::string work = arisim::working_path(out);
  ASSERT_FALSE(fs::exists(out));
  edit_series(work, "/time", 50);  // grow /time by 10 rows that are never written
  const arisim::RepairResult r = arisim::repair_output(work);
  EXPECT_EQ(r.rows, 37);
  ASSERT_EQ(r.series.size(), 2u);
  EXPECT_EQ(arisim::h5_read_matrix(work, "/time").rows(), 37);
  const Eigen::MatrixXd x = arisim::h5_read_matrix(work, "/g/x");
  ASSERT_EQ(x.rows(), 37);
  EXPECT_EQ(x(36, 2), 108.0);
  EXPECT_EQ(arisim::h5_read_string_attribute(work, "/g", "note"), "kept");
  EXPECT_EQ(arisim::h5_read_string_attribute(work, "/g/x", "units"), "m");
  EXPECT_EQ(arisim::h5_read_number_attribute(work, "/", "complete").value_or(-1), 0.0);
  EXPECT_FALSE(fs::exists(work + ".repair"));
}

// ------------------------------------------------------------------ resume

namespace {
// A run of baseline_passive with checkpoints every 2 s stopped by SIGTERM once
// its checkpoint exists: the working file and FILE.ckpt stay.
void interrupted_run(const std::string& out) {
  CommandOptions opt;
  opt.signal = SIGTERM;
  opt.send_signal_when = [&](double) { return fs::exists(arisim::checkpoint_path(out)); };
  const CommandResult r = run_arisim_argv(
      {"run", kPassive, "--duration", "400", "--no-progress", "--checkpoint-interval", "2", "-o", out}, opt);
  ASSERT_EQ(r.status, 2) << r.output();
  ASSERT_TRUE(fs::exists(arisim::working_path(out))) << r.output();
  ASSERT_TRUE(fs::exists(arisim::checkpoint_path(out))) << r.output();
  ASSERT_FALSE(fs::exists(out));
}
}  // namespace

// A resume that finds the output modified (a series cut below the
// checkpoint's rows) refuses, and the working file keeps every byte.
TEST(Resume, RefusedResumeChangesNothing) {
  const std::string out = tmp("refused.h5");
  interrupted_run(out);
  const std::string work = arisim::working_path(out);
  const arisim::Checkpoint ck = arisim::read_checkpoint(arisim::checkpoint_path(out));
  ASSERT_GT(ck.samples, 10);
  edit_series(work, "/time", ck.samples - 5);  // modify: /time cut to fewer rows than the checkpoint counts
  // and another series overwritten with NaN in its checkpointed rows (a torn chunk)
  edit_series(work, "/station/position", -1, 3, 3, [](double* v) { v[0] = v[1] = v[2] = NAN; });
  const std::string before = bytes_of(work), ck_before = bytes_of(arisim::checkpoint_path(out));
  const CommandResult r = run_arisim_argv({"run", "--resume", out, "--no-progress"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("cannot resume"), std::string::npos) << r.output();
  EXPECT_EQ(bytes_of(work), before);
  EXPECT_EQ(bytes_of(arisim::checkpoint_path(out)), ck_before);
  EXPECT_FALSE(fs::exists(out));
}

// A resume continues the working file to a complete target; the same scenario
// named by another path (with a comment added) is accepted.
TEST(Resume, SameResolvedScenarioByAnotherPathIsAccepted) {
  const std::string out = tmp("resumed.h5");
  interrupted_run(out);
  const std::string copy = tmp("copy_of_baseline.yaml");
  write_text(copy, bytes_of(kPassive) + "\n# a comment added\n");
  const CommandResult r = run_arisim_argv(
      {"run", copy, "--duration", "400", "--checkpoint-interval", "2", "--resume", out, "--no-progress"});
  ASSERT_EQ(r.status, 0) << r.output();
  expect_complete_run(out, 40001);
  EXPECT_FALSE(fs::exists(arisim::working_path(out)));
  EXPECT_FALSE(fs::exists(arisim::checkpoint_path(out)));
}

TEST(Resume, TruncatedCheckpointIsNamedSo) {
  const std::string out = tmp("trunc_ckpt.h5");
  interrupted_run(out);
  const std::string ck = arisim::checkpoint_path(out);
  fs::resize_file(ck, fs::file_size(ck) / 2);
  const CommandResult r = run_arisim_argv({"run", "--resume", out, "--no-progress"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("truncated or damaged checkpoint"), std::string::npos) << r.output();
}

// ------------------------------------------------------------------ signals

TEST(Signals, HupPipeUsr1StopARunLikeTerm) {
  for (int sig : {SIGHUP, SIGPIPE, SIGUSR1, SIGALRM}) {
    const std::string out = tmp("sig" + std::to_string(sig) + ".h5");
    CommandOptions opt;
    opt.signal = sig;
    opt.send_signal_when = [&](double) { return fs::exists(arisim::checkpoint_path(out)); };
    const CommandResult r = run_arisim_argv(
        {"run", kPassive, "--duration", "400", "--no-progress", "--checkpoint-interval", "2", "-o", out}, opt);
    EXPECT_EQ(r.status, 2) << sig << r.output();
    EXPECT_EQ(r.signal, 0) << sig;
    const std::string work = arisim::working_path(out);
    ASSERT_TRUE(fs::exists(work)) << sig;
    EXPECT_EQ(arisim::h5_read_number_attribute(work, "/", "complete").value_or(-1), 0.0);
    EXPECT_NE(arisim::h5_read_string_attribute(work, "/", "status").find("incomplete"), std::string::npos);
    EXPECT_TRUE(fs::exists(arisim::checkpoint_path(out))) << sig;
    EXPECT_FALSE(fs::exists(arisim::lock_path(out))) << sig;
  }
}

// ------------------------------------------------------------------ full disk

namespace {
// A tmpfs of `kib` KiB mounted on a fresh folder, unmounted at the end; empty
// path() when this process may not mount (not root, or in a container that
// forbids it).
struct SmallDisk {
  std::string dir;
  explicit SmallDisk(int kib) {
    // one mount per process: ctest runs each test as its own process, two at a
    // time, and two tests sharing a mount point remounted each other's disk
    dir = (fs::path(ARISIM_BINARY_DIR) / "integrity-test-tmp" /
           ("disk_" + std::to_string(kib) + "_" + std::to_string(::getpid())))
              .string();
    ::umount2(dir.c_str(), MNT_DETACH);  // left by an earlier run that died
    std::error_code ec;
    fs::remove_all(dir, ec);
    fs::create_directories(dir);
    const std::string opts = "size=" + std::to_string(kib) + "k";
    if (::geteuid() != 0 || ::mount("tmpfs", dir.c_str(), "tmpfs", 0, opts.c_str()) != 0) dir.clear();
  }
  ~SmallDisk() {
    if (dir.empty()) return;
    ::umount2(dir.c_str(), MNT_DETACH);
    std::error_code ec;
    fs::remove(dir, ec);  // the empty mount point
  }
  // Fills the disk but `leave` bytes.
  void fill(long leave) const {
    const std::string f = dir + "/filler";
    std::ofstream o(f, std::ios::binary);
    std::string block(4096, 'x');
    while (o.write(block.data(), static_cast<std::streamsize>(block.size())).good()) o.flush();
    o.close();
    const long have = static_cast<long>(fs::file_size(f));
    fs::resize_file(f, static_cast<uintmax_t>(std::max(0L, have - leave)));
  }
};
}  // namespace

TEST(FullDisk, AtCreationMidRunDuringACheckpointAndASweepTable) {
  SmallDisk disk(1024);
  if (disk.dir.empty()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root and mount rights)";
  // old complete target, kept whatever the failing run does
  const std::string out = disk.dir + "/run.h5";
  ASSERT_EQ(run_arisim_argv({"run", kPassive, "--duration", "0.2", "--no-progress", "-o", out}).status, 0);
  const std::string before = bytes_of(out);

  // mid-run: the disk fills while samples are written
  // (--allow-large-output: past the pre-flight estimate, to the real failure)
  CommandResult r =
      run_arisim_argv({"run", kPassive, "--duration", "1e4", "--no-progress", "--allow-large-output", "-o", out});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_EQ(r.signal, 0) << r.output();
  EXPECT_NE(r.output().find(arisim::working_path(out)), std::string::npos) << r.output();
  EXPECT_EQ(bytes_of(out), before);
  fs::remove(arisim::working_path(out));

  // during a checkpoint: the samples fit, the checkpoint does not (most of the
  // disk taken, a checkpoint at every output interval)
  disk.fill(200 * 1024);
  r = run_arisim_argv({"run", kPassive, "--duration", "1e4", "--no-progress", "--checkpoint-interval", "0.01",
                       "--allow-large-output", "-o", out});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_EQ(r.signal, 0) << r.output();
  EXPECT_EQ(bytes_of(out), before);
  EXPECT_FALSE(fs::exists(arisim::checkpoint_path(out) + ".tmp"));
  fs::remove(arisim::working_path(out));
  fs::remove(arisim::checkpoint_path(out));
  fs::remove(disk.dir + "/filler");

  // at creation: 3 KiB left
  disk.fill(3 * 1024);
  r = run_arisim_argv({"run", kPassive, "--duration", "10", "--no-progress", "--allow-large-output", "-o", out});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_EQ(r.signal, 0) << r.output();
  EXPECT_NE(r.output().find(out), std::string::npos) << r.output();
  EXPECT_EQ(bytes_of(out), before);
  EXPECT_FALSE(fs::exists(arisim::working_path(out)));  // nothing worth keeping: removed

  // a sweep table on the full disk
  const std::string sweep = tmp("full_sweep.yaml");
  write_text(sweep, "base: " + kPassive + "\nduration: 2 s\noverrides:\n  - output.rate=20 Hz\nstudy:\n  grid:\n"
                    "    racks[0].mass: [600 kg, 700 kg]\n");
  r = run_arisim_argv({"sweep", sweep, "-o", disk.dir + "/table.h5", "--jobs", "1", "--quiet"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_EQ(r.signal, 0) << r.output();
  EXPECT_NE(r.output().find(disk.dir + "/table.h5"), std::string::npos) << r.output();
  EXPECT_FALSE(fs::exists(disk.dir + "/table.h5.tmp"));
  fs::remove(disk.dir + "/filler");
}

// ------------------------------------------------------------------ bad input stays bad

// Inputs that once ended in "internal error" (exit 1): validate and run give
// exit 2 with the file and key.
TEST(BadInput, DenormalMassDurationBeyondMemoryAndOutputBeyondTheDisk) {
  const std::string den = kSrc + "/tests/bad_inputs/denormal_mass.yaml";
  for (const std::string cmd : {"validate", "run"}) {
    std::vector<std::string> args = {cmd, den};
    if (cmd == "run") args.push_back("--no-progress");
    const CommandResult r = run_arisim_argv(args);
    EXPECT_EQ(r.status, 2) << cmd << r.output();
    EXPECT_NE(r.output().find("denormal_mass.yaml:"), std::string::npos) << r.output();
    EXPECT_NE(r.output().find("racks[0].mass: value 4.9406564584124654e-324 is denormal"), std::string::npos)
        << r.output();
  }
  // 1e15 s: the perturbed reference orbit's block starts alone would need ~23 TB of memory
  const std::string q = kSrc + "/scenarios/one_orbit_quasi_steady.yaml";
  for (const std::string cmd : {"validate", "run"}) {
    std::vector<std::string> args = {cmd, q, "--set", "duration=1e15 s"};
    if (cmd == "run") args.insert(args.end(), {"--no-progress", "-o", tmp("huge.h5")});
    const CommandResult r = run_arisim_argv(args);
    EXPECT_EQ(r.status, 2) << cmd << r.output();
    EXPECT_NE(r.output().find("duration: a run of 1000000000000000 s needs about"), std::string::npos) << r.output();
  }
  EXPECT_FALSE(fs::exists(tmp("huge.h5")));
  // fits in memory, not on the disk: refused before the run, unless asked for
  SmallDisk disk(1024);
  if (disk.dir.empty()) return;
  const std::string out = disk.dir + "/big.h5";
  CommandResult r = run_arisim_argv({"run", kPassive, "--duration", "1e4", "--no-progress", "-o", out});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("(--allow-large-output runs anyway)"), std::string::npos) << r.output();
  EXPECT_FALSE(fs::exists(arisim::working_path(out)));
  r = run_arisim_argv({"run", kPassive, "--duration", "1e4", "--no-progress", "--allow-large-output", "-o", out});
  EXPECT_EQ(r.status, 2) << r.output();  // then the disk fills: a clean stop, not a crash
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.output().find("no space"), std::string::npos) << r.output();
}

// A CSV written by a spreadsheet starts with a UTF-8 byte order mark: accepted
// (as YAML accepts one), the same data as without.
TEST(BadInput, CsvWithAByteOrderMarkIsAccepted) {
  const std::string csv = tmp("bom.csv"), plain = tmp("plain.csv");
  const std::string body = "time,ax,ay,az\n0.0,0.1,0,0\n0.5,0.2,0,0\n1.0,0.3,0,0\n";
  write_text(csv, "\xEF\xBB\xBF" + body);
  write_text(plain, body);
  std::vector<std::string> json;
  for (const auto& [f, yaml] : {std::pair<std::string, std::string>{csv, tmp("bom.yaml")}, {plain, tmp("plain.yaml")}}) {
    write_text(yaml, csv_scenario("bom", "1 s", f));
    const CommandResult r = run_arisim_argv({"validate", yaml});
    EXPECT_EQ(r.status, 0) << f << r.output();
    std::string j = r.out;
    const size_t k = j.find(f);
    if (k != std::string::npos) j.erase(k, f.size());  // the file names differ
    json.push_back(j.substr(j.find("\"disturbances\""), 600));
  }
  ASSERT_EQ(json.size(), 2u);
  EXPECT_EQ(json[0], json[1]);
  EXPECT_NE(json[0].find("2.9419"), std::string::npos) << json[0];  // 0.3 ug in m/s^2

}

// An inertia whose off-diagonals differ in the 12th digit passes the loader's
// symmetry check (1e-9 of the largest element) and is made exactly symmetric
// there: Simbody's Inertia(Mat33) accepts only about 1e-14, and the run once
// ended "internal error" (exit 1).  A difference in the 6th digit is refused
// with FILE:LINE: KEY, exit 2.
TEST(BadInput, InertiaAsymmetricWithinTheToleranceRunsBeyondItIsRefused) {
  auto yaml = [](double rel) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", -7.1478 * (1 + rel));
    return std::string("name: asym\n"
                       "duration: 1 s\n"
                       "orbit: {altitude: 400 km, eccentricity: 0}\n"
                       "station: {mode: prescribed, mass: 4.0e5 kg, inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}}\n"
                       "racks:\n"
                       "  - name: rack\n"
                       "    mass: 800 kg\n"
                       "    inertia:\n"
                       "      value:\n"
                       "        - [183, -0.0076831, 0.11565]\n"
                       "        - [-0.0076831, 194.99, -7.1478]\n"
                       "        - [0.11565, ") +
           b +
           ", 81.279]\n"
           "      unit: slug*ft^2\n"
           "    position: [0 m, 3 m, 1.5 m]\n"
           "umbilicals:\n"
           "  - {name: umbilical, rack: rack, k_translation: [1200 N/m, 1500 N/m, 1500 N/m],\n"
           "     k_rotation: [70 N*m/rad, 150 N*m/rad, 100 N*m/rad], point: [0 m, 0 m, -0.7 m], damping_ratio: 0.015}\n";
  };
  for (double rel : {1e-12, 1e-10}) {
    const std::string f = tmp("asym_ok.yaml"), out = tmp("asym_ok.h5");
    write_text(f, yaml(rel));
    CommandResult r = run_arisim_argv({"validate", f});
    ASSERT_EQ(r.status, 0) << rel << r.output();
    r = run_arisim_argv({"run", f, "--no-progress", "-o", out});
    ASSERT_EQ(r.status, 0) << rel << r.output();
    // the stored inertia is exactly symmetric, the mean of the two given values
    const auto j = nlohmann::json::parse(arisim::h5_read_string_attribute(out, "/", "scenario_json"));
    const auto& in = j["racks"][0]["inertia"];
    EXPECT_EQ(in[1][2].get<double>(), in[2][1].get<double>());
    const double slug_ft2 = 14.593902937206364 * 0.3048 * 0.3048;
    EXPECT_NEAR(in[1][2].get<double>(), -7.1478 * (1 + rel / 2) * slug_ft2, 1e-13);
  }
  const std::string f = tmp("asym_bad.yaml");
  write_text(f, yaml(1e-6));
  for (const std::string cmd : {"validate", "run"}) {
    std::vector<std::string> args = {cmd, f};
    if (cmd == "run") args.insert(args.end(), {"--no-progress", "-o", tmp("asym_bad.h5")});
    const CommandResult r = run_arisim_argv(args);
    EXPECT_EQ(r.status, 2) << cmd << r.output();
    EXPECT_NE(r.output().find("asym_bad.yaml:8: racks[0].inertia: inertia matrix is not symmetric"), std::string::npos)
        << r.output();
  }
  EXPECT_FALSE(fs::exists(tmp("asym_bad.h5")));
}

// An output written in place by an arisim from before working files (the
// incomplete run in FILE itself, FILE.ckpt beside it, no FILE.partial; made
// here by moving a stopped run's working file onto FILE): `--resume` continues
// it, bit-identical to the uninterrupted run; a refused resume (another
// scenario) leaves it in place, byte for byte.
TEST(Resume, AnOutputWrittenInPlaceBeforeWorkingFilesIsContinuedOrLeftAsItWas) {
  const std::string out = tmp("in_place.h5"), ref = tmp("in_place_ref.h5");
  const std::vector<std::string> run = {"run", kPassive, "--duration", "600", "--no-progress", "--checkpoint-interval",
                                        "20"};
  auto with_output = [&](const std::string& o) {
    std::vector<std::string> a = run;
    a.insert(a.end(), {"-o", o});
    return a;
  };
  ASSERT_EQ(run_arisim_argv(with_output(ref)).status, 0);
  CommandOptions opt;
  opt.signal = SIGTERM;
  opt.send_signal_when = [&](double) { return fs::exists(out + ".ckpt"); };
  const CommandResult stopped = run_arisim_argv(with_output(out), opt);
  ASSERT_EQ(stopped.status, 2) << stopped.output();
  fs::rename(arisim::working_path(out), out);  // the in-place layout
  const std::string before = bytes_of(out), ckpt = bytes_of(out + ".ckpt");

  CommandResult r = run_arisim_argv({"run", "--resume", out, kSrc + "/scenarios/rotating_disturber.yaml", "--no-progress"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("written in place by arisim"), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("it is left as it was"), std::string::npos) << r.output();
  EXPECT_EQ(bytes_of(out), before);
  EXPECT_EQ(bytes_of(out + ".ckpt"), ckpt);
  EXPECT_FALSE(fs::exists(arisim::working_path(out)));

  r = run_arisim_argv({"run", "--resume", out, "--no-progress"});
  ASSERT_EQ(r.status, 0) << r.output();
  EXPECT_NE(r.output().find("continued as " + arisim::working_path(out)), std::string::npos) << r.output();
  EXPECT_FALSE(fs::exists(arisim::working_path(out)));
  EXPECT_FALSE(fs::exists(out + ".ckpt"));
  expect_complete_run(out, 60001);
  for (const auto& d : datasets(ref)) {
    const Eigen::MatrixXd a = arisim::h5_read_matrix(out, d), b = arisim::h5_read_matrix(ref, d);
    ASSERT_EQ(a.rows(), b.rows()) << d;
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<size_t>(a.size()))) << d;
  }
}

// A CSV input of a million rows is stored as two datasets (/inputs/...), not
// spelled out in the scenario_json root attribute (it was 94 MB there); the
// resume comparison reads it back.
TEST(Recorder, AMillionRowCsvInputIsStoredAsDatasets) {
  const std::string csv = tmp("million.csv"), yaml = tmp("million.yaml"), out = tmp("million.h5");
  {
    std::ofstream f(csv);
    f << "time,ax,ay,az\n";
    char line[128];
    for (long i = 0; i < 1000000; ++i) {
      const double t = 1e-3 * static_cast<double>(i);
      std::snprintf(line, sizeof line, "%.17g,%.17g,0,%.17g\n", t, 0.1 * std::sin(0.2 * M_PI * t), 0.02 * std::cos(t));
      f << line;
    }
  }
  write_text(yaml, csv_scenario("million", "2 s", csv));
  const CommandResult r = run_arisim_argv({"run", yaml, "--no-progress", "-o", out});
  ASSERT_EQ(r.status, 0) << r.output();
  const std::string attr = arisim::h5_read_string_attribute(out, "/", "scenario_json");
  EXPECT_LT(attr.size(), 20000u);
  const Eigen::MatrixXd t = arisim::h5_read_matrix(out, "/inputs/disturbances.station.csv.t");
  const Eigen::MatrixXd a = arisim::h5_read_matrix(out, "/inputs/disturbances.station.csv.a");
  ASSERT_EQ(t.rows(), 1000000);
  ASSERT_EQ(a.rows(), 1000000);
  ASSERT_EQ(a.cols(), 3);
  EXPECT_EQ(t(999999, 0), 999.999);
  const double ug = 9.80665e-6;
  EXPECT_NEAR(a(250000, 0), 0.1 * std::sin(0.2 * M_PI * 250.0) * ug, 1e-18);
  // read back: the scenario the run was started from, number for number
  const auto j = nlohmann::json::parse(arisim::read_scenario_json(out));
  const auto& c = j["disturbances"]["station"]["csv"];
  ASSERT_EQ(c["t"].size(), 1000000u);
  EXPECT_EQ(c["t"][999999].get<double>(), 999.999);
  EXPECT_EQ(c["a"][250000][0].get<double>(), a(250000, 0));
  fs::remove(csv);
  fs::remove(out);
}

// A checkpointed row that is finite but not what the run wrote (after a kill,
// a torn chunk index can point a chunk at other data) passes every validity
// check; the checkpoint's checksum of each series' rows catches it: refused,
// nothing changed.  Untouched, the same file resumes.
TEST(Resume, AFiniteButWrongCheckpointedRowIsRefusedByItsChecksum) {
  const std::string out = tmp("checksum.h5");
  interrupted_run(out);
  const std::string work = arisim::working_path(out);
  const arisim::Checkpoint ck = arisim::read_checkpoint(arisim::checkpoint_path(out));
  ASSERT_GT(ck.samples, 10);
  ASSERT_FALSE(ck.checksums.empty());
  for (const auto& d : ck.checksums) EXPECT_EQ(d.rows, ck.samples) << d.path;
  const std::string pristine = bytes_of(work);
  // row 3 of /station/position: finite, and off by one unit in the last place
  edit_series(work, "/station/position", -1, 3, 3, [](double* v) { v[1] = std::nextafter(v[1], 1e300); });
  const std::string before = bytes_of(work), ck_before = bytes_of(arisim::checkpoint_path(out));
  CommandResult r = run_arisim_argv({"run", "--resume", out, "--no-progress"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_NE(r.output().find("are not the ones the run wrote"), std::string::npos) << r.output();
  EXPECT_EQ(bytes_of(work), before);
  EXPECT_EQ(bytes_of(arisim::checkpoint_path(out)), ck_before);
  EXPECT_FALSE(fs::exists(out));
  write_text(work, pristine);
  r = run_arisim_argv({"run", "--resume", out, "--no-progress"});
  EXPECT_EQ(r.status, 0) << r.output();
}

// A resume copies the checkpointed rows into a fresh working file before it
// writes: on a disk without room for that copy it exits 2 naming the file,
// with no signal, the working file and the checkpoint byte for byte as they
// were and no FILE.partial.tmp left; with room again, the same resume completes.
TEST(FullDisk, AResumeWithoutRoomForItsCopyChangesNothing) {
  SmallDisk disk(32 * 1024);
  if (disk.dir.empty()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root and mount rights)";
  const std::string out = disk.dir + "/resume.h5";
  interrupted_run(out);
  const std::string work = arisim::working_path(out), ck = arisim::checkpoint_path(out);
  const std::string before = bytes_of(work), ck_before = bytes_of(ck);
  disk.fill(16 * 1024);
  // (--allow-large-output: past the pre-flight estimate of the whole run, to the copy)
  CommandResult r = run_arisim_argv({"run", "--resume", out, "--no-progress", "--allow-large-output"});
  EXPECT_EQ(r.status, 2) << r.output();
  EXPECT_EQ(r.signal, 0) << r.output();
  EXPECT_NE(r.output().find(work), std::string::npos) << r.output();
  EXPECT_NE(r.output().find("no space"), std::string::npos) << r.output();
  EXPECT_EQ(bytes_of(work), before);
  EXPECT_EQ(bytes_of(ck), ck_before);
  EXPECT_FALSE(fs::exists(work + ".tmp"));
  EXPECT_FALSE(fs::exists(out));
  fs::remove(disk.dir + "/filler");
  r = run_arisim_argv({"run", "--resume", out, "--no-progress"});
  ASSERT_EQ(r.status, 0) << r.output();
  expect_complete_run(out, 40001);
  EXPECT_FALSE(fs::exists(work));
  EXPECT_FALSE(fs::exists(work + ".tmp"));
}

// A scenario text beyond 8 MiB is refused before yaml-cpp builds its tree
// (about 60 times the text: an 89 MB file took 5 GB), by validate and run.
TEST(BadInput, AScenarioTooLargeToParseInBoundedMemoryIsRefused) {
  const std::string big = tmp("too_large.yaml");
  {
    std::ofstream o(big, std::ios::binary);
    o << bytes_of(kPassive) << "\n";
    const std::string line = "# " + std::string(98, 'x') + "\n";
    for (int i = 0; i < 90000; ++i) o << line;  // 9 MB of comment lines
  }
  ASSERT_GT(fs::file_size(big), 8u << 20);
  for (const std::string cmd : {"validate", "run"}) {
    std::vector<std::string> args = {cmd, big};
    if (cmd == "run") args.insert(args.end(), {"--no-progress", "-o", tmp("too_large.h5")});
    const CommandResult r = run_arisim_argv(args);
    EXPECT_EQ(r.status, 2) << cmd << r.output();
    EXPECT_NE(r.output().find("too_large.yaml: a scenario of " + std::to_string(fs::file_size(big)) +
                              " bytes is larger than the 8388608 bytes (8 MiB) a scenario may have"),
              std::string::npos)
        << r.output();
  }
  EXPECT_FALSE(fs::exists(tmp("too_large.h5")));
}

// Numbers in messages round-trip: a duration of 4e-7 s is not "0", and
// 0.0123456789 s is not rounded to 6 digits.
TEST(BadInput, MessagesPrintNumbersThatRoundTrip) {
  const std::pair<std::string, std::string> cases[] = {{"4e-7", "over 4e-07 s simulated"},
                                                        {"0.0123456789", "over 0.0123456789 s simulated"}};
  for (const auto& [d, want] : cases) {
    const std::string out = tmp("digits.h5");
    const CommandResult r = run_arisim_argv({"run", kPassive, "--duration", d, "--no-progress", "-o", out});
    ASSERT_EQ(r.status, 0) << r.output();
    EXPECT_NE(r.output().find(want), std::string::npos) << want << "\n" << r.output();
  }
}
