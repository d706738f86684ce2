// `arisim run --model thesis`: the thesis's linear model (Eq. 73, linear/) in
// the time domain, driven by the same scenario inputs as the full model, and
// written with the same datasets where the linear model has them, so that the
// two can be compared sample by sample.
//
// Inputs at time t: the station interface acceleration and angular
// acceleration (station axes, rotation about the station CM, as the full
// model's prescribed station moves), and every onboard force on the rack
// (point forces; disturbers as their imbalance force m_p e W^2, as the thesis
// treats them, Appendix C), each at its own point.  Outputs: the relative
// response plus the quasi-steady specific force of the equilibrium (the
// thesis's constants, Eqs. 74-80), which is the full model's at rest.
// Integrated with DOPRI5 at the scenario's tolerance, inputs evaluated
// continuously.
#pragma once

#include "arisim/sim/simulation.hpp"

namespace arisim {

RunResult run_thesis_to_file(const Scenario& sc, const RunOptions& opt);

}  // namespace arisim
