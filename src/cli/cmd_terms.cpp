// arisim terms: the term-significance study.
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <thread>

#include "arisim/analysis/term_study.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/run_scenario.hpp"
#include "command.hpp"
#include "quantity_option.hpp"

namespace arisim::cli {
namespace {

struct TermsArgs {
  std::string scenario, output;
  std::vector<std::string> sets;
  bool json = false;
  bool steady = false;
  int jobs = 0;
  double discard = 0.0, duration = -1.0;
  std::string requirement = "iss";
};

Registrar terms_cmd("terms", 40, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<TermsArgs>();
  app.description(
      "Measure how much each orbital term matters: runs the scenario with every term on, then with each off in turn\n"
      "(tidal_gravity, centripetal, coriolis, tangential, gravity_gradient_torque, rotational_coupling),\n"
      "disturber_coupling (rotor bodies vs prescribed imbalance force) and thesis_linear (Eq. 73); reports the\n"
      "difference in rack and science-point specific force (micro-g): quasi-steady and vibratory, peak, RMS and\n"
      "1/3-octave bands against the requirement, beside the thesis's own estimate (thesis_ug).  Verdicts in words,\n"
      "vibratory and quasi-steady (against the 1 ug quasi-steady requirement); the rule is printed under the table.\n"
      "On a flexible station (station.mode: flexible) two more entries, each the difference of two runs of the same\n"
      "assembly: station_feedback (station.coupling two_way minus one_way) and station_local_rigidity\n"
      "(station.interface per_node minus rigid_patch).\n"
      "On a terminal, a progress line goes to stderr.");
  app.add_option("scenario", a->scenario, "scenario YAML file")->required();
  app.add_option("-o,--output", a->output, "HDF5 file for the table (/terms/table, attribute json)");
  app.add_option("--set", a->sets, "override a scenario value: key.path=value")->take_all();
  add_quantity_option(app, "--duration", a->duration, units::kTime, "run length (overrides the scenario)");
  add_quantity_option(app, "--discard", a->discard, units::kTime,
                      "time dropped from the start of every statistic (transients; default 0, stated in the output)");
  app.add_flag("--steady", a->steady,
               "start every run (the reference and each case) at its own periodic steady state, found by shooting\n"
               "(Newton on the one-period map of the full model; the thesis model's own map for thesis_linear), so\n"
               "that no start-up transient needs discarding; the residual |P(x)-x| is printed.  Needs periodic\n"
               "forcing (station sines, sine forces, constant-speed rotors with a common period; no random or CSV\n"
               "input, nothing ramping after t = 0, no sampled ARIS controller or accelerometer noise, a circular\n"
               "orbit; a flexible station's modes are solved for as well)");
  app.add_option("--requirement", a->requirement, "requirement curve for the band ratios: iss | thesis")
      ->check(CLI::IsMember({"iss", "thesis"}));
  app.add_option("--jobs", a->jobs, "parallel runs (default: the machine's cores)");
  app.add_flag("--json", a->json, "print the table as JSON on stdout");
  return [a]() {
    std::vector<std::string> sets = a->sets;
    if (a->duration >= 0) sets.push_back(duration_override(a->duration));
    const Scenario sc = load_scenario(a->scenario, sets);
    analysis::TermStudyOptions opt;
    opt.jobs = a->jobs > 0 ? a->jobs : std::max(1u, std::thread::hardware_concurrency());
    opt.discard = a->discard;
    opt.steady = a->steady;
    opt.requirement = a->requirement;
    const bool tty = ::isatty(STDERR_FILENO) == 1;
    if (tty) {
      opt.progress = [](int done, int total, const std::string& name) {
        std::fprintf(stderr, "\rarisim terms: %d/%d runs done (last: %s)\033[K", done, total, name.c_str());
        if (done == total) std::fprintf(stderr, "\n");
        std::fflush(stderr);
      };
      std::fprintf(stderr, "arisim terms: %zu runs of %g s\n", analysis::term_study_plan(sc).runs.size(), sc.duration);
    }
    const analysis::TermStudy st = analysis::run_term_study(sc, opt);
    if (!a->output.empty()) analysis::write_term_study(a->output, st);
    if (a->json) std::cout << analysis::term_study_json(st) << "\n";
    else std::cout << analysis::term_study_table(st);
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
