// Running a sweep (`arisim sweep`, docs/studies.md): each case is a scenario
// run (run_to_file) whose summary becomes one row of an HDF5 table.
//
// Table (FILE, written only by one process: rank 0 under MPI), every dataset
// 2-D with one row per case (row i = case id i) and a "units" attribute:
//   /cases/id                      (N x 1)  case id
//   /cases/name, /cases/overrides, /cases/status   (N) strings: "ok", "failed: MESSAGE", "pending"
//   /cases/wall_time_s             (N x 1)  s
//   /cases/param/KEY               (N x w)  the value the case ran with, SI (from the resolved scenario)
//   /cases/band_center_hz          (1 x 45) the PIMS 1/3-octave centres 0.01-251 Hz
//   /cases/summary/SIG/quasi_steady_ug   (N x 3)  mean specific force per axis [ug]
//   /cases/summary/SIG/band_rms_ug       (N x 45) band RMS of the vector magnitude [ug] (NaN: not resolved)
//   /cases/summary/SIG/worst_band_ratio  (N x 1)  max over bands of band RMS / requirement
//   /cases/summary/SIG/worst_band_hz     (N x 1)
//   /cases/summary/SIG/term_ratio/TERM   (N x 1)  worst band ratio of the TERM-off minus the case (outputs.terms)
//   /cases/summary/peak_actuator_force_n (N x 1)  max |u_j| over the 8 ARIS actuators [N] (NaN: no ARIS)
//   /cases/summary/stability_margin      (N x 1)  max real part of the closed-loop poles [1/s] (NaN: no ARIS)
// SIG is the signal as given with '/' -> '_' (rack, points_experiment).
// Attributes on /cases: sweep_hash, sweep_file, sweep_yaml, base_scenario,
// requirement, discard_s, kind, n_cases, program_version, git_commit.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

#include "arisim/scenario/scenario.hpp"
#include "arisim/study/sweep_spec.hpp"

namespace arisim::study {

struct Column {
  std::string path;  // under /cases/
  int width = 1;
  std::string units, description;
};

// The numeric columns of a row, in order (parameters, then the summary).
std::vector<Column> table_columns(const SweepSpec& sp);
int row_width(const std::vector<Column>& cols);

struct CaseResult {
  long id = -1;
  std::string status;            // "ok" | "failed: ..." | "interrupted" (never recorded)
  double wall_s = 0.0;
  std::vector<double> values;    // row_width(table_columns) numbers
};

// Runs case `id` (never throws: a failure is the row's status).  The case's run
// file goes to work_dir/NAME.h5 and is removed unless outputs.time_histories.
CaseResult run_case(const SweepSpec& sp, size_t id, const std::string& work_dir);

// The stability column: max real part of the closed-loop poles [1/s] (NaN
// without ARIS, or while aris_loop_stability is not in this build).
double stability_margin(const Scenario& sc);

struct Table {
  std::vector<Column> columns;
  std::vector<std::string> status;  // N
  std::vector<double> wall_s;       // N
  Eigen::MatrixXd values;           // N x row_width
  void put(const CaseResult& r);
  bool done(size_t i) const;        // ok or failed
};
Table empty_table(const SweepSpec& sp);

// Writes the whole table to FILE (via FILE.tmp and a rename: an interrupted
// write never leaves a broken table).
void write_table(const std::string& file, const SweepSpec& sp, const Table& t);
// The table already in FILE (resume), or an empty one when FILE does not exist.
// Throws InputError when FILE holds another study (different sweep_hash).
Table read_table(const std::string& file, const SweepSpec& sp);

// A 1-D string dataset of a table (/cases/status, /cases/name, /cases/overrides).
std::vector<std::string> read_string_dataset(const std::string& file, const std::string& path);

struct SweepOptions {
  std::string output;          // FILE
  int jobs = 1;                // threads (per rank under MPI)
  long max_cases = -1;         // stop after this many new cases (testing resume); < 0: all
  bool quiet = false;
};

struct SweepReport {
  long total = 0, skipped = 0, ran = 0, failed = 0;
  bool complete = false;        // every case is in the table
  bool interrupted = false;     // SIGINT/SIGTERM
  double wall_s = 0.0;
  int ranks = 1;
};

// Runs every case not yet in the table on `jobs` threads, writing the table
// after each case.
SweepReport run_sweep_threads(const SweepSpec& sp, const SweepOptions& opt);

// Whether this build has MPI (find_package(MPI) found it at configure time).
bool built_with_mpi();
// True when the process was started by mpirun (and this build has MPI).
bool launched_by_mpi();
// The same over MPI ranks (rank 0 hands out case ids one at a time and writes
// the table; it also runs cases on its own `jobs` threads).  Call only when
// launched_by_mpi(); MPI is initialised and finalised inside.  Returns the
// exit status for this rank.
int run_sweep_mpi(const std::string& sweep_file, const SweepOptions& opt,
                  const std::function<void(const SweepReport&)>& on_done);

}  // namespace arisim::study
