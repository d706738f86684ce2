// Scenario loader: YAML file (+ --set overrides) -> validated Scenario in SI.
//
// Every error is an arisim::InputError with the file, the 1-based line, the
// dotted key path (racks[0].mass) and the reason.  Overrides are
// "key.path=value" strings (value parsed as YAML: "30 slug", "false",
// "[1, 2, 3]"), applied to the YAML tree before validation; an error in a value
// that came from --set is reported with file "" and line 0.
//
// The keys, their types, units, defaults and descriptions: the schema table,
// include/arisim/scenario/schema.hpp (schema_reference_markdown() prints it).
// A dimensional value needs its unit (a bare number is an error naming the key,
// the dimension and two examples) unless the file's top level says
// bare_numbers: si; zero needs none.
// Value forms: scalar "86.4 lbf/ft" or {value: 86.4, unit: lbf/ft};
// vector [a, b, c] of scalars or {value: [..], unit: U}; 3x3 matrix [[..],[..],[..]] or
// {value: [[..]..], unit: U} or {diagonal: [..], unit: U}; 6x6 {value: 6x6, units: thesis|si}
// (per-block dimensions), or 6x6 quantities.
#pragma once

#include <string>
#include <vector>

#include "arisim/scenario/scenario.hpp"

namespace arisim {

// Load and validate a scenario file.  Relative CSV paths are resolved against
// the scenario file's folder.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {});

// Same from text; `name_for_messages` is the file name used in errors (its
// folder resolves relative CSV paths; none: the current directory).
Scenario load_scenario_text(const std::string& text, const std::string& name_for_messages,
                            const std::vector<std::string>& overrides = {});

// The resolved scenario, SI, every field, as pretty-printed JSON; a "units"
// object at the top names the unit of each quantity.
std::string scenario_to_json(const Scenario& s);

// A human-readable summary (several lines) with derived numbers: orbit period,
// rotor speed in rpm and rev/s, imbalance force amplitude m_p e W^2.
std::string scenario_summary(const Scenario& s);

}  // namespace arisim
