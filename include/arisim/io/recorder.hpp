// HDF5 recorder: time series written in chunks as the run goes, so memory does
// not grow with the run's length, and a file that says whether it is complete.
//
// Layout written by the simulation (docs/model.md "Outputs"):
//   /time                         (N)      s
//   /GROUP/DATASET                (N x w)  rows are samples
// Every dataset carries string attributes "units" and "frame" (and
// "description").  The root carries "program_version", "git_commit",
// "scenario_yaml" (as given), "scenario_json" (resolved, SI), "complete"
// (int 0/1) and "status" (a message).  "complete" is written 0 when the file is
// created and set to 1 only by finish(true, ...).
//
// Atomic completion: a recorder writes its output FILE as the working file
// FILE.partial (working_path) beside it, and renames that onto FILE only when
// finish(true) has written and closed it.  So FILE is either what it was
// before the run (or absent) or a complete run; an interrupted or failed run
// leaves FILE.partial, flagged incomplete (with FILE.ckpt when the run wrote
// checkpoints: `arisim run --resume FILE` continues it; `arisim repair FILE`
// makes it consistent after a kill).
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <optional>
#include <cstdint>
#include <string>
#include <vector>

namespace arisim {

struct RecorderInfo {
  std::string program_version;
  std::string git_commit;
  std::string scenario_yaml;
  std::string scenario_json;
  std::string model;  // "full" | "thesis" | "linearized"
};

// An HDF5 file held in memory instead of on disk (HDF5's core driver, no
// backing store): a Recorder given one writes nothing to disk, and when it
// closes the file it stores the file's bytes here (an HDF5 reader opens them
// with H5Pset_file_image).
struct FileImage {
  std::vector<unsigned char> bytes;
};

// What a resume checks a series against: its first `rows` rows hash to
// `checksum` (64-bit FNV-1a over their IEEE f64 little-endian bytes, row-major).
struct SeriesChecksum {
  std::string path;
  long rows = 0;
  std::uint64_t checksum = 0;
};

class Recorder {
 public:
  // Creates (truncates) working_path(path); finish(true) renames it onto `path`.
  // Throws RunError naming the file when it cannot (and removes the working
  // file it could not set up).
  // With `memory`, the file is held in memory and `path` only names it in
  // messages; its image is stored in *memory when the recorder closes it
  // (finish() or the destructor, so also after a failed run).
  Recorder(const std::string& path, const RecorderInfo& info, int chunk_rows = 1024, FileImage* memory = nullptr);
  // Reopens the working file of `path` (a run this recorder wrote, stopped),
  // to continue from a checkpoint: each series then declared with add_series
  // must already exist with the same width and at least `rows` valid rows
  // (series_valid_rows in recorder.cpp: written chunks inside the file, finite
  // values), and every root attribute must read.  The file is only read: at
  // the first write (append, flush, finish(true)) its content, every series
  // cut to `rows` rows (what was written after the checkpoint is dropped), is
  // copied into a fresh file (FILE.partial.tmp) with complete = 0, status
  // "running" and the attributes set meanwhile; that file is renamed onto
  // FILE.partial and the run continues in it.  Nothing of the killed file's
  // storage (chunk index, free space, end of file) is written to again.  So a
  // resume refused (RunError naming the file) before it wrote anything, or
  // failing while it makes the copy, leaves the file as it was.
  //
  // `checksums` (from the checkpoint): the first `rows` rows of each series
  // must also be the bytes the run wrote, by their checksum; a finite row that
  // is not (a torn chunk index after a kill pointing at other data) is
  // refused like an invalid one.  Empty (an older checkpoint): not checked.
  struct Resume {
    long rows = 0;
    std::vector<SeriesChecksum> checksums;
  };
  Recorder(const std::string& path, Resume at, int chunk_rows = 1024);
  ~Recorder();  // flushes what is buffered; leaves complete = 0 unless finish(true) ran
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Declares a series of `width` columns at `path` ("/rack/position"); groups are
  // created as needed.  width 1 gives a 1-D dataset.  Returns an id for append().
  int add_series(const std::string& path, int width, const std::string& units,
                 const std::string& frame, const std::string& description = "");
  // Buffers one row (width values).  Writes a chunk when chunk_rows are buffered.
  void append(int id, const double* row);
  // Writes every buffered row and flushes the file to disk.
  void flush();
  // String / numeric attributes on a dataset or group (created if missing).
  void set_attribute(const std::string& object_path, const std::string& name, const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  // A numeric array attribute (float64, 1-D): e.g. a point's position [x, y, z].
  void set_attribute(const std::string& object_path, const std::string& name, const std::vector<double>& value);
  // Flushes, then writes complete (1 if `complete`) and status, closes the
  // file and, when complete, renames the working file onto the output.
  // Idempotent.
  void finish(bool complete, const std::string& status);
  // Number of rows appended so far to series `id`.
  long rows(int id) const;
  const std::string& path() const;  // the output (not its working file)
  // The checksum of the rows of every series written to the file so far (after
  // flush(): every row recorded), for a checkpoint.
  std::vector<SeriesChecksum> checksums() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes a whole matrix (rows x cols) at `path`, with units/frame attributes,
// into an existing file (used by analysis results).  Creates groups as needed;
// replaces an existing dataset of that name.
void h5_write_matrix(const std::string& file, const std::string& path, const Eigen::MatrixXd& m,
                     const std::string& units, const std::string& frame, const std::string& description = "");

// Writes a string attribute on a group or dataset of a file (the group is
// created when missing; the file too).
void h5_write_string_attribute(const std::string& file, const std::string& object_path, const std::string& name,
                               const std::string& value);

// Reads a dataset as a matrix (a 1-D dataset gives one column).  Throws
// InputError naming the file and dataset when missing.
Eigen::MatrixXd h5_read_matrix(const std::string& file, const std::string& path);
// Reads a string attribute ("" when missing) / lists child names of a group.
std::string h5_read_string_attribute(const std::string& file, const std::string& object_path, const std::string& name);
std::vector<std::string> h5_list_group(const std::string& file, const std::string& group_path);

// Additions (io module):
// Reads a numeric scalar attribute (int or float); nullopt when the object or
// the attribute is missing or not numeric.  E.g. the root "complete" flag.
std::optional<double> h5_read_number_attribute(const std::string& file, const std::string& object_path,
                                               const std::string& name);
// Reads a numeric attribute of any length (a scalar gives one value); empty
// when the object or the attribute is missing or not numeric.
std::vector<double> h5_read_numbers_attribute(const std::string& file, const std::string& object_path,
                                              const std::string& name);
// True when `path` names an existing object (group or dataset) in `file`;
// false when it, or the file, does not exist.
bool h5_exists(const std::string& file, const std::string& path);
// Writes a numeric (double) attribute on a group or dataset of an existing
// file (the group is created when missing); replaces one of that name.
void h5_write_number_attribute(const std::string& file, const std::string& object_path, const std::string& name,
                               double value);

// FILE.partial: the working file a Recorder writes for output FILE.
std::string working_path(const std::string& output_file);

// `arisim repair FILE`: makes a working file left by a killed run consistent.
// Every series (a dataset extendible along its rows) is cut to the rows all of
// them hold valid (written chunks that lie inside the file, finite values);
// groups, other datasets and attributes are kept; the root gets complete = 0
// and a status saying what was done.  The repaired copy is written beside the
// file (FILE.repair) and renamed over it, so the damaged file is only read.
// InputError when the file is missing or HDF5 cannot open it.
struct RepairResult {
  struct Series {
    std::string path;
    long rows = 0;   // rows the dataset had
    long valid = 0;  // rows of them that were valid
  };
  std::string file;
  long rows = 0;  // rows every series has now
  std::vector<Series> series;
  std::string status;
};
RepairResult repair_output(const std::string& file);

}  // namespace arisim
