// Checkpoint of a run: everything `arisim run --resume FILE` needs to continue
// an interrupted run to the same result as an uninterrupted one.
//
// Stored beside the output as FILE.ckpt (a small HDF5 file), written to
// FILE.ckpt.tmp and renamed over the old one, so a kill at any moment leaves
// either the previous checkpoint or the new one, never a torn file.
//   /state/y         (ny x 1)  the Simbody state Y = [q; u; z] at `time`
//   /state/counters  (1 x 7)   time [s], next_sample, samples, steps, rejected, evaluations,
//                              aris_saturated (samples with an ARIS actuator at its limit so far;
//                              a 1 x 6 checkpoint of an earlier version reads as 0)
//   root attributes: output_file, scenario_file, scenario_yaml, scenario_json,
//                    model, overrides (count) and override_0, override_1, ...
// Checkpoints fall on integrator restarts (the run stops its integrator at
// every checkpoint time, interrupted or not), so the state Y and the time are
// all the integrator needs.
#pragma once

#include <string>
#include <vector>

#include "arisim/io/recorder.hpp"

namespace arisim {

struct Checkpoint {
  std::string output_file;    // the HDF5 output the checkpoint belongs to
  std::string scenario_file;  // as given (its folder resolves relative CSV paths)
  std::string scenario_yaml;  // the scenario text as given
  std::vector<std::string> overrides;  // --set strings applied on top
  std::string scenario_json;  // resolved scenario: what identifies the run
  std::string model;          // "full"
  double time = 0.0;          // [s]
  std::vector<double> y;      // Simbody Y at `time`
  long next_sample = 1;       // index k of the next output time k * dt
  long samples = 0;           // rows in every output series at `time`
  long steps = 0, rejected = 0, evaluations = 0;  // integrator counters so far
  long aris_saturated = 0;    // recorded samples with an ARIS actuator at its force limit so far
  std::vector<SeriesChecksum> checksums;  // of every series' rows at `time` (empty in older checkpoints)
};

// FILE.ckpt for output FILE.
std::string checkpoint_path(const std::string& output_file);

// Writes atomically (temp file + rename).  Throws RunError naming the path.
void write_checkpoint(const std::string& path, const Checkpoint& c);

// Throws InputError naming the path when it is missing or not a checkpoint.
Checkpoint read_checkpoint(const std::string& path);

}  // namespace arisim
