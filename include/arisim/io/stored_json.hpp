// The resolved scenario (scenario_json) as an output file stores it: large
// numeric arrays (a CSV input of many rows) become datasets under /inputs
// instead of being spelled out in the root attribute.
//
// In the stored text every numeric array of more than kInlineNumbers numbers
// (a list of numbers, or a list of equal-length lists of numbers) is replaced
// by {"hdf5_dataset": "/inputs/<its JSON pointer with '/' as '.'>",
// "shape": [rows, columns]}; the dataset holds the numbers (IEEE f64, rows x
// columns).  Reading puts them back: read_scenario_json() gives the text the
// run was started from (the same values, number for number).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace arisim {

inline constexpr size_t kInlineNumbers = 256;

struct StoredArray {
  std::string dataset;     // "/inputs/disturbances.station.csv.t"
  std::string pointer;     // "/disturbances/station/csv/t" (RFC 6901)
  Eigen::MatrixXd values;  // rows x columns (a list of numbers: rows x 1)
};

struct StoredJson {
  std::string text;                 // the JSON with references in place of the arrays
  std::vector<StoredArray> arrays;  // what the references name
};

// The description attribute of the dataset of `a`.
std::string stored_array_description(const StoredArray& a);

// Splits `json_text` (text that is not JSON is kept as it is, with no arrays).
StoredJson split_stored_json(const std::string& json_text);

// Writes root attribute `name` of `file` (which must exist) as split text and
// the datasets it references (units "SI": the scenario's "units" table names
// them).  Throws RunError naming `file` on failure.
void h5_write_stored_json(const std::string& file, const std::string& name, const std::string& json_text);

// The root attribute `name` of `file` with the arrays it references read back
// (InputError when a referenced dataset is missing or has another shape).
std::string read_stored_json(const std::string& file, const std::string& name);

// read_stored_json(file, "scenario_json").
inline std::string read_scenario_json(const std::string& file) { return read_stored_json(file, "scenario_json"); }

}  // namespace arisim
