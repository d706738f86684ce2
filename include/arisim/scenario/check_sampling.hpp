// The sampling check of a scenario: no known excitation at or above the output
// Nyquist frequency output.rate / 2, where its samples would alias (an 80 Hz
// fan recorded at 100 Hz shows up at 20 Hz).  The known excitations are the
// disturbers' speeds (rev/s), the station sines' and sine forces' frequencies
// and the upper band edge f_max of each random PSD.  `arisim validate` and
// `arisim run` (run_scenario, so also the embedding facade) both call it.
#pragma once

#include <string>
#include <vector>

#include "arisim/scenario/scenario.hpp"

namespace arisim {

// One excitation frequency and the key it comes from.
struct Excitation {
  std::string key;         // "disturbers[0].speed"
  double frequency = 0.0;  // [Hz]
};
std::vector<Excitation> known_excitations(const Scenario& s);

// Throws InputError (FILE:LINE: KEY: ... Nyquist ...; the smallest output rate
// that resolves it) for an excitation at or above rate/2, unless
// output.allow_aliasing; returns notes for the user ("note: ..."): the aliased
// excitations the opt-in lets through, and a CSV input sampled more coarsely
// than the output (interpolated linearly between its samples).
std::vector<std::string> check_sampling(const Scenario& s);

}  // namespace arisim
