// A sweep file (`arisim sweep SWEEP.yaml`, docs/studies.md): a base scenario,
// overrides common to every case, and a study that makes the cases:
//   grid:   {key.path: [v1, v2, ...], ...}  Cartesian product; the first key
//           varies slowest (nested loops in file order), case id = row-major index
//   random: {samples: N, seed: S, parameters: {key.path: {distribution:
//           uniform|normal|log_uniform, min/max | mean/std, unit}}}; every
//           value is drawn up front from one generator (case 0 first, the
//           parameters in file order within a case), so case i is the same
//           whatever the ranks or threads
//   cases:  [{name: N, set: ["key=value" | {key: value}, ...]}]
// A case is the base scenario loaded with the common overrides and then the
// case's own "key.path=value" overrides (the same strings as `--set`).
// Errors are InputError (file, line, key, reason); unknown keys are rejected
// with a suggestion, as in the scenario loader.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace arisim::study {

struct SweepCase {
  std::string name;                    // grid/random: case_0000, ...; cases: as given
  std::vector<std::string> overrides;  // this case's "key.path=value" strings (after the common ones)
  std::vector<std::string> values;     // per SweepSpec::param_keys: the value text as given ("" = not set)
};

struct SweepOutputs {
  std::vector<std::string> signals;        // "rack", "points/NAME" (default: every rack and rack point)
  std::vector<std::string> datasets;       // the matching dataset paths (/rack/specific_force_cm, ...)
  std::string requirement = "iss";         // iss | thesis
  double discard = 0.0;                    // [s] dropped from the start of every statistic
  bool time_histories = false;             // keep each case's full HDF5 run file
  std::vector<std::string> terms;          // term ratios (names of analysis::term_case_names())
};

struct SweepSpec {
  std::string file;                  // the sweep file as given
  std::string text;                  // its content
  std::string base_path;             // resolved against the sweep file's folder
  std::string base_text;             // the base scenario's content
  std::string hash;                  // 16 hex digits, FNV-1a 64 of text + base_text (resume check)
  std::vector<std::string> common;   // overrides for every case (duration: appended as duration=...)
  std::string kind;                  // grid | random | cases
  std::vector<std::string> param_keys;
  std::vector<int> param_width;      // 1 for a scalar, n for a list of n values
  std::vector<std::string> param_units;  // SI unit of each parameter column ("" when unknown)
  std::vector<SweepCase> cases;
  SweepOutputs outputs;
  // common + the case's own overrides, for load_scenario(base_path, ...).
  std::vector<std::string> case_overrides(size_t i) const;
};

// Reads and validates `path`; loads the base scenario with the common overrides
// and with case 0's overrides (bad keys or values there are bad input; a later
// case that does not load is a failed case of the sweep).
SweepSpec load_sweep(const std::string& path);

// Random draws as documented (portable: the generator std::mt19937_64 is fully
// specified, the transforms are ours): u = (x >> 11) 2^-53 in [0, 1);
// normal = mean + std sqrt(-2 ln(1 - u1)) cos(2 pi u2); log_uniform =
// exp(ln min + u (ln max - ln min)).
struct Distribution {
  std::string kind;  // uniform | normal | log_uniform
  double a = 0, b = 0;  // min/max, or mean/std
};
std::vector<std::vector<double>> draw_samples(const std::vector<Distribution>& params, long samples, uint64_t seed);

// "disturbers[0].speed" -> {"disturbers", "[0]", "speed"}.
std::vector<std::string> split_key(const std::string& key);

uint64_t fnv1a64(const std::string& s, uint64_t h = 14695981039346656037ull);

}  // namespace arisim::study
