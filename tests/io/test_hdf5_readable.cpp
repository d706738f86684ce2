// The run output reads itself: frames name their body, the attitude says one
// thing, numeric attributes are numeric, and /RACK/relative_position holds the
// sway relative to the station interface, checked against racks[i].sway_limit.
//
// Physics: a rack on a passive umbilical of stiffness k (at its CM, no orbital
// terms) in a station that accelerates at a constant a sits at the static
// offset -m a / k, which relative_position must read.
#include <gtest/gtest.h>

#include <fstream>

#include "arisim/io/recorder.hpp"
#include "common/cli_run.hpp"

using arisim::test::run_arisim_argv;

namespace {
bool has(const std::string& s, const std::string& p) { return s.find(p) != std::string::npos; }

constexpr double kMass = 800.0, kK = 1000.0, kA = 0.01;  // kg, N/m, m/s^2: offset m a / k = 8 mm

std::string write_scenario(const std::string& dir) {
  {
    std::ofstream csv(dir + "/accel.csv");  // a constant station acceleration along x from t = 0
    csv << "time,ax,ay,az\n0,0.01,0,0\n1,0.01,0,0\n";
  }
  const std::string path = dir + "/static_offset.yaml";
  std::ofstream y(path);
  y << "name: static_offset\n"
       "duration: 4 s\n"
       "orbit: {altitude: 400 km, eccentricity: 0}\n"
       "terms: {tidal_gravity: false, centripetal: false, coriolis: false, tangential: false,\n"
       "        gravity_gradient_torque: false, gravity_gradient_force: false, rotational_coupling: false,\n"
       "        external_forces: false}\n"
       "output: {rate: 10 Hz}\n"
       "station: {mode: prescribed, mass: 4e5 kg, inertia: {diagonal: [1e8, 1e8, 1e8], unit: kg*m^2}}\n"
       "racks:\n"
       "  - name: rack\n"
       "    mass: 800 kg\n"
       "    inertia: {diagonal: [250, 260, 110], unit: kg*m^2}\n"
       "    position: [0 m, 0 m, 0 m]\n"
       "    initial_offset: [-8 mm, 0 m, 0 m]   # the static offset -m a / k: the rack starts at rest there\n"
       "    sway_limit: 5 mm\n"
       "umbilicals:\n"
       "  - name: umbilical\n"
       "    rack: rack\n"
       "    k_translation: [1000 N/m, 1000 N/m, 1000 N/m]\n"
       "    k_rotation: [100 N*m/rad, 100 N*m/rad, 100 N*m/rad]\n"
       "    point: [0 m, 0 m, 0 m]\n"
       "    damping_ratio: 0.05\n"
       "disturbances:\n"
       "  station:\n"
       "    csv: {file: accel.csv, columns: [ax, ay, az], unit: m/s^2}\n"
       "points:\n"
       "  - {name: corner, body: rack, position: [0.1 m, 0.2 m, 0.3 m]}\n";
  return path;
}
}  // namespace

TEST(Hdf5Readable, RelativePositionReadsTheStaticOffsetAndTheSwayLimitIsFlagged) {
  const std::string dir = ::testing::TempDir();
  const std::string scen = write_scenario(dir), out = dir + "/static_offset.h5";
  const auto r = run_arisim_argv({"run", scen, "--no-progress", "-o", out});
  ASSERT_EQ(r.status, 0) << r.output();

  const Eigen::MatrixXd p = arisim::h5_read_matrix(out, "/rack/relative_position");
  const Eigen::MatrixXd q = arisim::h5_read_matrix(out, "/rack/relative_rotation");
  ASSERT_EQ(p.rows(), 41);
  ASSERT_EQ(p.cols(), 3);
  const double offset = kMass * kA / kK;  // 8 mm, the rack lagging behind the accelerating station
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    EXPECT_NEAR(p(i, 0), -offset, 1e-6 * offset) << "row " << i;
    EXPECT_NEAR(p(i, 1), 0.0, 1e-9) << "row " << i;
    EXPECT_NEAR(p(i, 2), 0.0, 1e-9) << "row " << i;
    EXPECT_LT(q.row(i).norm(), 1e-9) << "row " << i;
  }
  // the station itself moved x = a t^2 / 2 = 8 cm over 4 s: relative_position is not /rack/position
  const Eigen::MatrixXd sx = arisim::h5_read_matrix(out, "/station/position");
  EXPECT_GT((sx.row(sx.rows() - 1) - sx.row(0)).norm(), 0.07);

  // units and frames name their body; the attitude says one direction in both attributes
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/rack/relative_position", "units"), "m");
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/rack/relative_position", "frame"), "interface:rack");
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/rack/relative_rotation", "units"), "rad");
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/rack/specific_force_cm", "frame"), "body:rack");
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/station/angular_velocity", "frame"), "body:station");
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/rack/attitude", "frame"), "body:rack->LVLH");
  const std::string att = arisim::h5_read_string_attribute(out, "/rack/attitude", "description");
  EXPECT_TRUE(has(att, "rotates body:rack components into LVLH components")) << att;
  EXPECT_FALSE(has(att, "LVLH->body")) << att;

  // numeric attributes are numeric
  const std::vector<double> pos = arisim::h5_read_numbers_attribute(out, "/points/corner", "position_body_m");
  ASSERT_EQ(pos.size(), 3u);
  EXPECT_DOUBLE_EQ(pos[0], 0.1);
  EXPECT_DOUBLE_EQ(pos[1], 0.2);
  EXPECT_DOUBLE_EQ(pos[2], 0.3);
  EXPECT_EQ(arisim::h5_read_number_attribute(out, "/rack/relative_position", "sway_limit").value_or(-1), 0.005);
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/rack/relative_position", "sway_limit_units"), "m");
  EXPECT_NEAR(arisim::h5_read_number_attribute(out, "/rack/relative_position", "max_norm").value_or(-1), offset,
              1e-6 * offset);

  // 8 mm against a 5 mm sway space: flagged on every sample, in the file and on stderr
  EXPECT_EQ(arisim::h5_read_number_attribute(out, "/rack/relative_position", "sway_limit_exceeded").value_or(-1), 1.0);
  EXPECT_EQ(arisim::h5_read_number_attribute(out, "/rack/relative_position", "sway_limit_exceeded_samples").value_or(-1),
            41.0);
  EXPECT_TRUE(has(r.err, "rack 'rack' leaves its sway space")) << r.err;
  // the CSV at 1 s spacing is coarser than the 10 Hz output: said so
  EXPECT_TRUE(has(r.err, "interpolated")) << r.err;

  // a sway space of 1 cm holds it: not exceeded, no warning
  const auto ok = run_arisim_argv({"run", scen, "--no-progress", "-o", out, "--set", "racks[0].sway_limit=1 cm"});
  ASSERT_EQ(ok.status, 0) << ok.output();
  EXPECT_EQ(arisim::h5_read_number_attribute(out, "/rack/relative_position", "sway_limit_exceeded").value_or(-1), 0.0);
  EXPECT_FALSE(has(ok.err, "sway space")) << ok.err;
}

TEST(Hdf5Readable, ArisAttributesCarryUnits) {
  const std::string out = ::testing::TempDir() + "/aris_units.h5";
  const auto r = run_arisim_argv({"run", std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml", "--duration",
                                  "0.2", "--no-progress", "-o", out});
  ASSERT_EQ(r.status, 0) << r.output();
  EXPECT_TRUE(arisim::h5_read_number_attribute(out, "/aris", "saturated_samples").has_value());
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/aris", "saturated_samples_units"), "1 (a count of output samples)");
  EXPECT_TRUE(arisim::h5_read_number_attribute(out, "/aris", "sample_rate").has_value());
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/aris", "sample_rate_units"), "Hz");
  EXPECT_EQ(arisim::h5_read_string_attribute(out, "/aris/actuator_force", "units"), "N");
}
