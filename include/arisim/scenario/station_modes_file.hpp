// Reading a flexible station's modal set from a file (station.modes.file):
// an HDF5 file or a CSV set, in the format docs/scenario-reference.md states.
#pragma once

#include <string>

#include "arisim/scenario/scenario.hpp"

namespace arisim {

// Fills m.nodes and m.modes from `path` (already resolved against the scenario
// file's folder).  Bad content throws InputError(scenario_file, line,
// "station.modes.file", reason naming the file, the dataset or column and why).
void read_station_modes_file(const std::string& path, const std::string& scenario_file, int line,
                             StationModalSpec& m);

}  // namespace arisim
