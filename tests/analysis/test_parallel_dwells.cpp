// Sine dwells on threads (analysis/parallel.hpp: for_each_index, dwell_map;
// linear::SineOptions::map_dwells; RmeOptions::jobs): the same numbers bit for
// bit as one after the other, the serial loop's error when a dwell fails, and
// a stop signal ends every running dwell.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "arisim/analysis/parallel.hpp"
#include "arisim/analysis/rme.hpp"
#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/error.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "rme_fixture.hpp"

using namespace arisim;
using namespace arisim::analysis;

namespace {

Scenario baseline_aris() { return load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml"); }

// equal bit for bit (NaN equal to the same NaN)
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!same_bits(a[i], b[i])) return false;
  return true;
}

// Clears the stop flag however the test ends.
struct StopFlagReset {
  ~StopFlagReset() { g_stop_signal.store(0); }
};

}  // namespace

// ============================================================== the queue

TEST(ForEachIndex, EveryIndexOnceInAnyOrderResultsInIndexOrder) {
  for (int jobs : {1, 2, 3, 8}) {
    std::mutex mu;
    std::multiset<size_t> seen;
    const std::vector<double> r = parallel_map<double>(jobs, 37, [&](size_t i) {
      {
        const std::lock_guard<std::mutex> lock(mu);
        seen.insert(i);
      }
      return 0.5 * static_cast<double>(i * i);
    });
    ASSERT_EQ(r.size(), 37u);
    ASSERT_EQ(seen.size(), 37u);
    for (size_t i = 0; i < 37; ++i) {
      EXPECT_EQ(seen.count(i), 1u) << i;
      EXPECT_EQ(r[i], 0.5 * static_cast<double>(i * i)) << i;
    }
  }
  EXPECT_TRUE(parallel_map<double>(2, 0, [](size_t) { return 1.0; }).empty());
}

// Two tasks fail: index 5 at once, index 3 later.  The exception is index 3's
// (the one a loop over i meets first) and no index is handed out after a
// failure but those already running.
TEST(ForEachIndex, LowestFailedIndexIsRethrownAndTheRestIsNotStarted) {
  std::atomic<int> started{0};
  try {
    for_each_index(2, 1000, [&](size_t i) {
      ++started;
      if (i == 3) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        throw std::runtime_error("task 3");
      }
      if (i == 5) throw std::runtime_error("task 5");
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 3");
  }
  EXPECT_LT(started.load(), 20) << "indices were handed out after the failure";
  // the serial path: the first failure ends the loop
  started = 0;
  EXPECT_THROW(for_each_index(1, 1000,
                              [&](size_t i) {
                                ++started;
                                if (i == 3) throw std::runtime_error("task 3");
                              }),
               std::runtime_error);
  EXPECT_EQ(started.load(), 4);
}

// ============================================================== freqresp --method sine

// The sine dwell station.accel.x -> rack.accel.x on baseline_aris, every
// orbital term on: --jobs 2 gives the serial numbers bit for bit, and both are
// the linearised full model's response to 0.05 dB / 0.5 deg (the check of
// tests/linear SineDwell.AgreesWithLinearisation).
TEST(ParallelDwells, FreqrespSineTwoJobsIsTheSerialResultBitForBit) {
  const Scenario sc = baseline_aris();
  const int in = linear::parse_input_name("station.accel.x"), out = linear::parse_output_name("rack.accel.x");
  const std::vector<double> f = {0.0691, 0.2, 0.5, 1.0, 2.0};
  linear::SineOptions so;
  so.min_fit_time = 10.0;
  const linear::SineDwellResult serial = analysis::sine_dwell(sc, in, out, f, {}, so);
  so.map_dwells = dwell_map(2);
  std::vector<double> order;  // on_point: one call per dwell, as they finish
  so.on_point = [&](const linear::SineDwellPoint& p) { order.push_back(p.frequency_hz); };
  const linear::SineDwellResult par = analysis::sine_dwell(sc, in, out, f, {}, so);
  ASSERT_EQ(par.points.size(), f.size());
  EXPECT_EQ(order.size(), f.size());
  EXPECT_TRUE(same_bits(serial.resp.frequency_hz, par.resp.frequency_hz));
  EXPECT_TRUE(same_bits(serial.resp.magnitude, par.resp.magnitude));
  EXPECT_TRUE(same_bits(serial.resp.magnitude_db, par.resp.magnitude_db));
  EXPECT_TRUE(same_bits(serial.resp.phase_deg, par.resp.phase_deg));
  for (size_t k = 0; k < f.size(); ++k) {
    EXPECT_TRUE(same_bits(serial.points[k].h.real(), par.points[k].h.real())) << f[k];
    EXPECT_TRUE(same_bits(serial.points[k].h.imag(), par.points[k].h.imag())) << f[k];
    EXPECT_TRUE(same_bits(serial.points[k].residual_rel, par.points[k].residual_rel)) << f[k];
    EXPECT_TRUE(same_bits(serial.points[k].dc, par.points[k].dc)) << f[k];
    EXPECT_EQ(serial.points[k].periods, par.points[k].periods);
  }
  EXPECT_EQ(serial.notes, par.notes);
  const linear::FullLinearModel lin = linear::linearize_full(sc);
  const linear::FreqResp l = linear::FreqRespSolver(lin.ss).response(in, out, f);
  for (size_t k = 0; k < f.size(); ++k) {
    EXPECT_LT(std::abs(par.resp.magnitude_db[k] - l.magnitude_db[k]), 0.05) << f[k];
    EXPECT_LT(std::abs(std::remainder(par.resp.phase_deg[k] - l.phase_deg[k], 360.0)), 0.5) << f[k];
  }
}

// A dwell that fails (here its start) ends the run with that dwell's error,
// as the serial loop does; with two failing dwells, the lower frequency's.
TEST(ParallelDwells, AFailedDwellEndsTheRunWithTheSerialError) {
  const Scenario sc = baseline_aris();
  const std::vector<double> f = {1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5, 2.75};
  std::atomic<int> started{0};
  linear::SineOptions so;
  so.fit_periods = 2;
  so.start = [&](Scenario&, ModelStart&, double fh, double) {  // from rest, but dwells 1 and 3 fail
    ++started;
    if (fh == f[1]) throw RunError("dwell at 1.25 Hz failed");
    if (fh == f[3]) throw RunError("dwell at 1.75 Hz failed");
  };
  std::string serial_error, parallel_error;
  try {
    analysis::sine_dwell(sc, 0, 0, f, {}, so);
  } catch (const RunError& e) {
    serial_error = e.what();
  }
  EXPECT_EQ(started.load(), 2);
  started = 0;
  so.map_dwells = dwell_map(2);
  try {
    analysis::sine_dwell(sc, 0, 0, f, {}, so);
  } catch (const RunError& e) {
    parallel_error = e.what();
  }
  EXPECT_EQ(serial_error, "dwell at 1.25 Hz failed");
  EXPECT_EQ(parallel_error, serial_error);
  EXPECT_LE(started.load(), 3) << "dwells were started after the failure";
}

// Ctrl-C (the stop flag the signal handler sets) while two dwells run: both
// stop at their next step, no further dwell starts, the run ends with the
// "interrupted" error as the serial one does, and the dwells finished before
// are the serial numbers (nothing finished is lost from the progress output).
TEST(ParallelDwells, StopSignalEndsEveryRunningDwell) {
  const StopFlagReset reset;
  const Scenario sc = baseline_aris();
  const std::vector<double> f = {1.0, 1.1, 1.2, 1.3, 1.4, 1.5, 1.6, 1.7, 1.8, 1.9};
  linear::SineOptions so;
  so.min_fit_time = 20.0;
  const linear::SineDwellResult serial = analysis::sine_dwell(sc, 0, 0, {f[0], f[1]}, {}, so);
  so.map_dwells = dwell_map(2);
  std::vector<linear::SineDwellPoint> done;
  so.on_point = [&](const linear::SineDwellPoint& p) {
    done.push_back(p);
    g_stop_signal.store(SIGINT);  // as on_stop_signal does
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::string error;
  try {
    analysis::sine_dwell(sc, 0, 0, f, {}, so);
  } catch (const RunError& e) {
    error = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(error.find("interrupted"), std::string::npos) << error;
  ASSERT_GE(done.size(), 1u);
  EXPECT_LE(done.size(), 2u) << "dwells went on after the stop";
  for (const auto& p : done) {
    const size_t k = p.frequency_hz == f[0] ? 0 : 1;
    ASSERT_EQ(p.frequency_hz, f[k]);
    EXPECT_TRUE(same_bits(p.h.real(), serial.points[k].h.real()));
    EXPECT_TRUE(same_bits(p.h.imag(), serial.points[k].h.imag()));
  }
  std::printf("stopped after %zu of %zu dwells, %.2f s\n", done.size(), f.size(), wall);
}

// ============================================================== rme

// rme on the RME fixture with an amplitude-dependent umbilical, two axes, one
// band (both dwell lists: nominal and amplitude-dependent umbilical), orbital
// terms off: --jobs 2 and 3 give the serial result bit for bit (the JSON too),
// and the full model is the thesis closed loop to 0.1 dB (the check of
// Rme.FullModelAgreesWithThesisModelWithTermsOff).
TEST(ParallelDwells, RmeJobsGiveTheSerialResultBitForBit) {
  Scenario s = test::rme_fixture();
  for (const auto& info : kTermTable) s.terms.*info.flag = false;
  AmplitudeDependenceSpec ad;
  ad.small_motion_factor = 2.0;
  ad.transition = 1e-3;
  for (auto& u : s.umbilicals) u.amplitude_dependence = ad;
  RmeOptions o;
  o.bands = {2};
  o.axes = {0, 2};
  o.settle_min = 10.0;
  o.fit_min = 20.0;
  int lines = 0;
  o.progress = [&](const std::string&) { ++lines; };
  const RmeResult r1 = rme_compare(s, o);
  const int serial_lines = lines;
  ASSERT_TRUE(r1.has_amplitude);
  for (int jobs : {2, 3}) {
    lines = 0;
    o.jobs = jobs;
    const RmeResult rj = rme_compare(s, o);
    EXPECT_EQ(lines, serial_lines);
    ASSERT_EQ(rj.axes.size(), r1.axes.size());
    for (size_t a = 0; a < r1.axes.size(); ++a) {
      EXPECT_TRUE(same_bits(r1.axes[a].full_db, rj.axes[a].full_db)) << jobs << " " << r1.axes[a].axis;
      EXPECT_TRUE(same_bits(r1.axes[a].amplitude_full_db, rj.axes[a].amplitude_full_db)) << jobs;
      EXPECT_TRUE(same_bits(r1.axes[a].thesis_db, rj.axes[a].thesis_db)) << jobs;
      EXPECT_TRUE(same_bits(r1.axes[a].rms_full, rj.axes[a].rms_full)) << jobs;
      EXPECT_TRUE(same_bits(r1.axes[a].rms_amplitude_full, rj.axes[a].rms_amplitude_full)) << jobs;
    }
    EXPECT_EQ(rme_json(r1, "fixture"), rme_json(rj, "fixture")) << jobs;
  }
  EXPECT_GT(serial_lines, 0);
  for (const auto& a : r1.axes) {
    ASSERT_EQ(a.full_db.size(), 1u);
    ASSERT_EQ(a.amplitude_full_db.size(), 1u);
    EXPECT_TRUE(std::isfinite(a.amplitude_full_db[0]));
    EXPECT_NEAR(a.full_db[0], a.thesis_db[0], 0.1) << a.axis;
  }
}
