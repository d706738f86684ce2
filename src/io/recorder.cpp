// HDF5 recorder (C API).  See include/arisim/io/recorder.hpp for the layout.
//
// Design notes:
//  * Every series is an extendible chunked dataset (chunk = chunk_rows x width,
//    IEEE f64 LE).  Rows are buffered per series (chunk_rows rows at most), and
//    a full buffer is appended with one hyperslab write followed by H5Fflush, so
//    memory is flat in the run length and the file on disk is consistent after
//    each chunk.  The HDF5 chunk cache is disabled for these datasets (full
//    chunks go straight to the file), so HDF5 holds no growing raw-data cache.
//  * Object time tracking is off for the root group, groups and datasets, and
//    the fill value is fixed, so two identical runs give identical bytes except
//    for the root "created" attribute.
//  * A full disk (ENOSPC, or EFBIG past RLIMIT_FSIZE) must never reach HDF5:
//    once one of its writes fails, HDF5 1.10 leaves a superblock whose end of
//    file lies past the real end ("truncated file", unreadable) and crashes
//    closing it at exit.  So before every write (a chunk, a flush) the
//    recorder reserves the space with posix_fallocate: HDF5's allocated end
//    (H5Fget_eoa) + the bytes about to be written + kReserveMargin for the
//    metadata that goes with them.  When that fails the recorder stops
//    writing (RunError naming the file and the OS error); finish() then cuts
//    every series to the rows all of them hold and, if 16 KiB still fit,
//    records the status.  The file stays readable, complete = 0, with every
//    sample up to the last chunk all series wrote.
//  * HDF5's automatic error printing is silenced; failures become RunError
//    (InputError for missing objects in the readers) naming the file, what
//    failed and the innermost HDF5 message.
#include "arisim/io/recorder.hpp"
#include "arisim/io/stored_json.hpp"

#include "arisim/error.hpp"

#include <hdf5.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>

#include <cstdio>
#include <cstring>
#include <ctime>
#include <limits>
#include <type_traits>
#include <utility>

namespace arisim {
namespace {

// ---------------------------------------------------------------- errors

void quiet_hdf5() {
  // Cheap; called at every entry point so that no code path prints HDF5's stack.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

// HDF5 closes the files still open when the program exits (H5_term_library
// from atexit).  After a failed write that close crashes (SIGSEGV in
// H5F__close_cb); every file of ours is closed, or given up on, explicitly, so
// the library is told not to do it.  This must run before the library starts,
// hence a static initialiser (and again at every entry point, a no-op then).
struct NoAtexitClose {
  NoAtexitClose() { H5dont_atexit(); }
} no_atexit_close;

herr_t collect_error(unsigned /*n*/, const H5E_error2_t* e, void* data) {
  auto* out = static_cast<std::vector<std::string>*>(data);
  std::string s = e->desc ? e->desc : "";
  if (s.empty()) {
    char buf[256] = {0};
    if (H5Eget_msg(e->min_num, nullptr, buf, sizeof buf) > 0) s = buf;
  }
  if (!s.empty()) out->push_back(s);
  return 0;
}

// HDF5's low-level messages look like
//   "file write failed: time = ..., filename = '...', errno = 28, error message = 'No space left on device', ..."
// Keep the summary and the OS error: "file write failed: No space left on device (errno 28)".
std::string simplify(const std::string& desc) {
  const std::string key = "error message = '";
  size_t k = desc.find(key);
  if (k == std::string::npos) {
    std::string s = desc;
    for (char& c : s)
      if (c == '\n') c = ' ';
    return s;
  }
  size_t colon = desc.find(':');
  std::string s = desc.substr(0, colon == std::string::npos || colon > k ? 0 : colon);
  size_t b = k + key.size(), e = desc.find('\'', b);
  std::string os = desc.substr(b, e == std::string::npos ? std::string::npos : e - b);
  s += (s.empty() ? "" : ": ") + os;
  size_t en = desc.find("errno = ");
  if (en != std::string::npos) {
    size_t d = en + 8, de = d;
    while (de < desc.size() && desc[de] >= '0' && desc[de] <= '9') ++de;
    if (de > d) s += " (errno " + desc.substr(d, de - d) + ")";
  }
  return s;
}

// The innermost HDF5 message (where the problem was detected, e.g. the errno
// text of a failed write), prefixed by the outermost one when different.
std::string hdf5_error_text() {
  std::vector<std::string> msgs;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect_error, &msgs);
  if (msgs.empty()) return "";
  std::string s = simplify(msgs.front());
  if (msgs.size() > 1 && msgs.back() != msgs.front()) s = simplify(msgs.back()) + ": " + s;
  return s;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  std::string detail = hdf5_error_text();
  std::string msg = file + ": HDF5: " + what;
  if (!detail.empty()) msg += " (" + detail + ")";
  throw RunError(msg);
}

hid_t check_id(hid_t id, const std::string& file, const std::string& what) {
  if (id < 0) fail(file, what);
  return id;
}
void check(herr_t r, const std::string& file, const std::string& what) {
  if (r < 0) fail(file, what);
}

// ---------------------------------------------------------------- handles

class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() { reset(); }
  Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      close_ = o.close_;
      o.id_ = -1;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  void reset() noexcept {
    if (id_ >= 0 && close_) close_(id_);
    id_ = -1;
  }
  hid_t get() const { return id_; }
  hid_t release() {
    hid_t id = id_;
    id_ = -1;
    return id;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

Handle make(hid_t id, herr_t (*close)(hid_t), const std::string& file, const std::string& what) {
  return Handle(check_id(id, file, what), close);
}

// ---------------------------------------------------------------- paths

std::vector<std::string> split_path(const std::string& p) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : p) {
    if (c == '/') {
      if (!cur.empty()) parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) parts.push_back(cur);
  return parts;
}

// "/a/b" form; "/" for the root.
std::string norm_path(const std::string& p) {
  std::string s;
  for (const auto& part : split_path(p)) s += "/" + part;
  return s.empty() ? std::string("/") : s;
}

std::string parent_path(const std::string& p) {
  auto parts = split_path(p);
  std::string s;
  for (size_t i = 0; i + 1 < parts.size(); ++i) s += "/" + parts[i];
  return s.empty() ? std::string("/") : s;
}

// 1 exists, 0 missing (any component), throws on HDF5 failure.
bool object_exists(hid_t file, const std::string& path, const std::string& fname) {
  std::string prefix;
  for (const auto& part : split_path(path)) {
    prefix += "/" + part;
    htri_t e = H5Lexists(file, prefix.c_str(), H5P_DEFAULT);
    if (e < 0) fail(fname, "cannot look up '" + prefix + "'");
    if (e == 0) return false;
    htri_t o = H5Oexists_by_name(file, prefix.c_str(), H5P_DEFAULT);
    if (o <= 0) return false;  // dangling soft link, or error resolving it
  }
  return true;
}

// HDF5 object type of an existing object.
H5O_type_t object_type(hid_t file, const std::string& path, const std::string& fname) {
  H5O_info_t info;
  check(H5Oget_info_by_name2(file, path.c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT), fname,
        "cannot get info on '" + path + "'");
  return info.type;
}

Handle group_create_plist(const std::string& fname) {
  Handle gcpl = make(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, fname, "cannot create group property list");
  check(H5Pset_obj_track_times(gcpl.get(), 0), fname, "cannot disable time tracking");
  return gcpl;
}

// Creates every missing group on `path` (time tracking off).
void ensure_group(hid_t file, const std::string& path, const std::string& fname) {
  std::string prefix;
  Handle gcpl;
  for (const auto& part : split_path(path)) {
    prefix += "/" + part;
    htri_t e = H5Lexists(file, prefix.c_str(), H5P_DEFAULT);
    if (e < 0) fail(fname, "cannot look up '" + prefix + "'");
    if (e > 0) {
      if (object_type(file, prefix, fname) != H5O_TYPE_GROUP)
        throw RunError(fname + ": HDF5: '" + prefix + "' exists and is not a group");
      continue;
    }
    if (gcpl.get() < 0) gcpl = group_create_plist(fname);
    make(H5Gcreate2(file, prefix.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose, fname,
         "cannot create group '" + prefix + "'");
  }
}

// ---------------------------------------------------------------- attributes

void delete_attribute_if_present(hid_t obj, const std::string& name, const std::string& fname,
                                 const std::string& where) {
  htri_t e = H5Aexists(obj, name.c_str());
  if (e < 0) fail(fname, "cannot look up attribute '" + name + "' on '" + where + "'");
  if (e > 0) check(H5Adelete(obj, name.c_str()), fname, "cannot replace attribute '" + name + "' on '" + where + "'");
}

// Scalar variable-length UTF-8 string (h5py reads it as str).
void write_string_attribute(hid_t obj, const std::string& name, const std::string& value, const std::string& fname,
                            const std::string& where) {
  const std::string what = "cannot write attribute '" + name + "' on '" + where + "'";
  delete_attribute_if_present(obj, name, fname, where);
  Handle type = make(H5Tcopy(H5T_C_S1), H5Tclose, fname, what);
  check(H5Tset_size(type.get(), H5T_VARIABLE), fname, what);
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), fname, what);
  Handle space = make(H5Screate(H5S_SCALAR), H5Sclose, fname, what);
  Handle attr = make(H5Acreate2(obj, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                     fname, what);
  const char* p = value.c_str();
  check(H5Awrite(attr.get(), type.get(), &p), fname, what);
}

void write_numeric_attribute(hid_t obj, const std::string& name, hid_t file_type, hid_t mem_type, const void* value,
                             const std::string& fname, const std::string& where) {
  const std::string what = "cannot write attribute '" + name + "' on '" + where + "'";
  delete_attribute_if_present(obj, name, fname, where);
  Handle space = make(H5Screate(H5S_SCALAR), H5Sclose, fname, what);
  Handle attr =
      make(H5Acreate2(obj, name.c_str(), file_type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, fname, what);
  check(H5Awrite(attr.get(), mem_type, value), fname, what);
}

void write_int_attribute(hid_t obj, const std::string& name, int value, const std::string& fname,
                         const std::string& where) {
  write_numeric_attribute(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT, &value, fname, where);
}

void write_double_attribute(hid_t obj, const std::string& name, double value, const std::string& fname,
                            const std::string& where) {
  write_numeric_attribute(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value, fname, where);
}

// A 1-D float64 attribute of n values (n = 1: still a 1-element array).
void write_double_array_attribute(hid_t obj, const std::string& name, const std::vector<double>& v,
                                  const std::string& fname, const std::string& where) {
  const std::string what = "cannot write attribute '" + name + "' on '" + where + "'";
  delete_attribute_if_present(obj, name, fname, where);
  const hsize_t n = v.size();
  Handle space = make(H5Screate_simple(1, &n, nullptr), H5Sclose, fname, what);
  Handle attr = make(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                     fname, what);
  check(H5Awrite(attr.get(), H5T_NATIVE_DOUBLE, v.data()), fname, what);
}

std::string iso_now_utc() {
  std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// ---------------------------------------------------------------- files

bool file_exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

// in_memory: HDF5's core driver without a backing store (nothing on disk).
Handle create_file(const std::string& path, unsigned flags, bool in_memory = false) {
  Handle fcpl = make(H5Pcreate(H5P_FILE_CREATE), H5Pclose, path, "cannot create file property list");
  // The root group is created from the file creation list: no time stamps on it.
  check(H5Pset_obj_track_times(fcpl.get(), 0), path, "cannot disable time tracking");
  Handle fapl;
  if (in_memory) {
    fapl = make(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, path, "cannot create file access property list");
    check(H5Pset_fapl_core(fapl.get(), 1 << 20, 0), path, "cannot select the in-memory driver");
  }
  return make(H5Fcreate(path.c_str(), flags, fcpl.get(), in_memory ? fapl.get() : H5P_DEFAULT), H5Fclose, path,
              "cannot create file");
}

// For the readers: a file that cannot be opened is bad input.
Handle open_for_reading(const std::string& file, const std::string& key) {
  quiet_hdf5();
  hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) {
    std::string detail = hdf5_error_text();
    throw InputError(file, 0, key, "cannot open HDF5 file" + (detail.empty() ? std::string() : " (" + detail + ")"));
  }
  return Handle(f, H5Fclose);
}

// Opens an attribute for reading; invalid Handle when the object or attribute is missing.
Handle open_attribute(hid_t f, const std::string& file, const std::string& object_path, const std::string& name) {
  std::string obj_path = norm_path(object_path);
  if (!object_exists(f, obj_path, file)) return Handle();
  Handle obj = make(H5Oopen(f, obj_path.c_str(), H5P_DEFAULT), H5Oclose, file, "cannot open '" + obj_path + "'");
  htri_t e = H5Aexists(obj.get(), name.c_str());
  if (e < 0) fail(file, "cannot look up attribute '" + name + "' on '" + obj_path + "'");
  if (e == 0) return Handle();
  return make(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), H5Aclose, file,
              "cannot open attribute '" + name + "' on '" + obj_path + "'");
}


// ---------------------------------------------------------------- valid rows

// Its bytes on the disk (best effort: a failure here changes nothing the
// program could act on).
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

// Size of the file on disk (0 when it cannot be read).
hsize_t disk_size(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 ? static_cast<hsize_t>(st.st_size) : 0;
}

// 64-bit FNV-1a, continued over `n` doubles (their bytes as written: IEEE f64
// little-endian, which is the native layout here)
constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;
std::uint64_t fnv1a(std::uint64_t h, const double* v, size_t n) {
  const auto* b = reinterpret_cast<const unsigned char*>(v);
  for (size_t i = 0; i < n * sizeof(double); ++i) {
    h ^= b[i];
    h *= 1099511628211ull;
  }
  return h;
}

// The checksum of the first `rows` rows of series `dset` (read in blocks).
std::uint64_t series_checksum(hid_t dset, long rows, int width, const std::string& fname) {
  const std::string what = "cannot read a dataset to check it";
  const int rank = width == 1 ? 1 : 2;
  std::uint64_t h = kFnvOffset;
  std::vector<double> buf;
  const long step = 4096;
  for (long r0 = 0; r0 < rows; r0 += step) {
    const hsize_t n = static_cast<hsize_t>(std::min(step, rows - r0));
    buf.resize(static_cast<size_t>(n) * static_cast<size_t>(width));
    Handle fspace = make(H5Dget_space(dset), H5Sclose, fname, what);
    hsize_t start[2] = {static_cast<hsize_t>(r0), 0}, count[2] = {n, static_cast<hsize_t>(width)};
    check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), fname, what);
    Handle mspace = make(H5Screate_simple(rank, count, nullptr), H5Sclose, fname, what);
    check(H5Dread(dset, H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, buf.data()), fname, what);
    h = fnv1a(h, buf.data(), buf.size());
  }
  return h;
}

// The rows of a series (an extendible chunked dataset, rows along dimension 0)
// that hold what was written: counted from the start up to the first row that
// lies in a chunk never written (no address in the chunk index), in a chunk
// that lies beyond the end of the file HDF5 recorded (`eoa`) or beyond the
// bytes on disk (`size`) (a kill between the chunk's write and the flush of
// the metadata that accounts for it: reopening the file for writing would
// allocate new metadata over it), or that holds a value that is not finite
// (the NaN fill value of rows never written; a run never records NaN).
long series_valid_rows(hid_t dset, const std::string& fname, haddr_t eoa, hsize_t size) {
  const std::string what = "cannot check the rows of a dataset";
  Handle space = make(H5Dget_space(dset), H5Sclose, fname, what);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 1};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) return 0;
  Handle dcpl = make(H5Dget_create_plist(dset), H5Pclose, fname, what);
  if (H5Pget_layout(dcpl.get()) != H5D_CHUNKED) return static_cast<long>(dims[0]);
  hsize_t chunk[2] = {1, 1};
  if (H5Pget_chunk(dcpl.get(), rank, chunk) < 0 || chunk[0] == 0) fail(fname, what);
  const hsize_t width = rank == 2 ? dims[1] : 1;
  const hsize_t limit = std::min<hsize_t>(eoa, size);
  std::vector<double> buf;
  for (hsize_t r0 = 0; r0 < dims[0]; r0 += chunk[0]) {
    hsize_t offset[2] = {r0, 0};
    unsigned mask = 0;
    haddr_t addr = HADDR_UNDEF;
    hsize_t nbytes = 0;
    if (H5Dget_chunk_info_by_coord(dset, offset, &mask, &addr, &nbytes) < 0 || addr == HADDR_UNDEF ||
        addr + nbytes > limit)
      return static_cast<long>(r0);
    const hsize_t n = std::min<hsize_t>(chunk[0], dims[0] - r0);
    buf.resize(static_cast<size_t>(n * width));
    Handle fspace = make(H5Dget_space(dset), H5Sclose, fname, what);
    hsize_t start[2] = {r0, 0}, count[2] = {n, width};
    check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), fname, what);
    Handle mspace = make(H5Screate_simple(rank, count, nullptr), H5Sclose, fname, what);
    if (H5Dread(dset, H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, buf.data()) < 0)
      return static_cast<long>(r0);
    for (hsize_t i = 0; i < n; ++i)
      for (hsize_t j = 0; j < width; ++j)
        if (!std::isfinite(buf[static_cast<size_t>(i * width + j)])) return static_cast<long>(r0 + i);
  }
  return static_cast<long>(dims[0]);
}

std::string format_double(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// ---------------------------------------------------------------- copies

// Copies every attribute of `src` onto `dst` (any type, variable-length strings included).
void copy_attributes(hid_t src, hid_t dst, const std::string& sname, const std::string& dname, const std::string& where) {
  H5O_info_t info;
  check(H5Oget_info2(src, &info, H5O_INFO_NUM_ATTRS), sname, "cannot read the attributes of '" + where + "'");
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    const std::string what = "cannot read an attribute of '" + where + "'";
    Handle a = make(H5Aopen_by_idx(src, ".", H5_INDEX_CRT_ORDER, H5_ITER_NATIVE, i, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                    sname, what);
    char name[1024] = {0};
    if (H5Aget_name(a.get(), sizeof name, name) < 0) fail(sname, what);
    Handle type = make(H5Aget_type(a.get()), H5Tclose, sname, what);
    Handle space = make(H5Aget_space(a.get()), H5Sclose, sname, what);
    const hssize_t n = std::max<hssize_t>(1, H5Sget_simple_extent_npoints(space.get()));
    std::vector<unsigned char> buf(H5Tget_size(type.get()) * static_cast<size_t>(n) + 1);
    check(H5Aread(a.get(), type.get(), buf.data()), sname, what);
    delete_attribute_if_present(dst, name, dname, where);
    Handle b = make(H5Acreate2(dst, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose, dname,
                    "cannot write attribute '" + std::string(name) + "' on '" + where + "'");
    const herr_t w = H5Awrite(b.get(), type.get(), buf.data());
    H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, buf.data());
    check(w, dname, "cannot write attribute '" + std::string(name) + "' on '" + where + "'");
  }
}

// A scalar string attribute of an open object, "" when missing or not a string.
std::string h5_attribute_or_empty(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return "";
  Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
  if (a.get() < 0) return "";
  Handle type(H5Aget_type(a.get()), H5Tclose);
  if (type.get() < 0 || H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) <= 0) return "";
  char* str = nullptr;
  if (H5Aread(a.get(), type.get(), &str) < 0) return "";
  std::string out = str ? str : "";
  if (str) H5free_memory(str);
  return out;
}

herr_t collect_object(hid_t, const char* name, const H5O_info_t* info, void* data) {
  auto* out = static_cast<std::vector<std::pair<std::string, H5O_type_t>>*>(data);
  if (std::strcmp(name, ".") != 0) out->push_back({std::string("/") + name, info->type});
  return 0;
}

bool is_series(hid_t dset) {
  Handle space(H5Dget_space(dset), H5Sclose);
  hsize_t dims[2] = {0, 0}, maxdims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, maxdims) < 0) return false;
  return maxdims[0] == H5S_UNLIMITED;
}


// A fresh copy of the run file `src` in the new, empty file `dst`: every group,
// dataset and attribute (the root's included), each series (a dataset
// extendible along its rows) cut to its first `rows` rows (all of them when
// it has fewer).  Only `src` is read.  Nothing of src's storage is carried
// over (chunk index, free space, end of file): the copy is laid out by this
// process alone, as a new run's file is.
void copy_run_file(hid_t src, const std::string& sname, hid_t dst, const std::string& dname, long rows) {
  std::vector<std::pair<std::string, H5O_type_t>> objects;
  check(H5Ovisit2(src, H5_INDEX_NAME, H5_ITER_INC, collect_object, &objects, H5O_INFO_BASIC), sname,
        "cannot list the objects");
  for (const auto& [p, type] : objects) {  // by name: a group before what it holds
    if (type == H5O_TYPE_GROUP) {
      Handle gcpl = group_create_plist(dname);
      Handle sg = make(H5Gopen2(src, p.c_str(), H5P_DEFAULT), H5Gclose, sname, "cannot open '" + p + "'");
      Handle dg = make(H5Gcreate2(dst, p.c_str(), H5P_DEFAULT, gcpl.get(), H5P_DEFAULT), H5Gclose, dname,
                       "cannot create group '" + p + "'");
      copy_attributes(sg.get(), dg.get(), sname, dname, p);
      continue;
    }
    if (type != H5O_TYPE_DATASET) continue;
    Handle sd = make(H5Dopen2(src, p.c_str(), H5P_DEFAULT), H5Dclose, sname, "cannot open '" + p + "'");
    if (!is_series(sd.get())) {
      check(H5Ocopy(src, p.c_str(), dst, p.c_str(), H5P_DEFAULT, H5P_DEFAULT), dname, "cannot copy '" + p + "'");
      continue;
    }
    const std::string what = "cannot copy the rows of '" + p + "'";
    Handle space = make(H5Dget_space(sd.get()), H5Sclose, sname, what);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 1}, maxdims[2] = {0, 0};
    H5Sget_simple_extent_dims(space.get(), dims, maxdims);
    dims[0] = std::min<hsize_t>(dims[0], static_cast<hsize_t>(std::max(0L, rows)));
    Handle nspace = make(H5Screate_simple(rank, dims, maxdims), H5Sclose, dname, what);
    Handle dcpl = make(H5Dget_create_plist(sd.get()), H5Pclose, sname, what);
    Handle ftype = make(H5Dget_type(sd.get()), H5Tclose, sname, what);
    Handle dd = make(H5Dcreate2(dst, p.c_str(), ftype.get(), nspace.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                     H5Dclose, dname, what);
    const hsize_t width = rank == 2 ? dims[1] : 1;
    std::vector<double> buf;
    for (hsize_t r0 = 0; r0 < dims[0]; r0 += 4096) {
      hsize_t start[2] = {r0, 0}, count[2] = {std::min<hsize_t>(4096, dims[0] - r0), width};
      buf.resize(static_cast<size_t>(count[0] * width));
      Handle ms = make(H5Screate_simple(rank, count, nullptr), H5Sclose, dname, what);
      Handle fs = make(H5Dget_space(sd.get()), H5Sclose, sname, what);
      check(H5Sselect_hyperslab(fs.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), sname, what);
      check(H5Dread(sd.get(), H5T_NATIVE_DOUBLE, ms.get(), fs.get(), H5P_DEFAULT, buf.data()), sname, what);
      Handle ts = make(H5Dget_space(dd.get()), H5Sclose, dname, what);
      check(H5Sselect_hyperslab(ts.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), dname, what);
      check(H5Dwrite(dd.get(), H5T_NATIVE_DOUBLE, ms.get(), ts.get(), H5P_DEFAULT, buf.data()), dname, what);
    }
    copy_attributes(sd.get(), dd.get(), sname, dname, p);
  }
  Handle sroot = make(H5Gopen2(src, "/", H5P_DEFAULT), H5Gclose, sname, "cannot open root group");
  Handle droot = make(H5Gopen2(dst, "/", H5P_DEFAULT), H5Gclose, dname, "cannot open root group");
  copy_attributes(sroot.get(), droot.get(), sname, dname, "/");
}

}  // namespace

// ====================================================================== Recorder

// Metadata that may come with a write (chunk index nodes, object header and
// heap updates) on top of its raw data; far more than one chunk write needs.
constexpr hsize_t kReserveMargin = 64 * 1024;

struct Recorder::Impl {
  struct Series {
    std::string path;
    int width = 1;
    hid_t dset = -1;
    std::vector<double> buf;  // chunk_rows x width, row-major
    int nbuf = 0;             // rows in buf
    long written = 0;         // rows in the file
    std::uint64_t checksum = kFnvOffset;  // of the `written` rows (SeriesChecksum)
  };

  std::string path;        // the file being written: the working file (or the target, in memory)
  std::string target;      // the output; the working file is renamed onto it by finish(true)
  int chunk_rows = 1024;
  hid_t file = -1;
  // Resume: the file is open read-only until the first write (commit_resume),
  // so that a resume refused while its series are declared changes nothing.
  bool resume_pending = false;
  std::vector<std::pair<std::string, std::pair<std::string, std::string>>> pending_string_attrs;
  std::vector<std::pair<std::string, std::pair<std::string, double>>> pending_double_attrs;
  std::vector<std::pair<std::string, std::pair<std::string, std::vector<double>>>> pending_array_attrs;
  std::vector<Series> series;
  bool finished = false;
  long resume_rows = -1;  // >= 0: reopened to continue from a checkpoint (Recorder(path, Resume))
  std::vector<SeriesChecksum> resume_checksums;  // from the checkpoint (empty: not checked)
  int fd = -1;             // the same file, for posix_fallocate (see the design notes)
  hsize_t reserved_end = 0;  // [0, reserved_end) allocated by reserve() (while the file is not cut below it)
  std::string full;        // set when space could not be reserved: no more writes
  FileImage* memory = nullptr;  // set: the file is held in memory, its image goes here at close

  // Makes sure the file can grow by `bytes` + `margin` beyond what HDF5 has
  // allocated; throws RunError (and stops all writing) when it cannot.
  // `last_try`: once full, finish() still asks for the little room its status needs.
  void reserve(hsize_t bytes, const std::string& what, hsize_t margin = kReserveMargin, bool last_try = false) {
    if (!full.empty() && !last_try) throw RunError(full);
    if (memory) return;  // in memory: no disk to fill
    if (fd < 0) fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) return;  // cannot check; HDF5 reports any write failure itself
    haddr_t eoa = 0;
    if (H5Fget_eoa(file, &eoa) < 0) return;
    struct stat st;
    const hsize_t want = static_cast<hsize_t>(eoa) + bytes + margin;
    // Only what is not reserved yet: [0, reserved_end) was allocated by an
    // earlier call unless the file was cut shorter since (HDF5 truncates it to
    // its allocated end at a flush); a file HDF5 extended by ftruncate can have
    // holes beyond reserved_end, which are filled too.
    hsize_t covered = 0;
    if (::fstat(fd, &st) == 0) covered = std::min<hsize_t>(static_cast<hsize_t>(st.st_size), reserved_end);
    if (covered >= want) return;
    const int err = ::posix_fallocate(fd, static_cast<off_t>(covered), static_cast<off_t>(want - covered));
    if (err == 0) {
      reserved_end = want;
      return;
    }
    if (!full.empty()) throw RunError(full);
    full = path + ": " + what + ": no space (" + std::strerror(err) + ", errno " + std::to_string(err) +
           "); the file keeps the samples written before, in every series";
    throw RunError(full);
  }


  ~Impl() { close_all(); }

  void require_open(const char* op) const {
    if (file < 0)
      throw RunError(path + ": HDF5: " + op + " after the recorder was " + (finished ? "finished" : "closed"));
  }

  Series& get(int id, const char* op) {
    if (id < 0 || id >= static_cast<int>(series.size()))
      throw RunError(path + ": HDF5: " + op + ": no series with id " + std::to_string(id));
    return series[static_cast<size_t>(id)];
  }

  // Appends the buffered rows of `s` to its dataset (no flush).
  void write_buffer(Series& s) {
    if (s.nbuf == 0) return;
    reserve(static_cast<hsize_t>(s.nbuf) * static_cast<hsize_t>(s.width) * sizeof(double),
            "cannot append " + std::to_string(s.nbuf) + " rows to '" + s.path + "'");
    const std::string what = "cannot append " + std::to_string(s.nbuf) + " rows to '" + s.path + "'";
    const int rank = s.width == 1 ? 1 : 2;
    hsize_t new_dims[2] = {static_cast<hsize_t>(s.written + s.nbuf), static_cast<hsize_t>(s.width)};
    check(H5Dset_extent(s.dset, new_dims), path, what);
    Handle fspace = make(H5Dget_space(s.dset), H5Sclose, path, what);
    hsize_t start[2] = {static_cast<hsize_t>(s.written), 0};
    hsize_t count[2] = {static_cast<hsize_t>(s.nbuf), static_cast<hsize_t>(s.width)};
    check(H5Sselect_hyperslab(fspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr), path, what);
    Handle mspace = make(H5Screate_simple(rank, count, nullptr), H5Sclose, path, what);
    check(H5Dwrite(s.dset, H5T_NATIVE_DOUBLE, mspace.get(), fspace.get(), H5P_DEFAULT, s.buf.data()), path, what);
    s.checksum = fnv1a(s.checksum, s.buf.data(), static_cast<size_t>(s.nbuf) * static_cast<size_t>(s.width));
    s.written += s.nbuf;
    s.nbuf = 0;
  }

  void flush_file() {
    reserve(0, "cannot flush file");
    check(H5Fflush(file, H5F_SCOPE_LOCAL), path, "cannot flush file");
  }

  void flush_all() {
    if (file < 0) return;
    for (auto& s : series) write_buffer(s);
    flush_file();
  }

  // Resume: checks the existing series `p` (read-only): its width, and that
  // its first resume_rows rows are valid (series_valid_rows).  It is cut to
  // resume_rows by commit_resume, at the first write.
  int reopen_series(const std::string& p, int width) {
    const std::string what = "cannot resume series '" + p + "'";
    if (!object_exists(file, p, path) || object_type(file, p, path) != H5O_TYPE_DATASET)
      throw RunError(path + ": cannot resume: no dataset '" + p + "' (not a file of this run)");
    Handle dset = make(H5Dopen2(file, p.c_str(), H5P_DEFAULT), H5Dclose, path, what);
    Handle space = make(H5Dget_space(dset.get()), H5Sclose, path, what);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 1};
    if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
      throw RunError(path + ": cannot resume: dataset '" + p + "' is not a series");
    const int have = rank == 1 ? 1 : static_cast<int>(dims[1]);
    if (have != width || (width == 1) != (rank == 1))
      throw RunError(path + ": cannot resume: dataset '" + p + "' has " + std::to_string(have) + " columns, the run writes " +
                     std::to_string(width));
    if (static_cast<long>(dims[0]) < resume_rows)
      throw RunError(path + ": cannot resume: dataset '" + p + "' has " + std::to_string(dims[0]) +
                     " rows, fewer than the checkpoint's " + std::to_string(resume_rows));
    haddr_t eoa = 0;
    check(H5Fget_eoa(file, &eoa), path, what);
    const long valid = series_valid_rows(dset.get(), path, eoa, disk_size(path));
    if (valid < resume_rows)
      throw RunError(path + ": cannot resume: dataset '" + p + "' holds " + std::to_string(valid) +
                     " valid rows, fewer than the checkpoint's " + std::to_string(resume_rows) +
                     " (damaged by the interruption; `arisim repair` keeps the valid rows, then run it again)");
    // the rows are the ones the run wrote (a finite row can still be wrong)
    const std::uint64_t checksum = series_checksum(dset.get(), resume_rows, width, path);
    if (!resume_checksums.empty()) {
      const auto d = std::find_if(resume_checksums.begin(), resume_checksums.end(),
                                  [&](const SeriesChecksum& x) { return x.path == p; });
      if (d == resume_checksums.end() || d->rows != resume_rows)
        throw RunError(path + ": cannot resume: the checkpoint records no checksum of the " + std::to_string(resume_rows) +
                       " rows of dataset '" + p + "' (not the checkpoint of this file)");
      if (d->checksum != checksum)
        throw RunError(path + ": cannot resume: the first " + std::to_string(resume_rows) + " rows of dataset '" + p +
                       "' are not the ones the run wrote (their checksum differs from the checkpoint's: damaged by "
                       "the interruption; `arisim repair` keeps the valid rows, then run it again)");
    }
    Series s;
    s.path = p;
    s.width = width;
    s.written = resume_rows;
    s.checksum = checksum;
    s.buf.assign(static_cast<size_t>(chunk_rows) * static_cast<size_t>(width), 0.0);
    series.push_back(std::move(s));
    return static_cast<int>(series.size()) - 1;
  }

  // Resume: the first write.  The checkpointed rows of every series (verified
  // by reopen_series) and everything else the working file holds are copied
  // into a fresh file, FILE.partial.tmp, flagged incomplete again, with the
  // attributes set since the recorder was made; that file replaces the working
  // file (rename) and the run continues in it.  The killed file is only ever
  // read: cutting it back in place (H5Dset_extent) frees the chunks past the
  // checkpoint, and after a kill in the middle of a flush one of them can lie
  // past the end of file HDF5 recorded (its index entry on disk, the new end
  // not); HDF5 hands that freed space to a later chunk while the end of file
  // grows over it, so metadata overwrote the chunk: stale rows (denormals and
  // zeros) in a file the resume marked complete.  A fresh copy inherits no
  // chunk index, free space or end of file from the killed run.  A failure
  // here (a full disk) removes the copy and leaves the working file as it was.
  void commit_resume() {
    if (!resume_pending) return;
    resume_pending = false;
    const hid_t src = file;
    const std::string work = path, fresh = work + ".tmp";
    haddr_t src_eoa = 0;
    check(H5Fget_eoa(src, &src_eoa), work, "cannot read the end of file");
    file = -1;
    try {
      ::unlink(fresh.c_str());
      path = fresh;
      file = create_file(fresh, H5F_ACC_TRUNC).release();
      reserve(static_cast<hsize_t>(src_eoa), "cannot copy the checkpointed rows into a fresh working file");
      copy_run_file(src, work, file, fresh, resume_rows);
      Handle root = make(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose, path, "cannot open root group");
      write_int_attribute(root.get(), "complete", 0, path, "/");
      write_string_attribute(root.get(), "status", "running", path, "/");
      root.reset();
      for (auto& s : series) {
        const std::string what = "cannot resume series '" + s.path + "'";
        Handle dapl = make(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose, path, what);
        check(H5Pset_chunk_cache(dapl.get(), H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0, H5D_CHUNK_CACHE_W0_DEFAULT), path, what);
        s.dset = make(H5Dopen2(file, s.path.c_str(), dapl.get()), H5Dclose, path, what).release();
      }
      for (const auto& [obj, kv] : pending_string_attrs) set_attr(obj, kv.first, kv.second);
      for (const auto& [obj, kv] : pending_double_attrs) set_attr(obj, kv.first, kv.second);
      for (const auto& [obj, kv] : pending_array_attrs) set_attr(obj, kv.first, kv.second);
      pending_string_attrs.clear();
      pending_double_attrs.clear();
      pending_array_attrs.clear();
      flush_file();
      H5Fclose(src);
      sync_file(fresh);  // on disk before it replaces the working file
      if (::rename(fresh.c_str(), work.c_str()) != 0) {
        const int err = errno;
        throw RunError(work + ": cannot replace it with its fresh copy " + fresh + " (" + std::strerror(err) + ")");
      }
      path = work;
    } catch (...) {
      if (H5Iis_valid(src) > 0) H5Fclose(src);
      close_all();
      ::unlink(fresh.c_str());
      path = work;
      throw;
    }
  }

  template <class T>
  void set_attr(const std::string& object_path, const std::string& name, const T& value) {
    const std::string p = norm_path(object_path);
    if (!object_exists(file, p, path)) ensure_group(file, p, path);
    Handle obj = make(H5Oopen(file, p.c_str(), H5P_DEFAULT), H5Oclose, path, "cannot open '" + p + "'");
    if constexpr (std::is_same_v<T, double>) write_double_attribute(obj.get(), name, value, path, p);
    else if constexpr (std::is_same_v<T, std::vector<double>>) write_double_array_attribute(obj.get(), name, value, path, p);
    else write_string_attribute(obj.get(), name, value, path, p);
    obj.reset();
    flush_file();
  }

  // Cuts every series to the rows all of them hold (a shrink rewrites
  // metadata in place; used once the disk is full), drops the buffers.
  void cut_to_common_rows() {
    long common = -1;
    for (const auto& s : series) common = common < 0 ? s.written : std::min(common, s.written);
    for (auto& s : series) {
      s.nbuf = 0;
      if (s.written == common) continue;
      hsize_t dims[2] = {static_cast<hsize_t>(common), static_cast<hsize_t>(s.width)};
      check(H5Dset_extent(s.dset, dims), path, "cannot cut '" + s.path + "' to the rows every series holds");
      s.written = common;
    }
  }

  // Closes every id; returns false when the final close failed.
  bool close_all() noexcept {
    if (fd >= 0) ::close(fd);
    fd = -1;
    for (auto& s : series) {
      if (s.dset >= 0) H5Dclose(s.dset);
      s.dset = -1;
    }
    bool ok = true;
    if (file >= 0 && memory) {
      // the image of the whole file, taken before the close discards it
      if (H5Fflush(file, H5F_SCOPE_LOCAL) < 0) ok = false;
      const ssize_t n = H5Fget_file_image(file, nullptr, 0);
      if (n > 0) {
        memory->bytes.resize(static_cast<size_t>(n));
        if (H5Fget_file_image(file, memory->bytes.data(), static_cast<size_t>(n)) != n) ok = false;
      } else {
        ok = false;
      }
    }
    if (file >= 0) ok = H5Fclose(file) >= 0 && ok;
    file = -1;
    return ok;
  }
};

namespace {
// A fixed-size (rows x columns, IEEE f64) dataset `p` of the open file `f`,
// replacing one of that name, with its units, frame and description.
void write_dataset(hid_t f, const std::string& p, const Eigen::MatrixXd& mat, const std::string& units,
                   const std::string& frame, const std::string& description, const std::string& file) {
  const std::string what = "cannot write dataset '" + p + "'";
  ensure_group(f, parent_path(p), file);
  htri_t e = H5Lexists(f, p.c_str(), H5P_DEFAULT);
  if (e < 0) fail(file, "cannot look up '" + p + "'");
  if (e > 0) check(H5Ldelete(f, p.c_str(), H5P_DEFAULT), file, "cannot replace dataset '" + p + "'");

  hsize_t dims[2] = {static_cast<hsize_t>(mat.rows()), static_cast<hsize_t>(mat.cols())};
  Handle space = make(H5Screate_simple(2, dims, nullptr), H5Sclose, file, what);
  Handle dcpl = make(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, file, what);
  check(H5Pset_obj_track_times(dcpl.get(), 0), file, what);
  Handle dset = make(H5Dcreate2(f, p.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
                     H5Dclose, file, what);
  if (mat.size() > 0) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm = mat;
    check(H5Dwrite(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rm.data()), file, what);
  }
  write_string_attribute(dset.get(), "units", units, file, p);
  write_string_attribute(dset.get(), "frame", frame, file, p);
  write_string_attribute(dset.get(), "description", description, file, p);
}

}  // namespace

std::string working_path(const std::string& output_file) { return output_file + ".partial"; }

Recorder::Recorder(const std::string& path, const RecorderInfo& info, int chunk_rows, FileImage* memory)
    : impl_(new Impl) {
  quiet_hdf5();
  impl_->target = path;
  impl_->path = memory ? path : working_path(path);
  if (chunk_rows < 1) throw RunError(path + ": HDF5: chunk_rows must be positive (got " + std::to_string(chunk_rows) + ")");
  impl_->chunk_rows = chunk_rows;
  impl_->memory = memory;
  // Created as FILE.partial.tmp and renamed onto FILE.partial once its root
  // attributes are flushed: a kill during creation leaves no working file
  // that is not an HDF5 file (a later run truncates the .tmp).
  const std::string work = impl_->path;
  if (!memory) impl_->path = work + ".tmp";
  try {
    impl_->file = create_file(impl_->path, H5F_ACC_TRUNC, memory != nullptr).release();
    const std::string& w = impl_->path;
    Handle root = make(H5Gopen2(impl_->file, "/", H5P_DEFAULT), H5Gclose, w, "cannot open root group");
    hid_t r = root.get();
    write_string_attribute(r, "program_version", info.program_version, w, "/");
    write_string_attribute(r, "git_commit", info.git_commit, w, "/");
    write_string_attribute(r, "scenario_yaml", info.scenario_yaml, w, "/");
    // large numeric arrays (a CSV input) as datasets under /inputs (io/stored_json.hpp)
    const StoredJson sj = split_stored_json(info.scenario_json);
    for (const auto& a : sj.arrays) {
      impl_->reserve(static_cast<hsize_t>(a.values.size()) * sizeof(double), "cannot write dataset '" + a.dataset + "'");
      write_dataset(impl_->file, a.dataset, a.values, "SI", "", stored_array_description(a), w);
    }
    write_string_attribute(r, "scenario_json", sj.text, w, "/");
    write_string_attribute(r, "model", info.model, w, "/");
    write_string_attribute(r, "created", iso_now_utc(), w, "/");
    write_int_attribute(r, "complete", 0, w, "/");
    write_string_attribute(r, "status", "running", w, "/");
    root.reset();
    impl_->flush_file();
    if (!memory) {
      if (::rename(impl_->path.c_str(), work.c_str()) != 0) {
        const int err = errno;
        throw RunError(work + ": cannot rename " + impl_->path + " onto it: " + std::strerror(err));
      }
      impl_->path = work;
    }
  } catch (...) {
    // a working file that could not even be set up holds nothing: remove it
    impl_->close_all();
    if (!memory) ::unlink(impl_->path.c_str());
    throw;
  }
}

Recorder::Recorder(const std::string& path, Resume at, int chunk_rows) : impl_(new Impl) {
  quiet_hdf5();
  impl_->target = path;
  impl_->path = working_path(path);
  const std::string& w = impl_->path;
  if (chunk_rows < 1) throw RunError(path + ": HDF5: chunk_rows must be positive (got " + std::to_string(chunk_rows) + ")");
  if (at.rows < 0) throw RunError(path + ": HDF5: cannot resume at a negative row count");
  impl_->chunk_rows = chunk_rows;
  impl_->resume_rows = at.rows;
  impl_->resume_checksums = at.checksums;
  if (!file_exists(w)) throw RunError(w + ": cannot resume: the working file of " + path + " does not exist");
  impl_->file = make(H5Fopen(w.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, w, "cannot open file to resume").release();
  impl_->resume_pending = true;
  // every root attribute must read (a kill can leave the attribute heap torn)
  Handle root = make(H5Gopen2(impl_->file, "/", H5P_DEFAULT), H5Gclose, w, "cannot open root group");
  H5O_info_t oinfo;
  check(H5Oget_info2(root.get(), &oinfo, H5O_INFO_NUM_ATTRS), w, "cannot read the root attributes");
  for (hsize_t i = 0; i < oinfo.num_attrs; ++i) {
    Handle attr = make(H5Aopen_by_idx(root.get(), ".", H5_INDEX_CRT_ORDER, H5_ITER_NATIVE, i, H5P_DEFAULT, H5P_DEFAULT),
                       H5Aclose, w, "cannot resume: a root attribute is unreadable");
    Handle type = make(H5Aget_type(attr.get()), H5Tclose, w, "cannot resume: a root attribute is unreadable");
    Handle space = make(H5Aget_space(attr.get()), H5Sclose, w, "cannot resume: a root attribute is unreadable");
    const size_t n = H5Tget_size(type.get()) * static_cast<size_t>(std::max<hssize_t>(1, H5Sget_simple_extent_npoints(space.get())));
    if (H5Tis_variable_str(type.get()) > 0) {
      char* str = nullptr;
      check(H5Aread(attr.get(), type.get(), &str), w, "cannot resume: a root attribute is unreadable");
      if (str) H5free_memory(str);
    } else {
      std::vector<unsigned char> bytes(std::max<size_t>(n, 1));
      check(H5Aread(attr.get(), type.get(), bytes.data()), w, "cannot resume: a root attribute is unreadable");
    }
  }
}

Recorder::~Recorder() {
  if (!impl_) return;
  try {
    quiet_hdf5();
    if (!impl_->resume_pending) impl_->flush_all();
  } catch (...) {
    // A destructor never throws; the file keeps complete = 0.
  }
  impl_->close_all();
}

int Recorder::add_series(const std::string& path, int width, const std::string& units, const std::string& frame,
                         const std::string& description) {
  quiet_hdf5();
  Impl& m = *impl_;
  m.require_open("add_series");
  const std::string p = norm_path(path);
  if (p == "/") throw RunError(m.path + ": HDF5: add_series: empty dataset path");
  if (width < 1)
    throw RunError(m.path + ": HDF5: add_series '" + p + "': width must be positive (got " + std::to_string(width) + ")");
  for (const auto& s : m.series)
    if (s.path == p) throw RunError(m.path + ": HDF5: add_series: series '" + p + "' already declared");

  if (m.resume_rows >= 0) return m.reopen_series(p, width);
  const std::string what = "cannot create dataset '" + p + "'";
  ensure_group(m.file, parent_path(p), m.path);

  const int rank = width == 1 ? 1 : 2;
  hsize_t dims[2] = {0, static_cast<hsize_t>(width)};
  hsize_t maxdims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(width)};
  hsize_t chunk[2] = {static_cast<hsize_t>(m.chunk_rows), static_cast<hsize_t>(width)};
  Handle space = make(H5Screate_simple(rank, dims, maxdims), H5Sclose, m.path, what);
  Handle dcpl = make(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, m.path, what);
  check(H5Pset_chunk(dcpl.get(), rank, chunk), m.path, what + " (chunk layout)");
  check(H5Pset_obj_track_times(dcpl.get(), 0), m.path, what);
  // Rows not (yet) written read as NaN, never as plausible zeros: if a kill
  // lands in the middle of an H5Fflush, the extent may reach the disk before
  // the chunk's index entry, and the reader sees NaN in the torn tail.
  const double fill = std::numeric_limits<double>::quiet_NaN();
  check(H5Pset_fill_value(dcpl.get(), H5T_NATIVE_DOUBLE, &fill), m.path, what);
  Handle dapl = make(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose, m.path, what);
  // No raw-data chunk cache: rows are buffered here and written a chunk at a time.
  check(H5Pset_chunk_cache(dapl.get(), H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0, H5D_CHUNK_CACHE_W0_DEFAULT), m.path, what);
  Handle dset = make(H5Dcreate2(m.file, p.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, dcpl.get(), dapl.get()),
                     H5Dclose, m.path, what);
  write_string_attribute(dset.get(), "units", units, m.path, p);
  write_string_attribute(dset.get(), "frame", frame, m.path, p);
  write_string_attribute(dset.get(), "description", description, m.path, p);

  Impl::Series s;
  s.path = p;
  s.width = width;
  s.buf.assign(static_cast<size_t>(m.chunk_rows) * static_cast<size_t>(width), 0.0);
  m.series.push_back(std::move(s));
  m.series.back().dset = dset.release();
  m.flush_file();
  return static_cast<int>(m.series.size()) - 1;
}

void Recorder::append(int id, const double* row) {
  Impl& m = *impl_;
  m.require_open("append");
  Impl::Series& s = m.get(id, "append");
  if (m.resume_pending) {
    quiet_hdf5();
    m.commit_resume();
  }
  if (s.nbuf == m.chunk_rows) {  // an earlier chunk write failed: retry before buffering more
    quiet_hdf5();
    m.write_buffer(s);
    m.flush_file();
  }
  std::memcpy(s.buf.data() + static_cast<size_t>(s.nbuf) * static_cast<size_t>(s.width), row,
              sizeof(double) * static_cast<size_t>(s.width));
  ++s.nbuf;
  if (s.nbuf == m.chunk_rows) {
    quiet_hdf5();
    m.write_buffer(s);
    m.flush_file();
  }
}

void Recorder::flush() {
  quiet_hdf5();
  impl_->commit_resume();
  impl_->flush_all();
}

void Recorder::set_attribute(const std::string& object_path, const std::string& name, const std::string& value) {
  quiet_hdf5();
  Impl& m = *impl_;
  m.require_open("set_attribute");
  if (m.resume_pending) m.pending_string_attrs.push_back({object_path, {name, value}});
  else m.set_attr(object_path, name, value);
}

void Recorder::set_attribute(const std::string& object_path, const std::string& name, double value) {
  quiet_hdf5();
  Impl& m = *impl_;
  m.require_open("set_attribute");
  if (m.resume_pending) m.pending_double_attrs.push_back({object_path, {name, value}});
  else m.set_attr(object_path, name, value);
}

void Recorder::set_attribute(const std::string& object_path, const std::string& name, const std::vector<double>& value) {
  quiet_hdf5();
  Impl& m = *impl_;
  m.require_open("set_attribute");
  if (m.resume_pending) m.pending_array_attrs.push_back({object_path, {name, value}});
  else m.set_attr(object_path, name, value);
}

void Recorder::finish(bool complete, const std::string& status) {
  quiet_hdf5();
  Impl& m = *impl_;
  if (m.finished || m.file < 0) return;
  if (m.resume_pending && !complete) {
    // a resume that wrote nothing leaves the file as it found it
    m.finished = true;
    m.close_all();
    return;
  }
  m.commit_resume();
  // Even when the data cannot be flushed (disk full) try to record the status;
  // the first error is the one reported.
  std::string first_error;
  try {
    m.flush_all();
  } catch (const RunError& e) {
    first_error = e.what();
    complete = false;
  }
  try {
    // on a full disk, only when the status still fits (else it stays "running", complete = 0)
    const bool disk_full = !m.full.empty();
    if (disk_full) {
      m.reserve(status.size(), "cannot write the status", 16 * 1024, true);
      m.cut_to_common_rows();  // the series written before the failure may hold one chunk more
    }
    Handle root = make(H5Gopen2(m.file, "/", H5P_DEFAULT), H5Gclose, m.path, "cannot open root group");
    write_string_attribute(root.get(), "status", status, m.path, "/");
    write_int_attribute(root.get(), "complete", complete ? 1 : 0, m.path, "/");
    root.reset();
    if (disk_full) check(H5Fflush(m.file, H5F_SCOPE_LOCAL), m.path, "cannot flush file");
    else m.flush_file();
  } catch (const RunError& e) {
    if (first_error.empty()) first_error = e.what();
  }
  if (!first_error.empty()) throw RunError(first_error);  // the destructor closes the file
  m.finished = true;
  if (!m.close_all()) fail(m.path, "cannot close file");
  if (complete && !m.memory && m.path != m.target) sync_file(m.path);  // on disk before it replaces the target
  if (complete && !m.memory && m.path != m.target && std::rename(m.path.c_str(), m.target.c_str()) != 0) {
    const int err = errno;
    throw RunError(m.target + ": cannot replace it with the complete run " + m.path + " (" + std::strerror(err) + ")");
  }
}

long Recorder::rows(int id) const {
  const Impl::Series& s = impl_->get(id, "rows");
  return s.written + s.nbuf;
}

const std::string& Recorder::path() const { return impl_->target; }

std::vector<SeriesChecksum> Recorder::checksums() const {
  std::vector<SeriesChecksum> out;
  for (const auto& x : impl_->series) out.push_back({x.path, x.written, x.checksum});
  return out;
}

// ====================================================================== free functions

void h5_write_matrix(const std::string& file, const std::string& path, const Eigen::MatrixXd& mat,
                     const std::string& units, const std::string& frame, const std::string& description) {
  quiet_hdf5();
  const std::string p = norm_path(path);
  if (p == "/") throw RunError(file + ": HDF5: h5_write_matrix: empty dataset path");
  Handle f;
  if (file_exists(file))
    f = make(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, file, "cannot open file for writing");
  else
    f = create_file(file, H5F_ACC_EXCL);

  write_dataset(f.get(), p, mat, units, frame, description, file);
  check(H5Fflush(f.get(), H5F_SCOPE_LOCAL), file, "cannot flush file");
  hid_t fid = f.release();
  check(H5Fclose(fid), file, "cannot close file");
}

Eigen::MatrixXd h5_read_matrix(const std::string& file, const std::string& path) {
  const std::string p = norm_path(path);
  Handle f = open_for_reading(file, path);
  if (p == "/" || !object_exists(f.get(), p, file)) throw InputError(file, 0, path, "no such dataset");
  if (object_type(f.get(), p, file) != H5O_TYPE_DATASET) throw InputError(file, 0, path, "not a dataset");
  const std::string what = "cannot read dataset '" + p + "'";
  Handle dset = make(H5Dopen2(f.get(), p.c_str(), H5P_DEFAULT), H5Dclose, file, what);
  Handle type = make(H5Dget_type(dset.get()), H5Tclose, file, what);
  H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_FLOAT && cls != H5T_INTEGER) throw InputError(file, 0, path, "dataset is not numeric");
  Handle space = make(H5Dget_space(dset.get()), H5Sclose, file, what);
  int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) fail(file, what);
  if (rank > 2) throw InputError(file, 0, path, "dataset has rank " + std::to_string(rank) + " (at most 2 supported)");
  hsize_t dims[2] = {1, 1};
  if (rank > 0 && H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0) fail(file, what);
  const Eigen::Index nr = static_cast<Eigen::Index>(dims[0]);
  const Eigen::Index nc = rank == 2 ? static_cast<Eigen::Index>(dims[1]) : 1;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm(nr, nc);
  if (rm.size() > 0)
    check(H5Dread(dset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rm.data()), file, what);
  return rm;
}

std::string h5_read_string_attribute(const std::string& file, const std::string& object_path,
                                     const std::string& name) {
  Handle f = open_for_reading(file, object_path);
  Handle attr = open_attribute(f.get(), file, object_path, name);
  if (attr.get() < 0) return "";
  const std::string what = "cannot read attribute '" + name + "' on '" + norm_path(object_path) + "'";
  Handle type = make(H5Aget_type(attr.get()), H5Tclose, file, what);
  Handle space = make(H5Aget_space(attr.get()), H5Sclose, file, what);
  if (H5Sget_simple_extent_npoints(space.get()) != 1) return "";
  H5T_class_t cls = H5Tget_class(type.get());
  if (cls == H5T_INTEGER || cls == H5T_FLOAT) {
    double v = 0;
    check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), file, what);
    if (cls == H5T_INTEGER) return std::to_string(static_cast<long long>(v));
    return format_double(v);
  }
  if (cls != H5T_STRING) return "";
  htri_t is_vlen = H5Tis_variable_str(type.get());
  if (is_vlen < 0) fail(file, what);
  Handle mem = make(H5Tcopy(H5T_C_S1), H5Tclose, file, what);
  check(H5Tset_cset(mem.get(), H5Tget_cset(type.get())), file, what);
  if (is_vlen) {
    check(H5Tset_size(mem.get(), H5T_VARIABLE), file, what);
    char* s = nullptr;
    check(H5Aread(attr.get(), mem.get(), &s), file, what);
    std::string out = s ? s : "";
    if (s) H5free_memory(s);
    return out;
  }
  size_t n = H5Tget_size(type.get());
  if (n == 0) fail(file, what);
  check(H5Tset_size(mem.get(), n), file, what);
  check(H5Tset_strpad(mem.get(), H5T_STR_NULLPAD), file, what);
  std::vector<char> buf(n + 1, '\0');
  check(H5Aread(attr.get(), mem.get(), buf.data()), file, what);
  std::string out(buf.data(), strnlen(buf.data(), n));
  while (!out.empty() && out.back() == ' ') out.pop_back();  // space-padded strings
  return out;
}

std::optional<double> h5_read_number_attribute(const std::string& file, const std::string& object_path,
                                               const std::string& name) {
  Handle f = open_for_reading(file, object_path);
  Handle attr = open_attribute(f.get(), file, object_path, name);
  if (attr.get() < 0) return std::nullopt;
  const std::string what = "cannot read attribute '" + name + "' on '" + norm_path(object_path) + "'";
  Handle type = make(H5Aget_type(attr.get()), H5Tclose, file, what);
  Handle space = make(H5Aget_space(attr.get()), H5Sclose, file, what);
  H5T_class_t cls = H5Tget_class(type.get());
  if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || H5Sget_simple_extent_npoints(space.get()) != 1)
    return std::nullopt;
  double v = 0;
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v), file, what);
  return v;
}

std::vector<double> h5_read_numbers_attribute(const std::string& file, const std::string& object_path,
                                              const std::string& name) {
  Handle f = open_for_reading(file, object_path);
  Handle attr = open_attribute(f.get(), file, object_path, name);
  if (attr.get() < 0) return {};
  const std::string what = "cannot read attribute '" + name + "' on '" + norm_path(object_path) + "'";
  Handle type = make(H5Aget_type(attr.get()), H5Tclose, file, what);
  Handle space = make(H5Aget_space(attr.get()), H5Sclose, file, what);
  const H5T_class_t cls = H5Tget_class(type.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) return {};
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n <= 0) return {};
  std::vector<double> v(static_cast<size_t>(n));
  check(H5Aread(attr.get(), H5T_NATIVE_DOUBLE, v.data()), file, what);
  return v;
}

namespace {
herr_t collect_name(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->push_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> h5_list_group(const std::string& file, const std::string& group_path) {
  const std::string p = norm_path(group_path);
  Handle f = open_for_reading(file, group_path);
  if (!object_exists(f.get(), p, file)) throw InputError(file, 0, group_path, "no such group");
  if (object_type(f.get(), p, file) != H5O_TYPE_GROUP) throw InputError(file, 0, group_path, "not a group");
  Handle g = make(H5Gopen2(f.get(), p.c_str(), H5P_DEFAULT), H5Gclose, file, "cannot open group '" + p + "'");
  std::vector<std::string> names;
  hsize_t idx = 0;
  check(H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_INC, &idx, collect_name, &names), file,
        "cannot list group '" + p + "'");
  return names;
}

bool h5_exists(const std::string& file, const std::string& path) {
  quiet_hdf5();
  if (!file_exists(file)) return false;
  hid_t fid = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (fid < 0) return false;
  Handle f(fid, H5Fclose);
  return object_exists(f.get(), norm_path(path), file);
}

}  // namespace arisim

namespace arisim {

namespace {
// Opens `file` for writing (creating it when `create` and it is missing), makes
// sure group `object_path` exists, runs write(object, normalised path) on it,
// then flushes and closes the file, checking each step.
template <class Write>
void write_to_object(const std::string& file, const std::string& object_path, bool create, Write write) {
  quiet_hdf5();
  const std::string p = norm_path(object_path);
  Handle f;
  if (!create || file_exists(file))
    f = make(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, file, "cannot open file for writing");
  else
    f = create_file(file, H5F_ACC_EXCL);
  ensure_group(f.get(), p, file);
  Handle obj = make(H5Oopen(f.get(), p.c_str(), H5P_DEFAULT), H5Oclose, file, "cannot open '" + p + "'");
  write(obj.get(), p);
  obj.reset();
  check(H5Fflush(f.get(), H5F_SCOPE_LOCAL), file, "cannot flush file");
  hid_t fid = f.release();
  check(H5Fclose(fid), file, "cannot close file");
}
}  // namespace

void h5_write_string_attribute(const std::string& file, const std::string& object_path, const std::string& name,
                               const std::string& value) {
  write_to_object(file, object_path, true,
                  [&](hid_t obj, const std::string& p) { write_string_attribute(obj, name, value, file, p); });
}

void h5_write_number_attribute(const std::string& file, const std::string& object_path, const std::string& name,
                               double value) {
  write_to_object(file, object_path, false,
                  [&](hid_t obj, const std::string& p) { write_double_attribute(obj, name, value, file, p); });
}

}  // namespace arisim

// ====================================================================== repair

namespace arisim {
namespace {

}  // namespace

RepairResult repair_output(const std::string& file) {
  quiet_hdf5();
  RepairResult res;
  res.file = file;
  if (!file_exists(file)) throw InputError(file, 0, "", "cannot repair: no such file");
  hid_t fid = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (fid < 0) {
    const std::string detail = hdf5_error_text();
    throw InputError(file, 0, "", "cannot repair: HDF5 cannot open it (" + detail + ")");
  }
  Handle src(fid, H5Fclose);
  haddr_t eoa = 0;
  check(H5Fget_eoa(src.get(), &eoa), file, "cannot read the end of file");
  const hsize_t size = disk_size(file);
  std::vector<std::pair<std::string, H5O_type_t>> objects;
  check(H5Ovisit2(src.get(), H5_INDEX_NAME, H5_ITER_INC, collect_object, &objects, H5O_INFO_BASIC), file,
        "cannot list the objects");
  // the rows every series holds valid
  long common = -1;
  for (const auto& [p, type] : objects) {
    if (type != H5O_TYPE_DATASET) continue;
    Handle d = make(H5Dopen2(src.get(), p.c_str(), H5P_DEFAULT), H5Dclose, file, "cannot open '" + p + "'");
    if (!is_series(d.get())) continue;
    Handle space = make(H5Dget_space(d.get()), H5Sclose, file, "cannot read '" + p + "'");
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    const long valid = series_valid_rows(d.get(), file, eoa, size);
    res.series.push_back({p, static_cast<long>(dims[0]), valid});
    common = common < 0 ? valid : std::min(common, valid);
  }
  res.rows = std::max(0L, common);
  // a fresh copy of what is valid, renamed over the file at the end (the
  // damaged file is only read)
  const std::string tmp = file + ".repair";
  ::unlink(tmp.c_str());
  try {
    Handle dst = create_file(tmp, H5F_ACC_TRUNC);
    copy_run_file(src.get(), file, dst.get(), tmp, res.rows);
    Handle sroot = make(H5Gopen2(src.get(), "/", H5P_DEFAULT), H5Gclose, file, "cannot open root group");
    Handle droot = make(H5Gopen2(dst.get(), "/", H5P_DEFAULT), H5Gclose, tmp, "cannot open root group");
    const std::string old_status = h5_attribute_or_empty(sroot.get(), "status");
    res.status = "repaired: every series cut to the " + std::to_string(res.rows) + " rows all of them hold valid" +
                 (old_status.empty() ? std::string() : " (was: " + old_status + ")");
    write_string_attribute(droot.get(), "status", res.status, tmp, "/");
    write_int_attribute(droot.get(), "complete", 0, tmp, "/");
    droot.reset();
    sroot.reset();
    check(H5Fflush(dst.get(), H5F_SCOPE_LOCAL), tmp, "cannot flush file");
    hid_t d = dst.release();
    check(H5Fclose(d), tmp, "cannot close file");
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  src.reset();
  sync_file(tmp);
  if (std::rename(tmp.c_str(), file.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw RunError(file + ": cannot replace it with its repaired copy (" + std::strerror(err) + ")");
  }
  return res;
}

}  // namespace arisim
