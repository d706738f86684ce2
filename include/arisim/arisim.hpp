// arisim embedding façade: the simulator as a library, for C++ programs and
// language bindings.  This header needs only the C++17 standard library and
// Eigen (no Simbody, SUNDIALS, HDF5, yaml-cpp or CLI11 headers), so
//   g++ -std=c++17 -I include $(pkg-config --cflags eigen3) -c my_program.cpp
// compiles a program that uses it; link it with the CMake target arisim_api.
//
// Everything lives in namespace arisim::api and is plain data: Eigen and std
// types, a Scenario value handle (its internals hidden), and one exception
// type, Error.  Each function does what the arisim command of the same name
// does, through the same library code, so that the numbers are the ones the
// command prints or writes:
//
//   Scenario::load / from_yaml / set   arisim validate SCENARIO --set KEY=VALUE
//   run                                arisim run (the same HDF5 file, or held in memory)
//   open                               reads a file written by arisim run
//   modes                              arisim modes --json
//   freqresp                           arisim freqresp --json (--method linear | sine)
//   terms                              arisim terms --json
//   analyze                            arisim analyze --json
//   rme                                arisim rme --json
//   sweep                              arisim sweep (the table it writes)
//
// The results of the studies carry, beside their fields, `json`: the text the
// command's --json prints, built by the same library function, so that a
// binding can hand on every field the command prints without naming each.
//
// Units: SI everywhere (m, s, kg, N, rad), micro-g (ug = 9.80665e-6 m/s^2)
// where a field's name says so.  docs/embedding.md has an example.
#pragma once

#include <Eigen/Dense>

#include <atomic>
#include <complex>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace arisim::api {

// ------------------------------------------------------------------- errors

// Every failure of the façade.  Kind::Input: bad input (a scenario value, a
// key, an option, a file that cannot be read), with the file ("" for a value
// given to Scenario::set), the 1-based line (0 when unknown), the dotted key
// ("racks[0].mass") and the reason; what() is "FILE:LINE: KEY: REASON" as the
// command line prints it.  Kind::Run: a failure during a run (integrator,
// non-finite state, I/O, a stop request); only reason() and what() are set.
class Error : public std::runtime_error {
 public:
  enum class Kind { Input, Run };
  Error(Kind kind, std::string file, int line, std::string key, std::string reason, const std::string& what);
  Kind kind() const { return kind_; }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  Kind kind_;
  std::string file_;
  int line_;
  std::string key_;
  std::string reason_;
};

// ------------------------------------------------------------------- scenario

// A validated scenario (a value: copies are independent).
class Scenario {
 public:
  // Reads and validates a YAML scenario file (relative CSV paths resolve
  // against its folder).
  static Scenario load(const std::string& path);
  // The same from YAML text; `name_for_messages` is the file name errors give
  // (its folder resolves relative CSV paths; "": the current directory).
  static Scenario from_yaml(const std::string& text, const std::string& name_for_messages = "");

  // Overrides one value exactly as `--set KEY_PATH=VALUE_TEXT` does: the
  // value is YAML text ("30 slug", "false", "[1, 2, 3]") applied to the
  // document before validation, key paths as "racks[0].mass".  On an error
  // the scenario is unchanged.  Returns *this, so that calls chain.
  Scenario& set(const std::string& key_path, const std::string& value_text);

  // The resolved scenario, SI, every field: the JSON `arisim validate` prints.
  std::string resolved_json() const;
  // The readable summary `arisim validate` prints on stderr.
  std::string summary() const;
  std::string name() const;
  double duration() const;  // [s]
  std::string source_file() const;          // "" for from_yaml without a name
  std::vector<std::string> overrides() const;  // "KEY=VALUE", in the order set
  std::vector<std::string> rack_names() const;

  Scenario(const Scenario& other);
  Scenario& operator=(const Scenario& other);
  Scenario(Scenario&&) noexcept;
  Scenario& operator=(Scenario&&) noexcept;
  ~Scenario();

  struct Impl;
  const Impl& impl() const { return *impl_; }  // for the façade's own code

 private:
  explicit Scenario(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// ------------------------------------------------------------------- results

// One recorded dataset: rows are samples (a 1-D dataset has one column).
struct Dataset {
  Eigen::MatrixXd data;
  std::string units;        // e.g. "m/s^2"
  std::string frame;        // e.g. "body" (the body's axes), "lvlh", "body:rack"
  std::string description;
  int rank = 2;  // of the HDF5 dataset: 1 for a 1-D dataset (data has one column), 0 for a scalar
};

// Attributes of one HDF5 object: strings and numbers, by name.
struct Attributes {
  std::map<std::string, std::string> text;
  std::map<std::string, double> number;
};

// A run's output, everything the HDF5 file holds (README "Output").
struct Result {
  std::string file;  // the HDF5 file read ("" when the run was held in memory)
  // Every dataset by its path without the leading '/': "time",
  // "rack/specific_force_cm", "points/science/specific_force", ...
  std::map<std::string, Dataset> datasets;
  // Attributes by object path without the leading '/': "" is the root
  // (program_version, git_commit, scenario_yaml, scenario_json, model,
  // complete, status, integrator_steps, ...), "aris" the ARIS group, ...
  std::map<std::string, Attributes> attributes;
  // From the root attributes:
  bool complete = false;
  std::string status, model, program_version, git_commit, scenario_json;
  // Of this call (0 for open()):
  double wall_seconds = 0.0;

  // The sample times [s] (the "time" dataset).
  Eigen::VectorXd time() const;
  // A dataset by name, with or without the leading '/'; Error (Kind::Input,
  // key = the name) when there is none.
  const Dataset& dataset(const std::string& name) const;
  bool has(const std::string& name) const;
  std::vector<std::string> names() const;  // every dataset name, sorted
};

// ------------------------------------------------------------------- run

enum class Model { Full, Thesis, Linearized };
enum class LinearStepping { Foh, Zoh, Dopri5 };

struct RunOptions {
  Model model = Model::Full;                 // as --model
  std::optional<double> duration;            // [s] as --duration (overrides the scenario's)
  std::string integrator;                    // as --integrator ("": the scenario's integrator.method)
  LinearStepping linear_stepping = LinearStepping::Foh;  // as --linear-stepping
  bool allow_unstable = false;               // as --allow-unstable
  // The HDF5 file to write, as -o ("" : the run is held in memory, nothing
  // is written to disk).  Either way the Result holds every dataset.
  std::string output;
  // Called with the simulated time t [s] and the run's end [s] as it goes.
  std::function<void(double t, double t_end)> progress;
  // When it becomes true (e.g. from another thread) the run stops at its next
  // step with Error (Kind::Run, "stopped at t = ..."); a file output is kept,
  // flagged incomplete.
  const std::atomic<bool>* stop = nullptr;
  // Warnings and notes the command line prints on stderr ("warning: ...").
  std::function<void(const std::string&)> notice;
  // When true, a run that stops (a stop request) or fails part-way returns the
  // samples recorded up to there (Result::complete false, Result::status
  // "incomplete: REASON") instead of throwing; a run that never started still throws.
  bool keep_partial = false;
};

// Runs the scenario through the code path of `arisim run`.  With output set,
// the file is byte for byte what the command writes (but its "created" time)
// and the Result is read back from it; in memory the file is built the same
// way and read from memory, so the arrays are equal in both cases.
Result run(const Scenario& scenario, const RunOptions& options = {});

// Reads a file written by `arisim run` (or run() with output set).
Result open(const std::string& path);

// ------------------------------------------------------------------- linear views

enum class LinearModel { Thesis, Full };

// The linear system of modes() and freqresp().
struct LinearOptions {
  LinearModel model = LinearModel::Thesis;  // as --model thesis | full
  std::string rack;                         // as --rack ("": the first rack)
  bool scenario_terms = false;              // as --thesis-terms scenario (thesis model only)
  bool open_loop = false;                   // as --open-loop: leave the analysed rack's ARIS out
  bool closed_loop = false;                 // as --closed-loop: accepted, no effect (an enabled ARIS is closed)
  std::optional<Eigen::Vector3d> force_point;  // as --at: rack.force point, rack axes from the CM [m]
};

struct Modes {
  std::string rack;
  std::string model;  // "thesis" | "linearized" (the linearised full model)
  std::string loop;   // "closed" | "open": the analysed rack's ARIS loop
  std::vector<std::string> dofs;   // the shape components, e.g. "rack.x" ... "rack.rz"
  Eigen::VectorXd undamped_hz;     // sorted
  Eigen::VectorXd damped_hz;       // sorted (its own order)
  Eigen::VectorXd damping_ratio;   // belongs to damped_hz
  Eigen::MatrixXd shapes;          // dofs x modes; column j belongs to undamped_hz[j] (m, rad; unit max)
  Eigen::VectorXd participation;   // closed loop: each pole's share in the rack's motion; else empty
  std::vector<std::string> notes;  // what the analysis changed (the command's "note:" lines)
  std::string json;                // what `arisim modes --json` prints (a flexible station, model Full:
                                   // with "dominant" and "share" per mode, docs/linear-model.md §7.8)
};
Modes modes(const Scenario& scenario, const LinearOptions& options = {});

struct FrequencyOptions {
  double fmin_hz = 1e-3, fmax_hz = 10.0;  // as --fmin / --fmax
  int points = 200;                       // log-spaced, as --points (<= 0: the command's default, 200; 8 for sine)
  std::vector<double> frequencies_hz;     // if not empty: these instead of fmin/fmax/points
  bool thesis_units = false;              // as --units thesis (ft, lbf)
  // as --method: "linear" (the linear system of LinearOptions) or "sine" (a
  // sine dwell on the nonlinear full model, ARIS as in the scenario; needs
  // LinearOptions::model Full, no open_loop, no scenario_terms; slow)
  std::string method = "linear";
  std::string amplitude;                  // sine: as --amplitude, with a unit ("1 ug"; "": automatic)
  double settle_s = 0.0;                  // sine: as --settle [s]
  int periods = 0;                        // sine: as --periods (0: the default of the start, see --periods)
  bool from_rest = false;                 // sine: as --from-rest
  bool steady = true;                     // sine: as --steady (false: as --no-steady); ignored with from_rest
  // sine: when it becomes true (e.g. from another thread) the dwell stops at
  // its next step with Error (Kind::Run, "interrupted ...")
  const std::atomic<bool>* stop = nullptr;  int jobs = 0;  // sine: as --jobs, dwells at once (0: the machine's cores); the result is the same for every value
};

struct FrequencyResponse {
  std::string input, output;  // e.g. "station.accel.x", "rack.accel.x"
  std::string units;          // of magnitude and response, e.g. "(m/s^2)/(m/s^2)"
  std::string model;          // "thesis" | "linearized", as the JSON's "model"
  std::string loop;           // "closed" | "open", as the JSON's "loop"
  std::string rack;           // the analysed rack
  std::string description;    // one line: what was computed (the command's header)
  std::vector<std::string> notes;
  Eigen::VectorXd frequency_hz, magnitude, magnitude_db, phase_deg;  // phase unwrapped
  Eigen::VectorXcd response;  // H(j 2 pi f), in `units`
  std::string method;         // "linear" | "sine"
  std::string json;           // what `arisim freqresp --json` prints
};
// Inputs: station.accel.x|y|z, station.angaccel.x|y|z, rack.force.x|y|z;
// outputs: rack.accel.x|y|z (specific force at the CM), rack.angaccel.x|y|z,
// rack.pos.x|y|z, rack.rot.x|y|z; a flexible station, model Full: also input
// station.node.NAME.force.x|y|z [N] and output station.node.NAME.accel.x|y|z
// (arisim freqresp --help).
FrequencyResponse freqresp(const Scenario& scenario, const std::string& input, const std::string& output,
                           const FrequencyOptions& frequencies = {}, const LinearOptions& options = {});

// ------------------------------------------------------------------- terms

struct TermsOptions {
  std::optional<double> duration;   // [s] as --duration
  double discard_s = 0.0;           // as --discard
  std::string requirement = "iss";  // iss | thesis
  int jobs = 0;                     // parallel runs (0: the machine's cores)
  // When it becomes true the runs stop at their next step with Error (Kind::Run, "interrupted ...").
  const std::atomic<bool>* stop = nullptr;
};

struct TermRow {
  std::string name, signal;  // term case, signal ("/rack/specific_force_cm", ...)
  double peak_ug = 0, rms_ug = 0, quasi_steady_ug = 0, vibratory_peak_ug = 0, vibratory_rms_ug = 0;
  double worst_band_hz = 0, worst_band_ratio = 0;
  Eigen::VectorXd band_center_hz, band_ratio;
  std::string thesis_estimate;
  double thesis_estimate_ug = -1;  // -1: the thesis gives no number
  std::string verdict;             // vibratory verdict in words (TermTable::rule)
  std::string quasi_steady_verdict;
  double quasi_steady_ratio = 0;   // quasi_steady_ug / 1 ug
  double thesis_ratio = -1;        // vibratory_peak_ug / thesis_estimate_ug (-1: no thesis number)
  // per axis (x, y, z) beside the norms
  Eigen::Vector3d peak_axes_ug, rms_axes_ug, quasi_steady_axes_ug, vibratory_peak_axes_ug, vibratory_rms_axes_ug;
};

struct TermTable {
  std::vector<std::string> cases;  // the reference "all_terms" first
  std::vector<TermRow> rows;
  double discard_s = 0.0;
  std::string requirement;
  double to_s = 0.0;               // the statistics cover discard_s .. to_s
  std::string rule;                // the verdict rule in words
  std::string json;                // what `arisim terms --json` prints
};
TermTable terms(const Scenario& scenario, const TermsOptions& options = {});

// ------------------------------------------------------------------- analyze

struct AnalyzeOptions {
  std::vector<std::string> signals;  // as --signal (empty: every specific-force dataset)
  std::string requirement = "iss";   // iss | thesis
  double segment_s = 0.0;            // as --segment (<= 0: min(100 s, record))
  double overlap = 0.5;
  double min_bins = 1.0;
  bool write = false;                // analyze(path): write /analysis into the file (the command's default)
  std::optional<double> from_s, to_s;  // analysis window on /time [s] (as --from / --to; unset: whole record)
};

struct SignalAnalysis {
  std::string name, frame;
  double sample_rate_hz = 0, duration_s = 0, segment_s = 0, overlap = 0, df_hz = 0;
  int segments = 0;
  Eigen::VectorXd psd_frequency_hz;
  Eigen::MatrixXd psd_m2s4_per_hz;  // bins x axes
  Eigen::VectorXd band_center_hz, band_rms_ug, requirement_ug, ratio, mean_ug;
  Eigen::MatrixXd band_rms_axes_ug;  // bands x axes
  int worst = -1;                    // index of the largest ratio (-1: no band resolved)
  double window_from_s = 0, window_to_s = 0;  // first and last sample analysed
  long window_samples = 0;
  std::vector<bool> band_exceeds;    // ratio > 1
  double quasi_steady_limit_ug = 1.0;
  bool mean_exceeds = false;         // |mean_ug| > quasi_steady_limit_ug
  Eigen::MatrixXd cumulative_rms_ug;       // bins x (axes + 1): per axis, then the vector magnitude
  Eigen::VectorXd spectrogram_time_s;      // segment centres
  Eigen::MatrixXd spectrogram_m2s4_per_hz; // segments x bins, summed over the axes
  int exceedances = 0;               // bands that exceed + 1 if the mean does
};

struct Analysis {
  std::string file, requirement;
  bool complete = true;
  std::vector<SignalAnalysis> signals;
  std::vector<std::string> warnings;
  std::string requirement_description, requirement_path;  // provenance ("" path: a built-in curve)
  int exceedances = 0;                                    // over all signals
  std::string json;  // what `arisim analyze --json` prints (warnings aside: the command prints them on stderr)
};
Analysis analyze(const std::string& result_file, const AnalyzeOptions& options = {});
Analysis analyze(const Result& result, const AnalyzeOptions& options = {});

// ------------------------------------------------------------------- rme

// The options of `arisim rme`; value texts carry units as on the command line.
struct RmeOptions {
  std::string rack;                       // as --rack ("": the first rack)
  std::string amplitude = "1 ug";         // as --amplitude
  std::string small_motion_factor;        // as --small-motion-factor ("": none)
  std::string transition;                 // as --transition (with small_motion_factor)
  std::string rotation_transition;        // as --rotation-transition ("": linear)
  std::vector<int> bands;                 // as --bands, flight band numbers 15..29 (empty: all)
  std::string axes = "xyz";               // as --axes
  bool steady = true;                     // as --steady (false: as --no-steady)
  double settle_s = 20.0;                 // as --settle [s] (with steady = false)
  double fit_s = std::numeric_limits<double>::quiet_NaN();  // as --fit [s] (NaN: the start's default)
  bool full = true;                       // false: as --no-full (thesis model only)
  bool amplitude_full = true;             // false: as --no-amplitude-full
  std::function<void(const std::string&)> progress;  // the progress lines the command prints on stderr
  // When it becomes true the sine dwells stop at their next step with Error (Kind::Run, "interrupted ...").
  const std::atomic<bool>* stop = nullptr;  int jobs = 0;  // as --jobs: sine dwells at once (0: the machine's cores); the result is the same for every value
};

struct RmeAxis {
  std::string axis;  // "x" | "y" | "z"
  // Per band [dB of (m/s^2)/(m/s^2)]; NaN where not computed; the amplitude
  // columns are empty without an amplitude-dependent umbilical.
  Eigen::VectorXd flight_db, thesis_db, full_db, amplitude_thesis_db, amplitude_small_db, amplitude_full_db;
  double rms_thesis = 0, rms_full = 0, rms_amplitude_thesis = 0, rms_amplitude_full = 0;  // RMS(model - flight) [dB]
};

struct Rme {
  std::string units = "dB of (m/s^2)/(m/s^2)";
  Eigen::VectorXd center_hz;  // band centres [Hz]
  std::vector<int> bands;     // flight band numbers 15..29, as the JSON's "band"
  std::vector<RmeAxis> axes;
  bool has_amplitude = false;
  std::vector<std::string> notes;
  std::string json;  // what `arisim rme --json` prints ("scenario": the scenario's file as loaded)
};
Rme rme(const Scenario& scenario, const RmeOptions& options = {});

// ------------------------------------------------------------------- sweep

struct SweepOptions {
  std::string output;   // the HDF5 table, as -o ("": the sweep file's name with .h5, here)
  int jobs = 0;         // as --jobs (0: the machine's cores)
  long max_cases = -1;  // as --max-cases (< 0: all)
  bool quiet = true;    // false: a line per case on stderr, as without --quiet
  // When it becomes true (e.g. from another thread) the sweep stops as on
  // Ctrl-C: the cases in flight stop, the table keeps every case finished
  // (SweepTable::interrupted true; running the sweep again resumes it).
  const std::atomic<bool>* stop = nullptr;
};

// The table `arisim sweep` writes (docs/studies.md), read back whole.
struct SweepTable {
  std::string file;  // the table written
  // Every numeric dataset under /cases by its path below it ("id",
  // "wall_time_s", "param/racks[0].mass", "summary/rack/worst_band_ratio",
  // ...), one row per case, with its units.
  std::map<std::string, Dataset> columns;
  std::vector<std::string> name, overrides, status;  // /cases/name, overrides, status
  Attributes attributes;                              // of /cases
  // What the command reports:
  long total = 0, skipped = 0, ran = 0, failed = 0;
  bool complete = false, interrupted = false;
  double wall_seconds = 0.0;
};
// Runs the sweep file's cases not yet in the table, as `arisim sweep` does
// (threads; resuming from an existing table), and returns the table.
SweepTable sweep(const std::string& sweep_file, const SweepOptions& options = {});

}  // namespace arisim::api
