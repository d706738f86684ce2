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
  const double mem = 96.0 * (sc.duration + 10.0);
  double limit = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  struct rlimit rl;
  if (::getrlimit(RLIMIT_AS, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY)
    limit = std::min(limit, static_cast<double>(rl.rlim_cur));
  if (limit > 0 && mem > limit) {
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "a run of %.17g s needs about %.3g GB of memory for its reference orbit (96 bytes per simulated "
                  "second), more than the %.3g GB available",
                  sc.duration, mem / 1e9, limit / 1e9);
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
