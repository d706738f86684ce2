// The shipped scenarios in scenarios/ load, and their numbers are the thesis's.
#include <cmath>

#include "test_support.hpp"
#include "common/thesis_units.hpp"

using namespace arisim;
using arisim::test::kFt;
using arisim::test::kLbf;
using arisim::test::kSlug;

namespace {

constexpr double kPi = 3.14159265358979323846;

Scenario shipped(const std::string& name) {
  return load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/" + name);
}

// The SIM_BSLN rack and its umbilical, common to every shipped scenario.
void expect_baseline_rack(const Scenario& s) {
  ASSERT_EQ(s.racks.size(), 1u);
  const RackSpec& r = s.racks[0];
  EXPECT_EQ(r.name, "rack");
  EXPECT_NEAR(r.mass, 54.916 * kSlug, 1e-10);
  EXPECT_NEAR(r.inertia(0, 0), 183 * kSlug * kFt * kFt, 1e-9);
  EXPECT_NEAR(r.inertia(1, 2), -7.1478 * kSlug * kFt * kFt, 1e-12);
  EXPECT_NEAR(r.inertia(2, 1), r.inertia(1, 2), 0.0);
  EXPECT_NEAR(r.position.y(), 3.0, 0.0);
  EXPECT_NEAR(s.station.mass, 4.0e5, 0.0);
  EXPECT_NEAR(s.station.inertia(1, 1), 0.91e8, 0.0);
  EXPECT_NEAR(s.station.attitude(1), -3 * kPi / 180, 1e-15);
  EXPECT_NEAR(s.orbit.semi_major_axis, kEarthRadius + 400e3, 1e-6);
  ASSERT_TRUE(s.points.size() == 1u);
  EXPECT_EQ(s.points[0].name, "experiment");
  EXPECT_NEAR(s.points[0].position.z(), 3.17 * kFt, 1e-15);
}

void expect_baseline_umbilical(const Scenario& s) {
  ASSERT_EQ(s.umbilicals.size(), 1u);
  const UmbilicalSpec& u = s.umbilicals[0];
  EXPECT_EQ(u.rack, "rack");
  EXPECT_NEAR(u.stiffness(0, 0), 86.4 * kLbf / kFt, 1e-10);
  EXPECT_NEAR(u.stiffness(2, 2), 104.4 * kLbf / kFt, 1e-10);
  EXPECT_NEAR(u.stiffness(4, 4), 109.27 * kLbf * kFt, 1e-10);
  EXPECT_NEAR(u.stiffness(5, 5), 78.56 * kLbf * kFt, 1e-10);
  EXPECT_EQ(u.stiffness(0, 4), 0.0);
  EXPECT_NEAR(u.point.z(), -2.42 * kFt, 1e-15);
  ASSERT_TRUE(u.damping_ratio.has_value());
  EXPECT_DOUBLE_EQ(*u.damping_ratio, 0.015);
  EXPECT_EQ(u.preload, PreloadMode::Spring);
}

}  // namespace

TEST(Shipped, BaselinePassive) {
  const Scenario s = shipped("baseline_passive.yaml");
  EXPECT_EQ(s.name, "baseline_passive");
  expect_baseline_rack(s);
  expect_baseline_umbilical(s);
  EXPECT_EQ(s.station.mode, StationMode::Prescribed);
  EXPECT_DOUBLE_EQ(s.duration, 100.0);
  EXPECT_DOUBLE_EQ(s.output.rate, 100.0);
  ASSERT_EQ(s.station_motion.sines.size(), 1u);
  EXPECT_NEAR(s.station_motion.sines[0].amplitude, 0.1 * kMicroG, 1e-20);
  EXPECT_DOUBLE_EQ(s.station_motion.sines[0].frequency, 0.1);
  EXPECT_DOUBLE_EQ(s.station_motion.sines[0].axis.x(), 1.0);
  EXPECT_TRUE(s.disturbers.empty());
}

TEST(Shipped, RotatingDisturber) {
  const Scenario s = shipped("rotating_disturber.yaml");
  expect_baseline_rack(s);
  expect_baseline_umbilical(s);
  ASSERT_EQ(s.disturbers.size(), 1u);
  const DisturberSpec& d = s.disturbers[0];
  EXPECT_EQ(d.body, "rack");
  EXPECT_NEAR(d.speed, 20 * kPi, 1e-12);         // 600 rpm = 10 Hz
  EXPECT_NEAR(d.imbalance_mass, 0.01, 1e-15);    // 0.5 % of 2 kg (Appendix C)
  EXPECT_NEAR(d.eccentricity, 0.0005, 1e-15);    // 0.5 % of 0.1 m
  EXPECT_NEAR(d.position.x(), 1.75 * kFt, 1e-15);
  EXPECT_TRUE(s.station_motion.sines.empty());
}

TEST(Shipped, StationDisturber) {
  const Scenario s = shipped("station_disturber.yaml");
  expect_baseline_rack(s);
  EXPECT_EQ(s.station.mode, StationMode::Free);
  EXPECT_DOUBLE_EQ(s.station.attitude_kp(2), 1e4);
  EXPECT_DOUBLE_EQ(s.station.attitude_kd(0), 1.4e6);
  ASSERT_EQ(s.disturbers.size(), 1u);
  const DisturberSpec& d = s.disturbers[0];
  EXPECT_EQ(d.body, "station");
  EXPECT_NEAR(d.speed, 6 * kPi, 1e-12);  // 3 Hz = 3 rev/s
  EXPECT_NEAR(d.imbalance_mass, 0.25, 1e-15);
  EXPECT_NEAR(d.eccentricity, 0.0015, 1e-15);
  EXPECT_DOUBLE_EQ(d.position.y(), 3.5);
}

TEST(Shipped, FreeDrift) {
  const Scenario s = shipped("free_drift.yaml");
  expect_baseline_rack(s);
  EXPECT_TRUE(s.umbilicals.empty());
  EXPECT_DOUBLE_EQ(s.racks[0].initial_velocity.x(), 0.001);
  EXPECT_DOUBLE_EQ(s.racks[0].initial_velocity.z(), 0.0005);
  EXPECT_DOUBLE_EQ(s.output.rate, 1.0);
  const double period = 2 * kPi * std::sqrt(std::pow(s.orbit.semi_major_axis, 3) / s.orbit.mu);
  EXPECT_NEAR(s.duration, period, 0.5);  // one orbit
}

TEST(Shipped, OverridesOnShippedFile) {
  const Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_passive.yaml",
                                   {"racks[0].mass=30 slug", "umbilicals[0].damping_ratio=0.05"});
  EXPECT_NEAR(s.racks[0].mass, 30 * kSlug, 1e-12);
  EXPECT_DOUBLE_EQ(*s.umbilicals[0].damping_ratio, 0.05);
}
