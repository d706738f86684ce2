// arisim freqresp: frequency response of one input/output pair, from the
// thesis model, the linearised full model, or a sine dwell on the nonlinear
// full model.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "arisim/analysis/parallel.hpp"
#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/analysis/views.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/study/mpi_dwells.hpp"
#include "arisim/study/sweep.hpp"
#include "arisim/units/format.hpp"
#include "arisim/units/units.hpp"
#include "arisim/version.hpp"
#include "command.hpp"
#include "quantity_option.hpp"

namespace arisim::cli {

// cmd_modes.cpp
int cli_rack_index(const Scenario& sc, const std::string& name);

namespace {

struct FreqArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string input, output;
  std::string model;  // "" = thesis (default)
  std::string method = "linear";
  double fmin = 1e-3, fmax = 10.0;
  int points = -1;
  std::string at;
  std::string units = "si";
  std::string amplitude;
  std::string out_file;
  std::string rack;
  std::string thesis_terms = "off";
  double settle = 0.0;
  int periods = 0;
  bool from_rest = false;
  bool steady = true;
  bool open_loop = false;
  bool closed_loop = false;  // accepted, no effect
  bool json = false;
  int jobs = 0;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t[]");
  const auto e = s.find_last_not_of(" \t[]");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// "1.75,1.59,3.17 ft" (or "[1.75, 1.59, 3.17] ft", or metres without a unit)
Vec3 parse_point(const std::string& text) {
  std::string t = trim(text);
  const auto last_comma = t.rfind(',');
  if (last_comma == std::string::npos)
    throw InputError("", 0, "--at", "expected \"X,Y,Z [UNIT]\", got '" + text + "'");
  std::string unit;
  const auto sp = t.find_first_of(" \t]", t.find_first_not_of(" \t", last_comma + 1));
  std::string nums = t;
  if (sp != std::string::npos) {
    unit = trim(t.substr(sp));
    nums = t.substr(0, sp);
  }
  std::vector<std::string> parts;
  size_t p0 = 0;
  while (true) {
    const auto c = nums.find(',', p0);
    parts.push_back(trim(nums.substr(p0, c == std::string::npos ? std::string::npos : c - p0)));
    if (c == std::string::npos) break;
    p0 = c + 1;
  }
  if (parts.size() != 3) throw InputError("", 0, "--at", "expected 3 components, got '" + text + "'");
  Vec3 v;
  for (int i = 0; i < 3; ++i) {
    try {
      v[i] = units::to_si(unit.empty() ? parts[i] : parts[i] + " " + unit, units::kLength);
    } catch (const std::invalid_argument& e) {
      throw InputError("", 0, "--at", e.what());
    }
  }
  return v;
}

void write_csv(const std::string& path, const linear::FreqResp& r, const std::vector<std::string>& header) {
  std::ofstream os(path);
  if (!os) throw RunError("cannot write '" + path + "'");
  for (const auto& h : header) os << "# " << h << "\n";
  os << "frequency [Hz],magnitude [" << r.units << "],magnitude [dB],phase [deg]\n";
  char buf[128];
  for (size_t k = 0; k < r.frequency_hz.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g\n", r.frequency_hz[k], r.magnitude[k],
                  r.magnitude_db[k], r.phase_deg[k]);
    os << buf;
  }
  if (!os) throw RunError("cannot write '" + path + "'");
}

void write_h5(const std::string& path, const linear::FreqResp& r, const Scenario& sc, const std::string& model,
              const std::string& method, const std::vector<std::string>& header) {
  std::error_code ec;
  std::filesystem::remove(path, ec);
  {
    RecorderInfo info;
    info.program_version = kVersion;
    info.git_commit = kGitCommit;
    info.scenario_yaml = sc.source_text;
    info.scenario_json = scenario_to_json(sc);
    info.model = model;  // thesis | linearized | full (the sine dwell on the nonlinear model)
    Recorder rec(path, info);
    rec.set_attribute("/", "input", r.input);
    rec.set_attribute("/", "output", r.output);
    rec.set_attribute("/", "units", r.units);
    rec.set_attribute("/", "method", method);
    std::string notes;
    for (const auto& h : header) notes += h + "\n";
    rec.set_attribute("/", "notes", notes);
    rec.finish(true, "complete: frequency response, " + std::to_string(r.frequency_hz.size()) + " frequencies");
  }
  auto col = [](const std::vector<double>& v) { return Eigen::MatrixXd(Eigen::Map<const Eigen::VectorXd>(v.data(), v.size())); };
  h5_write_matrix(path, "/frequency_hz", col(r.frequency_hz), "Hz", "", "frequency");
  h5_write_matrix(path, "/magnitude", col(r.magnitude), r.units, "", "|H| of " + r.input + " -> " + r.output);
  h5_write_matrix(path, "/magnitude_db", col(r.magnitude_db), "dB", "", "20 log10 |H|");
  h5_write_matrix(path, "/phase_deg", col(r.phase_deg), "deg", "", "arg H, unwrapped along frequency");
}

Registrar freqresp_cmd("freqresp", 41, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<FreqArgs>();
  app.description(
      "Frequency response of one input -> output pair: magnitude (linear, in the pair's units, and dB) and\n"
      "phase (deg, unwrapped).  Inputs: station.accel.x|y|z [m/s^2, station axes], station.angaccel.x|y|z\n"
      "[rad/s^2, about the rack's umbilical centroid], rack.force.x|y|z [N, rack axes, at --at].  Outputs:\n"
      "rack.accel.x|y|z (specific force at the rack CM, rack axes), rack.angaccel.x|y|z, rack.pos.x|y|z,\n"
      "rack.rot.x|y|z (relative to the station).  A flexible station (station.mode: flexible, --model full):\n"
      "input station.node.NAME.force.x|y|z [N, at node NAME along the node's axes: the station axes moved with\n"
      "the node, as a point force with body: station, node: NAME], output station.node.NAME.accel.x|y|z\n"
      "(specific force at node NAME, the node's axes [m/s^2]: what an accelerometer there reads).\n"
      "--model thesis (default): the thesis's rigid-rack model (Eq. 73).  --model full (or linearized): the\n"
      "Simbody model linearised about its equilibrium (a free station is held for the analysis; a flexible\n"
      "one stays free, its modes included).  If the rack has an enabled ARIS, every model includes its\n"
      "controller (the loop is closed; for the thesis model the linear ARIS controller of Figs. 18-22);\n"
      "--open-loop leaves the rack's ARIS out (the rack on its umbilicals alone).  The header (stderr with\n"
      "--json) and the JSON's \"model\" and \"loop\" say which system answered.  --method sine: sine dwell on\n"
      "the nonlinear full model, ARIS included as in the scenario (starts at the periodic steady state of the\n"
      "nonlinear model, fits whole periods; slow: few --points).");
  app.add_option("scenario", a->scenario, "scenario YAML file")->required();
  app.add_option("--set", a->sets, "override a scenario value: key.path=value")->take_all();
  app.add_option("--input", a->input, "input name, e.g. station.accel.x, station.node.NAME.force.x")->required();
  app.add_option("--output", a->output,
                 "output signal name, e.g. rack.accel.x (not a file: the file option is -o/--output-file,\n"
                 "unlike `run -o/--output FILE`)")
      ->required();
  app.add_option("--model", a->model, "thesis (default) | full | linearized (the same as full)")
      ->check(CLI::IsMember({"thesis", "full", "linearized"}));
  app.add_option("--method", a->method, "linear (default) | sine (full nonlinear model, time domain)")
      ->check(CLI::IsMember({"linear", "sine"}));
  add_quantity_option(app, "--fmin", a->fmin, units::kFrequency, "lowest frequency (default 1 mHz)");
  add_quantity_option(app, "--fmax", a->fmax, units::kFrequency, "highest frequency (default 10 Hz)");
  app.add_option("--points", a->points, "number of log-spaced frequencies (default 200; 8 with --method sine)");
  app.add_option("--at", a->at, "rack.force point, rack axes from the CM: \"X,Y,Z UNIT\" (metres without a unit)");
  app.add_option("--units", a->units, "si (default) | thesis (ft, lbf)")->check(CLI::IsMember({"si", "thesis"}));
  app.add_option("--amplitude", a->amplitude,
                 "sine amplitude, a quantity with a unit (\"1e-5 m/s^2\", \"1 ug\", \"0.01 N\"); a bare number is SI;\n"
                 "default: automatic");
  add_quantity_option(app, "--settle", a->settle, units::kTime, "sine: time discarded before the fit (whole periods; default 0)");
  app.add_option("--periods", a->periods,
                 "sine: periods fitted (default: at the steady state at least " + std::to_string(analysis::kSteadyFitPeriods) +
                     " and enough for " + units::shortest_text(analysis::kSteadyFitTime) +
                     " s; with --no-steady or --from-rest enough for 20 s, at least 2)");
  app.add_flag("--open-loop", a->open_loop,
               "leave the rack's ARIS out (its loop open; --method linear); the header says so");
  app.add_flag("--closed-loop", a->closed_loop,
               "accepted for old scripts and ignored: an enabled ARIS is always closed unless --open-loop");
  app.add_option("--jobs", a->jobs,
                 "sine: dwell frequencies run at once, threads (default: the machine's cores; 1: one after the\n"
                 "other; under mpirun: threads of rank 0 beside the other ranks, default 1).  The result is the same\n"
                 "bit for bit for every N and every number of ranks")
      ->check(CLI::PositiveNumber);
  CLI::Option* steady_opt =
      app.add_flag("--steady,!--no-steady", a->steady,
                   "sine (default --steady): refine the linear steady start to the periodic steady state of the\n"
                   "nonlinear model by shooting (Newton on the one-period map; its residual is printed) and fit from\n"
                   "there.  --no-steady: start on the linear steady state, discard --settle, fit at least 20 s\n"
                   "(slower; the same numbers within 1e-4 dB)");
  app.add_flag("--from-rest", a->from_rest,
               "sine: start at the equilibrium at rest instead of the linear steady state (no shooting)");
  app.add_option("--rack", a->rack, "rack name (default: the first rack)");
  app.add_option("--thesis-terms", a->thesis_terms, "thesis model: off (default, Eq. 73) | scenario")
      ->check(CLI::IsMember({"off", "scenario"}));
  app.add_option("-o,--output-file", a->out_file,
                 "write CSV (header with units), or HDF5 if FILE ends with .h5, and print a summary instead of the table");
  app.add_flag("--json", a->json,
               "print {\"frequency_hz\", \"magnitude\", \"magnitude_db\", \"phase_deg\", \"units\", \"input\", "
               "\"output\", \"model\", \"loop\", \"rack\"}");
  return [a, steady_opt]() {
    if (!(a->fmin > 0.0) || !(a->fmax >= a->fmin))
      throw InputError("", 0, "--fmin/--fmax", "need 0 < fmin <= fmax");
    const bool sine = a->method == "sine";
    if (sine && a->model == "thesis")  // given explicitly: a different model is not silently substituted
      throw InputError("", 0, "--model", "--method sine runs the full nonlinear model; give --model full (or none)");
    const int npts = a->points > 0 ? a->points : (sine ? 8 : 200);
    const Scenario sc = load_scenario(a->scenario, a->sets);
    // the thesis model's names, or the full model's (with a flexible station's node channels)
    const analysis::ViewModel view_model =
        sine || a->model == "full" || a->model == "linearized" ? analysis::ViewModel::Full : analysis::ViewModel::Thesis;
    const int in = analysis::view_input_index(sc, view_model, a->input, "--input");
    const int out = analysis::view_output_index(sc, view_model, a->output, "--output");
    const int ri = cli_rack_index(sc, a->rack);
    std::optional<Vec3> at;
    if (!a->at.empty()) at = parse_point(a->at);
    const std::vector<double> f = linear::logspace_hz(a->fmin, a->fmax, npts);
    std::vector<std::string> header;
    header.push_back("scenario: " + a->scenario);
    header.push_back("input: " + a->input + ", output: " + a->output);
    linear::FreqResp r;
    std::unique_ptr<study::MpiDwells> mpi;  // under mpirun (--method sine)
    if (a->open_loop && a->closed_loop)
      throw InputError("", 0, "--open-loop", "--open-loop and --closed-loop contradict each other");
    if (sine && a->open_loop)
      throw InputError("", 0, "--open-loop", "the sine dwell runs the nonlinear model as the scenario has it; for "
                                             "an open loop, --set aris.enabled=false");
    if (sine && a->thesis_terms != "off")
      throw InputError("", 0, "--thesis-terms", "applies to --model thesis only (--method sine runs the full model)");
    std::string model_name = sine ? "full" : a->model == "thesis" || a->model.empty() ? "thesis" : "linearized";
    std::string loop;
    {
      const ArisSpec* ar = find_aris(sc, sc.racks[ri].name);
      loop = ar && ar->enabled && !a->open_loop ? "closed" : "open";
    }
    if (!sine) {
      analysis::ViewOptions vo;
      vo.model = view_model;
      vo.loop = a->open_loop ? analysis::ViewLoop::Open : analysis::ViewLoop::Default;
      vo.rack = sc.racks[ri].name;
      vo.thesis_terms = a->thesis_terms == "scenario";
      vo.force_point = at;
      const analysis::LinearView v = analysis::linear_view(sc, vo);
      for (const auto& n : v.notes) header.push_back("note: " + n);
      header.push_back("model: " + v.model + ", " + v.loop + " loop: " + v.description + ", method: linear");
      loop = v.loop;
      r = linear::FreqRespSolver(v.ss).response(in, out, f);
    } else {
      linear::FullLinearOptions lo;
      lo.rack_index = ri;
      lo.force_point = at;
      {
        linear::SineOptions so;
        if (!a->amplitude.empty()) {
          try {
            so.amplitude = units::to_si(a->amplitude, linear::input_dimension(in));
          } catch (const std::invalid_argument& e) {
            throw InputError("", 0, "--amplitude", e.what());
          }
        }
        if (a->steady && a->from_rest && steady_opt->count() > 0)
          throw InputError("", 0, "--steady", "--steady and --from-rest exclude each other");
        if (a->steady && !a->from_rest) analysis::use_periodic_steady_state(so);
        so.steady_start = !a->from_rest;
        so.settle_time = a->settle;
        so.fit_periods = a->periods;
        if (study::launched_by_mpi()) {  // the dwells over the ranks; rank 0 prints and writes
          mpi = std::make_unique<study::MpiDwells>(a->jobs > 0 ? a->jobs : 1);
          so.map_dwells = mpi->map();
        } else {
          so.map_dwells = analysis::dwell_map(a->jobs > 0 ? a->jobs : analysis::default_jobs());
        }
        install_stop_signal_handlers();
        const linear::SineDwellResult sr = analysis::sine_dwell(sc, in, out, f, lo, so);
        for (const auto& n : sr.notes) header.push_back("note: " + n);
        header.push_back(std::string("model: full nonlinear Simbody model, ") + loop +
                         " loop, method: sine dwell; initial state: " +
                         (so.shooting       ? "periodic steady state of the nonlinear model (shooting)"
                          : so.steady_start ? "steady-state response of the linearised full model at t = 0"
                                            : "equilibrium at rest") +
                         "; least-squares fit of c0 + a sin + b cos over whole periods");
        double settle_total = 0.0, sim_total = 0.0;
        for (const auto& p : sr.points) {
          char buf[256];
          std::snprintf(buf, sizeof buf,
                        "sine %.6g Hz: amplitude %.4g %s, %.6g s discarded, %d periods fitted (%.6g s), "
                        "fit residual %.2e of the amplitude",
                        p.frequency_hz, p.amplitude, linear::si_unit(a->input).c_str(), p.settle_s, p.periods,
                        p.fit_s, p.residual_rel);
          header.push_back(buf);
          settle_total += p.settle_s;
          sim_total += p.settle_s + p.fit_s;
        }
        char buf[128];
        std::snprintf(buf, sizeof buf, "sine dwell: %.6g s discarded in total, %.6g s simulated", settle_total,
                      sim_total);
        header.push_back(buf);
        r = sr.resp;
      }
    }
    if (mpi && mpi->rank() != 0) return 0;
    if (a->units == "thesis") {
      r = linear::to_thesis_units(r);
      header.push_back("units: thesis (ft, lbf, rad, s)");
    }
    header.push_back("units of magnitude: " + r.units);
    if (a->json)  // the header lines go to stderr, so that stdout stays JSON
      for (const auto& h : header)
        if (h.rfind("note:", 0) == 0 || h.rfind("sine", 0) == 0 || h.rfind("model:", 0) == 0) std::cerr << h << "\n";
    if (!a->out_file.empty()) {
      const std::string& p = a->out_file;
      if (p.size() >= 3 && p.compare(p.size() - 3, 3, ".h5") == 0) write_h5(p, r, sc, model_name, a->method, header);
      else write_csv(p, r, header);
    }
    if (a->json) {
      linear::write_freqresp_json(std::cout, r, {{"model", model_name}, {"loop", loop}, {"rack", sc.racks[ri].name},
                                                 {"scenario", sc.name}});
    } else if (!a->out_file.empty()) {  // the table is in the file: a summary here
      size_t peak = 0;
      for (size_t k = 1; k < r.magnitude.size(); ++k)
        if (r.magnitude[k] > r.magnitude[peak]) peak = k;
      std::printf("wrote %s: %zu frequencies, %.6g-%.6g Hz, %s -> %s (%s model, %s loop)\n", a->out_file.c_str(),
                  r.frequency_hz.size(), r.frequency_hz.front(), r.frequency_hz.back(), a->input.c_str(),
                  a->output.c_str(), model_name.c_str(), loop.c_str());
      if (!r.magnitude.empty())
        std::printf("peak |H| = %.6g %s (%.4f dB) at %.6g Hz\n", r.magnitude[peak], r.units.c_str(),
                    r.magnitude_db[peak], r.frequency_hz[peak]);
    } else {
      for (const auto& h : header) std::printf("# %s\n", h.c_str());
      std::printf("%14s %16s %12s %12s\n", "frequency_hz", "magnitude", "magnitude_db", "phase_deg");
      for (size_t k = 0; k < r.frequency_hz.size(); ++k)
        std::printf("%14.6g %16.8g %12.4f %12.3f\n", r.frequency_hz[k], r.magnitude[k], r.magnitude_db[k],
                    r.phase_deg[k]);
    }
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
