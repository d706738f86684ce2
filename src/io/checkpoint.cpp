// Checkpoint file: see include/arisim/io/checkpoint.hpp.  Built on the
// recorder's free HDF5 functions (one way of writing HDF5 in the project).
#include "arisim/io/checkpoint.hpp"
#include "arisim/io/stored_json.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>

#include <sys/stat.h>

#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"

namespace arisim {

std::string checkpoint_path(const std::string& output_file) { return output_file + ".ckpt"; }

namespace {
void write_checkpoint_file(const std::string& tmp, const Checkpoint& c);
}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  const std::string tmp = path + ".tmp";
  std::remove(tmp.c_str());
  try {
    write_checkpoint_file(tmp, c);
  } catch (...) {
    std::remove(tmp.c_str());  // a torn temporary is no checkpoint: the previous one stays
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(tmp.c_str());
    throw RunError(path + ": cannot write checkpoint (rename from " + tmp + ": " + std::strerror(err) + ")");
  }
}

namespace {
void write_checkpoint_file(const std::string& tmp, const Checkpoint& c) {
  Eigen::MatrixXd y(static_cast<Eigen::Index>(c.y.size()), 1);
  for (size_t i = 0; i < c.y.size(); ++i) y(static_cast<Eigen::Index>(i), 0) = c.y[i];
  Eigen::MatrixXd counters(1, 7);
  counters << c.time, static_cast<double>(c.next_sample), static_cast<double>(c.samples),
      static_cast<double>(c.steps), static_cast<double>(c.rejected), static_cast<double>(c.evaluations),
      static_cast<double>(c.aris_saturated);
  h5_write_matrix(tmp, "/state/y", y, "SI", "Simbody Y", "the state Y = [q; u; z] at the checkpoint time");
  h5_write_matrix(tmp, "/state/counters", counters, "s, -, -, -, -, -, -", "",
                  "time, next_sample, samples, steps, rejected, evaluations, aris_saturated");
  for (const auto& [name, value] :
       std::vector<std::pair<std::string, std::string>>{{"output_file", c.output_file},
                                                        {"scenario_file", c.scenario_file},
                                                        {"scenario_yaml", c.scenario_yaml},
                                                        {"model", c.model},
                                                        {"overrides", std::to_string(c.overrides.size())}})
    h5_write_string_attribute(tmp, "/", name, value);
  h5_write_stored_json(tmp, "scenario_json", c.scenario_json);  // a large CSV input as datasets
  // one line per series: rows, checksum (16 hex digits), path
  std::string checksums;
  for (const auto& d : c.checksums) {
    char head[64];
    std::snprintf(head, sizeof head, "%ld %016llx ", d.rows, static_cast<unsigned long long>(d.checksum));
    checksums += head + d.path + "\n";
  }
  if (!c.checksums.empty()) h5_write_string_attribute(tmp, "/", "series_checksums", checksums);
  for (size_t i = 0; i < c.overrides.size(); ++i)
    h5_write_string_attribute(tmp, "/", "override_" + std::to_string(i), c.overrides[i]);
}
}  // namespace

Checkpoint read_checkpoint(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path, 0, "", "no checkpoint here (expected the file written by a run with "
                                  "output.checkpoint_interval or --checkpoint-interval)");
  // throws InputError "cannot open HDF5 file (...)" for a file cut short
  try {
    (void)h5_list_group(path, "/");
  } catch (const InputError& e) {
    throw InputError(path, 0, "", "truncated or damaged checkpoint (" + std::to_string(st.st_size) +
                                      " bytes; HDF5 cannot open it: " + e.reason + ")");
  }
  if (!h5_exists(path, "/state/y") || !h5_exists(path, "/state/counters"))
    throw InputError(path, 0, "/state", "not a checkpoint (no /state/y and /state/counters)");
  Checkpoint c;
  const Eigen::MatrixXd y = h5_read_matrix(path, "/state/y");
  const Eigen::MatrixXd n = h5_read_matrix(path, "/state/counters");
  if (y.cols() != 1 || n.rows() != 1 || (n.cols() != 6 && n.cols() != 7) || !n.allFinite() || !y.allFinite())
    throw InputError(path, 0, "/state", "malformed checkpoint");
  c.y.assign(y.data(), y.data() + y.rows());
  c.time = n(0, 0);
  c.next_sample = std::lround(n(0, 1));
  c.samples = std::lround(n(0, 2));
  c.steps = std::lround(n(0, 3));
  c.rejected = std::lround(n(0, 4));
  c.evaluations = std::lround(n(0, 5));
  c.aris_saturated = n.cols() > 6 ? std::lround(n(0, 6)) : 0;
  c.output_file = h5_read_string_attribute(path, "/", "output_file");
  c.scenario_file = h5_read_string_attribute(path, "/", "scenario_file");
  c.scenario_yaml = h5_read_string_attribute(path, "/", "scenario_yaml");
  c.scenario_json = read_scenario_json(path);
  std::string checksums;
  try {
    checksums = h5_read_string_attribute(path, "/", "series_checksums");
  } catch (const InputError&) {
    // absent in older checkpoints: the resume checks the rows' validity only
  }
  {
    std::istringstream in(checksums);
    std::string line;
    while (std::getline(in, line)) {
      SeriesChecksum d;
      char* end = nullptr;
      d.rows = std::strtol(line.c_str(), &end, 10);
      const char* p = end;
      d.checksum = std::strtoull(p, &end, 16);
      if (end == p || *end != ' ' || d.rows < 0) throw InputError(path, 0, "series_checksums", "malformed checkpoint");
      d.path = std::string(end + 1);
      c.checksums.push_back(d);
    }
  }
  c.model = h5_read_string_attribute(path, "/", "model");
  const std::string count = h5_read_string_attribute(path, "/", "overrides");
  char* end = nullptr;
  const long k = std::strtol(count.c_str(), &end, 10);
  if (count.empty() || *end != '\0' || k < 0) throw InputError(path, 0, "overrides", "malformed checkpoint");
  for (long i = 0; i < k; ++i) c.overrides.push_back(h5_read_string_attribute(path, "/", "override_" + std::to_string(i)));
  return c;
}

}  // namespace arisim
