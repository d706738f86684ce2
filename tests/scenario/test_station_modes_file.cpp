// The modal-file reader (station.modes.file, docs/station-modes-format.md):
// small HDF5 and CSV files written here, read back; values, unit conversion
// (mm, mHz, deg/m, modal mass -> mass-normalised) and every refusal.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "arisim/error.hpp"
#include "arisim/scenario/station_modes_file.hpp"

using namespace arisim;
namespace fs = std::filesystem;

namespace {

const double kPi = 3.14159265358979323846;

fs::path dir() {
  static const fs::path d = [] {
    const fs::path p = fs::temp_directory_path() / ("arisim_modes_" + std::to_string(::getpid()));
    fs::create_directories(p);
    return p;
  }();
  return d;
}

// ------------------------------------------------------------ writing HDF5

void put_string_attr(hid_t obj, const std::string& name, const std::string& value) {
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value.c_str());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

// A numeric dataset of shape `dims` with string attributes.
void put_numbers(hid_t file, const std::string& path, const std::vector<hsize_t>& dims, const std::vector<double>& v,
                 const std::vector<std::pair<std::string, std::string>>& attrs) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(file, path.c_str(), H5T_NATIVE_DOUBLE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  for (const auto& [k, val] : attrs) put_string_attr(d, k, val);
  H5Dclose(d);
  H5Sclose(space);
  H5Pclose(lcpl);
}

// A list of names as variable-length strings (what h5py writes for a list of str).
void put_names(hid_t file, const std::string& path, const std::vector<std::string>& names) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  const hsize_t n = names.size();
  hid_t space = H5Screate_simple(1, &n, nullptr);
  hid_t d = H5Dcreate2(file, path.c_str(), type, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<const char*> p;
  for (const auto& s : names) p.push_back(s.c_str());
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data());
  H5Dclose(d);
  H5Sclose(space);
  H5Tclose(type);
  H5Pclose(lcpl);
}

// The content of a small modal file: 2 nodes, 2 modes.
struct H5Content {
  std::vector<std::string> names = {"rack_site_a", "pump"};
  std::string position_units = "mm";
  std::vector<double> positions = {10000, 2000, 0, -5000, 0, 1500};  // mm
  std::string frequency_units = "Hz";
  std::vector<double> frequency = {0.5, 2.0};
  std::string damping_units = "1";
  std::vector<double> damping = {0.01, 0.02};
  std::vector<hsize_t> shape_dims = {2, 2, 6};
  std::vector<double> shapes = {
      // mode 1: node a, node pump
      1e-3, 0, 2e-3, 0, 1e-4, 0, /**/ -1e-3, 0, 0, 0, 0, 3e-5,
      // mode 2
      0, 4e-3, 0, 2e-4, 0, 0, /**/ 0, 0, -2e-3, 0, -1e-4, 0};
  std::string translation_units = "kg^-1/2", rotation_units = "rad kg^-1/2 m^-1";
  bool with_modal_mass = false;
  std::vector<double> modal_mass = {4.0, 100.0};
  std::string modal_mass_units = "kg";
  std::vector<std::string> skip;  // datasets (or "path@attribute") left out
};

bool skipped(const H5Content& c, const std::string& what) {
  for (const auto& s : c.skip)
    if (s == what) return true;
  return false;
}

std::vector<std::pair<std::string, std::string>> attrs(const H5Content& c, const std::string& path,
                                                       std::vector<std::pair<std::string, std::string>> a) {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto& kv : a)
    if (!skipped(c, path + "@" + kv.first)) out.push_back(kv);
  return out;
}

std::string write_h5(const H5Content& c, const std::string& name = "modes.h5") {
  const std::string path = (dir() / name).string();
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t nn = c.names.size(), nm = c.frequency.size();
  if (!skipped(c, "/nodes/names")) put_names(f, "/nodes/names", c.names);
  if (!skipped(c, "/nodes/positions"))
    put_numbers(f, "/nodes/positions", {c.positions.size() / 3, 3}, c.positions,
                attrs(c, "/nodes/positions", {{"units", c.position_units}}));
  if (!skipped(c, "/modes/frequency"))
    put_numbers(f, "/modes/frequency", {nm}, c.frequency, attrs(c, "/modes/frequency", {{"units", c.frequency_units}}));
  if (!skipped(c, "/modes/damping_ratio"))
    put_numbers(f, "/modes/damping_ratio", {c.damping.size()}, c.damping,
                attrs(c, "/modes/damping_ratio", {{"units", c.damping_units}}));
  if (!skipped(c, "/modes/shapes"))
    put_numbers(f, "/modes/shapes", c.shape_dims, c.shapes,
                attrs(c, "/modes/shapes", {{"translation_units", c.translation_units}, {"rotation_units", c.rotation_units}}));
  if (c.with_modal_mass)
    put_numbers(f, "/modes/modal_mass", {c.modal_mass.size()}, c.modal_mass,
                attrs(c, "/modes/modal_mass", {{"units", c.modal_mass_units}}));
  (void)nn;
  H5Fclose(f);
  return path;
}

InputError read_error(const std::string& path, StationModalSpec m = {}) {
  try {
    read_station_modes_file(path, "scene.yaml", 7, m);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file, "scene.yaml");
    EXPECT_EQ(e.line, 7);
    EXPECT_EQ(e.key, "station.modes.file");
    EXPECT_NE(e.reason.find(path), std::string::npos) << "the reason names the file: " << e.reason;
    return e;
  }
  ADD_FAILURE() << "no InputError for " << path;
  return InputError("", -1, "", "");
}

bool has(const InputError& e, const std::string& part) { return e.reason.find(part) != std::string::npos; }

Vec6 v6(double a, double b, double c, double d, double e, double f) {
  Vec6 v;
  v << a, b, c, d, e, f;
  return v;
}

// ------------------------------------------------------------ HDF5

TEST(StationModesFileH5, MassNormalisedShapesAndUnits) {
  const H5Content c;
  StationModalSpec m;
  read_station_modes_file(write_h5(c), "scene.yaml", 7, m);
  ASSERT_EQ(m.nodes.size(), 2u);
  EXPECT_EQ(m.nodes[0].name, "rack_site_a");
  EXPECT_EQ(m.nodes[1].name, "pump");
  // mm -> m
  EXPECT_NEAR((m.nodes[0].position - Vec3(10, 2, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.nodes[1].position - Vec3(-5, 0, 1.5)).norm(), 0.0, 1e-15);
  ASSERT_EQ(m.modes.size(), 2u);
  EXPECT_DOUBLE_EQ(m.modes[0].frequency, 0.5);
  EXPECT_DOUBLE_EQ(m.modes[1].frequency, 2.0);
  EXPECT_DOUBLE_EQ(m.modes[0].damping_ratio, 0.01);
  EXPECT_DOUBLE_EQ(m.modes[1].damping_ratio, 0.02);
  ASSERT_EQ(m.modes[0].shape.size(), 2u);
  EXPECT_EQ(m.modes[0].shape[0], v6(1e-3, 0, 2e-3, 0, 1e-4, 0));
  EXPECT_EQ(m.modes[0].shape[1], v6(-1e-3, 0, 0, 0, 0, 3e-5));
  EXPECT_EQ(m.modes[1].shape[0], v6(0, 4e-3, 0, 2e-4, 0, 0));
  EXPECT_EQ(m.modes[1].shape[1], v6(0, 0, -2e-3, 0, -1e-4, 0));
}

TEST(StationModesFileH5, ModalMassNormalisesAndUnitsConvert) {
  H5Content c;
  c.with_modal_mass = true;
  c.modal_mass = {4.0, 100.0};  // kg: shapes divided by 2 and by 10
  c.translation_units = "1";
  c.rotation_units = "deg/m";
  c.frequency_units = "mHz";
  c.frequency = {500, 2000};
  StationModalSpec m;
  read_station_modes_file(write_h5(c), "scene.yaml", 7, m);
  ASSERT_EQ(m.modes.size(), 2u);
  EXPECT_DOUBLE_EQ(m.modes[0].frequency, 0.5);
  EXPECT_DOUBLE_EQ(m.modes[1].frequency, 2.0);
  const double deg = kPi / 180.0;
  const Vec6 want0 = v6(1e-3, 0, 2e-3, 0, 1e-4 * deg, 0) / 2.0;
  const Vec6 want1 = v6(0, 0, -2e-3, 0, -1e-4 * deg, 0) / 10.0;
  EXPECT_NEAR((m.modes[0].shape[0] - want0).norm(), 0.0, 1e-18);
  EXPECT_NEAR((m.modes[1].shape[1] - want1).norm(), 0.0, 1e-18);
  // a modal mass in slug: 1 slug = 14.5939 kg
  c.modal_mass = {1.0, 1.0};
  c.modal_mass_units = "slug";
  StationModalSpec s;
  read_station_modes_file(write_h5(c), "scene.yaml", 7, s);
  EXPECT_NEAR(s.modes[0].shape[0](0), 1e-3 / std::sqrt(14.59390293720636), 1e-15);
}

TEST(StationModesFileH5, RefusesMissingOrUnknownUnits) {
  {
    H5Content c;
    c.skip = {"/nodes/positions@units"};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/nodes/positions") && has(e, "'units'") && has(e, "missing")) << e.what();
  }
  {
    H5Content c;
    c.position_units = "meters";
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/nodes/positions") && has(e, "unknown unit 'meters'")) << e.what();
  }
  {
    H5Content c;
    c.frequency_units = "rad/s";  // an angular rate is not a frequency in Hz
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/frequency") && has(e, "rad/s")) << e.what();
  }
  {
    H5Content c;
    c.skip = {"/modes/damping_ratio@units"};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/damping_ratio") && has(e, "missing")) << e.what();
  }
  {
    H5Content c;
    c.translation_units = "kg^-0.5";  // not the mass-normalised spelling, and no modal mass
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "translation_units") && has(e, "kg^-1/2") && has(e, "modal_mass")) << e.what();
  }
  {
    H5Content c;
    c.skip = {"/modes/shapes@rotation_units"};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/shapes") && has(e, "rotation_units") && has(e, "missing")) << e.what();
  }
  {
    H5Content c;
    c.with_modal_mass = true;  // mass-normalised units and a modal mass: ambiguous
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/shapes") && has(e, "one or the other")) << e.what();
  }
  {
    H5Content c;
    c.with_modal_mass = true;
    c.translation_units = "1";
    c.rotation_units = "rad";  // not per metre
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "rotation_units") && has(e, "'rad'")) << e.what();
  }
  {
    H5Content c;
    c.with_modal_mass = true;
    c.translation_units = "1";
    c.rotation_units = "rad/m";
    c.skip = {"/modes/modal_mass@units"};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/modal_mass") && has(e, "missing")) << e.what();
  }
}

TEST(StationModesFileH5, RefusesBadContent) {
  {
    H5Content c;
    c.skip = {"/modes/damping_ratio"};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "dataset '/modes/damping_ratio'") && has(e, "missing")) << e.what();
  }
  {
    H5Content c;
    c.skip = {"/nodes/names"};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/nodes/names") && has(e, "missing")) << e.what();
  }
  {
    H5Content c;
    c.shape_dims = {2, 6, 2};  // transposed
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/shapes") && has(e, "2 x 6 x 2") && has(e, "expected 2 x 2 x 6")) << e.what();
  }
  {
    H5Content c;
    c.damping = {0.01};  // one value for two modes
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/damping_ratio") && has(e, "expected 2")) << e.what();
  }
  {
    H5Content c;
    c.names = {"a", "a"};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/nodes/names") && has(e, "duplicate node name 'a'")) << e.what();
  }
  {
    H5Content c;
    c.frequency = {0.0, 2.0};  // a rigid mode left in
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/frequency") && has(e, "mode 1") && has(e, "> 0")) << e.what();
  }
  {
    H5Content c;
    c.damping = {0.01, -0.02};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/damping_ratio") && has(e, "mode 2") && has(e, ">= 0")) << e.what();
  }
  {
    H5Content c;
    c.shapes[7] = std::nan("");
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/shapes") && has(e, "not finite")) << e.what();
  }
  {
    H5Content c;
    c.with_modal_mass = true;
    c.translation_units = "1";
    c.rotation_units = "rad/m";
    c.modal_mass = {4.0, 0.0};
    const InputError e = read_error(write_h5(c));
    EXPECT_TRUE(has(e, "/modes/modal_mass") && has(e, "mode 2") && has(e, "> 0")) << e.what();
  }
  {  // inline nodes beside an HDF5 set
    StationModalSpec m;
    m.nodes.push_back({"x", Vec3::Zero()});
    const InputError e = read_error(write_h5(H5Content()), m);
    EXPECT_TRUE(has(e, "station.nodes") && has(e, "CSV")) << e.what();
  }
  {
    const std::string p = (dir() / "not_hdf5.h5").string();
    std::ofstream(p) << "mode,frequency\n";
    const InputError e = read_error(p);
    EXPECT_TRUE(has(e, "not an HDF5 file")) << e.what();
  }
  {
    const InputError e = read_error((dir() / "absent.h5").string());
    EXPECT_TRUE(has(e, "cannot be opened")) << e.what();
  }
  {
    const InputError e = read_error((dir() / "modes.txt").string());
    EXPECT_TRUE(has(e, ".h5") && has(e, ".csv")) << e.what();
  }
}

// ------------------------------------------------------------ CSV

const char* kHeader =
    "mode,frequency [Hz],damping_ratio [1],modal_mass [kg],node,translation_x [1],translation_y [1],translation_z [1],"
    "rotation_x [rad/m],rotation_y [rad/m],rotation_z [rad/m]\n";

std::string write_csv(const std::string& text, const std::string& name = "modes.csv") {
  const std::string path = (dir() / name).string();
  std::ofstream(path) << text;
  return path;
}

StationModalSpec two_nodes() {
  StationModalSpec m;
  m.nodes.push_back({"rack_site_a", Vec3(10, 2, 0)});
  m.nodes.push_back({"pump", Vec3(-5, 0, 1.5)});
  return m;
}

TEST(StationModesFileCsv, ShapesDividedBySqrtModalMass) {
  const std::string text = std::string("# an illustrative set\n") + kHeader +
                           "1,0.5,0.01,4,rack_site_a,0.2,0,0.4,0,0.02,0\n"
                           "1,0.5,0.01,4,pump,-0.2,0,0,0,0,0.006\n"
                           "\n"
                           "2,2.0,0.02,100,pump,0,0,-0.1,0,-0.005,0\n";
  StationModalSpec m = two_nodes();
  read_station_modes_file(write_csv(text), "scene.yaml", 7, m);
  ASSERT_EQ(m.modes.size(), 2u);
  EXPECT_DOUBLE_EQ(m.modes[0].frequency, 0.5);
  EXPECT_DOUBLE_EQ(m.modes[1].damping_ratio, 0.02);
  ASSERT_EQ(m.modes[0].shape.size(), 2u);
  EXPECT_NEAR((m.modes[0].shape[0] - v6(0.1, 0, 0.2, 0, 0.01, 0)).norm(), 0.0, 1e-16);
  EXPECT_NEAR((m.modes[0].shape[1] - v6(-0.1, 0, 0, 0, 0, 0.003)).norm(), 0.0, 1e-16);
  // a node not listed for a mode has zero shape
  EXPECT_EQ(m.modes[1].shape[0], Vec6::Zero());
  EXPECT_NEAR((m.modes[1].shape[1] - v6(0, 0, -0.01, 0, -0.0005, 0)).norm(), 0.0, 1e-16);
  // the nodes (names, positions) stay those of station.nodes
  EXPECT_EQ(m.nodes.size(), 2u);
  EXPECT_EQ(m.nodes[1].position, Vec3(-5, 0, 1.5));
}

TEST(StationModesFileCsv, UnitsFromTheHeader) {
  // columns in another order, mHz, deg/m, slug
  const std::string text =
      "node,mode,modal_mass [slug],frequency [mHz],damping_ratio [1],rotation_x [deg/m],rotation_y [deg/m],"
      "rotation_z [deg/m],translation_x [m/m],translation_y [1],translation_z [1]\n"
      "pump,1,1,800,0.005,10,0,0,1,0,0\n";
  StationModalSpec m = two_nodes();
  read_station_modes_file(write_csv(text), "scene.yaml", 7, m);
  ASSERT_EQ(m.modes.size(), 1u);
  EXPECT_DOUBLE_EQ(m.modes[0].frequency, 0.8);
  const double s = 1.0 / std::sqrt(14.59390293720636);
  EXPECT_NEAR(m.modes[0].shape[1](3), 10.0 * kPi / 180.0 * s, 1e-14);
  EXPECT_NEAR(m.modes[0].shape[1](0), s, 1e-14);
  EXPECT_EQ(m.modes[0].shape[0], Vec6::Zero());
}

TEST(StationModesFileCsv, Refusals) {
  const std::string row1 = "1,0.5,0.01,4,rack_site_a,0.2,0,0.4,0,0.02,0\n";
  struct Case {
    std::string text, want1, want2;
  };
  const std::string no_rot_unit =
      "mode,frequency [Hz],damping_ratio [1],modal_mass [kg],node,translation_x [1],translation_y [1],translation_z [1],"
      "rotation_x,rotation_y [rad/m],rotation_z [rad/m]\n";
  const std::string no_mass =
      "mode,frequency [Hz],damping_ratio [1],node,translation_x [1],translation_y [1],translation_z [1],"
      "rotation_x [rad/m],rotation_y [rad/m],rotation_z [rad/m]\n";
  const std::string bad_unit =
      "mode,frequency [Hertz],damping_ratio [1],modal_mass [kg],node,translation_x [1],translation_y [1],translation_z [1],"
      "rotation_x [rad/m],rotation_y [rad/m],rotation_z [rad/m]\n";
  const std::string wrong_dim =
      "mode,frequency [Hz],damping_ratio [1],modal_mass [N],node,translation_x [1],translation_y [1],translation_z [1],"
      "rotation_x [rad/m],rotation_y [rad/m],rotation_z [rad/m]\n";
  const std::vector<Case> cases = {
      {no_rot_unit + row1, "column 'rotation_x'", "no unit"},
      {no_mass + "1,0.5,0.01,rack_site_a,0.2,0,0.4,0,0.02,0\n", "no column 'modal_mass'", "columns:"},
      {bad_unit + row1, "column 'frequency'", "unknown unit 'Hertz'"},
      {wrong_dim + row1, "column 'modal_mass'", "'N'"},
      {std::string(kHeader) + row1 + "1,0.5,0.01,4,galley,0,0,0,0,0,0\n", "line 3, column 'node'", "'galley' is not a node"},
      {std::string(kHeader) + row1 + row1, "line 3", "given twice"},
      {std::string(kHeader) + row1 + "1,0.6,0.01,4,pump,0,0,0,0,0,0\n", "line 3, column 'frequency'", "line 2"},
      {std::string(kHeader) + row1 + "3,0.6,0.01,4,pump,0,0,0,0,0,0\n", "column 'mode'", "mode 2 is missing"},
      {std::string(kHeader) + "1,0.5,0.01,4,rack_site_a,0.2,x,0.4,0,0.02,0\n", "line 2, column 'translation_y'",
       "'x' is not a number"},
      {std::string(kHeader) + "1,0.5,0.01,4,rack_site_a,0.2,0,0.4,0,0.02\n", "line 2", "10 fields"},
      {std::string(kHeader) + "1.5,0.5,0.01,4,rack_site_a,0.2,0,0.4,0,0.02,0\n", "line 2, column 'mode'",
       "not a mode number"},
      {std::string(kHeader) + "1,0.5,0.01,0,rack_site_a,0.2,0,0.4,0,0.02,0\n", "line 2, column 'modal_mass'", "> 0"},
      {std::string(kHeader) + "1,-0.5,0.01,4,rack_site_a,0.2,0,0.4,0,0.02,0\n", "column 'frequency'", "> 0"},
      {std::string(kHeader), "line 1", "no rows"},
      {"", "line 0", "empty"},
  };
  for (const Case& c : cases) {
    const InputError e = read_error(write_csv(c.text), two_nodes());
    EXPECT_TRUE(has(e, c.want1) && has(e, c.want2)) << "want '" << c.want1 << "' and '" << c.want2 << "': " << e.what();
  }
  {  // no inline nodes
    const InputError e = read_error(write_csv(std::string(kHeader) + row1));
    EXPECT_TRUE(has(e, "station.nodes") && has(e, "empty")) << e.what();
  }
}

// ------------------------------------------------------------ the shipped set

// scenarios/station_modes.h5 and .csv (scripts/make_station_modes.py) hold the
// same set: 24 elastic modes in 0.1-5 Hz, damping 0.5-2 %, 14 nodes (two rack
// bay centres, an exercise device, a pump, two umbilicals, eight actuators).
TEST(StationModesFileShipped, HdfAndCsvHoldTheSameSet) {
  const std::string dir = std::string(ARISIM_SOURCE_DIR) + "/scenarios/";
  StationModalSpec h;
  read_station_modes_file(dir + "station_modes.h5", "flexible_station.yaml", 1, h);
  ASSERT_EQ(h.modes.size(), 24u);
  ASSERT_EQ(h.nodes.size(), 14u);
  EXPECT_EQ(h.nodes[0].name, "rack_site_a");
  EXPECT_EQ(h.nodes[1].name, "rack_site_b");
  EXPECT_EQ(h.nodes[2].name, "exercise");
  EXPECT_EQ(h.nodes[3].name, "pump");
  EXPECT_EQ(h.nodes[4].name, "umbilical_a");
  EXPECT_EQ(h.nodes[13].name, "aris_a_8");
  for (size_t k = 0; k < h.modes.size(); ++k) {
    EXPECT_GE(h.modes[k].frequency, 0.1);
    EXPECT_LE(h.modes[k].frequency, 5.0);
    EXPECT_GE(h.modes[k].damping_ratio, 0.005 - 1e-12);
    EXPECT_LE(h.modes[k].damping_ratio, 0.02 + 1e-12);
    if (k > 0) {
      EXPECT_GE(h.modes[k].frequency, h.modes[k - 1].frequency);
    }
  }
  StationModalSpec c;
  c.nodes = h.nodes;
  read_station_modes_file(dir + "station_modes.csv", "flexible_station.yaml", 1, c);
  ASSERT_EQ(c.modes.size(), h.modes.size());
  double scale = 0.0;
  for (const auto& m : h.modes)
    for (const auto& v : m.shape) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  for (size_t k = 0; k < h.modes.size(); ++k) {
    EXPECT_NEAR(c.modes[k].frequency, h.modes[k].frequency, 1e-11 * h.modes[k].frequency);
    EXPECT_NEAR(c.modes[k].damping_ratio, h.modes[k].damping_ratio, 1e-5 * h.modes[k].damping_ratio);
    for (size_t n = 0; n < h.nodes.size(); ++n)
      EXPECT_LT((c.modes[k].shape[n] - h.modes[k].shape[n]).cwiseAbs().maxCoeff(), 1e-9 * scale) << k << " " << n;
  }
}

}  // namespace
