// disturbances.forces[i].shape: harmonics in a scenario file: what the loader
// reads (SI values), what it refuses (FILE:LINE: KEY: REASON), and the
// sampling check, where the highest harmonic is the excitation that counts.
#include "arisim/scenario/check_sampling.hpp"
#include "arisim/scenario/scenario_json.hpp"
#include "test_support.hpp"

using namespace arisim;
using arisim::test::contains;

namespace {

std::string with_force(const std::string& force, const std::string& rate = "100 Hz") {
  return std::string(
             "name: h\n"                                                   // 1
             "orbit: {altitude: 400 km}\n"                                 // 2
             "output: {rate: ") + rate + "}\n"                             // 3
         "racks:\n"                                                        // 4
         "  - name: rack\n"                                                // 5
         "    mass: 800 kg\n"                                              // 6
         "    inertia: {diagonal: [250, 260, 110], unit: kg*m^2}\n"        // 7
         "disturbances:\n"                                                 // 8
         "  forces:\n"                                                     // 9
         "    - name: exercise\n"                                          // 10
         "      direction: [0, 0, 1]\n"                                    // 11
         + force;                                                          // 12 ...
}

const char* kGood =
    "      shape: harmonics\n"                                            // 12
    "      frequency: 1.2 Hz\n"                                           // 13
    "      harmonics:\n"                                                  // 14
    "        - {amplitude: 40 N, phase: 0 rad}\n"                         // 15
    "        - {amplitude: 3 lbf, phase: 90 deg}\n"                       // 16
    "        - {amplitude: 5 N}\n"                                        // 17
    "      ramp: 5 s\n";                                                  // 18

}  // namespace

TEST(HarmonicsInput, LoadsInSi) {
  const Scenario s = load_scenario_text(with_force(kGood), "h.yaml");
  ASSERT_EQ(s.forces.size(), 1u);
  const PointForceSpec& f = s.forces[0];
  EXPECT_EQ(f.shape, ForceShape::Harmonics);
  EXPECT_DOUBLE_EQ(f.frequency, 1.2);
  EXPECT_DOUBLE_EQ(f.ramp, 5.0);
  ASSERT_EQ(f.harmonics.size(), 3u);
  EXPECT_DOUBLE_EQ(f.harmonics[0].amplitude, 40.0);
  EXPECT_NEAR(f.harmonics[1].amplitude, 3 * 4.4482216152605, 1e-12);  // lbf -> N
  EXPECT_NEAR(f.harmonics[1].phase, 1.5707963267948966, 1e-15);       // deg -> rad
  EXPECT_EQ(f.harmonics[2].phase, 0.0);                               // default
  // in the resolved JSON
  const std::string j = scenario_to_json(s);
  EXPECT_TRUE(contains(j, "\"harmonics\"")) << j;
  EXPECT_TRUE(contains(j, "\"shape\": \"harmonics\"")) << j;
}

TEST(HarmonicsInput, Refusals) {
  struct Case {
    std::string force, key, why;
    int line;
  };
  const std::vector<Case> cases = {
      {"      shape: harmonics\n      amplitude: 1 N\n      frequency: 1 Hz\n      harmonics: [{amplitude: 1 N}]\n",
       "disturbances.forces[0].amplitude", "give each harmonic its amplitude", 13},
      {"      shape: harmonics\n      frequency: 1 Hz\n      phase: 1 rad\n      harmonics: [{amplitude: 1 N}]\n",
       "disturbances.forces[0].phase", "give each harmonic its phase", 14},
      {"      shape: harmonics\n      harmonics: [{amplitude: 1 N}]\n", "disturbances.forces[0].frequency",
       "fundamental", 10},
      {"      shape: harmonics\n      frequency: 1 Hz\n", "disturbances.forces[0].harmonics", "{amplitude, phase}", 10},
      {"      shape: harmonics\n      frequency: 1 Hz\n      harmonics: []\n", "disturbances.forces[0].harmonics",
       "at least one harmonic", 14},
      {"      shape: harmonics\n      frequency: 1 Hz\n      harmonics: [{phase: 1 rad}]\n",
       "disturbances.forces[0].harmonics[0].amplitude", "", 14},
      {"      shape: harmonics\n      frequency: 1 Hz\n      harmonics: [{amplitude: 1}]\n",
       "disturbances.forces[0].harmonics[0].amplitude", "unit", 14},
      {"      shape: sine\n      amplitude: 1 N\n      frequency: 1 Hz\n      harmonics: [{amplitude: 1 N}]\n",
       "disturbances.forces[0].harmonics", "shape: harmonics", 15},
  };
  for (const Case& c : cases) {
    const InputError e = test::load_error(with_force(c.force), {}, "h.yaml");
    EXPECT_EQ(e.file, "h.yaml") << e.what();
    EXPECT_EQ(e.key, c.key) << e.what();
    EXPECT_TRUE(contains(e.reason, c.why)) << c.why << ": " << e.what();
    if (c.line > 0 && e.key != "disturbances.forces[0].frequency" && e.key != "disturbances.forces[0].harmonics[0].amplitude") {
      EXPECT_EQ(e.line, c.line) << e.what();
    }
  }
}

// The highest harmonic is the excitation the output rate must resolve: 3 x 20 Hz
// at 100 Hz output is refused at the third harmonic; 2 harmonics (40 Hz) pass.
TEST(HarmonicsInput, SamplingCheckCountsTheHighestHarmonic) {
  const std::string three =
      "      shape: harmonics\n      frequency: 20 Hz\n      harmonics:\n"   // 12-14
      "        - {amplitude: 1 N}\n        - {amplitude: 1 N}\n"            // 15-16
      "        - {amplitude: 1 N}\n";                                        // 17
  const Scenario s = load_scenario_text(with_force(three), "h.yaml");
  try {
    check_sampling(s);
    ADD_FAILURE() << "60 Hz at 100 Hz output is not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key, "disturbances.forces[0].harmonics[2]") << e.what();
    EXPECT_EQ(e.line, 17) << e.what();
    EXPECT_TRUE(contains(e.reason, "60 Hz")) << e.what();
    EXPECT_TRUE(contains(e.reason, "alias to 40 Hz")) << e.what();
  }
  const std::string two = "      shape: harmonics\n      frequency: 20 Hz\n      harmonics: [{amplitude: 1 N}, {amplitude: 1 N}]\n";
  EXPECT_NO_THROW(check_sampling(load_scenario_text(with_force(two), "h.yaml")));
  EXPECT_NO_THROW(check_sampling(load_scenario_text(with_force(three, "150 Hz"), "h.yaml")));
}
