// The sweep's HDF5 table: written whole after each case (to FILE.tmp, then
// renamed over FILE), read back to resume.
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "arisim/analysis/spectrum.hpp"
#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/study/sweep.hpp"
#include "arisim/version.hpp"

namespace arisim::study {
namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A 1-D dataset of variable-length UTF-8 strings (h5py: f[path].asstr()[:]).
void write_strings(const std::string& file, const std::string& path, const std::vector<std::string>& v,
                   const std::string& description) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0) throw RunError(file + ": HDF5: cannot open file for writing");
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  hsize_t n = v.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_obj_track_times(dcpl, 0);
  hid_t d = H5Dcreate2(f, path.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT);
  bool ok = d >= 0;
  std::vector<const char*> ptr;
  for (const auto& s : v) ptr.push_back(s.c_str());
  if (ok && n > 0) ok = H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptr.data()) >= 0;
  if (ok) {  // attribute "description" (h5_write_string_attribute is for groups)
    hid_t atype = H5Tcopy(H5T_C_S1);
    H5Tset_size(atype, std::max<size_t>(1, description.size()));
    H5Tset_cset(atype, H5T_CSET_UTF8);
    hid_t aspace = H5Screate(H5S_SCALAR);
    hid_t a = H5Acreate2(d, "description", atype, aspace, H5P_DEFAULT, H5P_DEFAULT);
    ok = a >= 0 && H5Awrite(a, atype, description.c_str()) >= 0;
    if (a >= 0) H5Aclose(a);
    H5Sclose(aspace);
    H5Tclose(atype);
  }
  if (d >= 0) H5Dclose(d);
  H5Pclose(dcpl);
  H5Sclose(space);
  H5Tclose(type);
  H5Fclose(f);
  if (!ok) throw RunError(file + ": HDF5: cannot write dataset '" + path + "'");
}

}  // namespace

std::vector<std::string> read_string_dataset(const std::string& file, const std::string& path) {
  std::vector<std::string> out;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(file, 0, "", "cannot open the table");
  hid_t d = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (d < 0) {
    H5Fclose(f);
    throw InputError(file, 0, path, "no such dataset (not a sweep table?)");
  }
  hid_t space = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  std::vector<char*> ptr(static_cast<size_t>(std::max<hssize_t>(n, 0)), nullptr);
  const bool ok = n <= 0 || H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, ptr.data()) >= 0;
  for (char* p : ptr) out.emplace_back(p ? p : "");
  if (ok && n > 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, ptr.data());
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  if (!ok) throw InputError(file, 0, path, "cannot read the strings");
  return out;
}

namespace {

std::string join_overrides(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& o : v) s += (s.empty() ? "" : "; ") + o;
  return s;
}

}  // namespace

void Table::put(const CaseResult& r) {
  status.at(r.id) = r.status;
  wall_s.at(r.id) = r.wall_s;
  for (size_t k = 0; k < r.values.size(); ++k) values(r.id, static_cast<Eigen::Index>(k)) = r.values[k];
}

bool Table::done(size_t i) const { return status[i] == "ok" || status[i].rfind("failed", 0) == 0; }

Table empty_table(const SweepSpec& sp) {
  Table t;
  t.columns = table_columns(sp);
  const size_t n = sp.cases.size();
  t.status.assign(n, "pending");
  t.wall_s.assign(n, kNaN);
  t.values = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(n), row_width(t.columns), kNaN);
  return t;
}

namespace {
void write_table_file(const std::string& tmp, const SweepSpec& sp, const Table& t);
}  // namespace

// The table is written whole to FILE.tmp and renamed over FILE: a failure (a
// full disk) or a kill leaves the previous table; a failed temporary is removed.
void write_table(const std::string& file, const SweepSpec& sp, const Table& t) {
  const std::string tmp = file + ".tmp";
  std::error_code ec;
  fs::remove(tmp, ec);
  try {
    write_table_file(tmp, sp, t);
  } catch (const std::exception& e) {
    fs::remove(tmp, ec);
    throw RunError(file + ": cannot write the sweep table (the previous one is kept): " + e.what());
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    std::error_code ec2;
    fs::remove(tmp, ec2);
    throw RunError(file + ": cannot replace the table: " + ec.message());
  }
}

namespace {
void write_table_file(const std::string& tmp, const SweepSpec& sp, const Table& t) {
  const Eigen::Index n = static_cast<Eigen::Index>(sp.cases.size());
  Eigen::MatrixXd id(n, 1), wall(n, 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    id(i, 0) = static_cast<double>(i);
    wall(i, 0) = t.wall_s[i];
  }
  h5_write_matrix(tmp, "/cases/id", id, "1", "", "case id = row; grid: row-major over the keys in file order");
  const std::vector<analysis::Band> bands = analysis::requirement_bands();
  Eigen::MatrixXd centres(1, static_cast<Eigen::Index>(bands.size()));
  for (size_t k = 0; k < bands.size(); ++k) centres(0, static_cast<Eigen::Index>(k)) = bands[k].center;
  h5_write_matrix(tmp, "/cases/band_center_hz", centres, "Hz", "",
                  "PIMS 1/3-octave band centres 10^(n/10) Hz, n = -20..24: the columns of every band_rms_ug");
  h5_write_matrix(tmp, "/cases/wall_time_s", wall, "s", "", "wall time of the case (load, run, summary)");
  Eigen::Index col = 0;
  for (const Column& c : t.columns) {
    h5_write_matrix(tmp, "/cases/" + c.path, t.values.middleCols(col, c.width), c.units, "", c.description);
    col += c.width;
  }
  std::vector<std::string> names, overrides;
  for (const auto& c : sp.cases) {
    names.push_back(c.name);
    overrides.push_back(join_overrides(c.overrides));
  }
  write_strings(tmp, "/cases/name", names, "case name");
  write_strings(tmp, "/cases/overrides", overrides, "the case's own overrides (after the sweep's common ones), '; '-separated");
  write_strings(tmp, "/cases/status", t.status, "ok | failed: MESSAGE | pending (not run yet)");
  long done = 0;
  for (size_t i = 0; i < t.status.size(); ++i) done += t.done(i) ? 1 : 0;
  const std::pair<const char*, std::string> attrs[] = {
      {"sweep_hash", sp.hash},
      {"sweep_file", sp.file},
      {"sweep_yaml", sp.text},
      {"base_scenario", sp.base_path},
      {"common_overrides", join_overrides(sp.common)},
      {"kind", sp.kind},
      {"requirement", sp.outputs.requirement},
      {"discard_s", std::to_string(sp.outputs.discard)},
      {"n_cases", std::to_string(sp.cases.size())},
      {"n_done", std::to_string(done)},
      {"program_version", kVersion},
      {"git_commit", kGitCommit}};
  for (const auto& a : attrs) h5_write_string_attribute(tmp, "/cases", a.first, a.second);
}
}  // namespace

Table read_table(const std::string& file, const SweepSpec& sp) {
  Table t = empty_table(sp);
  if (!fs::exists(file)) return t;
  const std::string h = h5_read_string_attribute(file, "/cases", "sweep_hash");
  if (h.empty()) throw InputError(file, 0, "/cases", "exists but is not a sweep table: use another -o or remove it");
  if (h != sp.hash)
    throw InputError(file, 0, "/cases", "holds another study (sweep_hash " + h + ", this sweep " + sp.hash +
                                            ": the sweep file or its base scenario changed): use another -o or "
                                            "remove the file to start again");
  const std::vector<std::string> status = read_string_dataset(file, "/cases/status");
  if (status.size() != sp.cases.size())
    throw InputError(file, 0, "/cases/status", "has " + std::to_string(status.size()) + " cases, the sweep " +
                                                   std::to_string(sp.cases.size()));
  const Eigen::MatrixXd wall = h5_read_matrix(file, "/cases/wall_time_s");
  Eigen::MatrixXd values(t.values.rows(), t.values.cols());
  Eigen::Index col = 0;
  for (const Column& c : t.columns) {
    values.middleCols(col, c.width) = h5_read_matrix(file, "/cases/" + c.path);
    col += c.width;
  }
  for (size_t i = 0; i < status.size(); ++i) {
    t.status[i] = status[i];
    if (!t.done(i)) {
      t.status[i] = "pending";
      continue;
    }
    t.wall_s[i] = wall(static_cast<Eigen::Index>(i), 0);
    t.values.row(static_cast<Eigen::Index>(i)) = values.row(static_cast<Eigen::Index>(i));
  }
  return t;
}

}  // namespace arisim::study
