// The sine dwell on the full nonlinear model, integrated by the Simulator:
// linear::sine_dwell (linear/linearize_full.hpp: the drive, the steady start,
// the fit) with sim::Simulator::run as its runner (the linear module sits
// below sim and cannot call it).  Every sine dwell of the program (freqresp
// --method sine, rme's full model, the tests) is this one function.
#pragma once

#include "arisim/linear/linearize_full.hpp"
#include "arisim/scenario/scenario.hpp"

#include <vector>

namespace arisim::analysis {

// linear::sine_dwell(sc, input, output, freqs_hz, lo, so, run) with run a
// Simulator of the dwell's model: Simulator(model).run(t_end, dt, on_sample).
linear::SineDwellResult sine_dwell(const Scenario& sc, int input, int output, const std::vector<double>& freqs_hz,
                                   const linear::FullLinearOptions& lo, const linear::SineOptions& so);

}  // namespace arisim::analysis
