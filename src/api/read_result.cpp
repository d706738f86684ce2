// Reads a whole HDF5 run output (every dataset and attribute) into an
// api::Result, from a file or from an in-memory image (io/recorder.hpp
// FileImage), with one walker for both.
#include <hdf5.h>

#include <algorithm>
#include <cstring>

#include "internal.hpp"

namespace arisim::api {
namespace {

struct Id {  // closes an HDF5 id
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw RunError(name + ": HDF5: cannot read " + what);
}

std::string strip(const std::string& path) { return path.empty() || path[0] != '/' ? path : path.substr(1); }

struct Walk {
  std::string name;  // for messages
  Result* out;
};

herr_t read_attribute(hid_t obj, const char* attr_name, const H5A_info_t*, void* data) {
  auto* at = static_cast<Attributes*>(data);
  Id a{H5Aopen(obj, attr_name, H5P_DEFAULT), H5Aclose};
  if (a.id < 0) return -1;
  Id type{H5Aget_type(a.id), H5Tclose};
  Id space{H5Aget_space(a.id), H5Sclose};
  if (type.id < 0 || space.id < 0) return -1;
  if (H5Sget_simple_extent_npoints(space.id) != 1) return 0;  // the recorder writes scalars only
  const H5T_class_t cls = H5Tget_class(type.id);
  if (cls == H5T_INTEGER || cls == H5T_FLOAT) {
    double v = 0;
    if (H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0) return -1;
    at->number[attr_name] = v;
  } else if (cls == H5T_STRING) {
    Id mem{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_cset(mem.id, H5Tget_cset(type.id));
    if (H5Tis_variable_str(type.id) > 0) {
      H5Tset_size(mem.id, H5T_VARIABLE);
      char* s = nullptr;
      if (H5Aread(a.id, mem.id, &s) < 0) return -1;
      at->text[attr_name] = s ? s : "";
      if (s) H5free_memory(s);
    } else {
      const size_t n = H5Tget_size(type.id);
      H5Tset_size(mem.id, n);
      H5Tset_strpad(mem.id, H5T_STR_NULLPAD);
      std::vector<char> buf(n + 1, '\0');
      if (H5Aread(a.id, mem.id, buf.data()) < 0) return -1;
      at->text[attr_name] = std::string(buf.data(), strnlen(buf.data(), n));
    }
  }
  return 0;
}

void read_attributes(hid_t obj, const std::string& path, Walk& w) {
  Attributes at;
  hsize_t idx = 0;
  if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, read_attribute, &at) < 0)
    fail(w.name, "the attributes of '/" + path + "'");
  if (!at.text.empty() || !at.number.empty()) w.out->attributes[path] = std::move(at);
}

void read_dataset(hid_t d, const std::string& path, Walk& w) {
  Id space{H5Dget_space(d), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  Id type{H5Dget_type(d), H5Tclose};
  const H5T_class_t cls = H5Tget_class(type.id);
  if (rank < 0 || rank > 2 || (cls != H5T_FLOAT && cls != H5T_INTEGER)) return;  // not an arisim series
  hsize_t dims[2] = {1, 1};
  if (rank > 0 && H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0) fail(w.name, "'/" + path + "'");
  const Eigen::Index nr = static_cast<Eigen::Index>(dims[0]), nc = rank == 2 ? static_cast<Eigen::Index>(dims[1]) : 1;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rm(nr, nc);
  if (rm.size() > 0 && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rm.data()) < 0)
    fail(w.name, "'/" + path + "'");
  Dataset ds;
  ds.data = rm;
  ds.rank = rank;
  Attributes at;
  hsize_t idx = 0;
  if (H5Aiterate2(d, H5_INDEX_NAME, H5_ITER_INC, &idx, read_attribute, &at) < 0)
    fail(w.name, "the attributes of '/" + path + "'");
  ds.units = at.text["units"];
  ds.frame = at.text["frame"];
  ds.description = at.text["description"];
  w.out->datasets[path] = std::move(ds);
}

void read_group(hid_t file, const std::string& path, Walk& w);

struct GroupWalk {
  hid_t file;
  std::string prefix;
  Walk* w;
  std::vector<std::string> children;
};

herr_t collect(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<GroupWalk*>(data)->children.push_back(name);
  return 0;
}

void read_group(hid_t file, const std::string& path, Walk& w) {
  Id g{H5Gopen2(file, path.empty() ? "/" : ("/" + path).c_str(), H5P_DEFAULT), H5Gclose};
  if (g.id < 0) fail(w.name, "group '/" + path + "'");
  read_attributes(g.id, path, w);
  GroupWalk gw{file, path, &w, {}};
  hsize_t idx = 0;
  if (H5Literate(g.id, H5_INDEX_NAME, H5_ITER_INC, &idx, collect, &gw) < 0) fail(w.name, "group '/" + path + "'");
  for (const std::string& c : gw.children) {
    const std::string child = path.empty() ? c : path + "/" + c;
    H5O_info_t info;
    if (H5Oget_info_by_name2(file, ("/" + child).c_str(), &info, H5O_INFO_BASIC, H5P_DEFAULT) < 0)
      fail(w.name, "'/" + child + "'");
    if (info.type == H5O_TYPE_GROUP) {
      read_group(file, child, w);
    } else if (info.type == H5O_TYPE_DATASET) {
      Id d{H5Dopen2(file, ("/" + child).c_str(), H5P_DEFAULT), H5Dclose};
      if (d.id < 0) fail(w.name, "'/" + child + "'");
      read_dataset(d.id, child, w);
    }
  }
}

Result read_open_file(hid_t f, const std::string& name, const std::string& file_field) {
  Result r;
  r.file = file_field;
  Walk w{name, &r};
  read_group(f, "", w);
  const Attributes& root = r.attributes[""];
  auto text = [&](const char* k) {
    auto it = root.text.find(k);
    return it == root.text.end() ? std::string() : it->second;
  };
  auto num = root.number.find("complete");
  r.complete = num != root.number.end() && num->second == 1.0;
  r.status = text("status");
  r.model = text("model");
  r.program_version = text("program_version");
  r.git_commit = text("git_commit");
  r.scenario_json = text("scenario_json");
  return r;
}

}  // namespace

Result read_result_file(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Id f{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (f.id < 0) throw InputError(path, 0, "", "cannot open HDF5 file");
  return read_open_file(f.id, path, path);
}

Result read_result_image(const std::vector<unsigned char>& bytes, const std::string& name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (bytes.empty()) throw RunError(name + ": the run held in memory left no file image");
  Id fapl{H5Pcreate(H5P_FILE_ACCESS), H5Pclose};
  if (fapl.id < 0 || H5Pset_fapl_core(fapl.id, 1 << 20, 0) < 0 ||
      H5Pset_file_image(fapl.id, const_cast<unsigned char*>(bytes.data()), bytes.size()) < 0)
    fail(name, "the in-memory file (driver setup)");
  Id f{H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.id), H5Fclose};
  if (f.id < 0) fail(name, "the in-memory file");
  return read_open_file(f.id, name, "");
}

// ------------------------------------------------------------------- Result

Eigen::VectorXd Result::time() const { return dataset("time").data.col(0); }

bool Result::has(const std::string& name) const { return datasets.count(strip(name)) > 0; }

const Dataset& Result::dataset(const std::string& name) const {
  auto it = datasets.find(strip(name));
  if (it == datasets.end()) {
    const std::string reason = "no such dataset in the result";
    throw Error(Error::Kind::Input, file, 0, name, reason, InputError::format(file, 0, name, reason));
  }
  return it->second;
}

std::vector<std::string> Result::names() const {
  std::vector<std::string> n;
  for (const auto& kv : datasets) n.push_back(kv.first);
  return n;
}

}  // namespace arisim::api
