#include "magnitude_checks.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace arisim::scen {

void check_not_denormal(const Ctx& c, double v) {
  if (v == 0.0 || std::abs(v) >= std::numeric_limits<double>::min()) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, "value %.17g is denormal (nonzero and below %.17g in SI): not a usable magnitude", v,
                std::numeric_limits<double>::min());
  c.fail(buf);
}

}  // namespace arisim::scen
