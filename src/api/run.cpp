// api::run and api::open: `arisim run` through sim/run_scenario.hpp, the
// output read back from the file written or from the file held in memory.
#include <atomic>
#include <chrono>

#include "arisim/io/recorder.hpp"
#include "arisim/sim/run_scenario.hpp"
#include "internal.hpp"

namespace arisim::api {

Result run(const Scenario& scenario, const RunOptions& o) {
  return guarded([&] {
    // as `arisim run --duration D --integrator M`: overrides after the scenario's own
    std::vector<std::string> extra;
    if (o.duration) extra.push_back(duration_override(*o.duration));
    if (!o.integrator.empty()) extra.push_back("integrator.method=" + o.integrator);
    const arisim::Scenario sc = with_overrides(scenario.impl().sc, extra);

    ScenarioRun how;
    how.model = o.model == Model::Thesis       ? RunModel::Thesis
                : o.model == Model::Linearized ? RunModel::Linearized
                                               : RunModel::Full;
    how.stepping = o.linear_stepping == LinearStepping::Zoh      ? arisim::LinearStepping::Zoh
                   : o.linear_stepping == LinearStepping::Dopri5 ? arisim::LinearStepping::Dopri5
                                                                 : arisim::LinearStepping::Foh;
    how.allow_unstable = o.allow_unstable;
    how.notice = o.notice;

    arisim::RunOptions ro;
    FileImage image;
    // In memory the name only labels the image, but HDF5 refuses two open
    // files of one name: each run held in memory gets its own (runs may overlap in threads).
    static std::atomic<long> memory_runs{0};
    ro.output_path = o.output.empty()
                         ? default_output_path(sc) + " (in memory, run " + std::to_string(++memory_runs) + ")"
                         : o.output;
    if (o.output.empty()) ro.memory = &image;
    const double t_end = sc.duration;
    if (o.progress) ro.on_time = [&o, t_end](double t) { o.progress(t, t_end); };
    ro.stop = o.stop;
    auto read_back = [&] {
      return o.output.empty() ? read_result_image(image.bytes, ro.output_path) : read_result_file(o.output);
    };
    const auto t0 = std::chrono::steady_clock::now();
    try {
      const RunResult rr = run_scenario(sc, how, ro);
      Result r = read_back();
      r.wall_seconds = rr.wall_seconds;
      return r;
    } catch (const RunError&) {
      // keep_partial: the recorder has closed the output flagged incomplete;
      // a run that wrote nothing rethrows
      if (!o.keep_partial || (o.output.empty() && image.bytes.empty())) throw;
      // a file output that did not complete stays in its working file (the
      // target is replaced only by a complete run)
      Result r = o.output.empty() ? read_back() : read_result_file(working_path(o.output));
      r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return r;
    }
  });
}

Result open(const std::string& path) {
  return guarded([&] { return read_result_file(path); });
}

}  // namespace arisim::api
