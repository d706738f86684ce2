// arisim plot: PNG figures of a run, a sweep table, or the JSON of freqresp,
// rme, terms and analyze, drawn by python/arisim/plot.py with the Python
// interpreter found at build time (cmake/plot_python.cmake; the environment
// variable ARISIM_PYTHON overrides it).  A run without /analysis is analysed
// here (as `arisim analyze --no-write`) into a temporary file the script reads,
// so the band RMS and PSD figures need no earlier step.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "arisim/analysis/analyze.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/units/units.hpp"
#include "cli/plot_python.hpp"
#include "command.hpp"

extern char** environ;

namespace arisim::cli {
namespace {

struct PlotArgs {
  std::vector<std::string> files;
  std::string outdir = ".", name, title, requirement, x, y, metric, fmin, fmax;
  std::vector<std::string> signals, hlines;
  bool magnitude_only = false, phase_only = false;
  int dpi = 120;
};

bool is_hdf5(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  char sig[8] = {};
  return f.read(sig, 8) && std::memcmp(sig, "\x89HDF\r\n\x1a\n", 8) == 0;
}

// FILE or FILE:LABEL (a label after an existing file name) -> FILE.
std::string file_part(const std::string& arg) {
  std::error_code ec;
  if (std::filesystem::exists(arg, ec)) return arg;
  for (size_t i = arg.find(':'); i != std::string::npos; i = arg.find(':', i + 1))
    if (std::filesystem::exists(arg.substr(0, i), ec)) return arg.substr(0, i);
  return arg;
}

std::string interpreter() {
  const char* e = std::getenv("ARISIM_PYTHON");
  return e && *e ? std::string(e) : std::string(kPlotPython);
}

// python/arisim/plot.py of the source tree; else the copy beside the binary (build/python/arisim/).
std::string script() {
  std::error_code ec;
  if (std::filesystem::exists(kPlotScript, ec)) return kPlotScript;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  const auto copy = exe.parent_path() / "python" / "arisim" / "plot.py";
  if (!ec && std::filesystem::exists(copy, ec)) return copy.string();
  throw RunError(std::string("the plotting module is missing: ") + kPlotScript + " (and no copy beside the binary)");
}

std::string hz(const std::string& text, const char* option) {
  try {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", units::to_si(text, units::kFrequency));
    return buf;
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, option, e.what());
  }
}

// A temporary file removed when it goes out of scope.
struct TempFile {
  std::string path;
  ~TempFile() {
    std::error_code ec;
    if (!path.empty()) std::filesystem::remove(path, ec);
  }
};

// Analyses a run into `tmp` (the run itself is not written).  False when there is nothing to analyse.
bool analyse_into(const std::string& run, const PlotArgs& a, const std::string& tmp) {
  analysis::AnalysisOptions opt;
  if (!a.requirement.empty()) opt.requirement = a.requirement;
  const analysis::FileReport r = analysis::analyze_file(run, a.signals, opt, false);
  for (const auto& w : r.warnings) std::cerr << "arisim: warning: " << w << "\n";
  for (const auto& s : r.signals) analysis::write_analysis(tmp, s, r.curve);
  return !r.signals.empty();
}

int run_python(const std::string& py, std::vector<std::string> args) {
  std::vector<char*> argv;
  for (auto& s : args) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int err = posix_spawnp(&pid, py.c_str(), nullptr, nullptr, argv.data(), environ);
  if (err != 0)
    throw RunError("cannot start the Python interpreter '" + py + "': " + std::strerror(err) +
                   " (set ARISIM_PYTHON to a python3 with numpy, h5py and matplotlib)");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw RunError(std::string("waiting for the plotting process: ") + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  throw RunError("the plotting process (" + py + ") was killed by signal " + std::to_string(WTERMSIG(status)));
}

Registrar plot_cmd("plot", 50, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<PlotArgs>();
  app.description(
      "PNG figures of arisim outputs; the kind of each file is detected:\n"
      "  run (HDF5 of `arisim run`)    time history, 1/3-octave band RMS stepped against the requirement, PSD\n"
      "                                (a run without /analysis is analysed here; the file is not changed)\n"
      "  sweep table (`arisim sweep`)  worst band ratio over the table's own parameter columns (--x, --y)\n"
      "  freqresp (JSON, CSV, HDF5)    Bode magnitude and phase; several files overlay, FILE:LABEL names a curve\n"
      "  rme, terms, analyze (--json)  isolation against flight, term chart, band RMS\n"
      "  work-precision CSV            cpu time against error (benchmarks/work_precision.sh)\n"
      "The scenario's name heads every figure; bands and cases above the requirement are marked in red.\n"
      "Files: DIR/STEM_FIGURE.png (STEM: --name, else the first file's stem); with --name and one figure,\n"
      "DIR/NAME.png.  Drawn by python/arisim/plot.py with the Python found when arisim was built\n"
      "(needs numpy, h5py, matplotlib); the environment variable ARISIM_PYTHON overrides it.\n"
      "Frequencies take units (\"1 mHz\"); a bare number is Hz.");
  app.add_option("files", a->files, "output file(s) to plot")->required()->take_all();
  app.add_option("-o,--output-dir", a->outdir, "directory for the PNG files (created; default: .)");
  app.add_option("--name", a->name, "file name stem of the PNGs (default: the first file's stem)");
  app.add_option("--signal", a->signals, "signal to draw, e.g. /rack/specific_force_cm; repeatable")
      ->allow_extra_args(false);
  app.add_option("--requirement", a->requirement,
                 "requirement curve for a run analysed here (as `arisim analyze --requirement`; "
                 "default: the file's /analysis, else iss)");
  app.add_option("--title", a->title, "title in place of the scenario name (Bode: after it)");
  app.add_option("--x", a->x, "sweep: parameter column on the horizontal axis, e.g. racks[0].mass");
  app.add_option("--y", a->y, "sweep: a second parameter; adds a colour map over (x, y)");
  app.add_option("--metric", a->metric,
                 "sweep: summary column, e.g. rack/worst_band_ratio (default: every SIG/worst_band_ratio)");
  app.add_flag("--magnitude-only", a->magnitude_only, "Bode: magnitude only");
  app.add_flag("--phase-only", a->phase_only, "Bode: phase only");
  app.add_option("--hline", a->hlines, "Bode: reference line on the magnitude, DB[:LABEL]; repeatable")
      ->allow_extra_args(false);
  app.add_option("--fmin", a->fmin, "Bode: lowest frequency shown (Hz, or with a unit)");
  app.add_option("--fmax", a->fmax, "Bode: highest frequency shown (Hz, or with a unit)");
  app.add_option("--dpi", a->dpi, "resolution of the PNGs (default 120)")->check(CLI::Range(20, 1200));
  return [a]() {
    const std::string py = interpreter();
    if (py.empty()) {
      std::cerr << "arisim: error: plot: no Python interpreter with numpy, h5py and matplotlib was found when "
                   "arisim was built (tried: "
                << kPlotPythonTried
                << ").  Install them (Debian: apt install python3-numpy python3-h5py python3-matplotlib) and "
                   "re-run cmake, or set ARISIM_PYTHON=/path/to/python3.\n";
      return 2;
    }
    for (const auto& f : a->files) {
      std::error_code ec;
      if (!std::filesystem::exists(file_part(f), ec)) throw InputError(file_part(f), 0, "", "no such file");
    }
    std::vector<std::string> args = {py, script()};
    for (const auto& f : a->files) args.push_back(f);
    args.insert(args.end(), {"-o", a->outdir, "--dpi", std::to_string(a->dpi)});
    auto opt = [&](const char* flag, const std::string& v) {  // --flag=VALUE: a value may start with '-'
      if (!v.empty()) args.push_back(std::string(flag) + "=" + v);
    };
    opt("--name", a->name);
    opt("--title", a->title);
    opt("--x", a->x);
    opt("--y", a->y);
    opt("--metric", a->metric);
    if (!a->fmin.empty()) opt("--fmin", hz(a->fmin, "--fmin"));
    if (!a->fmax.empty()) opt("--fmax", hz(a->fmax, "--fmax"));
    for (const auto& s : a->signals) opt("--signal", s);
    for (const auto& h : a->hlines) opt("--hline", h);
    if (a->magnitude_only) args.push_back("--magnitude-only");
    if (a->phase_only) args.push_back("--phase-only");

    // A run without /analysis, or with another requirement or signals asked for: analysed into a temporary file.
    TempFile tmp;
    const std::string first = file_part(a->files.front());
    if (a->files.size() == 1 && is_hdf5(first) && h5_exists(first, "/time") && !h5_exists(first, "/cases") &&
        (!h5_exists(first, "/analysis") || !a->requirement.empty() || !a->signals.empty())) {
      tmp.path = (std::filesystem::temp_directory_path() /
                  ("arisim-plot-" + std::to_string(static_cast<long>(getpid())) + "-analysis.h5"))
                     .string();
      std::error_code ec;
      std::filesystem::remove(tmp.path, ec);
      if (analyse_into(first, *a, tmp.path)) opt("--analysis", tmp.path);
    }
    std::cout.flush();
    return run_python(py, args);
  };
});

}  // namespace
}  // namespace arisim::cli
