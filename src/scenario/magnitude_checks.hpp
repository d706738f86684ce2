// Magnitude checks of a scenario's numbers beyond "finite, |x| <= 1e30":
// a denormal (subnormal) value is never a physical input (4.9e-324 kg reaches
// Simbody as a NaN inertia); it is refused where it is read, with FILE:LINE.
#pragma once

#include "yaml_access.hpp"

namespace arisim::scen {

// Fails (FILE:LINE: KEY: REASON) when v is nonzero and below the smallest
// normal double (2.2250738585072014e-308), printed with round-trip digits.
void check_not_denormal(const Ctx& c, double v);

}  // namespace arisim::scen
