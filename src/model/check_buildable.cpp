#include "arisim/model/check_buildable.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "arisim/error.hpp"
#include "arisim/model/orbital_model.hpp"

namespace arisim {

void check_run_memory(const Scenario& sc) {
  // The perturbed reference orbit keeps one 24-byte start state per block of
  // ReferenceOrbit::kBlock steps (1024 s) beside its fixed cache.
  const double block_s = ReferenceOrbit::kBlock * 0.25;
  const double mem = 24.0 * (sc.duration / block_s + 2.0);
  double limit = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  struct rlimit rl;
  if (::getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
    limit = std::min(limit, static_cast<double>(rl.rlim_cur));
  if (limit > 0 && mem > limit) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "a run of %.17g s needs about %.3g GB of memory for its reference orbit (24 bytes per %g "
                  "simulated seconds), more than the %.3g GB available",
                  sc.duration, mem / 1e9, block_s, limit / 1e9);
    throw InputError(sc.source_file, 0, "duration", buf);
  }
}

void check_buildable(const Scenario& sc, bool convert_failures) {
  check_run_memory(sc);
  if (!convert_failures) {
    const OrbitalModel model(sc);
    return;
  }
  try {
    const OrbitalModel model(sc);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n') c = ' ';
    throw InputError(sc.source_file, 0, "", "the model cannot be built: " + what);
  }
}

}  // namespace arisim
