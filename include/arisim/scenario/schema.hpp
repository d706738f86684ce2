// The scenario schema: every key of a scenario file, declared once.
//
// Each key has a path pattern ("racks[].mass": the key mass of every entry of
// the list racks), a type, a physical dimension (for quantities) or its enum
// values, a default and a one-line description with units.  The loader takes
// the keys a mapping may hold and the values an enum may take from this
// table, the resolved-scenario JSON (scenario_to_json) writes the keys marked
// in_json, and schema_reference_markdown() prints the key reference.  A test
// (tests/scenario/test_schema.cpp) checks the loader, the JSON and the shipped
// scenarios against the table.
#pragma once

#include <string>
#include <vector>

#include "arisim/units/units.hpp"

namespace arisim::schema {

enum class Type {
  Number,       // a scalar quantity ("86.4 lbf/ft", 1.2, {value: 1.2, unit: m})
  Integer,      // a whole number
  Bool,         // true | false
  String,       // text
  Name,         // [A-Za-z0-9_-]+ (HDF5 group names)
  Enum,         // one of `choices`
  Vector3,      // [x, y, z] of quantities
  Matrix3,      // 3x3 ([[..],[..],[..]], {value: .., unit: U} or {diagonal: [..], unit: U})
  Matrix6,      // 6x6 with per-block dimensions ({value: 6x6, units: thesis|si} or SI numbers)
  NumberList,   // [a, b, ...] of quantities
  IntegerList,  // [1, 2, ...]
  StringList,   // [a, b, ...] of text
  Mapping,      // a block of the keys below it
  List,         // a list of mappings, each with the keys below "path[]"
};

struct Key {
  std::string path;  // pattern: "orbit.mu", "racks[].mass", "racks" (the list itself)
  Type type = Type::Number;
  // Number, Vector3, Matrix3, NumberList: the dimension (two when it depends on
  // a sibling, e.g. a sine's kind); Matrix6: the four blocks
  // {top-left, top-right, bottom-left, bottom-right}.
  std::vector<units::Dimension> dims;
  std::vector<std::string> choices;  // Enum
  std::string default_text;          // "" when there is none
  bool required = false;
  std::string description;  // one line, with units
  bool in_yaml = true;      // the loader accepts it
  bool in_json = true;      // the resolved JSON writes it (some only when set: see the description)
  std::vector<std::string> excludes;  // sibling keys it replaces (--set of one removes the others)
};

// Every key, in reference order (a parent before its children).
const std::vector<Key>& keys();

// The key with this pattern, or nullptr.
const Key* find(const std::string& pattern);

// "racks[0].aris.controller.lag" -> "racks[].aris.controller.lag"
std::string pattern_of(const std::string& path);

// Names of the keys a mapping at `pattern` may hold in a scenario file
// ("" = the top level; "racks[]" = an entry of racks), in table order.
std::vector<std::string> yaml_children(const std::string& pattern);
// Same for the resolved JSON.
std::vector<std::string> json_children(const std::string& pattern);

// "number", "vector3", "matrix6", "enum", ...
std::string type_name(Type t);
// Human SI spelling of a dimension: "kg m^2", "N m/rad", "(m/s^2)^2/Hz", "1".
std::string unit_text(const units::Dimension& d);
// The unit text of a key's first dimension ("" when it has none).
std::string unit_of(const std::string& pattern);

// The key reference as a Markdown document: one table per top-level section
// with key, type, unit or values, default and description.
// It also explains the value forms and units, the CSV input (with an
// example) and the sweep file format; docs/scenario-reference.md is this text.
std::string schema_reference_markdown();
// The keys whose pattern starts with `prefix` ("" = all), as plain text: one
// key a line with its type, units or values and default, then its description.
// std::invalid_argument when no key matches.
std::string schema_reference_text(const std::string& prefix);

}  // namespace arisim::schema
