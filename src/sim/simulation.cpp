#include "arisim/sim/simulation.hpp"
#include "arisim/io/stored_json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "arisim/error.hpp"
#include "arisim/units/format.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/periodic_steady_state.hpp"
#include "arisim/sim/stepper.hpp"
#include "arisim/sim/stop_schedule.hpp"
#include "arisim/version.hpp"

namespace arisim {

std::atomic<int> g_stop_signal{0};

namespace {
// A time in messages, with the digits that round-trip (not std::to_string's %f).
std::string secs(double t) { return units::shortest_text(t); }
extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }
}  // namespace

void install_stop_signal_handlers() {
  // a dropped terminal or SSH connection (HUP), a closed pipe (PIPE), a
  // batch system's warning (USR1, ALRM): stopped as for Ctrl-C
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGUSR1, SIGALRM}) std::signal(sig, on_stop_signal);
}

namespace {

// ---- the ARIS controller: the run loop's only controller-specific parts

// Absolute tolerances of every controller's states (ArisForceImpl::state_atol).
void set_controller_atol(const OrbitalModel& m, double accuracy, std::vector<double>& atol) {
  for (const ArisForceImpl* a : m.aris_elements()) {
    const std::vector<double> za = a->state_atol(accuracy);
    const int y0 = a->y_start(m.initial_state());
    for (size_t i = 0; i < za.size(); ++i) atol[y0 + i] = za[i];
  }
}

// Whether a controller holds states between sample instants (discrete, or
// with held sensor noise).
bool controller_sampled(const OrbitalModel& m) {
  const auto& el = m.aris_elements();
  return std::any_of(el.begin(), el.end(), [](const ArisForceImpl* a) { return a->sampled(); });
}

// The controllers are LTI in their states: their Jacobian columns (A, and the
// actuator forces' effect through the rack's dynamics, which the rack's small
// rotations barely change) are computed once (CVODE: 74 of the 99 columns of
// baseline_aris).
std::vector<int> controller_state_indices(const OrbitalModel& m) {
  std::vector<int> idx;
  for (const ArisForceImpl* a : m.aris_elements()) {
    const int z0 = a->y_start(m.initial_state());
    for (int i = 0; i < a->num_states(); ++i) idx.push_back(z0 + i);
  }
  return idx;
}

// The sampled controllers' instants (every controller's, merged:
// ArisSampleSchedule), taken in order as the run reaches them.
class ControllerSamples {
 public:
  ControllerSamples(const OrbitalModel& m, double t_end) : schedule_(m.aris_elements(), t_end) {}
  bool any() const { return !schedule_.times().empty(); }
  // Every instant but the first (t = 0, taken before the first segment): where the run restarts.
  std::vector<double> restarts() const {
    const std::vector<double>& t = schedule_.times();
    return t.empty() ? std::vector<double>{} : std::vector<double>(t.begin() + 1, t.end());
  }
  // A resumed run at t0: the samples before it are in the checkpoint's state;
  // the one at t0 (if any) is taken when the first segment starts, as it was.
  void skip_before(double t0) { schedule_.skip_before(t0); }
  // Whether a controller samples at t.
  bool due(double t) const { return schedule_.due(t); }
  // The sample at t (s realized through Acceleration at t from Y = y): the
  // held states of the controllers due, written into y.
  void take(double t, const SimTK::State& s, std::vector<double>& y) { schedule_.update(t, s, y.data()); }

 private:
  ArisSampleSchedule schedule_;
};

// ---- the model's working state in a run

// RunError naming the body when q, u or udot is not finite: y = Y (ny
// values), udot (nu values, or null); s for the indices and the time.
void check_finite(const OrbitalModel& m, const SimTK::State& s, const double* y, const double* udot) {
  const int ny = s.getNY(), nu = s.getNU();
  bool all_finite = true;  // the cheap pass (every output sample); the body is looked up only on failure
  for (int i = 0; i < ny; ++i) all_finite = all_finite && std::isfinite(y[i]);
  if (udot)
    for (int i = 0; i < nu; ++i) all_finite = all_finite && std::isfinite(udot[i]);
  if (all_finite) return;
  const int nq = s.getNQ();
  for (const auto& b : m.bodies()) {
    const auto& mb = b.term.mobod;
    bool ok = true;
    const int q0 = mb.getFirstQIndex(s), u0 = mb.getFirstUIndex(s);
    for (int j = 0; j < mb.getNumQ(s); ++j) ok = ok && std::isfinite(y[q0 + j]);
    for (int j = 0; j < mb.getNumU(s); ++j) {
      ok = ok && std::isfinite(y[nq + u0 + j]);
      if (udot) ok = ok && std::isfinite(udot[u0 + j]);
    }
    if (!ok)
      throw RunError("NaN or Inf in the state or acceleration of body '" + b.name + "' at t = " +
                     std::to_string(s.getTime()) + " s");
  }
  throw RunError("NaN or Inf in the auxiliary (ARIS controller) states at t = " + std::to_string(s.getTime()) + " s");
}

// ... of s itself (udot when realized through Acceleration).
void check_finite(const OrbitalModel& m, const SimTK::State& s) {
  const bool have_udot = s.getSystemStage() >= SimTK::Stage::Acceleration && s.getNU() > 0;
  check_finite(m, s, &s.getY()[0], have_udot ? &s.getUDot()[0] : nullptr);
}

// The dynamics at (t, y) and the output samples, on one working state.
class Evaluator {
 public:
  // interpolated: output.accelerations = interpolated (udot from the
  // integrator's dense output of y', when it has one)
  Evaluator(const OrbitalModel& m, bool interpolated)
      : m_(m),
        s_(m.initial_state()),
        ny_(s_.getNY()),
        nq_(s_.getNQ()),
        nu_(s_.getNU()),
        udot_(nu_, 0.0),
        interpolated_(interpolated),
        closed_form_(interpolated && m.closed_form_kinematics()) {}
  const SimTK::State& state() const { return s_; }
  // The state at (t, y), realized through `stage` (Acceleration: the dynamics).
  void load(double t, const double* y, SimTK::Stage stage = SimTK::Stage::Acceleration) {
    SimTK::Vector& Y = s_.updY();
    for (int i = 0; i < ny_; ++i) Y[i] = y[i];
    s_.setTime(t);
    try {
      if (stage == SimTK::Stage::Acceleration) m_.realize_acceleration(s_);
      else m_.realize_velocity(s_);
    } catch (const RunError&) {
      throw;
    } catch (const std::exception& e) {  // Simbody's own checks (a NaN inertia, a singular mass matrix)
      check_finite(m_, s_);
      throw RunError("the dynamics failed at t = " + secs(t) + " s: " + e.what());
    }
  }
  // y' = f(t, y)
  void rhs(double t, const double* y, double* dy) {
    load(t, y);
    const SimTK::Vector& Yd = s_.getYDot();
    for (int i = 0; i < ny_; ++i) dy[i] = Yd[i];
  }
  // The output sample at (t, y) (model/sample.hpp), dy its interpolated
  // derivative or null.  With dy (output.accelerations = interpolated), udot
  // is the interpolant's: the motion then comes from the closed-form
  // kinematics when the model allows (no Simbody realization at all), else
  // from the state realized through Velocity.  Without (evaluated; t = 0;
  // Simbody's integrators), from the dynamics evaluated at the state.
  void sample(double t, const std::vector<double>& y, const std::vector<double>* dy,
              const std::function<void(const Sample&)>& on_sample) {
    bool realized = true;
    const double* ydot = dy ? dy->data() : nullptr;  // the flexible station's modal accelerations
    if (dy && closed_form_) {
      SimTK::Vector& Y = s_.updY();
      for (int i = 0; i < ny_; ++i) Y[i] = y[i];
      s_.setTime(t);
      check_finite(m_, s_, y.data(), dy->data() + nq_);
      m_.body_motions(t, y.data(), dy->data(), motion_);
      realized = false;
    } else if (dy && interpolated_) {
      load(t, y.data(), SimTK::Stage::Velocity);
      for (int i = 0; i < nu_; ++i) udot_[i] = (*dy)[nq_ + i];
      m_.set_prescribed_udot(s_, udot_);
      check_finite(m_, s_, &s_.getY()[0], nu_ > 0 ? &udot_[0] : nullptr);
      simbody_motions(m_.matter(), s_, &udot_, motion_);
    } else {
      load(t, y.data());
      check_finite(m_, s_);
      simbody_motions(m_.matter(), s_, nullptr, motion_);
    }
    on_sample(Sample(m_, s_, motion_, realized, ydot));
  }

 private:
  const OrbitalModel& m_;
  SimTK::State s_;
  const int ny_, nq_, nu_;
  SimTK::Vector udot_;
  std::vector<BodyMotion> motion_;
  const bool interpolated_, closed_form_;
};

// The response of f to the model's known inputs (OrbitalModel::input_channels,
// the encke integrator's B) at (0, y0): the station motion's, the loads' and
// the imbalances' channels by central differences through the model's probe
// (steps 1e-6 rad, rad/s, rad/s^2, m, m/s, m/s^2 and 1e-3 N: f is linear in
// them far below the differences' roundoff there); a rotor's cos and sin of
// its angle q by the first harmonic of f over q = 0, pi/2, pi, 3 pi/2 (its
// other states held): f ~ f0 + b_c cos q + b_s sin q, b_c = (f(0) - f(pi)) / 2,
// b_s = (f(pi/2) - f(3 pi/2)) / 2.
Eigen::MatrixXd known_input_response(const OrbitalModel& m, Evaluator& ev, std::vector<double> y, long& evaluations) {
  const OrbitalModel::InputChannels& c = m.input_channels();
  const int n = static_cast<int>(y.size());
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, c.count);
  Eigen::VectorXd fp(n), fm(n);
  std::vector<double> dw(c.count, 0.0);
  struct ProbeReset {
    const OrbitalModel& m;
    ~ProbeReset() { m.set_input_probe(nullptr); }
  } reset{m};
  const int probed = c.rotors >= 0 ? c.rotors : c.count;  // the rotors' channels come last
  for (int j = 0; j < probed; ++j) {
    const double step = (c.loads >= 0 && j >= c.loads) ? 1e-3 : 1e-6;
    for (int sign : {1, -1}) {
      dw[j] = sign * step;
      m.set_input_probe(dw.data());
      ev.rhs(0.0, y.data(), (sign > 0 ? fp : fm).data());
      ++evaluations;
    }
    dw[j] = 0.0;
    B.col(j) = (fp - fm) / (2.0 * step);
  }
  m.set_input_probe(nullptr);
  constexpr double kHalfPi = 1.5707963267948966;
  for (size_t k = 0; k < c.rotor_q.size(); ++k) {
    const int q = c.rotor_q[k];
    const double q0 = y[q];
    Eigen::VectorXd f[4];
    for (int i = 0; i < 4; ++i) {
      f[i].resize(n);
      y[q] = i * kHalfPi;
      ev.rhs(0.0, y.data(), f[i].data());
      ++evaluations;
    }
    y[q] = q0;
    B.col(c.rotors + 2 * k) = 0.5 * (f[0] - f[2]);
    B.col(c.rotors + 2 * k + 1) = 0.5 * (f[1] - f[3]);
  }
  return B;
}

// The integrator of integrator.method on the model's y' = f(t, y), for a run
// sampled every dt_out seconds.
std::unique_ptr<Stepper> make_stepper(const OrbitalModel& m, Evaluator& ev, const std::vector<double>& atol,
                                      double dt_out) {
  const auto& spec = m.scenario().integrator;
  const std::string method = to_string(spec.method);  // the steppers take the method's name
  if (spec.method == IntegratorMethod::Rkm || spec.method == IntegratorMethod::Cpodes)
    return make_simbody_stepper(method, m.system(), m.initial_state(), spec.accuracy, spec.max_step);
  StepperProblem p;
  p.n = static_cast<int>(atol.size());
  p.rhs = [&ev](double t, const double* y, double* dy) { ev.rhs(t, y, dy); };
  p.atol = atol;
  p.rtol = spec.accuracy;
  p.max_step = spec.max_step;
  // the exponential integrators' linearisation point: the model's initial state at t = 0
  const SimTK::Vector& y0 = m.initial_state().getY();
  p.y_linear.assign(&y0[0], &y0[0] + y0.size());
  if (spec.method == IntegratorMethod::Dopri5) return make_dopri5_stepper(p);
  if (spec.method == IntegratorMethod::Etdrk4) {
    // steps of the output interval (or the whole fraction of it within max_step)
    const double dt = 1.0 / m.scenario().output.rate;
    p.max_step = dt / std::ceil(dt / spec.max_step - 1e-9);
    return make_etdrk4_stepper(p);
  }
  if (spec.method == IntegratorMethod::Encke) {
    // substeps of the run's output interval (a sine dwell's is not the
    // scenario's), or the whole fraction of it within max_step (a shooting
    // run samples once a period) and short enough for the inputs' quintic:
    // w_max h <= 1.3, where its error is (w h)^6 / 3e5 = 1.6e-5 of the input;
    // macro steps of max_step in whole substeps
    const double pieces = std::max(dt_out / spec.max_step, dt_out * m.known_input_max_frequency() / 1.3);
    p.output_interval = dt_out / std::max(1.0, std::ceil(pieces - 1e-9));
    const OrbitalModel::InputChannels& c = m.input_channels();
    p.inputs = c.count;
    p.input = [&m](double t, double* w) { m.known_input_values(t, w); };
    p.input_matrix = [&m, &ev, y = p.y_linear](long& evaluations) {
      return known_input_response(m, ev, y, evaluations);
    };
    p.input_states = c.rotor_q;
    return make_encke_stepper(p);
  }
  p.constant_jacobian_columns = controller_state_indices(m);
  try {
    return make_sundials_stepper(method, p);  // CVODE / ARKODE, isolated in libarisim_sundials
  } catch (const std::invalid_argument& e) {
    throw InputError(m.scenario().source_file, 0, "integrator.method", e.what());
  }
}

void check_signal(double t) {
  if (g_stop_signal.load())
    throw RunError("interrupted by signal " + std::to_string(g_stop_signal.load()) + " at t = " + secs(t) +
                   " s");
}

// Whatever a run leaves, the model's loads are evaluated at their own time again.
struct LoadWindowReset {
  const OrbitalModel& m;
  ~LoadWindowReset() { m.set_load_window(-1e300, 1e300); }
};

}  // namespace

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
  // auxiliary states z (the controller's): their own scales
  atol_.resize(st.getNY(), spec.accuracy);
  set_controller_atol(model, spec.accuracy, atol_);
  if (const StationModesForce* sm = model.station_modes()) {
    // a flexible station's eta [kg^1/2 m]: the node translation length_scale, through the largest shape
    const Eigen::VectorXd g = sm->shape_scale();
    const int y0 = sm->y_start(st), nm = sm->modes();
    for (int k = 0; k < nm; ++k) {
      const double a = spec.accuracy * spec.length_scale / (g[k] > 0.0 ? g[k] : 1.0);
      atol_[y0 + k] = a;
      atol_[y0 + nm + k] = a / spec.time_scale;
    }
  }
}

// Simbody's integrators run from the start to t_end in one piece: what needs
// a restart inside the run is refused.
void Simulator::refuse_what_needs_restarts(const Stepper& stepper, bool sampled_controller) const {
  if (stepper.restartable()) return;
  const auto& sc = m_.scenario();
  if (sampled_controller)
    throw InputError(sc.source_file, 0, "integrator.method",
                     "a sampled ARIS controller (aris.controller.sample_rate or accelerometer noise) needs dopri5, "
                     "etdrk4, encke or a SUNDIALS method (cvode_*, arkode_*), not " + to_string(sc.integrator.method));
  if (checkpoint_interval_ > 0.0)
    throw InputError(sc.source_file, 0, "output.checkpoint_interval",
                     "checkpoints need integrator.method dopri5, etdrk4, encke or a SUNDIALS method (cvode_*, arkode_*), not " +
                         to_string(sc.integrator.method));
  if (resume_) throw RunError("cannot resume a run of integrator.method " + to_string(sc.integrator.method));
}

void Simulator::set_checkpoints(double interval, std::function<void(const RestartPoint&)> on_checkpoint) {
  checkpoint_interval_ = interval;
  on_checkpoint_ = std::move(on_checkpoint);
}

SimulationStats Simulator::run(double t_end, double dt_out, const std::function<void(const Sample&)>& on_sample,
                               const std::function<void(double)>& on_progress) {
  // a sampled controller restarts the integrator at every sample instant (1 ms
  // apart at 1 kHz): CVODE's interpolant never leaves first order there, so its
  // slope is no u' to record (measured: docs/performance.md); evaluate instead
  // etdrk4 ends a step at every output time, where its derivative is f evaluated
  // there: the evaluated sample without evaluating again (the same bits)
  const bool etd = m_.scenario().integrator.method == IntegratorMethod::Etdrk4;
  const bool interpolated =
      (m_.scenario().output.accelerations == AccelerationSource::Interpolated || etd) && !controller_sampled(m_);
  Evaluator ev(m_, interpolated);
  std::unique_ptr<Stepper> stepper = make_stepper(m_, ev, atol_, dt_out);
  ControllerSamples controller(m_, t_end);
  refuse_what_needs_restarts(*stepper, controller.any());
  const bool restarts = stepper->restartable();
  std::vector<double> stops;
  if (restarts) {
    stops = m_.load_breakpoints(t_end);
    const std::vector<double> ctl = controller.restarts();
    stops.insert(stops.end(), ctl.begin(), ctl.end());
  }
  const StopSchedule schedule(t_end, dt_out, std::move(stops), checkpoint_interval_);
  // the controllers' sample at t, when t is their next instant: y's held states updated
  auto controller_sample_at = [&](double t, std::vector<double>& y) {
    if (!controller.due(t)) return;
    ev.load(t, y.data());
    controller.take(t, ev.state(), y);
  };

  SimulationStats st;
  auto emit = [&](double t, const std::vector<double>& y, const std::vector<double>* dy) {
    ev.sample(t, y, dy, on_sample);
    ++st.samples;
  };
  const int ny = m_.initial_state().getNY();
  std::vector<double> y(ny);
  for (int i = 0; i < ny; ++i) y[i] = m_.initial_state().getY()[i];
  double t0 = 0.0;
  long k = 1;            // the next output time's index
  SimulationStats base;  // counters of the run before a resume
  if (resume_) {
    if (static_cast<int>(resume_->y.size()) != ny)
      throw RunError("cannot resume: the checkpoint has " + std::to_string(resume_->y.size()) +
                     " state values, the model " + std::to_string(ny));
    t0 = resume_->t;
    y = resume_->y;
    k = resume_->next_sample;
    base = resume_->stats;
    st.samples = base.samples;
    controller.skip_before(t0);
  } else {
    controller_sample_at(0.0, y);
    emit(0.0, y, nullptr);
  }
  auto add_counters = [&](SimulationStats& s) {
    const StepperCounters c = stepper->counters();
    s.steps = base.steps + c.steps;
    s.rejected = base.rejected + c.rejected;
    s.evaluations = base.evaluations + c.evaluations;
  };
  auto checkpoint = [&](double t, const std::vector<double>& yv) {
    RestartPoint p;
    p.t = t;
    p.y = yv;
    p.next_sample = k;
    p.stats = st;
    add_counters(p.stats);
    p.stats.t_end = t;
    if (on_checkpoint_) on_checkpoint_(p);
  };
  // a failed step names the body whose state went non-finite, when one did
  auto guarded = [&](auto&& call) -> decltype(auto) {
    try {
      return call();
    } catch (const RunError&) {
      check_finite(m_, ev.state());
      throw;
    }
  };
  const bool with_derivative = interpolated && stepper->has_derivative();
  std::vector<double> dy(ny);
  LoadWindowReset window_reset{m_};
  for (double lo = t0; lo < t_end;) {
    const Stop stop = schedule.next_stop(lo);
    // loads are evaluated inside the segment (a jump at its ends belongs to
    // the far side); Simbody's integrators see the loads at their own time
    if (restarts) m_.set_load_window(lo, stop.t);
    if (lo > 0.0) controller_sample_at(lo, y);  // a resumed run restarts here as the whole run did
    stepper->restart(lo, y);
    stepper->set_stop_time(stop.t);
    for (; schedule.output_before(k, stop.t); ++k) {
      check_signal(stepper->time());
      const double tk = schedule.output_time(k);
      const std::vector<double>& yk = guarded([&]() -> const std::vector<double>& { return stepper->advance_to(tk); });
      if (with_derivative) stepper->derivative(tk, dy);
      emit(tk, yk, with_derivative ? &dy : nullptr);
      if (on_progress) on_progress(stepper->time());
    }
    check_signal(stepper->time());
    y = guarded([&]() -> const std::vector<double>& { return stepper->finish(); });
    if (on_progress) on_progress(stepper->time());
    if (stop.checkpoint) checkpoint(stop.t, y);
    lo = stop.t;
  }
  add_counters(st);
  st.t_end = stepper->time();
  st.integrator_counters = stepper->counters_text();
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

namespace {
// The checkpoint of a run at `p`: the state plus what identifies the run.
Checkpoint make_checkpoint(const Scenario& sc, const std::string& output, const RestartPoint& p, long saturated) {
  Checkpoint c;
  c.output_file = output;
  c.scenario_file = sc.source_file;
  c.scenario_yaml = sc.source_text;
  c.overrides = sc.overrides;
  c.scenario_json = scenario_to_json(sc);
  c.model = "full";
  c.time = p.t;
  c.y = p.y;
  c.next_sample = p.next_sample;
  c.samples = p.stats.samples;
  c.steps = p.stats.steps;
  c.rejected = p.stats.rejected;
  c.evaluations = p.stats.evaluations;
  c.aris_saturated = saturated;
  return c;
}

RestartPoint restart_point(const Checkpoint& c) {
  RestartPoint p;
  p.t = c.time;
  p.y = c.y;
  p.next_sample = c.next_sample;
  p.stats.samples = c.samples;
  p.stats.steps = c.steps;
  p.stats.rejected = c.rejected;
  p.stats.evaluations = c.evaluations;
  p.stats.t_end = c.time;
  return p;
}
}  // namespace

RunResult run_to_file(const Scenario& sc, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (opt.steady && opt.resume) throw InputError(sc.source_file, 0, "--steady", "a resumed run continues its checkpoint");
  std::optional<PeriodicSteadyState> steady;
  ModelStart start;
  if (opt.steady) {
    steady = periodic_steady_state(sc);
    start.y = steady->y;
  }
  OrbitalModel model(sc, std::move(start));
  const std::string ckpt_path = checkpoint_path(opt.output_path);
  if (opt.memory && (opt.resume || sc.output.checkpoint_interval > 0.0))
    throw InputError(sc.source_file, 0, "output.checkpoint_interval",
                     "checkpoints need an output file (the run is held in memory)");
  std::unique_ptr<Recorder> rec_ptr =
      opt.resume ? std::make_unique<Recorder>(opt.output_path, Recorder::Resume{opt.resume->samples, opt.resume->checksums},
                                              sc.output.chunk)
                 : std::make_unique<Recorder>(opt.output_path, recorder_info(sc, "full"), sc.output.chunk, opt.memory);
  Recorder& rec = *rec_ptr;
  if (!opt.resume && !opt.memory) std::remove(ckpt_path.c_str());  // a stale checkpoint of an earlier run of this file
  rec.set_attribute("/", "specific_force_mode", to_string(sc.output.specific_force));
  rec.set_attribute("/", "equilibrium_residual", model.equilibrium().residual);
  if (steady) write_steady_state_attributes(rec, *steady);
  OutputWriter out(model, rec);
  Simulator sim(model);
  if (opt.resume) {
    sim.resume_from(restart_point(*opt.resume));
    out.set_saturated_before(opt.resume->aris_saturated);
  }
  if (sc.output.checkpoint_interval > 0.0)
    sim.set_checkpoints(sc.output.checkpoint_interval, [&](const RestartPoint& p) {
      rec.flush();  // every sample up to the checkpoint is in the file before the checkpoint says so
      Checkpoint c = make_checkpoint(sc, opt.output_path, p, std::max(0L, out.aris_saturated_samples()));
      c.checksums = rec.checksums();  // what a resume checks the rows against
      write_checkpoint(ckpt_path, c);
    });
  RunResult res;
  int last_pct = -1;
  auto progress = [&](double t) {
    if (opt.stop && opt.stop->load()) throw RunError("stopped at t = " + secs(t) + " s");
    if (opt.on_time) opt.on_time(t);
    if (!opt.progress) return;
    const int pct = static_cast<int>(100.0 * t / sc.duration);
    if (pct != last_pct) {
      last_pct = pct;
      std::fprintf(stderr, "\r[%-50s] %3d%%  t = %.1f s", std::string(pct / 2, '#').c_str(), pct, t);
      std::fflush(stderr);
    }
  };
  long delivered = 0;
  auto on_sample = [&](const Sample& s) {
    if (opt.stop_after_samples >= 0 && delivered >= opt.stop_after_samples)
      throw RunError("interrupted (injected stop after " + std::to_string(delivered) + " samples) at t = " +
                     secs(s.time()) + " s");
    out.write(s);
    ++delivered;
  };
  try {
    res.stats = sim.run(sc.duration, 1.0 / sc.output.rate, on_sample, progress);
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
  rec.set_attribute("/", "integrator_evaluations", static_cast<double>(res.stats.evaluations));
  if (!res.stats.integrator_counters.empty())
    rec.set_attribute("/", "integrator_counters", res.stats.integrator_counters);
  if (!model.aris_elements().empty()) {
    // over every recorded sample (a resumed run: the checkpoint's count plus its own),
    // a sample counted once whichever controllers saturated in it
    res.aris_saturated_samples = out.aris_saturated_samples();
    rec.set_attribute("/aris", "saturated_samples", static_cast<double>(res.aris_saturated_samples));
    for (const ArisForceImpl* a : model.aris_elements())
      rec.set_attribute(aris_output_group(model.aris_elements().size(), a->rack()), "sample_rate",
                        a->setup().controller.spec.sample_rate);
  }
  res.notes = out.finish();  // sway-space attributes and warnings
  if (steady) res.notes.insert(res.notes.begin(), "note: " + steady->summary());
  rec.finish(true, res.status);
  if (!opt.memory) std::remove(ckpt_path.c_str());  // the run is whole: nothing left to resume
  return res;
}

namespace {
// Two resolved scenarios (scenario_to_json) are the same run when their JSON
// values are equal, apart from where they were read from (source_file,
// source_text: another path, an added comment): the text may differ in
// formatting too (100 and 100.0).
bool same_resolved(const std::string& a, const std::string& b) {
  if (a == b) return true;
  nlohmann::json ja = nlohmann::json::parse(a, nullptr, false), jb = nlohmann::json::parse(b, nullptr, false);
  if (ja.is_discarded() || jb.is_discarded() || !ja.is_object() || !jb.is_object()) return false;
  for (const char* k : {"source_file", "source_text"}) {
    ja.erase(k);
    jb.erase(k);
  }
  return ja == jb;
}
}  // namespace

ResumePlan prepare_resume(const std::string& output_file, const std::optional<Scenario>& given) {
  const std::string ckpt_path = checkpoint_path(output_file);
  const std::string work = working_path(output_file);  // what an interrupted run leaves (io/recorder.hpp)
  if (!std::filesystem::exists(work)) {
    if (std::filesystem::exists(output_file) && h5_exists(output_file, "/time") &&
        h5_read_number_attribute(output_file, "/", "complete").value_or(0) == 1.0)
      throw InputError(output_file, 0, "", "cannot resume: the run is already complete");
    throw InputError(output_file, 0, "",
                     "cannot resume: no working file " + work + " (what an interrupted run leaves beside its output)");
  }
  // throws "cannot open HDF5 file (...)" when the working file does not open
  if (h5_read_number_attribute(work, "/", "complete").value_or(0) == 1.0 || !h5_exists(work, "/time"))
    throw InputError(work, 0, "", "cannot resume: not the working file of an interrupted arisim run (no /time dataset)");
  if (!std::filesystem::exists(ckpt_path))
    throw InputError(ckpt_path, 0, "",
                     "cannot resume " + output_file + ": no checkpoint (run with output.checkpoint_interval or "
                     "--checkpoint-interval to write one)");
  ResumePlan plan{read_checkpoint(ckpt_path), Scenario{}};
  const Checkpoint& c = plan.checkpoint;
  if (c.model != "full") throw InputError(ckpt_path, 0, "model", "cannot resume a run of model '" + c.model + "'");
  // the output must be the run of this checkpoint
  if (!same_resolved(read_scenario_json(work), c.scenario_json))  // a large CSV input read back from /inputs
    throw InputError(work, 0, "scenario_json",
                     "cannot resume: the file was written by another scenario than its checkpoint " + ckpt_path);
  if (given) {
    if (!same_resolved(scenario_to_json(*given), c.scenario_json))
      throw InputError(given->source_file, 0, "",
                       "cannot resume " + output_file + ": it was run from another scenario (or other --set values); " +
                           "give the same scenario and --set values, or none to use the ones stored in " + ckpt_path);
    plan.scenario = *given;
  } else {
    plan.scenario = load_scenario_text(c.scenario_yaml, c.scenario_file, c.overrides);
    if (!same_resolved(scenario_to_json(plan.scenario), c.scenario_json))  // e.g. a CSV data file changed since
      throw InputError(c.scenario_file, 0, "",
                       "cannot resume " + output_file + ": the scenario no longer resolves as it did when the run "
                       "started (a data file it reads changed?)");
  }
  return plan;
}

}  // namespace arisim
