// The thesis model of a rack with that rack's ARIS: the one closed loop every
// view of the thesis model uses (`run --model thesis`, `freqresp`, `modes`,
// `rme`, the amplitude-dependent describing-function loop).
//
//   plant       the thesis model (linear/thesis_model.hpp) of racks[rack_index],
//               M, K_umb, C_umb from model/rack_at_cm.hpp, plus the actuators'
//               passive stiffness K_act (aris.passive_stiffness; no damping,
//               as the full model's element), with the actuator wrench at the
//               CM as 6 more inputs (x'' += M^-1 w)
//   controller  the rack's own ARIS (find_aris(sc, rack name)): geometry and
//               controller of build_aris_setup (model/aris_force.hpp), its pk
//               from the nominal K = K_umb + K_act
//   loop        aris::connect_aris: the controller reads the plant's outputs
//               rack.accel, rack.angaccel (its a6) and rack.pos, rack.rot (z6)
//   inputs, outputs  the thesis model's (input_names(), output_names())
//   states      the plant's (z.pos.x ...), then "aris.0" .. the controller's
// The loop is continuous; a controller with a sample_rate is run continuous
// here (aris::discrete_aris_loop(loop, 1 / sample_rate) gives its discrete
// form, with the same disturbance inputs).
#pragma once

#include <optional>

#include "arisim/aris/controller.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim::linear {

struct ThesisClosedLoop {
  aris::Lti ss;             // the closed loop, thesis inputs and outputs
  ArisSetup setup;           // the rack's ARIS (controller designed on the nominal K)
  Mat6 K_plant = Mat6::Zero();  // plant stiffness at the CM (umbilicals + K_act when passive)
  Mat6 C = Mat6::Zero();        // plant damping at the CM (the umbilicals', model/rack_at_cm.hpp)
  ThesisModel thesis;        // the plant (K_act included), open loop
  aris::ArisClosedLoop loop; // plant (thesis inputs + wrench), controller, connected loop
};

// The enabled ARIS of racks[rack_index], or nullptr (no aris section for the rack, or enabled: false).
const ArisSpec* enabled_rack_aris(const Scenario& sc, int rack_index);

// The closed loop of racks[rack_index]; throws InputError if that rack has no
// enabled ARIS.  K_umb_plant replaces the plant's umbilical stiffness at the CM
// (the controller and the damping keep the nominal ones, as the full model's
// amplitude-dependent umbilical does).
ThesisClosedLoop thesis_closed_loop(const Scenario& sc, int rack_index, const ThesisOptions& options = {},
                                    const std::optional<Mat6>& K_umb_plant = std::nullopt);

// The thesis model as the scenario has it: closed by the rack's ARIS when the
// rack has an enabled one (unless open_loop), else the passive model.
aris::Lti thesis_system(const Scenario& sc, int rack_index, const ThesisOptions& options = {},
                         bool open_loop = false);

}  // namespace arisim::linear
