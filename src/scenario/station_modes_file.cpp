#include "arisim/scenario/station_modes_file.hpp"

#include "arisim/error.hpp"

namespace arisim {

void read_station_modes_file(const std::string& path, const std::string& scenario_file, int line,
                             StationModalSpec&) {
  throw InputError(scenario_file, line, "station.modes.file", "reading a modal file is not supported yet: " + path);
}

}  // namespace arisim
