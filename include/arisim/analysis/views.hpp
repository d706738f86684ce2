// The one linear system behind every linear view of a scenario (`arisim
// freqresp --method linear`, `arisim modes`), for either model, with the ARIS
// loop of the analysed rack closed or open, and what was computed, stated.
//
// The rule (docs/linear-model.md, "Which system a view answers for"):
//   * A rack whose scenario has an enabled ARIS is analysed with its loop
//     CLOSED by default, by every model; ViewLoop::Open leaves that rack's ARIS
//     out (no controller, no actuator force, no actuator flex-joint stiffness:
//     the rack on its umbilicals alone) and says so.
//   * model Thesis, loop closed: analysis::thesis_closed_loop (the rigid-rack
//     plant of Eq. 73 closed by the continuous linear ARIS controller; states
//     [z; z'; controller]).  Loop open: linear::build_thesis_model (Eq. 73,
//     optionally with the scenario's linearised orbital terms).
//   * model Full: linear::linearize_full (the Simbody model linearised about
//     its equilibrium, every orbital term of the physics, every enabled
//     ARIS's controller states included); loop open: FullLinearOptions::
//     rack_aris = false.
//   * What a model cannot honour is refused (InputError), never dropped: the
//     thesis closed loop has no orbital terms (thesis_terms with a closed loop)
//     and no "kinematic" specific force; no linear view has a sampled or noisy
//     controller (aris.controller.sample_rate, accelerometer noise).
// Plain data in, plain data out (Eigen and std types; no Simbody header).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "arisim/linear/modes.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim::analysis {

enum class ViewModel { Thesis, Full };   // Full: the linearised full model ("full" | "linearized")
enum class ViewLoop { Default, Closed, Open };  // Default: closed when the rack has an enabled ARIS

struct ViewOptions {
  ViewModel model = ViewModel::Thesis;
  ViewLoop loop = ViewLoop::Default;
  std::string rack;                     // rack name; empty: the first rack
  bool thesis_terms = false;            // thesis model: add the orbital terms switched on in the scenario
  std::optional<Vec3> force_point;      // rack.force point, rack axes from the CM [m]; unset: the models' default
  bool prescribe_free_station = true;   // full model: a free station is held for the analysis (false: stays free)
};

struct LinearView {
  aris::Lti ss;               // inputs linear::input_names(), outputs linear::output_names() (SI)
  std::string model;                   // "thesis" | "linearized" (the linearised full model)
  std::string loop;                    // "closed" | "open": the ARIS loop of the analysed rack
  std::string rack;                    // the analysed rack
  int rack_index = 0;                  // its index in Scenario::racks
  int controller_states = 0;           // states of every controller in ss (0: no loop closed anywhere)
  // State layout, for the modal analysis: states [0, n_mech) are the mechanical
  // displacements (dofs order), [n_mech, 2 n_mech) their rates; the analysed
  // rack's six are at rack_dof; input_integrators lists the [y; y'] states that
  // integrate the station input (no dynamics of the system).
  int n_mech = 6;
  int rack_dof = 0;
  std::vector<std::string> dofs;       // n_mech names, "RACK.x" ... "RACK.rz"
  std::vector<int> input_integrators;
  // A flexible station (full model): the states of each part of the system a
  // mode is labelled by, {"station": its rigid-body DOFs and modal coordinates
  // [eta; eta'], "rack": every rack's, "controller": every ARIS controller's};
  // empty otherwise.
  std::vector<std::pair<std::string, std::vector<int>>> parts;
  std::string description;             // one line: what was computed
  std::vector<std::string> notes;      // what was changed or assumed for the analysis
  std::optional<linear::ThesisModel> thesis;  // the open thesis model (its M, K, C), thesis view only
};

// The index of a named input / output in the system of a view of `model` (and
// in a sine dwell's, which runs the full model): the thesis model has the fixed
// names (linear::input_names(), output_names()), the full model those and a
// flexible station's node channels (linear::full_input_names).  Throws
// InputError(key) saying why a name is not there (linear::parse_input_name,
// linear::full_input_index).
int view_input_index(const Scenario& sc, ViewModel model, const std::string& name, const std::string& key = "input");
int view_output_index(const Scenario& sc, ViewModel model, const std::string& name,
                      const std::string& key = "output");

// The system every linear view uses.  Throws InputError (rack unknown, a part
// of the scenario the chosen model cannot honour, see above).
LinearView linear_view(const Scenario& sc, const ViewOptions& opt = {});

// The thesis model's options from the scenario: its specific-force convention,
// and with terms_from_scenario the orbital terms switched on in terms:.
linear::ThesisOptions thesis_options_for(const Scenario& sc, bool terms_from_scenario);

// Modes of a view, one table for every model and loop.
//   Without controller states (every loop open): the undamped modes of the
//   mechanical block (sqrt(eig(M^-1 K)) / 2 pi, shapes its eigenvectors) and,
//   in their own frequency order, the damped frequencies and ratios of
//   [x; x'] (linear/modes.hpp, FullModalResult): participation is empty.
//   With controller states (a closed loop): the poles of the whole system (the
//   input integrators excluded), one per conjugate pair, those whose
//   participation in the analysed rack's 12 states is at least
//   min_participation: undamped_hz = |lambda| / 2 pi (natural frequency),
//   damped_hz = |Im lambda| / 2 pi, damping_ratio = -Re lambda / |lambda|, all
//   in one order (by undamped_hz); shapes are the rack's 6 displacement
//   components of the eigenvector (linear/modes.hpp loop_modes).
//   A flexible station (v.parts set), with or without a closed loop: every pole
//   of the coupled system as above (station, rack and controller modes, none
//   left out), each with its share of participation in each part and the
//   dominant part (ModeTable::part_names, shares, dominant).
using ViewModes = linear::ModeTable;
ViewModes view_modes(const LinearView& v, double min_participation = 0.05);

}  // namespace arisim::analysis
