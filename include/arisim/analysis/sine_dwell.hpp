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

// The fit of a dwell started at its periodic steady state: at least
// kSteadyFitPeriods whole periods and at least kSteadyFitTime seconds.  There
// is no transient left to average out: one period fits the sine to 1e-11 of a
// long-settled dwell on a passive rack; on rme_high_gain (ARIS, 20 steps a
// period at 1 Hz) the integrator's error needs about 5 s of samples for 1e-7
// (docs/linear-model.md §7.3 has the measurement).
inline constexpr int kSteadyFitPeriods = 1;
inline constexpr double kSteadyFitTime = 5.0;  // [s]

// Sets `so` to the dwell at the periodic steady state (the default of `rme`
// and `freqresp --method sine`): the start refined by shooting (so.shooting),
// nothing settled, the fit above.  Without it a dwell starts on the linear
// steady state and discards so.settle_time before a fit of so.min_fit_time.
void use_periodic_steady_state(linear::SineOptions& so);

// linear::sine_dwell(sc, input, output, freqs_hz, lo, so, run) with run a
// Simulator of the dwell's model: Simulator(model).run(t_end, dt, on_sample).
linear::SineDwellResult sine_dwell(const Scenario& sc, int input, int output, const std::vector<double>& freqs_hz,
                                   const linear::FullLinearOptions& lo, const linear::SineOptions& so);

}  // namespace arisim::analysis
