// arisim run / arisim validate
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "arisim/error.hpp"
#include "arisim/units/format.hpp"
#include "arisim/scenario/check_sampling.hpp"
#include "arisim/io/checkpoint.hpp"
#include "arisim/io/output_lock.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/model/check_buildable.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/run_scenario.hpp"
#include "command.hpp"
#include "quantity_option.hpp"

namespace arisim::cli {
namespace {

std::string default_scenario() {
  // the shipped baseline, found beside the binary's source tree or in the working directory
  for (const char* p : {"scenarios/baseline_passive.yaml", ARISIM_SOURCE_DIR "/scenarios/baseline_passive.yaml"})
    if (std::filesystem::exists(p)) return p;
  return ARISIM_SOURCE_DIR "/scenarios/baseline_passive.yaml";
}


// Pre-flight (besides check_buildable's memory check): a lower bound of the
// output's size (every model writes /time and, per rack, at least 12 columns:
// 8 bytes each per sample) against the free space of the output's folder,
// unless `allow_large`.
void check_output_size(const Scenario& sc, const std::string& output, bool allow_large) {
  char buf[320];
  if (allow_large) return;
  const double samples = std::floor(sc.duration * sc.output.rate) + 1.0;
  const double columns = 1.0 + 12.0 * static_cast<double>(std::max<size_t>(1, sc.racks.size()));
  const double bytes = samples * columns * 8.0;
  std::filesystem::path dir = std::filesystem::path(output).parent_path();
  if (dir.empty()) dir = ".";
  struct statvfs vfs;
  if (::statvfs(dir.c_str(), &vfs) != 0) return;  // the run reports an unwritable folder itself
  const double free_bytes = static_cast<double>(vfs.f_bavail) * static_cast<double>(vfs.f_frsize);
  if (bytes > free_bytes) {
    std::snprintf(buf, sizeof buf,
                  "a run of %.17g s at %.17g Hz writes at least %.3g GB (%.17g samples x %.0f columns x 8 bytes), "
                  "more than the %.3g GB free in %s (--allow-large-output runs anyway)",
                  sc.duration, sc.output.rate, bytes / 1e9, samples, columns, free_bytes / 1e9, dir.c_str());
    throw InputError(sc.source_file, 0, "duration", buf);
  }
}

// An output written in place by an arisim from before working files: FILE
// itself incomplete (complete = 0, a /time series), FILE.ckpt beside it, no
// FILE.partial.  It is moved to FILE.partial, the layout a resume continues,
// and moved back at the end unless the resume wrote to it (a refused resume,
// or a stop before its first write: the file as it was, where it was).
struct InPlaceOutput {
  std::string target, work;
  bool adopted = false;
  struct stat before {};

  static bool incomplete_run(const std::string& f) {
    try {
      return h5_exists(f, "/time") && h5_read_number_attribute(f, "/", "complete").value_or(0) != 1.0;
    } catch (const InputError&) {
      return false;  // not a readable run file: prepare_resume says what it found
    }
  }

  explicit InPlaceOutput(const std::string& out) : target(out), work(working_path(out)) {
    namespace fs = std::filesystem;
    if (fs::exists(work) || !fs::exists(out) || !incomplete_run(out)) return;
    if (!fs::exists(checkpoint_path(out)))
      throw InputError(out, 0, "",
                       "cannot resume: an incomplete output written in place (by an arisim from before working "
                       "files), with no checkpoint " + checkpoint_path(out) + " to continue from");
    std::error_code ec;
    fs::rename(out, work, ec);
    if (ec)
      throw InputError(out, 0, "", "cannot resume: an incomplete output written in place (by an arisim from before "
                                   "working files) cannot be moved to " + work + ": " + ec.message());
    adopted = true;
    ::stat(work.c_str(), &before);
    std::fprintf(stderr, "arisim: %s: an incomplete output written in place (by an arisim from before working "
                 "files): continued as %s\n", out.c_str(), work.c_str());
  }
  // "written in place by arisim VERSION (git COMMIT)"
  std::string written_by() const {
    std::string v;
    try {
      v = " " + h5_read_string_attribute(work, "/", "program_version") + " (git " +
          h5_read_string_attribute(work, "/", "git_commit") + ")";
    } catch (const InputError&) {
    }
    return "written in place by arisim" + v + ", before working files";
  }
  InPlaceOutput(const InPlaceOutput&) = delete;
  InPlaceOutput& operator=(const InPlaceOutput&) = delete;
  // Back to FILE if the working file is as it was (a completed run renamed it
  // onto FILE already; an interrupted one wrote to it: it stays FILE.partial).
  ~InPlaceOutput() {
    struct stat now {};
    if (!adopted || ::stat(work.c_str(), &now) != 0 || now.st_ino != before.st_ino ||
        now.st_size != before.st_size ||
        now.st_mtim.tv_sec != before.st_mtim.tv_sec || now.st_mtim.tv_nsec != before.st_mtim.tv_nsec)
      return;
    std::error_code ec;
    std::filesystem::rename(work, target, ec);
  }
};

struct RunArgs {
  std::string scenario;
  std::string output;
  std::vector<std::string> sets;
  double duration = -1.0;
  std::string model = "full";
  std::string integrator;           // empty: the scenario's integrator.method
  std::string linear_stepping = "foh";
  bool no_progress = false;
  bool allow_unstable = false;
  std::string resume;                // --resume FILE
  double checkpoint_interval = -1.0;  // --checkpoint-interval SECONDS
  bool allow_large_output = false;
  bool steady = false;
};

Registrar run_cmd("run", 10, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<RunArgs>();
  app.description(
      "Run a scenario in the time domain and write an HDF5 file (/time, /BODY/..., /points/..., /elements/...).\n"
      "Without SCENARIO, runs the shipped scenarios/baseline_passive.yaml.");
  app.add_option("scenario", a->scenario, "scenario YAML file");
  CLI::Option* out_opt = app.add_option(
      "-o,--output", a->output,
      "output HDF5 file (default: the scenario's name, with path separators and control characters replaced by _,\n"
      "and .h5, in the current directory).  The run writes OUTPUT.partial and renames it onto OUTPUT when complete;\n"
      "an interrupted run leaves OUTPUT.partial (and OUTPUT.ckpt with checkpoints).  OUTPUT.lock, holding the PID,\n"
      "keeps a second run, resume or repair off the same output.  Note: `freqresp --output` names the\n"
       "response's output signal, and its file option is -o/--output-file");
  app.add_option("--set", a->sets, "override a scenario value: key.path=value (e.g. racks[0].mass=30 slug)")
      ->take_all();
  add_quantity_option(app, "--duration", a->duration, units::kTime, "run length (overrides the scenario's duration)");
  app.add_option("--model", a->model,
                 "model to run: full (nonlinear orbital multibody, default), thesis (the thesis's linear Eq. 73, one\n"
                 "rack) or linearized (the full model linearised about its equilibrium); with an enabled ARIS every\n"
                 "model includes its controller")
      ->check(CLI::IsMember({"full", "thesis", "linearized"}));
  app.add_option("--integrator", a->integrator,
                 "integrator of the full model (same as --set integrator.method=...): dopri5, rkm, cpodes,\n"
                 "cvode_bdf, cvode_adams, arkode_erk, arkode_dirk, arkode_imex, etdrk4, encke");
  app.add_option("--linear-stepping", a->linear_stepping,
                 "thesis/linearized models: foh (exact discretisation at the output interval, input linear\n"
                 "between samples; default), zoh (input held at the interval's midpoint) or dopri5")
      ->check(CLI::IsMember({"foh", "zoh", "dopri5"}));
  app.add_flag("--no-progress", a->no_progress, "no progress bar on stderr");
  app.add_flag("--allow-large-output", a->allow_large_output,
               "run even when the output's estimated size (a lower bound) exceeds the free disk space");
  app.add_flag("--allow-unstable", a->allow_unstable,
               "run even when the ARIS closed loop (rigid-rack linearisation) has an unstable pole");
  add_quantity_option(app, "--checkpoint-interval", a->checkpoint_interval, units::kTime,
                      "write OUTPUT.ckpt at this interval of simulated time (sets output.checkpoint_interval)");
  app.add_flag("--steady", a->steady,
               "start the run at the periodic steady state of the scenario's periodic forcing (station sines, sine\n"
               "forces, constant-speed rotors with a common period), found by shooting: Newton on the one-period\n"
               "map of the full nonlinear model with the linearised monodromy matrix as its Jacobian (the linear\n"
               "models: their own one-period map).  The residual |P(x)-x| is printed and stored in the root\n"
               "attributes steady_state_*.  Refused (exit 2) when the forcing is not periodic");
  app.add_option("--resume", a->resume,
                 "continue the interrupted run of output FILE (its working file FILE.partial) from its checkpoint\n"
                 "FILE.ckpt (the scenario and --set values stored there are used; if given, they must resolve to the\n"
                 "same scenario).  Refused, changing nothing, when a row the checkpoint counts is not valid");
  return [a, out_opt]() {
    if (out_opt->count() > 0 && a->output.empty())
      throw InputError("", 0, "--output", "empty file name (omit -o for the default name)");
    std::vector<std::string> sets = a->sets;
    if (a->duration >= 0) sets.push_back(duration_override(a->duration));
    if (a->checkpoint_interval >= 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.17g s", a->checkpoint_interval);
      sets.push_back(std::string("output.checkpoint_interval=") + buf);
    }
    if (!a->integrator.empty()) sets.push_back("integrator.method=" + a->integrator);
    RunOptions opt;
    std::optional<ResumePlan> plan;
    std::unique_ptr<OutputLock> lock;
    std::unique_ptr<InPlaceOutput> in_place;
    if (!a->resume.empty()) {
      // FILE, or its working file FILE.partial, names the run
      const std::string suffix = ".partial";
      if (a->resume.size() > suffix.size() && a->resume.compare(a->resume.size() - suffix.size(), suffix.size(), suffix) == 0)
        a->resume.resize(a->resume.size() - suffix.size());
      lock = std::make_unique<OutputLock>(a->resume);  // before anything reads the file
      if (a->model != "full") throw InputError("", 0, "--resume", "only runs of --model full can be resumed");
      if (!a->output.empty() && a->output != a->resume)
        throw InputError("", 0, "--output", "--resume continues FILE itself; do not name another output");
      std::optional<Scenario> given;
      if (!a->scenario.empty()) given = load_scenario(a->scenario, sets);
      else if (!sets.empty())
        throw InputError("", 0, "--resume", "--set, --duration or --checkpoint-interval need the scenario named too");
      in_place = std::make_unique<InPlaceOutput>(a->resume);
      try {
        plan = prepare_resume(a->resume, given);
      } catch (const InputError& e) {
        if (!in_place->adopted) throw;
        throw InputError(e.file, e.line, e.key, e.reason + " [" + a->resume + ": " + in_place->written_by() +
                                                    "; it is left as it was]");
      }
      opt.resume = &plan->checkpoint;
      opt.output_path = a->resume;
    }
    if (a->scenario.empty()) a->scenario = default_scenario();
    Scenario sc = plan ? plan->scenario : load_scenario(a->scenario, sets);
    if (!plan) {
      opt.output_path = a->output.empty() ? default_output_path(sc) : a->output;
      lock = std::make_unique<OutputLock>(opt.output_path);
    }
    check_run_memory(sc);
    check_output_size(sc, opt.output_path, a->allow_large_output);
    opt.progress = !a->no_progress && isatty(STDERR_FILENO);
    opt.steady = a->steady;
    install_stop_signal_handlers();
    ScenarioRun how;
    how.model = a->model == "thesis" ? RunModel::Thesis : a->model == "linearized" ? RunModel::Linearized : RunModel::Full;
    how.stepping = a->linear_stepping == "dopri5" ? LinearStepping::Dopri5
                   : a->linear_stepping == "zoh"  ? LinearStepping::Zoh
                                                  : LinearStepping::Foh;
    how.allow_unstable = a->allow_unstable;
    how.notice = [](const std::string& s) { std::fprintf(stderr, "arisim: %s\n", s.c_str()); };
    RunResult r;
    try {
      r = run_scenario(sc, how, opt);
    } catch (const RunError& e) {
      const std::string work = working_path(opt.output_path);
      if (!std::filesystem::exists(work)) throw;
      throw RunError(std::string(e.what()) + "; the samples written so far are in " + work + " (flagged incomplete" +
                     (std::filesystem::exists(checkpoint_path(opt.output_path))
                          ? "; arisim run --resume " + opt.output_path + " continues it)"
                          : ")"));
    }
    std::printf("wrote %s: %ld samples over %s s simulated, %ld steps, %.3f s wall (%.0fx real time)\n",
                opt.output_path.c_str(), r.stats.samples, units::shortest_text(r.stats.t_end).c_str(), r.stats.steps, r.wall_seconds,
                r.stats.t_end / std::max(r.wall_seconds, 1e-9));
    const std::vector<const ArisSpec*> on = enabled_aris(sc);
    if (r.aris_saturated_samples >= 0 &&
        std::any_of(on.begin(), on.end(), [](const ArisSpec* s) { return !s->force_limit.empty(); }))
      std::printf("aris: %ld of %ld samples with an actuator at its force limit\n", r.aris_saturated_samples,
                  r.stats.samples);
    return 0;
  };
});

Registrar validate_cmd("validate", 20, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<RunArgs>();
  app.description(
      "Check a scenario (the loader's checks, then building its model, and whether a run of it fits in memory)\n"
      "and print it resolved in SI units (JSON). Exit status 2 on bad input, also when a known excitation is\n"
      "at or above the output Nyquist frequency output.rate/2 (unless output.allow_aliasing: true).");
  app.add_option("scenario", a->scenario, "scenario YAML file")->required();
  app.add_option("--set", a->sets, "override a scenario value: key.path=value")->take_all();
  return [a]() {
    Scenario sc = load_scenario(a->scenario, a->sets);
    const std::vector<std::string> notes = check_sampling(sc);  // refuses aliased excitations
    check_buildable(sc);  // what run would refuse while building the model, or for want of memory
    std::cout << scenario_to_json(sc) << "\n";
    std::cerr << scenario_summary(sc) << "\n";
    for (const std::string& n : notes) std::cerr << n << "\n";
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
