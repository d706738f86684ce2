// libFuzzer target: everything `arisim validate` checks -- the scenario
// loader (YAML parsing, units, every key's checks, --set overrides), its JSON
// and summary, and building the model (check_buildable: bodies, forces, ARIS
// controllers, the equilibrium) -- so that an input the loader accepts but
// the model cannot take (a denormal mass once reached Simbody as a NaN
// inertia) is a finding.
//
// Input: YAML text, then optional overrides, each after a NUL byte:
//   "<yaml>\0racks[0].mass=30 slug\0duration=5 s"
// A bad input must end as arisim::InputError; any other exception, a crash, a
// hang or a sanitizer report is a finding.
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

#include "arisim/error.hpp"
#include "arisim/model/check_buildable.hpp"
#include "arisim/scenario/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string in(reinterpret_cast<const char*>(data), size);
  const size_t nul = in.find('\0');
  const std::string yaml = in.substr(0, nul);
  std::vector<std::string> overrides;
  if (nul != std::string::npos) {
    size_t a = nul + 1;
    while (a <= in.size()) {
      const size_t b = in.find('\0', a);
      overrides.push_back(in.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
  }
  try {
    // No folder: a csv.file key resolves against the working directory (a
    // relative name rarely exists, which is itself a path worth exercising).
    const arisim::Scenario sc = arisim::load_scenario_text(yaml, "fuzz.yaml", overrides);
    (void)arisim::scenario_to_json(sc);
    (void)arisim::scenario_summary(sc);
    arisim::check_buildable(sc, false);  // a failure other than InputError is a finding
  } catch (const arisim::InputError&) {
    // the expected outcome of a bad input
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
