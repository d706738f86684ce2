// Runs a model in time: integrates the Simbody state y = [q; u; z] relative to
// the orbiting frame with error weights set per state scale, and hands a
// Sample (state and accelerations) to a callback at every output time.
// One run loop for every integrator (sim/stepper.hpp), stopping where
// sim/stop_schedule.hpp says.
#pragma once

#include <Simbody.h>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "arisim/io/checkpoint.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/model/sample.hpp"

namespace arisim {

// Set by SIGINT / SIGTERM handlers; a run stops cleanly at the next step.
extern std::atomic<int> g_stop_signal;
void install_stop_signal_handlers();

struct SimulationStats {
  long steps = 0, rejected = 0, evaluations = 0, samples = 0;
  double t_end = 0.0;
  std::string integrator_counters;  // the integrator's own counters (SUNDIALS: Newton iterations, Jacobians, ...)
};

// Where a run stands at a restart of its integrator: enough to continue it.
struct RestartPoint {
  double t = 0.0;
  std::vector<double> y;  // Simbody Y at t
  long next_sample = 1;   // k of the next output time k * dt_out
  SimulationStats stats;  // counters up to t (samples delivered, steps, ...)
};

class Stepper;

class Simulator {
 public:
  explicit Simulator(const OrbitalModel& model);
  // Integrates from the model's initial state to t_end, calling on_sample at
  // t = 0, dt, 2 dt, ... <= t_end with the state there and every body's
  // acceleration (model/sample.hpp: between steps both come from the
  // integrator's dense output, of y and of y').  Throws RunError on failure
  // (after the samples up to then were delivered).
  SimulationStats run(double t_end, double dt_out, const std::function<void(const Sample&)>& on_sample,
                      const std::function<void(double)>& on_progress = {});
  const std::vector<double>& absolute_tolerances() const { return atol_; }
  // Checkpoints: the integrator stops and restarts at interval, 2 interval, ...
  // (< t_end) in every run given the same interval, so that a run resumed from
  // one matches a run that was never interrupted; on_checkpoint gets the state
  // there, after the samples up to it were delivered.  dopri5, etdrk4 and the
  // SUNDIALS methods only (InputError otherwise).
  void set_checkpoints(double interval, std::function<void(const RestartPoint&)> on_checkpoint);
  // Starts run() from a checkpoint instead of the model's initial state.
  void resume_from(RestartPoint p) { resume_ = std::move(p); }

 private:
  void refuse_what_needs_restarts(const Stepper& stepper, bool sampled_controller) const;
  const OrbitalModel& m_;
  std::vector<double> atol_;
  double checkpoint_interval_ = 0.0;
  std::function<void(const RestartPoint&)> on_checkpoint_;
  std::optional<RestartPoint> resume_;
};

struct RunOptions {
  std::string output_path = "arisim_out.h5";
  bool progress = false;  // a progress bar on stderr
  // Set: the output file is held in memory (output_path only names it in
  // messages; no checkpoint) and its image is stored here when the run ends.
  FileImage* memory = nullptr;
  // Called with the simulated time [s] as the run goes (every step, or every
  // output interval for the linear models).
  std::function<void(double t)> on_time;
  // Set to true (from any thread) to stop the run at its next step: RunError
  // "stopped at t = ...", the output flagged incomplete, as for a signal.
  const std::atomic<bool>* stop = nullptr;
  // Continue the run of this checkpoint (see prepare_resume) in output_path.
  const Checkpoint* resume = nullptr;
  // Fault injection for tests: stop as a signal would, after this many samples.
  long stop_after_samples = -1;
  // Start at the periodic steady state of the scenario's periodic forcing
  // (sim/periodic_steady_state.hpp: shooting; the linear models: their own
  // one-period map) instead of the equilibrium; the residual |P(x) - x| goes
  // into the root attributes steady_state_* and a note.  InputError when the
  // forcing is not periodic.
  bool steady = false;
};

struct RunResult {
  SimulationStats stats;
  double wall_seconds = 0.0;
  bool complete = false;
  std::string status;
  long aris_saturated_samples = -1;  // recorded samples with an ARIS actuator at its limit (-1: no ARIS)
  std::vector<std::string> notes;    // warnings found while recording (a rack beyond its sway limit)
};

// What the HDF5 root says about a run: version, commit, the scenario as given
// and resolved, and the model ("full" | "thesis").
RecorderInfo recorder_info(const Scenario& sc, const std::string& model);

// The whole job of `arisim run`: build the model, integrate, record to HDF5.
// On failure the file keeps every sample written so far, flagged incomplete,
// and the error is rethrown.
// With sc.output.checkpoint_interval > 0 it keeps OUTPUT.ckpt (io/checkpoint.hpp)
// up to date, and removes it when the run completes.
RunResult run_to_file(const Scenario& sc, const RunOptions& opt);

// For `arisim run --resume FILE`: reads FILE.ckpt and the scenario it was made
// from.  With `given` (a scenario named on the command line), that scenario
// must resolve to the same one.  InputError naming the file when the
// checkpoint is missing or belongs to another scenario or output.
struct ResumePlan {
  Checkpoint checkpoint;
  Scenario scenario;
};
ResumePlan prepare_resume(const std::string& output_file, const std::optional<Scenario>& given);

}  // namespace arisim
