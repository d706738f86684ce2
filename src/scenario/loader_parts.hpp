// Internal to the scenario module: the pieces load_scenario_text is made of.
#pragma once

#include <string>
#include <vector>

#include "yaml_access.hpp"

namespace arisim::scen {

// Parse YAML text (one document, a mapping at the top).  InputError on syntax
// errors (with the parser's line) and on an empty document.
YAML::Node parse_document(const std::string& text, const Source& src);

// Apply "key.path=value" overrides to the tree; records each path in src.
void apply_overrides(YAML::Node root, const std::vector<std::string>& overrides, Source& src);

// Read a CSV acceleration history into spec.t / spec.a (spec.file resolved,
// spec.columns, spec.time_column and spec.scale set).  `at` locates the csv key.
void load_csv(CsvSeriesSpec& spec, const Ctx& at);

// CSV text (the measured-input CSV and the modal-file CSV): a field without
// its surrounding blanks and quotes; a line split at commas, each field
// trimmed (a trailing comma gives an empty last field).
std::string csv_trim(const std::string& s);
std::vector<std::string> csv_split(const std::string& line);

// Build the Scenario from a validated-as-we-go tree.
Scenario build_scenario(const Ctx& root);

}  // namespace arisim::scen
