#include "arisim/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <memory>

#include "arisim/error.hpp"
#include "arisim/integrate/dopri5.hpp"
#include "arisim/integrate/ode_solver.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/version.hpp"

namespace arisim {

std::atomic<int> g_stop_signal{0};

namespace {
extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }
}  // namespace

void install_stop_signal_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

Simulator::Simulator(const OrbitalModel& model) : m_(model) {
  const auto& st = model.initial_state();
  const auto& spec = model.scenario().integrator;
  const int nq = st.getNQ(), nu = st.getNU();
  atol_.assign(nq + nu, spec.accuracy * spec.length_scale);
  // per mobilizer: rotational coordinates first, then translational (Free, Bushing, Pin)
  for (const auto& b : model.bodies()) {
    const auto& mb = b.term.mobod;
    const int q0 = mb.getFirstQIndex(st), nqb = mb.getNumQ(st);
    const int u0 = mb.getFirstUIndex(st), nub = mb.getNumU(st);
    const int nrot = b.kind == "rotor" ? 1 : 3;
    for (int j = 0; j < nqb; ++j)
      atol_[q0 + j] = spec.accuracy * (j < nrot ? spec.angle_scale : spec.length_scale);
    for (int j = 0; j < nub; ++j)
      atol_[nq + u0 + j] = spec.accuracy * (j < nrot ? spec.angle_scale : spec.length_scale) / spec.time_scale;
  }
  // auxiliary states z (the ARIS controller's): their own scales, see ArisForceImpl::state_atol
  atol_.resize(st.getNY(), spec.accuracy);
  if (const ArisForceImpl* a = model.aris()) {
    const std::vector<double> za = a->state_atol(spec.accuracy);
    const int y0 = a->y_start(st);
    for (size_t i = 0; i < za.size(); ++i) atol_[y0 + i] = za[i];
  }
}

void Simulator::check_finite(const SimTK::State& s) const {
  const bool have_udot = s.getSystemStage() >= SimTK::Stage::Acceleration;
  for (const auto& b : m_.bodies()) {
    const auto& mb = b.term.mobod;
    bool ok = true;
    for (int j = 0; j < mb.getNumQ(s); ++j) ok = ok && std::isfinite(mb.getOneQ(s, j));
    for (int j = 0; j < mb.getNumU(s); ++j) {
      ok = ok && std::isfinite(mb.getOneU(s, SimTK::MobilizerUIndex(j)));
      if (have_udot) ok = ok && std::isfinite(mb.getOneUDot(s, SimTK::MobilizerUIndex(j)));
    }
    if (!ok)
      throw RunError("NaN or Inf in the state or acceleration of body '" + b.name + "' at t = " +
                     std::to_string(s.getTime()) + " s");
  }
}

SimulationStats Simulator::run(double t_end, double dt_out, const std::function<void(const SimTK::State&)>& on_sample,
                               const std::function<void(double)>& on_progress) {
  const auto& spec = m_.scenario().integrator;
  SimTK::State s = m_.initial_state();
  const int ny = s.getNY();
  auto load = [&](double t, const double* y) {
    SimTK::Vector& Y = s.updY();
    for (int i = 0; i < ny; ++i) Y[i] = y[i];
    s.setTime(t);
    try {
      m_.realize_acceleration(s);
    } catch (const RunError&) {
      throw;
    } catch (const std::exception& e) {  // Simbody's own checks (a NaN inertia, a singular mass matrix)
      check_finite(s);
      throw RunError("the dynamics failed at t = " + std::to_string(t) + " s: " + e.what());
    }
  };
  auto rhs = [&](double t, const double* y, double* dy) {
    load(t, y);
    const SimTK::Vector& Yd = s.getYDot();
    for (int i = 0; i < ny; ++i) dy[i] = Yd[i];
  };
  std::vector<double> y(ny), yi(ny);
  for (int i = 0; i < ny; ++i) y[i] = s.getY()[i];
  SimulationStats st;
  auto emit = [&](double t, const std::vector<double>& yv) {
    load(t, yv.data());
    check_finite(s);
    on_sample(s);
    ++st.samples;
  };
  auto check_signal = [&](double t) {
    if (g_stop_signal.load())
      throw RunError("interrupted by signal " + std::to_string(g_stop_signal.load()) + " at t = " +
                     std::to_string(t) + " s");
  };
  const long n_out = static_cast<long>(std::floor(t_end / dt_out + 1e-9));
  // loads that jump (steps, impulses) split the run: the integrators stop at
  // each jump and restart after it, so that no step straddles one
  std::vector<double> stops = m_.load_breakpoints(t_end);
  // a sampled ARIS controller (discrete, or with held sensor noise) updates its
  // held z states at its sample instants: the integrators stop there too
  const ArisForceImpl* aris = m_.aris();
  const std::vector<double> samples = aris ? aris->sample_times(t_end) : std::vector<double>{};
  size_t next_sample = 0;
  auto sample_at = [&](double t, std::vector<double>& yv) {
    if (next_sample >= samples.size() || std::abs(samples[next_sample] - t) > 1e-9 * std::max(1.0, t)) return;
    ++next_sample;
    load(t, yv.data());
    const Eigen::VectorXd z = aris->sample_update(s);
    const int z0 = aris->y_start(s);
    for (Eigen::Index i = 0; i < z.size(); ++i) yv[z0 + i] = z[i];
  };
  if (!samples.empty()) {
    if (spec.method == "rkm" || spec.method == "cpodes")
      throw InputError(m_.scenario().source_file, 0, "integrator.method",
                       "a sampled ARIS controller (aris.controller.sample_rate or accelerometer noise) needs dopri5 "
                       "or a SUNDIALS method");
    stops.insert(stops.end(), samples.begin() + 1, samples.end());
    std::sort(stops.begin(), stops.end());
    stops.erase(std::unique(stops.begin(), stops.end(),
                            [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, a); }),
                stops.end());
    sample_at(0.0, y);
  }
  stops.push_back(t_end);
  emit(0.0, y);
  if (spec.method == "dopri5") {
    Dopri5 ode([&](double t, const std::vector<double>& yy, std::vector<double>& dy) {
      dy.resize(ny);
      rhs(t, yy.data(), dy.data());
    }, atol_, spec.accuracy, spec.max_step);
    long k = 1;
    double lo = 0.0;
    for (double hi : stops) {
      m_.set_load_window(lo, hi);
      std::vector<double> y_lo = lo == 0.0 ? y : ode.y();
      if (lo > 0.0) sample_at(lo, y_lo);
      ode.reset(lo, y_lo);
      ode.set_limit(hi);
      while (ode.t() < hi) {
        check_signal(ode.t());
        try {
          ode.step();
        } catch (const RunError&) {
          check_finite(s);
          throw;
        }
        while (k <= n_out && k * dt_out <= ode.t() + 1e-12) {
          ode.interpolate(k * dt_out, yi);
          emit(k * dt_out, yi);
          ++k;
        }
        if (on_progress) on_progress(ode.t());
      }
      lo = hi;
    }
    m_.set_load_window(-1e300, 1e300);
    st.steps = ode.steps();
    st.rejected = ode.rejected();
    st.evaluations = ode.evaluations();
    st.t_end = ode.t();
    return st;
  }
  if (spec.method == "rkm" || spec.method == "cpodes") {
    // Simbody's own integrators (its error weights, not ours: see docs/performance.md)
    std::unique_ptr<SimTK::Integrator> integ;
    if (spec.method == "rkm") integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(m_.system());
    else integ = std::make_unique<SimTK::CPodesIntegrator>(m_.system(), SimTK::CPodes::BDF, SimTK::CPodes::Newton);
    integ->setAccuracy(spec.accuracy);
    integ->setMaximumStepSize(spec.max_step);
    integ->setInternalStepLimit(100000000);
    SimTK::TimeStepper ts(m_.system(), *integ);
    ts.initialize(m_.initial_state());
    for (long k = 1; k <= n_out; ++k) {
      check_signal(ts.getTime());
      try {
        ts.stepTo(k * dt_out);
      } catch (const std::exception& e) {
        throw RunError(std::string("Simbody integrator failed: ") + e.what());
      }
      for (int i = 0; i < ny; ++i) yi[i] = ts.getState().getY()[i];
      emit(k * dt_out, yi);
      if (on_progress) on_progress(ts.getTime());
    }
    st.steps = integ->getNumStepsTaken();
    st.evaluations = integ->getNumRealizations();
    st.t_end = ts.getTime();
    return st;
  }
  // SUNDIALS (CVODE / ARKODE), isolated in libarisim_sundials
  OdeProblem prob;
  prob.n = ny;
  prob.rhs = [&](double t, const double* yy, double* dy) {
    rhs(t, yy, dy);
    for (int i = 0; i < ny; ++i)
      if (!std::isfinite(dy[i])) return 1;  // recoverable: the solver retries with a smaller step
    return 0;
  };
  prob.atol = atol_;
  prob.rtol = spec.accuracy;
  prob.max_step = spec.max_step;
  OdeMethod method;
  try {
    method = ode_method_from_name(spec.method);
  } catch (const std::exception& e) {
    throw InputError(m_.scenario().source_file, 0, "integrator.method", e.what());
  }
  OdeSolver ode(method, prob, 0.0, y.data());
  long k = 1;
  double lo = 0.0;
  std::vector<double> ycur = y;
  for (double hi : stops) {
    m_.set_load_window(lo, hi);
    if (lo > 0.0) {
      sample_at(lo, ycur);
      ode.reinit(lo, ycur.data());
    }
    try {
      for (; k <= n_out && k * dt_out <= hi + 1e-12; ++k) {
        check_signal(ode.time());
        ode.advance(k * dt_out, yi.data());
        emit(k * dt_out, yi);
        if (on_progress) on_progress(ode.time());
      }
      if (ode.time() < hi - 1e-12) ode.advance(hi, ycur.data());
      else ycur = yi;
    } catch (const std::runtime_error& e) {
      throw RunError(std::string("integrator failed: ") + e.what());
    }
    lo = hi;
  }
  m_.set_load_window(-1e300, 1e300);
  st.steps = ode.steps();
  st.evaluations = ode.rhs_evals();
  st.t_end = ode.time();
  return st;
}

RecorderInfo recorder_info(const Scenario& sc, const std::string& model) {
  RecorderInfo info;
  info.program_version = kVersion;
  info.git_commit = kGitCommit;
  info.scenario_yaml = sc.source_text;
  info.scenario_json = scenario_to_json(sc);
  info.model = model;
  return info;
}

RunResult run_to_file(const Scenario& sc, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  OrbitalModel model(sc);
  Recorder rec(opt.output_path, recorder_info(sc, "full"), sc.output.chunk);
  rec.set_attribute("/", "specific_force_mode", sc.output.specific_force);
  rec.set_attribute("/", "equilibrium_residual", model.equilibrium().residual);
  OutputWriter out(model, rec);
  Simulator sim(model);
  RunResult res;
  int last_pct = -1;
  auto progress = [&](double t) {
    if (!opt.progress) return;
    const int pct = static_cast<int>(100.0 * t / sc.duration);
    if (pct != last_pct) {
      last_pct = pct;
      std::fprintf(stderr, "\r[%-50s] %3d%%  t = %.1f s", std::string(pct / 2, '#').c_str(), pct, t);
      std::fflush(stderr);
    }
  };
  try {
    res.stats = sim.run(sc.duration, 1.0 / sc.output.rate, [&](const SimTK::State& s) { out.write(s); }, progress);
  } catch (const std::exception& e) {
    if (opt.progress) std::fprintf(stderr, "\n");
    rec.finish(false, std::string("incomplete: ") + e.what());
    throw;
  }
  if (opt.progress) std::fprintf(stderr, "\n");
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.complete = true;
  res.status = "complete: " + std::to_string(res.stats.samples) + " samples, " + std::to_string(res.stats.steps) +
               " steps";
  rec.set_attribute("/", "integrator_steps", static_cast<double>(res.stats.steps));
  if (sc.aris && sc.aris->enabled) {
    res.aris_saturated_samples = out.aris_saturated_samples();
    rec.set_attribute("/aris", "saturated_samples", static_cast<double>(res.aris_saturated_samples));
    rec.set_attribute("/aris", "sample_rate", sc.aris->controller.sample_rate);
  }
  rec.finish(true, res.status);
  return res;
}

}  // namespace arisim
