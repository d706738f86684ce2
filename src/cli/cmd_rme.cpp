// arisim rme: the RME flight comparison (thesis Sec. 9.2, Figs. 24-26):
// SISO isolation x->x, y->y, z->z averaged over the thesis code's 1/3-octave
// bands, beside the STS-79 flight data, for the thesis model and the full
// model (analysis/rme.hpp; docs/aris.md "RME comparison").
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <algorithm>
#include <limits>

#include "arisim/analysis/parallel.hpp"
#include "arisim/analysis/rme.hpp"
#include "arisim/error.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/study/mpi_dwells.hpp"
#include "arisim/study/sweep.hpp"
#include "arisim/units/format.hpp"
#include "arisim/units/units.hpp"
#include "command.hpp"
#include "quantity_option.hpp"

namespace arisim::cli {

int cli_rack_index(const Scenario& sc, const std::string& name);  // cmd_modes.cpp

namespace {

constexpr const char* kUnits = analysis::kRmeUnits;

struct RmeArgs {
  std::string scenario, rack, out_file, amplitude = "1 ug";
  std::vector<std::string> sets;
  std::string factor, transition, rotation_transition;
  std::vector<int> bands;
  std::string axes = "xyz";
  double settle = 20.0, fit = std::numeric_limits<double>::quiet_NaN();  // NaN: the start's default
  bool json = false, no_full = false, no_amplitude_full = false;
  int jobs = 0;
  bool steady = true;
};

double at(const std::vector<double>& v, size_t i) {
  return i < v.size() ? v[i] : std::numeric_limits<double>::quiet_NaN();
}

void write_json(std::ostream& os, const analysis::RmeResult& r, const std::string& scenario) {
  os << analysis::rme_json(r, scenario) << "\n";
}

void write_table(std::ostream& os, const analysis::RmeResult& r) {
  for (const auto& n : r.notes) os << "# " << n << "\n";
  for (const auto& a : r.axes) {
    os << "\naxis " << a.axis << ": station " << a.axis << " acceleration -> rack CM " << a.axis
       << " specific force, band averages [" << kUnits << "]\n";
    char b[256];
    std::snprintf(b, sizeof b, "%5s %10s %8s %8s %8s %8s %8s", "band", "center_Hz", "flight", "thesis", "diff",
                  "full", "diff");
    os << b;
    if (r.has_amplitude) {
      std::snprintf(b, sizeof b, " %8s %8s %8s %8s %8s", "amp_th", "diff", "small", "amp_full", "diff");
      os << b;
    }
    os << "\n";
    for (size_t i = 0; i < r.center_hz.size(); ++i) {
      std::snprintf(b, sizeof b, "%5d %10.4g %8.2f %8.2f %+8.2f %8.2f %+8.2f", r.bands[i] + 15, r.center_hz[i],
                    a.flight_db[i], a.thesis_db[i], a.thesis_db[i] - a.flight_db[i], a.full_db[i],
                    a.full_db[i] - a.flight_db[i]);
      os << b;
      if (r.has_amplitude) {
        std::snprintf(b, sizeof b, " %8.2f %+8.2f %8.2f %8.2f %+8.2f", at(a.amplitude_thesis_db, i),
                      at(a.amplitude_thesis_db, i) - a.flight_db[i], at(a.amplitude_small_db, i),
                      at(a.amplitude_full_db, i), at(a.amplitude_full_db, i) - a.flight_db[i]);
        os << b;
      }
      os << "\n";
    }
    std::snprintf(b, sizeof b, "  RMS(model - flight) [dB]: thesis %.2f, full %.2f", a.rms_thesis, a.rms_full);
    os << b;
    if (r.has_amplitude) {
      std::snprintf(b, sizeof b, ", amplitude-dependent thesis %.2f, full %.2f", a.rms_amplitude_thesis,
                    a.rms_amplitude_full);
      os << b;
    }
    os << "\n";
  }
}

Registrar rme_cmd("rme", 45, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<RmeArgs>();
  app.description(
      "RME flight comparison (thesis Sec. 9.2, Figs. 24-26): SISO isolation station x->rack x, y->y, z->z\n"
      "(station translational acceleration -> rack CM specific force) averaged over the thesis code's\n"
      "1/3-octave bands (mean of |H| over its 150-point grid), at the 15 flight band centres 0.042-1.07 Hz,\n"
      "beside the STS-79 flight data, for the thesis model (linear closed loop) and the full model (sine\n"
      "dwell on the nonlinear model at every grid point of each band; slow, --no-full skips it).  With an\n"
      "amplitude-dependent umbilical (umbilicals[i].amplitude_dependence, or --small-motion-factor and\n"
      "--transition) also the describing-function thesis model and the full model at the --amplitude level.");
  app.add_option("scenario", a->scenario, "scenario YAML file with an aris: section")->required();
  app.add_option("--set", a->sets, "override a scenario value: key.path=value")->take_all();
  app.add_option("--rack", a->rack, "rack name (default: the first rack)");
  app.add_option("--amplitude", a->amplitude,
                 "station acceleration amplitude of the dwell and of the describing function (default \"1 ug\")");
  app.add_option("--small-motion-factor", a->factor, "add amplitude dependence to the rack's umbilicals: K_small/K_large");
  app.add_option("--transition", a->transition, "... its transition amplitude x0 of the translations (e.g. \"1 mm\")");
  app.add_option("--rotation-transition", a->rotation_transition, "... of the rotations (e.g. \"1 mrad\"; default: linear)");
  app.add_option("--bands", a->bands, "flight bands to compute, 15..29 (default all)")->delimiter(',');
  add_quantity_option(app, "--settle", a->settle, units::kTime,
                      "sine dwell with --no-steady: time discarded before the fit, at least one period (default 20 s)");
  add_quantity_option(app, "--fit", a->fit, units::kTime,
                      "sine dwell: time fitted, whole periods (default: at the steady state at least " +
                          std::to_string(analysis::kSteadyFitPeriods) + " period(s) and " +
                          units::shortest_text(analysis::kSteadyFitTime) +
                          " s; with --no-steady at least 2 periods and 40 s)");
  app.add_option("--axes", a->axes, "axes to compare, any of x, y, z (default xyz)");
  app.add_flag("--steady,!--no-steady", a->steady,
               "full model (default --steady): start every sine dwell at the periodic steady state of the\n"
               "nonlinear model, found by shooting from the thesis loop's steady state, and fit whole periods\n"
               "from there (nothing settled: --settle is not used).  --no-steady: start on the thesis loop's\n"
               "steady state and discard --settle before a fit of --fit (slower; the same numbers within 1e-4 dB)");
  app.add_flag("--no-full", a->no_full, "thesis model only (no sine dwell)");
  app.add_flag("--no-amplitude-full", a->no_amplitude_full, "no sine dwell with the amplitude-dependent umbilical");
  app.add_option("--jobs", a->jobs,
                 "sine dwells run at once: threads (default: the machine's cores; 1: one after the other; under\n"
                 "mpirun: threads of rank 0 beside the other ranks, default 1).  The result is the same bit for bit\n"
                 "for every N and every number of ranks")
      ->check(CLI::PositiveNumber);
  app.add_flag("--json", a->json, "print JSON: bands[] {center_hz, flight_db, thesis_db, full_db, diff}, rms");
  app.add_option("-o,--output-file", a->out_file, "also write the JSON to FILE");
  return [a]() {
    Scenario sc = load_scenario(a->scenario, a->sets);
    analysis::RmeOptions o;
    o.rack_index = cli_rack_index(sc, a->rack);
    o.full = !a->no_full;
    o.amplitude_full = !a->no_amplitude_full;
    if (!(a->settle >= 0.0) || !(std::isnan(a->fit) || a->fit > 0.0)) throw InputError("", 0, "--settle/--fit", "need settle >= 0, fit > 0");
    o.settle_min = a->settle;
    o.steady = a->steady;
    if (a->fit > 0.0) (o.steady ? o.steady_fit_min : o.fit_min) = a->fit;
    try {
      o.amplitude.station_accel = units::to_si(a->amplitude, units::kAcceleration);
    } catch (const std::invalid_argument& e) {
      throw InputError("", 0, "--amplitude", e.what());
    }
    if (!(o.amplitude.station_accel > 0.0)) throw InputError("", 0, "--amplitude", "must be > 0");
    o.axes.clear();
    for (char c : a->axes) {
      const auto k = std::string("xyz").find(c);
      if (k == std::string::npos || std::find(o.axes.begin(), o.axes.end(), int(k)) != o.axes.end())
        throw InputError("", 0, "--axes", "expected distinct letters x, y, z, got '" + a->axes + "'");
      o.axes.push_back(static_cast<int>(k));
    }
    if (o.axes.empty()) throw InputError("", 0, "--axes", "empty");
    for (int b : a->bands) {
      if (b < 15 || b > 29) throw InputError("", 0, "--bands", "band numbers are 15..29, got " + std::to_string(b));
      o.bands.push_back(b - 15);
    }
    if (!a->factor.empty() || !a->transition.empty()) {
      if (a->factor.empty() || a->transition.empty())
        throw InputError("", 0, "--small-motion-factor/--transition", "give both");
      AmplitudeDependenceSpec ad;
      try {
        ad.small_motion_factor = units::to_si(a->factor, units::kDimensionless);
        ad.transition = units::to_si(a->transition, units::kLength);
        if (!a->rotation_transition.empty()) ad.rotation_transition = units::to_si(a->rotation_transition, units::kAngle);
      } catch (const std::invalid_argument& e) {
        throw InputError("", 0, "--small-motion-factor/--transition", e.what());
      }
      if (!(ad.small_motion_factor >= 1.0)) throw InputError("", 0, "--small-motion-factor", "must be >= 1");
      if (!(ad.transition > 0.0)) throw InputError("", 0, "--transition", "must be > 0");
      for (auto& u : sc.umbilicals)
        if (u.rack == sc.racks[o.rack_index].name) u.amplitude_dependence = ad;
    }
    install_stop_signal_handlers();
    o.progress = [](const std::string& s) { std::cerr << s << "\n"; };
    std::unique_ptr<study::MpiDwells> mpi;  // under mpirun: the dwells over the ranks; rank 0 prints and writes
    if (study::launched_by_mpi()) {
      mpi = std::make_unique<study::MpiDwells>(a->jobs > 0 ? a->jobs : 1);
      o.map_dwells = mpi->map();
    } else {
      o.jobs = a->jobs > 0 ? a->jobs : analysis::default_jobs();
    }
    const analysis::RmeResult r = analysis::rme_compare(sc, o);
    if (mpi && mpi->rank() != 0) return 0;
    if (!a->out_file.empty()) {
      std::ofstream f(a->out_file);
      if (!f) throw RunError("cannot write '" + a->out_file + "'");
      write_json(f, r, a->scenario);
    }
    if (a->json) write_json(std::cout, r, a->scenario);
    else write_table(std::cout, r);
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
