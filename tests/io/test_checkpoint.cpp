// The pieces of checkpoint/resume on their own: the checkpoint file round
// trip (exact doubles, strings, overrides) and the recorder reopened at a
// checkpoint (series cut back, a file of another run refused).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "arisim/error.hpp"
#include "arisim/io/checkpoint.hpp"
#include "arisim/io/recorder.hpp"

namespace fs = std::filesystem;
using arisim::Checkpoint;
using arisim::Recorder;

namespace {
std::string tmp(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("arisim_ckpt_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return (d / name).string();
}

arisim::RecorderInfo info() {
  arisim::RecorderInfo i;
  i.program_version = "test";
  i.model = "full";
  return i;
}
}  // namespace

TEST(Checkpoint, RoundTripIsExact) {
  Checkpoint c;
  c.output_file = "out.h5";
  c.scenario_file = "dir/s.yaml";
  c.scenario_yaml = "name: x\nduration: 5 s\n";
  c.overrides = {"racks[0].mass=30 slug", "terms.coriolis=false"};
  c.scenario_json = "{\"name\": \"x\"}";
  c.model = "full";
  c.time = 0.1 * 3;  // not a short decimal
  c.y = {1.0 / 3.0, -0.0, std::numeric_limits<double>::denorm_min(), 6.02214076e23, -1e-300};
  c.next_sample = 41;
  c.samples = 41;
  c.steps = 123456789;
  c.rejected = 7;
  c.evaluations = 987654321;
  const std::string p = tmp("a.ckpt");
  arisim::write_checkpoint(p, c);
  EXPECT_FALSE(fs::exists(p + ".tmp"));
  const Checkpoint r = arisim::read_checkpoint(p);
  EXPECT_EQ(r.output_file, c.output_file);
  EXPECT_EQ(r.scenario_file, c.scenario_file);
  EXPECT_EQ(r.scenario_yaml, c.scenario_yaml);
  EXPECT_EQ(r.overrides, c.overrides);
  EXPECT_EQ(r.scenario_json, c.scenario_json);
  EXPECT_EQ(r.model, c.model);
  EXPECT_EQ(r.time, c.time);
  ASSERT_EQ(r.y.size(), c.y.size());
  for (size_t i = 0; i < c.y.size(); ++i) {
    EXPECT_EQ(r.y[i], c.y[i]) << i;
    EXPECT_EQ(std::signbit(r.y[i]), std::signbit(c.y[i])) << i;
  }
  EXPECT_EQ(r.next_sample, c.next_sample);
  EXPECT_EQ(r.samples, c.samples);
  EXPECT_EQ(r.steps, c.steps);
  EXPECT_EQ(r.rejected, c.rejected);
  EXPECT_EQ(r.evaluations, c.evaluations);
  // a second checkpoint replaces the first
  c.time = 0.6;
  c.overrides.clear();
  arisim::write_checkpoint(p, c);
  const Checkpoint r2 = arisim::read_checkpoint(p);
  EXPECT_EQ(r2.time, 0.6);
  EXPECT_TRUE(r2.overrides.empty());
}

TEST(Checkpoint, MissingOrForeignFileIsInputErrorNamingIt) {
  const std::string missing = tmp("none.ckpt");
  try {
    arisim::read_checkpoint(missing);
    FAIL();
  } catch (const arisim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(missing), std::string::npos) << e.what();
  }
  const std::string other = tmp("other.h5");
  {
    Recorder rec(other, info(), 4);
    rec.finish(true, "ok");
  }
  EXPECT_THROW(arisim::read_checkpoint(other), arisim::InputError);
}

// Reopened at 6 rows, every series is cut back to 6 and continues from there.
TEST(Checkpoint, RecorderResumeCutsSeriesAndContinues) {
  const std::string p = tmp("resume.h5");
  double row[3];
  {
    Recorder rec(p, info(), 4);
    const int t = rec.add_series("/time", 1, "s", "");
    const int x = rec.add_series("/rack/position", 3, "m", "lvlh");
    for (int k = 0; k < 10; ++k) {
      const double tk = k;
      row[0] = k, row[1] = 10 * k, row[2] = 100 * k;
      rec.append(t, &tk);
      rec.append(x, row);
    }
    rec.finish(false, "interrupted");
  }
  {
    Recorder rec(p, Recorder::Resume{6, {}}, 4);  // continues the working file p.partial
    EXPECT_EQ(arisim::h5_read_number_attribute(arisim::working_path(p), "/", "complete").value_or(-1), 0.0);
    const int t = rec.add_series("/time", 1, "s", "");
    const int x = rec.add_series("/rack/position", 3, "m", "lvlh");
    EXPECT_EQ(rec.rows(t), 6);
    for (int k = 6; k < 13; ++k) {
      const double tk = k + 0.5;  // marks the rows written after the resume
      row[0] = tk, row[1] = 10 * tk, row[2] = 100 * tk;
      rec.append(t, &tk);
      rec.append(x, row);
    }
    rec.finish(true, "complete");
  }
  const Eigen::MatrixXd t = arisim::h5_read_matrix(p, "/time"), x = arisim::h5_read_matrix(p, "/rack/position");
  ASSERT_EQ(t.rows(), 13);
  ASSERT_EQ(x.rows(), 13);
  for (int k = 0; k < 13; ++k) {
    const double want = k < 6 ? k : k + 0.5;
    EXPECT_EQ(t(k, 0), want) << k;
    EXPECT_EQ(x(k, 2), 100 * want) << k;
  }
  EXPECT_EQ(arisim::h5_read_string_attribute(p, "/rack/position", "units"), "m");
  EXPECT_EQ(arisim::h5_read_number_attribute(p, "/", "complete").value_or(-1), 1.0);
}

TEST(Checkpoint, RecorderResumeRefusesAFileOfAnotherRun) {
  const std::string p = tmp("foreign.h5");
  {
    Recorder rec(p, info(), 4);
    const int t = rec.add_series("/time", 1, "s", "");
    const double v = 0;
    rec.append(t, &v);
    rec.finish(false, "interrupted");
  }
  {
    Recorder rec(p, Recorder::Resume{1, {}}, 4);
    EXPECT_THROW(rec.add_series("/time", 2, "s", ""), arisim::RunError);          // other width
    EXPECT_THROW(rec.add_series("/rack/position", 3, "m", ""), arisim::RunError);  // not in the file
  }
  {
    Recorder rec(p, Recorder::Resume{5, {}}, 4);
    EXPECT_THROW(rec.add_series("/time", 1, "s", ""), arisim::RunError);  // fewer rows than the checkpoint
  }
  EXPECT_THROW(Recorder(tmp("nofile.h5"), Recorder::Resume{0, {}}, 4), arisim::RunError);
}
