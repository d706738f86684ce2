// The sine dwell on the full model with the Simulator; see
// include/arisim/analysis/sine_dwell.hpp.
#include "arisim/analysis/sine_dwell.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <mutex>

#include "arisim/model/orbital_model.hpp"
#include "arisim/sim/periodic_steady_state.hpp"
#include "arisim/sim/simulation.hpp"

namespace arisim::analysis {

namespace {
// Integrates model m from its initial state, or (shooting) from the periodic
// steady state found from it.  The shooting's evaluation of the one-period
// map that started at that state is the run's first period: its samples
// (every dt, which divides the period) are handed on as they are, and a
// longer run resumes from its end.  *residual receives the start's relative
// residual.
void run_dwell(const OrbitalModel& m, double t_end, double dt, const std::function<void(const Sample&)>& on_sample,
               bool shooting, double* residual) {
  Simulator sim(m);
  if (!shooting) {
    sim.run(t_end, dt, on_sample);
    return;
  }
  std::map<int, std::vector<std::pair<double, std::vector<double>>>> periods;  // evaluation -> its (t, Y)
  SteadyStateOptions so;
  so.stop_when_converged = true;  // each further evaluation costs a period
  so.sample_interval = dt;
  so.on_sample = [&](int evaluation, double t, const std::vector<double>& y) { periods[evaluation].emplace_back(t, y); };
  const PeriodicSteadyState ps = periodic_steady_state(m, so);
  *residual = ps.residual_relative;
  const auto& first = periods.at(ps.evaluation);  // t = 0, dt, ..., T
  SimTK::State s = m.initial_state();
  long k = 0;
  for (const auto& [t, y] : first) {
    if (k * dt > t_end + 1e-9 * dt) return;
    s.setTime(t);
    SimTK::Vector& Y = s.updY();
    for (int i = 0; i < Y.size(); ++i) Y[i] = y[i];
    m.realize_acceleration(s);
    on_sample(RealizedSample(m, s));
    ++k;
  }
  if ((k - 1) * dt >= t_end - 1e-9 * dt) return;
  RestartPoint p;  // the rest from the period's end state
  p.t = first.back().first;
  p.y = first.back().second;
  p.next_sample = k;
  sim.resume_from(p);
  sim.run(t_end, dt, on_sample);
}
}  // namespace

void use_periodic_steady_state(linear::SineOptions& so) {
  so.steady_start = true;
  so.shooting = true;
  so.settle_time = 0.0;
  so.min_settle_periods = 0;
  so.min_fit_periods = kSteadyFitPeriods;
  so.min_fit_time = kSteadyFitTime;
}

linear::SineDwellResult sine_dwell(const Scenario& sc, int input, int output, const std::vector<double>& freqs_hz,
                                   const linear::FullLinearOptions& lo, const linear::SineOptions& so) {
  const bool shooting = so.shooting && so.steady_start;
  std::vector<double> residuals;
  std::mutex residuals_mutex;  // the runner is called from several threads at once (SineOptions::map_dwells)
  const linear::SimRunner run = [&](const OrbitalModel& m, double t_end, double dt,
                                    const std::function<void(const Sample&)>& on_sample) {
    double r = -1.0;
    run_dwell(m, t_end, dt, on_sample, shooting, &r);
    if (shooting) {
      std::lock_guard<std::mutex> lock(residuals_mutex);
      residuals.push_back(r);
    }
  };
  linear::SineDwellResult res = linear::sine_dwell(sc, input, output, freqs_hz, lo, so, run);
  if (shooting && !residuals.empty()) {
    char buf[200];
    std::snprintf(buf, sizeof buf,
                  "start of every dwell: the periodic steady state of the nonlinear model by shooting, largest "
                  "relative residual |P(x)-x| %.2e over the %zu dwells run in this process",
                  *std::max_element(residuals.begin(), residuals.end()), residuals.size());
    res.notes.push_back(buf);
  }
  return res;
}

}  // namespace arisim::analysis
