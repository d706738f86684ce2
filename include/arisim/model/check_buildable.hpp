// What `arisim validate` checks beyond the loader: that the model of a
// scenario can be built (bodies, forces, the ARIS controllers, the
// equilibrium) and held in memory, so that `validate` accepts only what `run`
// can start.
#pragma once

#include "arisim/scenario/scenario.hpp"

namespace arisim {

// The memory check alone (run calls it before it builds the model):
// the reference orbit of a perturbed orbit is tabulated over the
// whole duration (r, r', h every 0.25 s: 96 bytes per simulated second);
// InputError (key "duration") beyond the physical memory or the address-space
// limit (RLIMIT_AS).
void check_run_memory(const Scenario& sc);

// check_run_memory, then builds the full model of `sc` and drops it.
// InputError as the loader gives it; with `convert_failures`, any other
// failure while building (e.g. Simbody refusing an inertia) becomes InputError
// naming the scenario file: "the model cannot be built: ..." (without, it
// propagates: the fuzz target counts it as a finding).
void check_buildable(const Scenario& sc, bool convert_failures = true);

}  // namespace arisim
