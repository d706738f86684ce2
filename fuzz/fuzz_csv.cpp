// libFuzzer target: the station-acceleration CSV reader (src/scenario/csv.cpp)
// through the loader, as a user reaches it: a fixed valid scenario whose
// disturbances.station.csv.file is the fuzzed bytes.  A bad file must end as
// arisim::InputError naming it; anything else is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "arisim/error.hpp"
#include "arisim/scenario/loader.hpp"

namespace {
const std::string& csv_path() {
  static const std::string p = "/tmp/arisim_fuzz_csv_" + std::to_string(::getpid()) + ".csv";
  return p;
}

const std::string& scenario_text() {
  static const std::string s =
      "name: fuzz_csv\n"
      "duration: 10 s\n"
      "orbit: {altitude: 400 km, eccentricity: 0}\n"
      "station: {mode: prescribed, mass: 4.0e5 kg, inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}}\n"
      "racks:\n"
      "  - name: rack\n"
      "    mass: 800 kg\n"
      "    inertia: {diagonal: [250, 260, 110], unit: kg*m^2}\n"
      "    position: [0 m, 3 m, 1.5 m]\n"
      "umbilicals:\n"
      "  - {name: umbilical, rack: rack, k_translation: [1200 N/m, 1500 N/m, 1500 N/m],\n"
      "     k_rotation: [70 N*m/rad, 150 N*m/rad, 100 N*m/rad], point: [0 m, 0 m, -0.7 m], damping_ratio: 0.015}\n"
      "disturbances:\n"
      "  station:\n"
      "    csv: {file: " + csv_path() + ", columns: [ax, ay, az], unit: ug}\n";
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(csv_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)arisim::load_scenario_text(scenario_text(), "fuzz_csv.yaml");
  } catch (const arisim::InputError& e) {
    if (std::string(e.what()).find(csv_path()) == std::string::npos) {
      std::fprintf(stderr, "the message does not name the CSV file: %s\n", e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
