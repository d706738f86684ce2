// The resolved-scenario JSON read back with nlohmann: every number equals the
// Scenario's double bit for bit (matrices, controller polynomials, CSV samples).
#include <nlohmann/json.hpp>

#include <cstring>

#include "arisim/aris/controller.hpp"
#include "test_support.hpp"

using namespace arisim;
using nlohmann::json;

namespace {
const std::string kScenarios = std::string(ARISIM_SOURCE_DIR) + "/scenarios/";

bool same_bits(const json& j, double v) {
  if (!j.is_number()) return false;
  const double g = j.get<double>();
  return std::memcmp(&g, &v, sizeof g) == 0;
}

template <class M>
void expect_matrix(const json& j, const M& m, const std::string& what) {
  ASSERT_EQ(j.size(), static_cast<size_t>(m.rows())) << what;
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) EXPECT_TRUE(same_bits(j[r][c], m(r, c))) << what << "(" << r << "," << c << ")";
}

void expect_list(const json& j, const std::vector<double>& v, const std::string& what) {
  ASSERT_EQ(j.size(), v.size()) << what;
  for (size_t i = 0; i < v.size(); ++i) EXPECT_TRUE(same_bits(j[i], v[i])) << what << "[" << i << "]: " << j[i];
}
}  // namespace

TEST(JsonExact, BaselineArisNumbersReadBackBitEqual) {
  const Scenario s = load_scenario(kScenarios + "rme_high_gain.yaml");
  const json j = json::parse(scenario_to_json(s));
  EXPECT_TRUE(same_bits(j["duration"], s.duration));
  EXPECT_TRUE(same_bits(j["orbit"]["semi_major_axis"], s.orbit.semi_major_axis));
  EXPECT_TRUE(same_bits(j["orbit"]["mu"], s.orbit.mu));
  expect_matrix(j["station"]["inertia"], s.station.inertia, "station.inertia");
  for (size_t i = 0; i < s.racks.size(); ++i) {
    EXPECT_TRUE(same_bits(j["racks"][i]["mass"], s.racks[i].mass));
    expect_matrix(j["racks"][i]["inertia"], s.racks[i].inertia, "inertia");
    expect_list(j["racks"][i]["position"], {s.racks[i].position.x(), s.racks[i].position.y(), s.racks[i].position.z()},
                "position");
  }
  for (size_t i = 0; i < s.umbilicals.size(); ++i) {
    expect_matrix(j["umbilicals"][i]["stiffness"], s.umbilicals[i].stiffness, "stiffness");
    expect_matrix(j["umbilicals"][i]["damping"], s.umbilicals[i].damping, "damping");
  }
  ASSERT_EQ(s.aris.size(), 1u);
  const aris::ArisControllerSpec& c = s.aris[0].controller;
  const aris::TransferFunction comp = aris::transfer_function(c.accel_comp), ell = aris::transfer_function(c.elliptic);
  expect_list(j["aris"]["controller"]["accel_comp"]["num"], comp.num(), "accel_comp.num");
  expect_list(j["aris"]["controller"]["accel_comp"]["den"], comp.den(), "accel_comp.den");
  expect_list(j["aris"]["controller"]["elliptic"]["den"], ell.den(), "elliptic.den");
  EXPECT_TRUE(same_bits(j["aris"]["controller"]["pid"]["derivative_pole"], c.deriv_pole));
  EXPECT_TRUE(same_bits(j["aris"]["target_frequency"], s.aris[0].controller.pk_omega));
}

TEST(JsonExact, AbsentValuesAreNull) {
  const Scenario s = load_scenario(kScenarios + "baseline_passive.yaml", {"umbilicals[0].damping=[[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0],[0,0,0,0,0,0]]"});
  const json j = json::parse(scenario_to_json(s));
  EXPECT_TRUE(j["umbilicals"][0]["damping_ratio"].is_null());  // a matrix instead of a ratio
  EXPECT_TRUE(j["disturbances"]["station"]["csv"].is_null());
  EXPECT_FALSE(j.contains("aris"));
  EXPECT_FALSE(j["output"].contains("checkpoint_interval"));  // only when set
}
