// api::modes and api::freqresp: the linear system is analysis::linear_view's,
// the one `arisim modes` and `arisim freqresp` use (the rack's ARIS loop closed
// by default in every model), and its modes analysis::view_modes's.
#include <cmath>

#include "arisim/analysis/rme.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/linear/modes.hpp"
#include "arisim/analysis/views.hpp"
#include "arisim/linear/thesis_model.hpp"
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
    return m;
  });
}

FrequencyResponse freqresp(const Scenario& scenario, const std::string& input, const std::string& output,
                           const FrequencyOptions& fo, const LinearOptions& options) {
  return guarded([&] {
    const int in = linear::parse_input_name(input, "--input");
    const int out = linear::parse_output_name(output, "--output");
    std::vector<double> f = fo.frequencies_hz;
    if (f.empty()) {
      if (!(fo.fmin_hz > 0.0) || !(fo.fmax_hz >= fo.fmin_hz))
        throw InputError("", 0, "--fmin/--fmax", "need 0 < fmin <= fmax");
      f = linear::logspace_hz(fo.fmin_hz, fo.fmax_hz, fo.points > 0 ? fo.points : 200);
    }
    const arisim::Scenario& sc = scenario.impl().sc;
    const analysis::LinearView v = choose_linear_view(sc, options, View::FreqResp);
    const linear::FreqRespSolver solver(v.ss);
    // as FreqRespSolver::response, keeping the complex samples
    std::vector<std::complex<double>> h;
    h.reserve(f.size());
    for (double fi : f) h.push_back(solver.evaluate_input(fi, in)(out));
    linear::FreqResp r = linear::make_freqresp(v.ss.input_names.at(in), v.ss.output_names.at(out), f, h);
    double scale = 1.0;
    if (fo.thesis_units) {
      scale = linear::thesis_scale(r.input, r.output);
      r = linear::to_thesis_units(r);
    }
    FrequencyResponse fr;
    fr.input = r.input;
    fr.output = r.output;
    fr.units = r.units;
    fr.model = v.model;
    fr.loop = v.loop;
    fr.rack = v.rack;
    fr.description = v.description;
    fr.notes = v.notes;
    fr.frequency_hz = vec(r.frequency_hz);
    fr.magnitude = vec(r.magnitude);
    fr.magnitude_db = vec(r.magnitude_db);
    fr.phase_deg = vec(r.phase_deg);
    fr.response.resize(static_cast<Eigen::Index>(h.size()));
    for (size_t k = 0; k < h.size(); ++k) fr.response[static_cast<Eigen::Index>(k)] = scale * h[k];
    return fr;
  });
}

}  // namespace arisim::api
