// Micro-benchmarks of the kernels a run spends its time in:
//   BM_Derivative          one derivative evaluation of the baseline model
//                          (state copy, perturbed time, prescribe + realize to
//                          Acceleration), what every integrator stage costs
//   BM_SampleBody          the rack's output sample (sample_body) at one state
//   BM_OutputWrite         one full output row (OutputWriter::write) into a
//                          Recorder in /tmp (includes buffering / chunk writes)
//   BM_RecorderChunk       1024 rows x 3 columns appended + flush (one HDF5 chunk)
//   BM_Terms_*             the orbital-term pure functions (orbit/terms.hpp)
//   BM_FrameState          ReferenceOrbit::at (Kepler solve)
//   BM_ArisDerivative      one derivative evaluation of baseline_aris (controller included)
//   BM_ControllerUpdate    one ARIS controller update (xc' and the actuator forces)
//   BM_LinearizedZohStep   one exact ZOH step of the linearised baseline_aris
//   BM_ArisRealizeVelocity a baseline_aris sample's motion from Simbody (realize
//                          through Velocity, accelerations from a known udot)
//   BM_ArisClosedFormSample the same in closed form (OrbitalModel::body_motions)
//   BM_SineSumDirect/N     a sum of N sines line by line (x, v, a)
//   BM_SineSumTable/N/E    the same from its table, E evaluations per cell
//   BM_CsvRandomTime/U     a CSV record's value at random times (U: uniform grid)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include "arisim/disturbance/sine_sum.hpp"
#include "arisim/disturbance/station_motion.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/aris/discretize.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"

namespace {

using namespace arisim;

const std::string kBaseline = ARISIM_SOURCE_DIR "/scenarios/baseline_passive.yaml";

// The model is expensive to build (equilibrium solve); build it once.
const OrbitalModel& baseline_model() {
  static const Scenario sc = load_scenario(kBaseline);
  static const OrbitalModel m(sc);
  return m;
}

std::string tmp_path(const char* tag) {
  return "/tmp/arisim_bench_" + std::string(tag) + "_" + std::to_string(::getpid()) + ".h5";
}

void BM_Derivative(benchmark::State& state) {
  const OrbitalModel& m = baseline_model();
  SimTK::State s = m.initial_state();
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    s.setTime(t);  // invalidates Time stage and above: full Acceleration realization
    m.realize_acceleration(s);
    benchmark::DoNotOptimize(s.getYDot()[0]);
  }
  state.counters["ny"] = s.getNY();
}
BENCHMARK(BM_Derivative);

// The same with a fresh copy of the initial state each time (as the brief's
// "copy the initial state, perturb time" literally reads): adds a State copy.
void BM_DerivativeWithCopy(benchmark::State& state) {
  const OrbitalModel& m = baseline_model();
  double t = 0.0;
  for (auto _ : state) {
    SimTK::State s = m.initial_state();
    t += 1e-3;
    s.setTime(t);
    m.realize_acceleration(s);
    benchmark::DoNotOptimize(s.getYDot()[0]);
  }
}
BENCHMARK(BM_DerivativeWithCopy);

void BM_SampleBody(benchmark::State& state) {
  const OrbitalModel& m = baseline_model();
  SimTK::State s = m.initial_state();
  s.setTime(0.37);
  m.realize_acceleration(s);
  const int rack = m.body_index("rack");
  const FrameState fs = m.orbit().at(s.getTime());
  const TermSwitches on = specific_force_terms(m.scenario());
  const RealizedSample smp(m, s);
  for (auto _ : state) {
    BodySample o = sample_body(m, rack, smp, fs, on);
    benchmark::DoNotOptimize(o.specific_force_cm.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_SampleBody);

void BM_OutputWrite(benchmark::State& state) {
  const OrbitalModel& m = baseline_model();
  SimTK::State s = m.initial_state();
  s.setTime(0.37);
  m.realize_acceleration(s);
  const std::string path = tmp_path("output");
  {
    Recorder rec(path, RecorderInfo{"bench", "bench", "", "{}", "full"}, m.scenario().output.chunk);
    OutputWriter out(m, rec);
    const RealizedSample smp(m, s);
    for (auto _ : state) out.write(smp);
    rec.finish(true, "bench");
  }
  std::remove(path.c_str());
}
BENCHMARK(BM_OutputWrite);

void BM_RecorderChunk(benchmark::State& state) {
  const int rows = 1024;
  const std::string path = tmp_path("chunk");
  {
    Recorder rec(path, RecorderInfo{"bench", "bench", "", "{}", "full"}, rows);
    const int id = rec.add_series("/bench/values", 3, "m", "LVLH");
    double row[3] = {1.0, 2.0, 3.0};
    for (auto _ : state) {
      for (int i = 0; i < rows; ++i) {
        row[0] += 1.0;
        rec.append(id, row);
      }
      rec.flush();
    }
    rec.finish(true, "bench");
  }
  std::remove(path.c_str());
  state.SetItemsProcessed(state.iterations() * rows);
  state.SetBytesProcessed(state.iterations() * rows * 3 * static_cast<int64_t>(sizeof(double)));
}
BENCHMARK(BM_RecorderChunk)->Unit(benchmark::kMicrosecond);

// --- orbital terms (pure functions) -----------------------------------------
struct TermInputs {
  FrameState fs;
  Vec3 p{0.3, 2.9, 1.4}, v{1e-3, -2e-4, 5e-4}, w{1e-4, -2e-5, 3e-5};
  Mat3 I;
  TermInputs() {
    fs = baseline_model().orbit().at(12.5);
    I << 248.1, -0.01, 0.16, -0.01, 264.4, -9.69, 0.16, -9.69, 110.2;
  }
};
const TermInputs& inputs() {
  static const TermInputs in;
  return in;
}

#define ARISIM_TERM_BENCH(NAME, EXPR)          \
  void BM_Terms_##NAME(benchmark::State& st) { \
    const TermInputs& in = inputs();           \
    Vec3 p = in.p;                             \
    for (auto _ : st) {                        \
      benchmark::DoNotOptimize(p.data());      \
      Vec3 r = EXPR;                           \
      benchmark::DoNotOptimize(r.data());      \
    }                                          \
  }                                            \
  BENCHMARK(BM_Terms_##NAME);

ARISIM_TERM_BENCH(Tidal, tidal_force(250.0, p, in.fs))
ARISIM_TERM_BENCH(Centripetal, centripetal_force(250.0, p, in.fs))
ARISIM_TERM_BENCH(Coriolis, coriolis_force(250.0, in.v, in.fs))
ARISIM_TERM_BENCH(Tangential, tangential_force(250.0, p, in.fs))
ARISIM_TERM_BENCH(GravityGradientTorque, gravity_gradient_torque(in.I, p, in.fs))
ARISIM_TERM_BENCH(GravityGradientForce, gravity_gradient_force(in.I, p, in.fs))
ARISIM_TERM_BENCH(RotationalCoupling, rotational_coupling_torque(in.I, in.w, in.fs))
ARISIM_TERM_BENCH(OrbitalAccelerationAll, orbital_acceleration(p, in.v, in.fs, TermSwitches{}))

void BM_FrameState(benchmark::State& st) {
  const ReferenceOrbit& orbit = baseline_model().orbit();
  double t = 0.0;
  for (auto _ : st) {
    t += 1e-3;
    FrameState fs = orbit.at(t);
    benchmark::DoNotOptimize(fs.omega.data());
  }
}
BENCHMARK(BM_FrameState);

// --- the ARIS closed loop (baseline_aris)
const OrbitalModel& aris_model() {
  static const Scenario sc = load_scenario(ARISIM_SOURCE_DIR "/scenarios/baseline_aris.yaml");
  static const OrbitalModel m(sc);
  return m;
}

// One derivative evaluation of baseline_aris: the Simbody model with the
// controller force element (74 states, xc' in realizeAcceleration).
void BM_ArisDerivative(benchmark::State& state) {
  const OrbitalModel& m = aris_model();
  SimTK::State s = m.initial_state();
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    s.setTime(t);
    m.realize_acceleration(s);
    benchmark::DoNotOptimize(s.getYDot()[0]);
  }
  state.counters["ny"] = s.getNY();
}
BENCHMARK(BM_ArisDerivative);

// One controller update as the force element does it: xc' = A xc + B [a6; zrel]
// (74 x 74 and 74 x 12, dense) and the actuator forces u = C_u xc + D_uz zrel.
void BM_ControllerUpdate(benchmark::State& state) {
  const aris::Lti& c = aris_model().aris()->setup().controller.ss;
  const Eigen::VectorXd xc = Eigen::VectorXd::Random(c.states());
  const Eigen::VectorXd in = Eigen::VectorXd::Random(12);
  Eigen::VectorXd xd(c.states()), u(8);
  for (auto _ : state) {
    xd.noalias() = c.A * xc + c.B * in;
    u.noalias() = c.C.topRows(8) * xc + c.D.block(0, 6, 8, 6) * in.tail(6);
    benchmark::DoNotOptimize(xd.data());
    benchmark::DoNotOptimize(u.data());
  }
  state.counters["states"] = c.states();
}
BENCHMARK(BM_ControllerUpdate);

// One exact (ZOH) step of the linearised baseline_aris (98 states, 6 inputs):
// what `arisim run --model linearized` spends per output sample on the state.
void BM_LinearizedZohStep(benchmark::State& state) {
  static const Scenario sc = load_scenario(ARISIM_SOURCE_DIR "/scenarios/baseline_aris.yaml");
  static const linear::FullLinearModel lm = linear::linearize_full(sc);
  static const aris::HoldStep d = aris::zoh(lm.ss.A, lm.ss.B.leftCols(6), 0.01);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(lm.ss.A.rows()), xn(x.size());
  const Eigen::VectorXd u = Eigen::VectorXd::Random(6) * 1e-6;
  for (auto _ : state) {
    xn.noalias() = d.Ad * x + d.Bd * u;
    x.swap(xn);
    benchmark::DoNotOptimize(x.data());
  }
  state.counters["states"] = static_cast<double>(x.size());
}
BENCHMARK(BM_LinearizedZohStep);

// One evaluation (x, v, a) of a sum of N sines, 0.05-10 Hz, at times advancing
// as an integrator's do: BM_SineSumDirect line by line (how every sum of sines
// was evaluated before the table), BM_SineSumTable from the table
// (disturbance/sine_sum.hpp), its second argument the evaluations per cell
// (one period of the 10 Hz line): 60 is dopri5 on a 10 Hz input (about 9 steps
// of 6 stages and 1 of output per period), 2 an output sample just above the
// Nyquist rate (the least a scenario may ask). The block computations are in
// the time per evaluation.
std::vector<SineSum::Line> bench_lines(long n) {
  std::vector<SineSum::Line> lines;
  for (long k = 0; k < n; ++k) {
    const double f = n == 1 ? 10.0 : 0.05 * std::pow(200.0, static_cast<double>(k) / static_cast<double>(n - 1));
    lines.push_back({1.0, 1e-6, 2.0 * M_PI * f, 0.7 * static_cast<double>(k)});
  }
  return lines;
}

void BM_SineSumDirect(benchmark::State& state) {
  const SineSum s(bench_lines(state.range(0)), SineSum::Mode::Direct);
  const double dt = 0.1 / 60.0;
  double t = 0.0;
  for (auto _ : state) {
    t += dt;
    benchmark::DoNotOptimize(s.direct_sum(t));
  }
}
BENCHMARK(BM_SineSumDirect)->RangeMultiplier(10)->Range(1, 10000);

void BM_SineSumTable(benchmark::State& state) {
  const SineSum s(bench_lines(state.range(0)), SineSum::Mode::Table);
  const double dt = s.cell_width() / static_cast<double>(state.range(1));
  double t = 0.0;
  for (auto _ : state) {
    t += dt;
    benchmark::DoNotOptimize(s.at(t));
  }
  state.counters["blocks"] = s.blocks_computed();
}
BENCHMARK(BM_SineSumTable)->ArgsProduct({{1, 10, 100, 1000, 10000}, {60, 2}});

// One station translation from a measured CSV record of 10^6 samples at 1 kHz,
// at random times (a checkpoint resume, a sweep of sample times): the cell by
// index arithmetic on the uniform grid (argument 1), or on a jittered grid by
// the walk from the last cell and bisection (argument 0, what every record did
// before).
void BM_CsvRandomTime(benchmark::State& state) {
  StationMotionSpec spec;
  CsvSeriesSpec csv;
  std::mt19937 gen(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int i = 0; i < 1000000; ++i) {
    csv.t.push_back(1e-3 * (i + (state.range(0) || i == 0 ? 0.0 : jitter(gen))));
    csv.a.push_back(Vec3(1e-6, 0.0, 0.0) * std::sin(0.01 * i));
  }
  spec.csv = csv;
  const StationMotion m(spec);
  std::uniform_real_distribution<double> when(0.0, 999.0);
  std::vector<double> times(4096);
  for (double& t : times) t = when(gen);
  size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(m.translation(times[i++ & 4095]));
}
BENCHMARK(BM_CsvRandomTime)->Arg(0)->Arg(1);

}  // namespace

BENCHMARK_MAIN();

// Target: the full 6-input x 6-output frequency response at 300
// frequencies, the linearisation of the full Simbody model included, <= 0.2 s.
void BM_FullFreqResp6x6At300(benchmark::State& state) {
  const arisim::Scenario sc =
      arisim::load_scenario(kBaseline);
  const std::vector<double> f = arisim::linear::logspace_hz(1e-3, 10.0, 300);
  for (auto _ : state) {
    const arisim::linear::FullLinearModel lm = arisim::linear::linearize_full(sc);
    const arisim::linear::FreqRespSolver solver(lm.ss);
    auto all = solver.all(f);
    benchmark::DoNotOptimize(all);
  }
}
BENCHMARK(BM_FullFreqResp6x6At300)->Unit(benchmark::kMillisecond);

// An output sample of baseline_aris with output.accelerations = interpolated,
// two ways: Simbody realized through Velocity plus the body accelerations from
// a known udot (what a model without a closed form needs), and the closed-form
// kinematics (OrbitalModel::body_motions, no Simbody at all).
void BM_ArisRealizeVelocity(benchmark::State& state) {
  const OrbitalModel& m = aris_model();
  SimTK::State s = m.initial_state();
  SimTK::Vector udot(s.getNU(), 0.0);
  SimTK::Vector_<SimTK::SpatialVec> A;
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    s.setTime(t);
    m.realize_velocity(s);
    body_accelerations(m.matter(), s, udot, A);
    benchmark::DoNotOptimize(A[1][0][0]);
  }
}
BENCHMARK(BM_ArisRealizeVelocity);

void BM_ArisClosedFormSample(benchmark::State& state) {
  const OrbitalModel& m = aris_model();
  const SimTK::State& s0 = m.initial_state();
  std::vector<double> y(s0.getNY()), yd(s0.getNY(), 1e-6);
  for (int i = 0; i < s0.getNY(); ++i) y[i] = s0.getY()[i];
  std::vector<BodyMotion> motion;
  double t = 0.0;
  for (auto _ : state) {
    t += 1e-3;
    m.body_motions(t, y.data(), yd.data(), motion);
    benchmark::DoNotOptimize(motion[1].A_GB[0][0]);
  }
}
BENCHMARK(BM_ArisClosedFormSample);
