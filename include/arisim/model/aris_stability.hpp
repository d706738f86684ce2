// Stability of a scenario's ARIS closed loop, checked before a run.
//
// The loop is the rigid-rack linearisation of aris::close_aris_loop: the
// rack's mass matrix M at its CM, the stiffness the controller is built on
// (umbilicals + K_act when aris.passive_stiffness), the umbilicals' damping at
// the CM as the full model has it, and the scenario's controller (every block
// of aris.controller, the failed actuators).  No orbital terms, no station
// dynamics, continuous time (docs/aris.md, "Stability check").
#pragma once

#include <complex>
#include <string>

#include "arisim/scenario/scenario.hpp"

namespace arisim {

struct LoopStability {
  bool stable = true;
  double max_real = 0.0;           // largest real part of the closed-loop poles [1/s]
  std::complex<double> pole;       // the pole that has it [rad/s]
  double frequency_hz = 0.0;       // |Im pole| / 2 pi: the mode's (damped) frequency [Hz]
  int states = 0;                  // closed-loop order (12 plant + controller)
  std::string message;             // one line, for the user
};

// Throws InputError when the scenario has no aris section or it cannot be built.
LoopStability aris_loop_stability(const Scenario& sc);

}  // namespace arisim
