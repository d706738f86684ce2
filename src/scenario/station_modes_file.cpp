// A flexible station's modal set from a file: HDF5 (.h5, nodes and modes in the
// file) or a long-format CSV table (.csv, node positions from station.nodes).
// The format, with its units, is docs/station-modes-format.md.  Every unit is
// read from the file (HDF5 "units" attributes, CSV header brackets); a missing
// or unknown unit is refused, nothing is guessed.
#include "arisim/scenario/station_modes_file.hpp"

#include <hdf5.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "arisim/error.hpp"
#include "arisim/units/units.hpp"
#include "loader_parts.hpp"

namespace arisim {
namespace {

namespace u = units;

// The exact spellings of the mass-normalised shape units (the unit parser has
// integer powers only, so these two are matched as text).
const char* const kPhiUnit = "kg^-1/2";
const char* const kPsiUnit = "rad kg^-1/2 m^-1";

std::string g(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

struct Fail {
  const std::string& scenario_file;
  int line;
  const std::string& path;
  [[noreturn]] void operator()(const std::string& where, const std::string& why) const {
    throw InputError(scenario_file, line, "station.modes.file", "modal file '" + path + "': " + where + ": " + why);
  }
};

// SI factor of `unit` as a `dim` quantity; refuses an unknown unit or one of another dimension.
double factor_of(const std::string& unit, const u::Dimension& dim, const Fail& fail, const std::string& where) {
  if (unit.empty()) fail(where, "no unit (a " + u::dimension_name(dim) + " unit is required, e.g. '" +
                                    u::example_units(dim).first + "')");
  try {
    return u::unit_factor(unit, dim);
  } catch (const std::invalid_argument& e) {
    fail(where, "unit '" + unit + "': " + e.what());
  }
}

void check_values(const StationModalSpec& m, const Fail& fail, const std::string& freq_at,
                  const std::string& damp_at, const std::string& shape_at) {
  for (size_t k = 0; k < m.modes.size(); ++k) {
    const StationModeSpec& s = m.modes[k];
    const std::string which = "mode " + std::to_string(k + 1);
    if (!(std::isfinite(s.frequency) && s.frequency > 0.0))
      fail(freq_at, which + ": frequency " + g(s.frequency) + " Hz must be finite and > 0 (a free-free set without its rigid modes)");
    if (!(std::isfinite(s.damping_ratio) && s.damping_ratio >= 0.0))
      fail(damp_at, which + ": damping ratio " + g(s.damping_ratio) + " must be finite and >= 0");
    for (size_t n = 0; n < s.shape.size(); ++n)
      if (!s.shape[n].allFinite()) fail(shape_at, which + ", node '" + m.nodes[n].name + "': shape is not finite");
  }
}

// ---------------------------------------------------------------- HDF5

struct H5 {
  hid_t id = -1;
  herr_t (*close)(hid_t) = nullptr;
  H5(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  H5(const H5&) = delete;
  H5& operator=(const H5&) = delete;
  ~H5() {
    if (id >= 0 && close) close(id);
  }
};

struct H5Reader {
  const std::string& path;
  const Fail& fail;
  hid_t file = -1;

  bool exists(const std::string& name) const {
    // each link along the path must exist before the next is asked about
    for (size_t p = name.find('/', 1);; p = name.find('/', p + 1)) {
      const std::string part = name.substr(0, p);
      if (H5Lexists(file, part.c_str(), H5P_DEFAULT) <= 0) return false;
      if (p == std::string::npos) return true;
    }
  }

  hid_t open(const std::string& name) const {
    if (!exists(name)) fail("dataset '" + name + "'", "missing");
    const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    if (d < 0) fail("dataset '" + name + "'", "not a dataset");
    return d;
  }

  std::vector<hsize_t> dims(hid_t d, const std::string& name) const {
    H5 space(H5Dget_space(d), H5Sclose);
    const int rank = space.id < 0 ? -1 : H5Sget_simple_extent_ndims(space.id);
    if (rank < 0) fail("dataset '" + name + "'", "cannot read its shape");
    std::vector<hsize_t> out(static_cast<size_t>(rank));
    if (rank > 0) H5Sget_simple_extent_dims(space.id, out.data(), nullptr);
    return out;
  }

  static std::string dims_text(const std::vector<hsize_t>& d) {
    std::string s;
    for (hsize_t x : d) s += (s.empty() ? "" : " x ") + std::to_string(x);
    return s.empty() ? "a scalar" : s;
  }

  // A numeric dataset of exactly the shape `want`, row-major.
  std::vector<double> numbers(const std::string& name, const std::vector<hsize_t>& want, const std::string& want_text) const {
    H5 d(open(name), H5Dclose);
    H5 type(H5Dget_type(d.id), H5Tclose);
    const H5T_class_t cls = H5Tget_class(type.id);
    if (cls != H5T_FLOAT && cls != H5T_INTEGER) fail("dataset '" + name + "'", "not numeric");
    const auto got = dims(d.id, name);
    if (got != want)
      fail("dataset '" + name + "'", "has shape " + dims_text(got) + ", expected " + dims_text(want) + " (" + want_text + ")");
    size_t n = 1;
    for (hsize_t x : want) n *= static_cast<size_t>(x);
    std::vector<double> v(n);
    if (n > 0 && H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      fail("dataset '" + name + "'", "cannot be read");
    for (size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) fail("dataset '" + name + "'", "value " + std::to_string(i) + " is not finite");
    return v;
  }

  // The length of a 1-D dataset.
  hsize_t length(const std::string& name) const {
    H5 d(open(name), H5Dclose);
    const auto got = dims(d.id, name);
    if (got.size() != 1) fail("dataset '" + name + "'", "has shape " + dims_text(got) + ", expected a 1-D list");
    return got[0];
  }

  std::vector<std::string> strings(const std::string& name) const {
    H5 d(open(name), H5Dclose);
    H5 type(H5Dget_type(d.id), H5Tclose);
    if (H5Tget_class(type.id) != H5T_STRING) fail("dataset '" + name + "'", "not a list of strings");
    const auto got = dims(d.id, name);
    if (got.size() != 1) fail("dataset '" + name + "'", "has shape " + dims_text(got) + ", expected a 1-D list of names");
    const size_t n = static_cast<size_t>(got[0]);
    std::vector<std::string> out;
    H5 mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_cset(mem.id, H5Tget_cset(type.id));
    if (H5Tis_variable_str(type.id) > 0) {
      H5Tset_size(mem.id, H5T_VARIABLE);
      std::vector<char*> p(n, nullptr);
      if (n > 0 && H5Dread(d.id, mem.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()) < 0)
        fail("dataset '" + name + "'", "cannot be read");
      for (char* s : p) {
        out.emplace_back(s ? s : "");
        if (s) H5free_memory(s);
      }
    } else {
      const size_t len = H5Tget_size(type.id);
      H5Tset_size(mem.id, len);
      H5Tset_strpad(mem.id, H5T_STR_NULLPAD);
      std::vector<char> buf(n * len + 1, '\0');
      if (n > 0 && H5Dread(d.id, mem.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        fail("dataset '" + name + "'", "cannot be read");
      for (size_t i = 0; i < n; ++i) {
        std::string s(buf.data() + i * len, strnlen(buf.data() + i * len, len));
        while (!s.empty() && s.back() == ' ') s.pop_back();
        out.push_back(s);
      }
    }
    return out;
  }

  // A string attribute of a dataset; refused when missing or not a string.
  std::string attribute(const std::string& name, const std::string& attr) const {
    H5 d(open(name), H5Dclose);
    const std::string where = "dataset '" + name + "', attribute '" + attr + "'";
    if (H5Aexists(d.id, attr.c_str()) <= 0) fail(where, "missing (the unit of the values is required)");
    H5 a(H5Aopen(d.id, attr.c_str(), H5P_DEFAULT), H5Aclose);
    H5 type(H5Aget_type(a.id), H5Tclose);
    H5 space(H5Aget_space(a.id), H5Sclose);
    if (a.id < 0 || H5Tget_class(type.id) != H5T_STRING || H5Sget_simple_extent_npoints(space.id) != 1)
      fail(where, "not a string");
    H5 mem(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_cset(mem.id, H5Tget_cset(type.id));
    std::string out;
    if (H5Tis_variable_str(type.id) > 0) {
      H5Tset_size(mem.id, H5T_VARIABLE);
      char* s = nullptr;
      if (H5Aread(a.id, mem.id, &s) < 0) fail(where, "cannot be read");
      out = s ? s : "";
      if (s) H5free_memory(s);
    } else {
      const size_t len = H5Tget_size(type.id);
      H5Tset_size(mem.id, len);
      H5Tset_strpad(mem.id, H5T_STR_NULLPAD);
      std::vector<char> buf(len + 1, '\0');
      if (H5Aread(a.id, mem.id, buf.data()) < 0) fail(where, "cannot be read");
      out.assign(buf.data(), strnlen(buf.data(), len));
      while (!out.empty() && out.back() == ' ') out.pop_back();
    }
    return out;
  }

  double unit(const std::string& name, const std::string& attr, const u::Dimension& dim) const {
    return factor_of(attribute(name, attr), dim, fail, "dataset '" + name + "', attribute '" + attr + "'");
  }
};

void read_h5(const std::string& path, const Fail& fail, StationModalSpec& m) {
  if (!m.nodes.empty())
    fail("station.nodes", "an HDF5 modal set holds its own nodes (/nodes); give station.nodes only with a CSV set");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are ours to report
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    std::ifstream probe(path);
    fail("file", probe ? "not an HDF5 file" : "cannot be opened");
  }
  H5 file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.id < 0) fail("file", "HDF5 cannot open it");
  const H5Reader rd{path, fail, file.id};

  // nodes
  const std::vector<std::string> names = rd.strings("/nodes/names");
  const hsize_t nn = names.size();
  if (nn == 0) fail("dataset '/nodes/names'", "no nodes");
  std::set<std::string> seen;
  for (const auto& s : names) {
    if (s.empty()) fail("dataset '/nodes/names'", "an empty node name");
    if (!seen.insert(s).second) fail("dataset '/nodes/names'", "duplicate node name '" + s + "'");
  }
  const double pos_f = rd.unit("/nodes/positions", "units", u::kLength);
  const auto pos = rd.numbers("/nodes/positions", {nn, 3}, "one [x, y, z] per node");
  for (hsize_t i = 0; i < nn; ++i)
    m.nodes.push_back({names[i], pos_f * Vec3(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])});

  // modes
  const hsize_t nm = rd.length("/modes/frequency");
  if (nm == 0) fail("dataset '/modes/frequency'", "no modes");
  const double f_f = rd.unit("/modes/frequency", "units", u::kFrequency);
  const auto freq = rd.numbers("/modes/frequency", {nm}, "one per mode");
  const double z_f = rd.unit("/modes/damping_ratio", "units", u::kDimensionless);
  const auto zeta = rd.numbers("/modes/damping_ratio", {nm}, "one per mode");
  const std::string tr_u = rd.attribute("/modes/shapes", "translation_units");
  const std::string rot_u = rd.attribute("/modes/shapes", "rotation_units");
  const auto shp = rd.numbers("/modes/shapes", {nm, nn, 6}, "modes x nodes x [translation x, y, z, rotation x, y, z]");
  std::vector<double> mass(nm, 1.0);
  double tr_f = 1.0, rot_f = 1.0;
  if (rd.exists("/modes/modal_mass")) {
    // shapes as given, each with its generalised mass
    const double m_f = rd.unit("/modes/modal_mass", "units", u::kMass);
    mass = rd.numbers("/modes/modal_mass", {nm}, "one per mode");
    for (hsize_t k = 0; k < nm; ++k) {
      if (!(mass[k] > 0.0))
        fail("dataset '/modes/modal_mass'", "mode " + std::to_string(k + 1) + ": modal mass " + g(mass[k]) + " must be > 0");
      mass[k] *= m_f;
    }
    if (tr_u == kPhiUnit || rot_u == kPsiUnit)
      fail("dataset '/modes/shapes'", "mass-normalised units ('" + std::string(kPhiUnit) + "', '" + kPsiUnit +
                                          "') together with /modes/modal_mass: give one or the other");
    tr_f = factor_of(tr_u, u::kDimensionless, fail, "dataset '/modes/shapes', attribute 'translation_units'");
    rot_f = factor_of(rot_u, u::kAngle / u::kLength, fail, "dataset '/modes/shapes', attribute 'rotation_units'");
  } else {
    // mass-normalised shapes
    if (tr_u != kPhiUnit)
      fail("dataset '/modes/shapes', attribute 'translation_units'",
           "'" + tr_u + "' is not '" + kPhiUnit + "' (mass-normalised shapes; shapes in other units need /modes/modal_mass)");
    if (rot_u != kPsiUnit)
      fail("dataset '/modes/shapes', attribute 'rotation_units'",
           "'" + rot_u + "' is not '" + kPsiUnit + "' (mass-normalised shapes; shapes in other units need /modes/modal_mass)");
  }
  for (hsize_t k = 0; k < nm; ++k) {
    StationModeSpec s;
    s.frequency = f_f * freq[k];
    s.damping_ratio = z_f * zeta[k];
    const double scale = 1.0 / std::sqrt(mass[k]);
    for (hsize_t n = 0; n < nn; ++n) {
      const double* p = shp.data() + (k * nn + n) * 6;
      Vec6 v;
      v << tr_f * p[0], tr_f * p[1], tr_f * p[2], rot_f * p[3], rot_f * p[4], rot_f * p[5];
      s.shape.push_back(scale * v);
    }
    m.modes.push_back(s);
  }
  check_values(m, fail, "dataset '/modes/frequency'", "dataset '/modes/damping_ratio'", "dataset '/modes/shapes'");
}

// ---------------------------------------------------------------- CSV

using scen::csv_split;
using scen::csv_trim;

// One header field "name [unit]".
struct Column {
  std::string name, unit;
  bool has_unit = false;
};
Column parse_column(const std::string& field) {
  Column c;
  const size_t a = field.find('[');
  if (a == std::string::npos) {
    c.name = csv_trim(field);
    return c;
  }
  c.name = csv_trim(field.substr(0, a));
  const size_t b = field.find(']', a);
  c.unit = csv_trim(field.substr(a + 1, b == std::string::npos ? std::string::npos : b - a - 1));
  c.has_unit = true;
  return c;
}

void read_csv(const std::string& path, const Fail& fail, StationModalSpec& m) {
  if (m.nodes.empty())
    fail("station.nodes", "a CSV modal set takes its node names and positions from station.nodes, which is empty");
  std::ifstream in(path);
  if (!in) fail("file", "cannot be opened");
  std::map<std::string, size_t> node_index;
  for (size_t i = 0; i < m.nodes.size(); ++i) node_index[m.nodes[i].name] = i;

  std::string line;
  int n = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++n;
    if (n == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);
    const std::string t = csv_trim(line);
    if (!t.empty() && t[0] != '#') header = csv_split(line);
  }
  if (header.empty()) fail("line " + std::to_string(n), "the file is empty (expected a header line and rows)");
  const std::string hl = "header (line " + std::to_string(n) + ")";

  // column name -> (dimension or none for text, index, SI factor)
  struct Want {
    const char* name;
    bool numeric;
    u::Dimension dim;
    size_t index = 0;
    double factor = 1.0;
  };
  std::vector<Want> want = {{"mode", false, u::kDimensionless},
                            {"frequency", true, u::kFrequency},
                            {"damping_ratio", true, u::kDimensionless},
                            {"modal_mass", true, u::kMass},
                            {"node", false, u::kDimensionless},
                            {"translation_x", true, u::kDimensionless},
                            {"translation_y", true, u::kDimensionless},
                            {"translation_z", true, u::kDimensionless},
                            {"rotation_x", true, u::kAngle / u::kLength},
                            {"rotation_y", true, u::kAngle / u::kLength},
                            {"rotation_z", true, u::kAngle / u::kLength}};
  std::vector<Column> cols;
  for (const auto& h : header) cols.push_back(parse_column(h));
  for (Want& w : want) {
    size_t found = cols.size();
    for (size_t i = 0; i < cols.size(); ++i)
      if (cols[i].name == w.name) {
        if (found != cols.size()) fail(hl, "column '" + std::string(w.name) + "' appears twice");
        found = i;
      }
    if (found == cols.size()) {
      std::string have;
      for (const auto& c : cols) have += (have.empty() ? "" : ", ") + c.name;
      fail(hl, "no column '" + std::string(w.name) + "' (columns: " + have + ")");
    }
    w.index = found;
    const std::string where = hl + ", column '" + w.name + "'";
    if (w.numeric) {
      if (!cols[found].has_unit)
        fail(where, "no unit: write it in brackets, e.g. '" + std::string(w.name) + " [" + u::example_units(w.dim).first +
                        "]' (dimensionless: [1])");
      w.factor = factor_of(cols[found].unit, w.dim, fail, where);
    } else if (cols[found].has_unit) {
      fail(where, "takes no unit");
    }
  }

  struct Row {
    int line;
    double f, z, mm;
  };
  std::map<long, Row> mode_rows;  // first row of each mode
  std::map<long, std::vector<Vec6>> shapes;
  std::set<std::pair<long, size_t>> seen;
  while (std::getline(in, line)) {
    ++n;
    const std::string t = csv_trim(line);
    if (t.empty() || t[0] == '#') continue;
    const std::string at = "line " + std::to_string(n);
    const auto f = csv_split(line);
    if (f.size() != header.size())
      fail(at, "has " + std::to_string(f.size()) + " fields, the " + hl + " has " + std::to_string(header.size()));
    auto number = [&](const Want& w) {
      const std::string& s = f[w.index];
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0') fail(at + ", column '" + w.name + "'", "value '" + s + "' is not a number");
      if (!std::isfinite(v)) fail(at + ", column '" + w.name + "'", "value '" + s + "' is not finite");
      return v * w.factor;
    };
    const std::string& ms = f[want[0].index];
    char* end = nullptr;
    const long mode = std::strtol(ms.c_str(), &end, 10);
    if (ms.empty() || *end != '\0' || mode < 1)
      fail(at + ", column 'mode'", "'" + ms + "' is not a mode number (1, 2, ...)");
    const std::string& node = f[want[4].index];
    const auto ni = node_index.find(node);
    if (ni == node_index.end()) {
      std::string have;
      for (const auto& nd : m.nodes) have += (have.empty() ? "" : ", ") + nd.name;
      fail(at + ", column 'node'", "'" + node + "' is not a node of station.nodes (" + have + ")");
    }
    if (!seen.insert({mode, ni->second}).second)
      fail(at, "mode " + std::to_string(mode) + " at node '" + node + "' is given twice");
    const Row r{n, number(want[1]), number(want[2]), number(want[3])};
    auto [it, fresh] = mode_rows.emplace(mode, r);
    if (!fresh) {
      const Row& first = it->second;
      const char* differs = first.f != r.f ? "frequency" : first.z != r.z ? "damping_ratio" : first.mm != r.mm ? "modal_mass" : nullptr;
      if (differs)
        fail(at + ", column '" + differs + "'",
             "mode " + std::to_string(mode) + " has another " + differs + " on line " + std::to_string(first.line) +
                 " (every row of a mode repeats its frequency, damping_ratio and modal_mass)");
    }
    if (!(r.mm > 0.0)) fail(at + ", column 'modal_mass'", "modal mass " + g(r.mm) + " kg must be > 0");
    auto& sh = shapes[mode];
    if (sh.empty()) sh.assign(m.nodes.size(), Vec6::Zero());
    Vec6 v;
    for (int c = 0; c < 6; ++c) v(c) = number(want[5 + static_cast<size_t>(c)]);
    sh[ni->second] = v;
  }
  if (mode_rows.empty()) fail("line " + std::to_string(n), "no rows after the header");
  long expect = 1;
  for (const auto& [mode, r] : mode_rows) {
    if (mode != expect)
      fail("column 'mode'", "mode " + std::to_string(expect) + " is missing (modes are numbered 1, 2, ... without gaps; the next given is " +
                                std::to_string(mode) + ")");
    ++expect;
    StationModeSpec s;
    s.frequency = r.f;
    s.damping_ratio = r.z;
    const double scale = 1.0 / std::sqrt(r.mm);
    for (const Vec6& v : shapes[mode]) s.shape.push_back(scale * v);
    m.modes.push_back(s);
  }
  check_values(m, fail, "column 'frequency'", "column 'damping_ratio'", "shape columns");
}

}  // namespace

void read_station_modes_file(const std::string& path, const std::string& scenario_file, int line,
                             StationModalSpec& m) {
  const Fail fail{scenario_file, line, path};
  m.modes.clear();
  if (ends_with(path, ".h5") || ends_with(path, ".hdf5"))
    read_h5(path, fail, m);
  else if (ends_with(path, ".csv"))
    read_csv(path, fail, m);
  else
    fail("file name", "the format is chosen by the extension: .h5 (HDF5) or .csv");
}

}  // namespace arisim
