#include "arisim/units/format.hpp"

#include <cstdio>
#include <cstdlib>

namespace arisim::units {

std::string shortest_text(double v) {
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace arisim::units
