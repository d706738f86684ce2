// Runs a model in time: integrates the Simbody state y = [q; u] relative to
// the orbiting frame with error weights set per state scale, and hands a
// realized state to a callback at every output time.
#pragma once

#include <Simbody.h>

#include <atomic>
#include <functional>
#include <string>

#include "arisim/io/recorder.hpp"
#include "arisim/model/orbital_model.hpp"

namespace arisim {

// Set by SIGINT / SIGTERM handlers; a run stops cleanly at the next step.
extern std::atomic<int> g_stop_signal;
void install_stop_signal_handlers();

struct SimulationStats {
  long steps = 0, rejected = 0, evaluations = 0, samples = 0;
  double t_end = 0.0;
};

class Simulator {
 public:
  explicit Simulator(const OrbitalModel& model);
  // Integrates from the model's initial state to t_end, calling on_sample at
  // t = 0, dt, 2 dt, ... <= t_end.  Throws RunError on failure (after the
  // samples up to then were delivered).
  SimulationStats run(double t_end, double dt_out, const std::function<void(const SimTK::State&)>& on_sample,
                      const std::function<void(double)>& on_progress = {});
  const std::vector<double>& absolute_tolerances() const { return atol_; }

 private:
  void check_finite(const SimTK::State& s) const;
  const OrbitalModel& m_;
  std::vector<double> atol_;
};

struct RunOptions {
  std::string output_path = "arisim_out.h5";
  bool progress = false;
};

struct RunResult {
  SimulationStats stats;
  double wall_seconds = 0.0;
  bool complete = false;
  std::string status;
  long aris_saturated_samples = -1;  // recorded samples with an ARIS actuator at its limit (-1: no ARIS)
};

// What the HDF5 root says about a run: version, commit, the scenario as given
// and resolved, and the model ("full" | "thesis").
RecorderInfo recorder_info(const Scenario& sc, const std::string& model);

// The whole job of `arisim run`: build the model, integrate, record to HDF5.
// On failure the file keeps every sample written so far, flagged incomplete,
// and the error is rethrown.
RunResult run_to_file(const Scenario& sc, const RunOptions& opt);

}  // namespace arisim
