// The one linear system behind every linear view; see
// include/arisim/analysis/views.hpp and docs/linear-model.md.
#include "arisim/analysis/views.hpp"

#include <algorithm>
#include <cstdio>

#include "arisim/analysis/rme.hpp"
#include "arisim/error.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/linear/modes.hpp"
#include "arisim/linear/scenario_options.hpp"

namespace arisim::analysis {

namespace {

const char* kDof[6] = {"x", "y", "z", "rx", "ry", "rz"};

int rack_index_of(const Scenario& sc, const std::string& name) { return linear::rack_index_named(sc, name); }

// A linear view needs a time-invariant, deterministic controller.
void require_continuous(const Scenario& sc, const ArisSpec& a) {
  if (aris_sampled(a))
    throw InputError(sc.source_file, 0, "aris",
                     "the linear views need a continuous, noise-free ARIS controller (no aris.controller.sample_rate, "
                     "no accelerometer noise) for rack '" + a.rack + "'; open its loop (--open-loop) or remove them");
}

std::vector<int> range(int first, int count) {
  std::vector<int> v(count);
  for (int i = 0; i < count; ++i) v[i] = first + i;
  return v;
}

}  // namespace

linear::ThesisOptions thesis_options_for(const Scenario& sc, bool terms_from_scenario) {
  linear::ThesisOptions o;
  o.specific_force = sc.output.specific_force;
  if (terms_from_scenario) {
    o.terms.coriolis = sc.terms.coriolis;
    o.terms.centripetal_perturbed = sc.terms.centripetal;
    o.terms.gravity_gradient = sc.terms.tidal_gravity;
    o.terms.gravity_gradient_torque = sc.terms.gravity_gradient_torque;
    o.terms.rotational_coupling = sc.terms.rotational_coupling;
  }
  return o;
}

int view_input_index(const Scenario& sc, ViewModel model, const std::string& name, const std::string& key) {
  return model == ViewModel::Thesis ? linear::parse_input_name(name, key) : linear::full_input_index(sc, name, key);
}

int view_output_index(const Scenario& sc, ViewModel model, const std::string& name, const std::string& key) {
  return model == ViewModel::Thesis ? linear::parse_output_name(name, key) : linear::full_output_index(sc, name, key);
}

LinearView linear_view(const Scenario& sc, const ViewOptions& opt) {
  LinearView v;
  v.rack_index = rack_index_of(sc, opt.rack);
  v.rack = sc.racks[v.rack_index].name;
  v.model = opt.model == ViewModel::Thesis ? "thesis" : "linearized";
  const ArisSpec* aris = find_aris(sc, v.rack);
  const bool has_aris = aris && aris->enabled;
  if (opt.loop == ViewLoop::Closed && !has_aris)
    throw InputError(sc.source_file, 0, "aris",
                     "rack '" + v.rack + "' has no enabled ARIS: there is no loop to close");
  const bool closed = has_aris && opt.loop != ViewLoop::Open;
  v.loop = closed ? "closed" : "open";
  if (closed) require_continuous(sc, *aris);
  if (has_aris && !closed)
    v.notes.push_back("the ARIS loop of rack '" + v.rack +
                      "' is open: its controller, actuator forces and actuator flex-joint stiffness are left out");

  if (opt.model == ViewModel::Thesis) {
    if (sc.racks.size() > 1)
      v.notes.push_back("thesis model: rack '" + v.rack + "' alone on a prescribed station (the other " +
                        std::to_string(sc.racks.size() - 1) + " rack(s) do not move it)");
    if (sc.station.mode == StationMode::Free)
      v.notes.push_back("thesis model: the scenario's free station is held (prescribed) for this analysis");
    linear::ThesisOptions to = thesis_options_for(sc, opt.thesis_terms);
    to.force_point = opt.force_point;
    v.thesis = linear::build_thesis_model(sc, v.rack_index, to);
    if (closed) {
      if (opt.thesis_terms && to.terms.any())
        throw InputError(sc.source_file, 0, "--thesis-terms",
                         "the thesis model's ARIS closed loop has no orbital terms; use --model full (every term), "
                         "--thesis-terms off, or --open-loop");
      if (sc.output.specific_force != SpecificForceMode::Consistent)
        throw InputError(sc.source_file, 0, "output.specific_force",
                         "the thesis model's ARIS closed loop outputs the consistent specific force only; use "
                         "--model full or --open-loop");
      ClosedLoopOptions co;
      co.rack_index = v.rack_index;
      co.force_point = opt.force_point;
      const ThesisClosedLoop cl = thesis_closed_loop(sc, co);
      v.ss = cl.ss;
      v.controller_states = static_cast<int>(cl.ss.A.rows()) - 12;
      v.description = "thesis rigid-rack plant (Eq. 73) closed by the linear ARIS controller (" +
                      std::to_string(cl.ss.A.rows()) + " states, " + std::to_string(v.controller_states) +
                      " of the controller)";
    } else {
      v.ss = v.thesis->ss;
      if (v.thesis->augmented) v.input_integrators = range(12, 12);
      v.description = std::string("thesis (Eq. 73") +
                      (opt.thesis_terms && to.terms.any() ? " + the scenario's orbital terms" : "") + ", " +
                      std::to_string(v.ss.A.rows()) + " states)";
    }
    v.n_mech = 6;
    v.rack_dof = 0;
    for (const char* d : kDof) v.dofs.push_back(v.rack + "." + d);
  } else {
    if (opt.thesis_terms)
      throw InputError(sc.source_file, 0, "--thesis-terms", "applies to --model thesis only (the full model has "
                                                             "every orbital term of the scenario)");
    for (const ArisSpec* a : enabled_aris(sc))
      if (a->rack != v.rack || closed) require_continuous(sc, *a);
    linear::FullLinearOptions lo;
    lo.rack_index = v.rack_index;
    lo.force_point = opt.force_point;
    lo.prescribe_free_station = opt.prescribe_free_station;
    lo.rack_aris = closed;
    const linear::FullLinearModel m = linear::linearize_full(sc, lo);
    for (const auto& n : m.notes)
      if (n.find("left out (open loop)") == std::string::npos) v.notes.push_back(n);
    if (m.station_was_free && !m.station_prescribed_for_analysis)
      v.notes.push_back("the station is free: its 6 DOFs are modes of the system too");
    v.ss = m.ss;
    v.controller_states = m.controller_states;
    v.n_mech = m.n_mech;
    v.dofs = m.dofs;
    for (int i = 0; i < m.n_mech; ++i)
      if (m.dofs[i] == v.rack + ".x") v.rack_dof = i;
    if (m.station_states) v.input_integrators = range(2 * m.n_mech, 12);
    if (m.modal_states) {  // a flexible station: label the coupled system's modes by part
      std::vector<int> station = range(m.modal_start, m.modal_states), racks;
      for (int i = 0; i < m.n_mech; ++i)
        for (int j : {i, m.n_mech + i}) (m.dofs[i].rfind("station.", 0) == 0 ? station : racks).push_back(j);
      v.parts = {{"station", station}, {"rack", racks},
                 {"controller", range(m.controller_start, m.controller_states)}};
    }
    v.description = "full Simbody model linearised about its equilibrium (" + std::to_string(m.ss.A.rows()) +
                    " states" + (m.controller_states ? ", " + std::to_string(m.controller_states) + " of the controller" : "") +
                    ")";
  }
  v.description += closed ? "; ARIS loop of '" + v.rack + "' closed" : has_aris ? "; ARIS loop of '" + v.rack + "' open" : "";
  if (opt.model == ViewModel::Full) {  // the full model closes every other rack's enabled ARIS too
    std::string others;
    for (const ArisSpec* a : enabled_aris(sc))
      if (a->rack != v.rack) others += (others.empty() ? "'" : ", '") + a->rack + "'";
    if (!others.empty()) v.description += "; the ARIS loops of " + others + " closed";
  }
  return v;
}

ViewModes view_modes(const LinearView& v, double min_participation) {
  ViewModes r;
  r.model = v.model;
  r.loop = v.loop;
  r.rack = v.rack;
  if (v.controller_states == 0 && v.parts.empty()) {
    if (v.thesis) {
      const linear::ModalResult m = linear::modes(*v.thesis);
      r.undamped_hz = m.undamped_hz;
      r.damped_hz = m.damped_hz;
      r.damping_ratio = m.damping_ratio;
      for (const auto& s : m.shapes) r.shapes.push_back(Eigen::VectorXd(s));
    } else {
      linear::FullLinearModel fm;
      fm.ss = v.ss;
      fm.n_mech = v.n_mech;
      fm.dofs = v.dofs;
      const linear::FullModalResult m = linear::full_modes(fm);
      r.undamped_hz = m.undamped_hz;
      r.damped_hz = m.damped_hz;
      r.damping_ratio = m.damping_ratio;
      r.shapes = m.shapes;
    }
    r.dofs = v.dofs;
    return r;
  }
  r.poles = true;
  std::vector<int> keep;
  for (int i = 0; i < v.ss.A.rows(); ++i)
    if (std::find(v.input_integrators.begin(), v.input_integrators.end(), i) == v.input_integrators.end())
      keep.push_back(i);
  std::vector<int> group = range(v.rack_dof, 6), shape = group;
  for (int k = 0; k < 6; ++k) group.push_back(v.n_mech + v.rack_dof + k);
  std::vector<std::vector<int>> parts;
  for (const auto& p : v.parts) {
    r.part_names.push_back(p.first);
    parts.push_back(p.second);
  }
  r.shares.resize(parts.size());
  const linear::LoopModalResult m = linear::loop_modes(v.ss, keep, group, shape, parts);
  for (size_t j = 0; j < m.poles.size(); ++j) {
    if (parts.empty() && m.participation[j] < min_participation) continue;  // a flexible station: every mode
    r.undamped_hz.push_back(m.natural_hz[j]);
    r.damped_hz.push_back(m.damped_hz[j]);
    r.damping_ratio.push_back(m.damping_ratio[j]);
    r.participation.push_back(m.participation[j]);
    r.shapes.push_back(m.shapes[j]);
    size_t top = 0;
    for (size_t p = 0; p < parts.size(); ++p) {
      r.shares[p].push_back(m.shares[p][j]);
      if (m.shares[p][j] > m.shares[top][j]) top = p;
    }
    if (!parts.empty()) r.dominant.push_back(r.part_names[top]);
  }
  for (int k = 0; k < 6; ++k) r.dofs.push_back(v.dofs[v.rack_dof + k]);
  return r;
}

}  // namespace arisim::analysis
