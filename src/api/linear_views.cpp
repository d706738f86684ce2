// api::modes and api::freqresp: the linear system is analysis::linear_view's,
// the one `arisim modes` and `arisim freqresp` use (the rack's ARIS loop closed
// by default in every model), and its modes analysis::view_modes's.
#include <cmath>
#include <sstream>

#include "arisim/analysis/parallel.hpp"
#include "arisim/analysis/rme.hpp"
#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/linear/modes.hpp"
#include "arisim/linear/scenario_options.hpp"
#include "arisim/analysis/views.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/units/units.hpp"
#include "internal.hpp"

namespace arisim::api {
namespace {

enum class View { Modes, FreqResp };

// The linear system of a view: analysis::linear_view, the function `arisim
// modes` and `arisim freqresp` call, with the façade's options mapped onto the
// commands' flags.
analysis::LinearView choose_linear_view(const arisim::Scenario& sc, const LinearOptions& o, View view) {
  if (o.open_loop && o.closed_loop)
    throw InputError("", 0, "open_loop", "open_loop and closed_loop contradict each other");
  analysis::ViewOptions vo;
  vo.model = o.model == LinearModel::Thesis ? analysis::ViewModel::Thesis : analysis::ViewModel::Full;
  vo.loop = o.open_loop ? analysis::ViewLoop::Open : analysis::ViewLoop::Default;  // closed_loop: no-op, as --closed-loop
  vo.rack = o.rack;
  vo.thesis_terms = o.scenario_terms;
  if (o.force_point) vo.force_point = Vec3(*o.force_point);
  vo.prescribe_free_station = view == View::FreqResp;  // modes: a free station stays free, as `arisim modes`
  return analysis::linear_view(sc, vo);
}

}  // namespace

Modes modes(const Scenario& scenario, const LinearOptions& options) {
  return guarded([&] {
    const arisim::Scenario& sc = scenario.impl().sc;
    const analysis::LinearView v = choose_linear_view(sc, options, View::Modes);
    const analysis::ViewModes r = analysis::view_modes(v);
    Modes m;
    m.rack = r.rack;
    m.model = r.model;
    m.loop = r.loop;
    m.notes = v.notes;
    m.dofs = r.dofs;
    m.undamped_hz = vec(r.undamped_hz);
    m.damped_hz = vec(r.damped_hz);
    m.damping_ratio = vec(r.damping_ratio);
    m.participation = vec(r.participation);
    m.shapes.resize(static_cast<Eigen::Index>(m.dofs.size()), static_cast<Eigen::Index>(r.shapes.size()));
    for (size_t j = 0; j < r.shapes.size(); ++j) m.shapes.col(static_cast<Eigen::Index>(j)) = r.shapes[j];
    std::ostringstream js;
    linear::write_mode_table_json(js, r);
    m.json = js.str();
    while (!m.json.empty() && m.json.back() == '\n') m.json.pop_back();
    return m;
  });
}

namespace {

// `arisim freqresp --method sine`: linear::sine_dwell on the nonlinear full
// model, with the command's checks and options.
linear::SineDwellResult sine_response(const arisim::Scenario& sc, int in, int out, const std::vector<double>& f,
                                      const FrequencyOptions& fo, const LinearOptions& o, int rack_index) {
  if (o.model != LinearModel::Full)
    throw InputError("", 0, "--model", "--method sine runs the full nonlinear model; give --model full (or none)");
  if (o.open_loop)
    throw InputError("", 0, "--open-loop", "the sine dwell runs the nonlinear model as the scenario has it; for "
                                           "an open loop, --set aris.enabled=false");
  if (o.scenario_terms)
    throw InputError("", 0, "--thesis-terms", "applies to --model thesis only (--method sine runs the full model)");
  linear::FullLinearOptions lo;
  lo.rack_index = rack_index;
  if (o.force_point) lo.force_point = Vec3(*o.force_point);
  linear::SineOptions so;
  if (!fo.amplitude.empty()) {
    try {
      so.amplitude = units::to_si(fo.amplitude, linear::input_dimension(in));
    } catch (const std::invalid_argument& e) {
      throw InputError("", 0, "--amplitude", e.what());
    }
  }
  if (fo.steady && !fo.from_rest) analysis::use_periodic_steady_state(so);
  so.steady_start = !fo.from_rest;
  so.settle_time = fo.settle_s;
  so.fit_periods = fo.periods;
  so.map_dwells = analysis::dwell_map(fo.jobs > 0 ? fo.jobs : analysis::default_jobs());
  const StopBridge bridge(fo.stop);
  return analysis::sine_dwell(sc, in, out, f, lo, so);
}

}  // namespace

FrequencyResponse freqresp(const Scenario& scenario, const std::string& input, const std::string& output,
                           const FrequencyOptions& fo, const LinearOptions& options) {
  return guarded([&] {
    if (fo.method != "linear" && fo.method != "sine")
      throw InputError("", 0, "--method", "expected linear or sine, got '" + fo.method + "'");
    const bool sine = fo.method == "sine";
    if (options.open_loop && options.closed_loop)
      throw InputError("", 0, "--open-loop", "--open-loop and --closed-loop contradict each other");
    std::vector<double> f = fo.frequencies_hz;
    if (f.empty()) {
      if (!(fo.fmin_hz > 0.0) || !(fo.fmax_hz >= fo.fmin_hz))
        throw InputError("", 0, "--fmin/--fmax", "need 0 < fmin <= fmax");
      f = linear::logspace_hz(fo.fmin_hz, fo.fmax_hz, fo.points > 0 ? fo.points : (sine ? 8 : 200));
    }
    const arisim::Scenario& sc = scenario.impl().sc;
    // the thesis model's names, or the full model's (with a flexible station's node channels)
    const analysis::ViewModel view_model =
        options.model == LinearModel::Thesis ? analysis::ViewModel::Thesis : analysis::ViewModel::Full;
    const int in = analysis::view_input_index(sc, view_model, input, "--input");
    const int out = analysis::view_output_index(sc, view_model, output, "--output");
    const int ri = linear::rack_index_named(sc, options.rack);
    FrequencyResponse fr;
    fr.method = fo.method;
    linear::FreqResp r;
    std::vector<std::complex<double>> h;
    if (!sine) {
      LinearOptions lo = options;
      lo.rack = sc.racks[ri].name;
      const analysis::LinearView v = choose_linear_view(sc, lo, View::FreqResp);
      const linear::FreqRespSolver solver(v.ss);
      // as FreqRespSolver::response, keeping the complex samples
      h.reserve(f.size());
      for (double fi : f) h.push_back(solver.evaluate_input(fi, in)(out));
      r = linear::make_freqresp(v.ss.input_names.at(in), v.ss.output_names.at(out), f, h);
      fr.model = options.model == LinearModel::Thesis ? "thesis" : "linearized";  // as the command's JSON
      fr.loop = v.loop;
      fr.description = v.description;
      fr.notes = v.notes;
    } else {
      const linear::SineDwellResult sr = sine_response(sc, in, out, f, fo, options, ri);
      r = sr.resp;
      for (const auto& p : sr.points) h.push_back(p.h);
      const ArisSpec* ar = find_aris(sc, sc.racks[ri].name);
      fr.model = "full";
      fr.loop = ar && ar->enabled ? "closed" : "open";
      fr.description = "full nonlinear Simbody model, sine dwell";
      fr.notes = sr.notes;
    }
    double scale = 1.0;
    if (fo.thesis_units) {
      scale = linear::thesis_scale(r.input, r.output);
      r = linear::to_thesis_units(r);
    }
    fr.input = r.input;
    fr.output = r.output;
    fr.units = r.units;
    fr.rack = sc.racks[ri].name;
    fr.frequency_hz = vec(r.frequency_hz);
    fr.magnitude = vec(r.magnitude);
    fr.magnitude_db = vec(r.magnitude_db);
    fr.phase_deg = vec(r.phase_deg);
    fr.response.resize(static_cast<Eigen::Index>(h.size()));
    for (size_t k = 0; k < h.size(); ++k) fr.response[static_cast<Eigen::Index>(k)] = scale * h[k];
    std::ostringstream js;
    linear::write_freqresp_json(js, r, {{"model", fr.model}, {"loop", fr.loop}, {"rack", fr.rack}, {"scenario", sc.name}});
    fr.json = js.str();
    while (!fr.json.empty() && fr.json.back() == '\n') fr.json.pop_back();
    return fr;
  });
}

}  // namespace arisim::api
