#include "arisim/sim/run_scenario.hpp"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "arisim/error.hpp"
#include "arisim/io/output_name.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/aris_stability.hpp"
#include "arisim/scenario/check_sampling.hpp"

namespace arisim {

const char* run_model_name(RunModel m) {
  return m == RunModel::Thesis ? "thesis" : m == RunModel::Linearized ? "linearized" : "full";
}

std::string duration_override(double seconds) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "duration=%.17g s", seconds);
  return buf;
}

std::string default_output_path(const Scenario& sc) {
  return (sc.name.empty() ? std::string("arisim_out") : safe_file_name(sc.name)) + ".h5";
}

RunResult run_scenario(const Scenario& sc, const ScenarioRun& how, const RunOptions& opt) {
  auto notice = [&](const std::string& s) {
    if (how.notice) how.notice(s);
  };
  if (how.model == RunModel::Thesis && sc.racks.size() != 1)
    throw InputError(sc.source_file, 0, "racks",
                     "--model thesis simulates one rack (the thesis's Eq. 73); the scenario has " +
                         std::to_string(sc.racks.size()) + ": use --model full or --model linearized");
  if (how.model != RunModel::Full && sc.output.checkpoint_interval > 0)
    throw InputError(sc.source_file, 0, "output.checkpoint_interval", "checkpoints are written by --model full only");
  for (const std::string& n : check_sampling(sc)) notice(n);  // refuses aliased excitations
  if (const std::vector<const ArisSpec*> on = enabled_aris(sc); !on.empty()) {
    // refuse an unstable controller before spending the run on it
    const LoopStability st = aris_loop_stability(sc);
    if (!st.stable && !how.allow_unstable)
      throw InputError(sc.source_file, 0, "aris", st.message + "; refusing to run (pass --allow-unstable to run anyway)");
    if (!st.stable) notice("warning: " + st.message + " (running: --allow-unstable)");
    const bool sampled = std::any_of(on.begin(), on.end(), [](const ArisSpec* s) { return aris_sampled(*s); });
    if (on.size() > 1 && sc.station.mode == StationMode::Free && !sampled) {
      // the racks couple through a free station: the whole linearised system, every loop closed
      linear::FullLinearOptions lo;
      lo.prescribe_free_station = false;
      const linear::FullStability fs = linear::full_loop_stability(linear::linearize_full(sc, lo));
      if (!fs.stable && !how.allow_unstable)
        throw InputError(sc.source_file, 0, "aris", fs.message + "; refusing to run (pass --allow-unstable to run anyway)");
      if (!fs.stable) notice("warning: " + fs.message + " (running: --allow-unstable)");
    }
    const IntegratorMethod m = sc.integrator.method;
    if (how.model == RunModel::Full && sampled && m != IntegratorMethod::Dopri5 && m != IntegratorMethod::ArkodeErk &&
        m != IntegratorMethod::Etdrk4 && m != IntegratorMethod::Encke)
      notice("note: a sampled ARIS controller (or held sensor noise) restarts the integrator at every sample "
             "instant, and each restart of " + to_string(m) + " recomputes its Jacobian; dopri5 is much faster here "
             "(--integrator dopri5; docs/aris.md)");
  }
  RunResult r = how.model == RunModel::Thesis       ? run_thesis_to_file(sc, opt, how.stepping)
                : how.model == RunModel::Linearized ? run_linearized_to_file(sc, opt, how.stepping)
                                                    : run_to_file(sc, opt);
  for (const std::string& n : r.notes) notice(n);
  return r;
}

}  // namespace arisim
