// arisim sweep: parameter sweeps and Monte Carlo over scenarios (docs/studies.md).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "arisim/sim/simulation.hpp"
#include "arisim/study/sweep.hpp"
#include "command.hpp"

namespace arisim::cli {
namespace {

struct SweepArgs {
  std::string sweep, output;
  int jobs = 0;
  long max_cases = -1;
  bool quiet = false;
};

void print_report(const study::SweepReport& r, const std::string& out) {
  std::printf("%s: %ld cases, %ld already in the table, %ld run (%ld failed), %s; %d rank(s), %.2f s wall",
              out.c_str(), r.total, r.skipped, r.ran, r.failed,
              r.complete ? "complete" : (r.interrupted ? "INTERRUPTED (rerun to resume)" : "incomplete (rerun to resume)"),
              r.ranks, r.wall_s);
  if (r.ran > 0) std::printf(", %.3f s per case", r.wall_s / static_cast<double>(r.ran));
  std::printf("\n");
}

Registrar sweep_cmd("sweep", 45, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<SweepArgs>();
  app.description(
      "Run a parameter sweep or Monte Carlo study: a base scenario, common overrides and a grid, random\n"
      "samples or a list of cases (SWEEP.yaml, docs/studies.md).  Each case's summary (quasi-steady and\n"
      "1/3-octave band RMS specific force, worst band against the requirement, peak actuator force,\n"
      "stability margin, term ratios) is one row of an HDF5 table, written after every case; rerunning\n"
      "on an existing table skips the cases already there.  Under mpirun the cases are spread over the\n"
      "ranks (rank 0 hands them out and writes the table); otherwise --jobs threads.");
  app.add_option("sweep", a->sweep, "sweep YAML file")->required();
  app.add_option("-o,--output", a->output, "HDF5 table (default: the sweep file's name with .h5, here)");
  app.add_option("--jobs", a->jobs,
                 "parallel cases: threads (default: the machine's cores; under mpirun: threads per rank, default 1)");
  app.add_option("--max-cases", a->max_cases, "stop after this many new cases (to test resuming)");
  app.add_flag("--quiet", a->quiet, "no line per case on stderr");
  return [a]() {
    study::SweepOptions opt;
    opt.output = a->output.empty() ? std::filesystem::path(a->sweep).stem().string() + ".h5" : a->output;
    opt.max_cases = a->max_cases;
    opt.quiet = a->quiet;
    if (study::launched_by_mpi()) {
      opt.jobs = a->jobs > 0 ? a->jobs : 1;
      return study::run_sweep_mpi(a->sweep, opt, [&](const study::SweepReport& r) { print_report(r, opt.output); });
    }
    opt.jobs = a->jobs > 0 ? a->jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    const study::SweepSpec sp = study::load_sweep(a->sweep);
    install_stop_signal_handlers();
    const study::SweepReport r = study::run_sweep_threads(sp, opt);
    print_report(r, opt.output);
    return r.interrupted ? 2 : 0;
  };
});

}  // namespace
}  // namespace arisim::cli
