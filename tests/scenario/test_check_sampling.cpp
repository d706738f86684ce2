// The sampling check (scenario/check_sampling.hpp): an excitation at or above
// the output Nyquist frequency is refused with its key, its frequency and the
// output rate that resolves it, unless output.allow_aliasing.
#include <fstream>

#include "arisim/scenario/check_sampling.hpp"
#include "test_support.hpp"

using namespace arisim;
using arisim::test::contains;

namespace {
// A rack with an 80 Hz fan recorded at 100 Hz; the speed on line 11.
const char* kFan80 =
    "name: fan80\n"                                                     // 1
    "orbit: {altitude: 400 km}\n"                                       // 2
    "output: {rate: 100 Hz}\n"                                          // 3
    "racks:\n"                                                          // 4
    "  - name: rack\n"                                                  // 5
    "    mass: 800 kg\n"                                                // 6
    "    inertia: {diagonal: [250, 260, 110], unit: kg*m^2}\n"          // 7
    "disturbers:\n"                                                     // 8
    "  - name: fan\n"                                                   // 9
    "    imbalance_mass: 10 g\n"                                        // 10
    "    speed: 80 Hz\n"                                                // 11
    "    eccentricity: 0.5 mm\n";                                       // 12

InputError sampling_error(const Scenario& s) {
  try {
    check_sampling(s);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", -1, "", "");
}
}  // namespace

TEST(SamplingCheck, EightyHertzFanAtOneHundredHertzIsRefusedWithKeyLineAndFix) {
  const Scenario s = load_scenario_text(kFan80, "fan80.yaml");
  const InputError e = sampling_error(s);
  EXPECT_EQ(e.file, "fan80.yaml");
  EXPECT_EQ(e.line, 11);
  EXPECT_EQ(e.key, "disturbers[0].speed");
  EXPECT_TRUE(contains(e.reason, "Nyquist")) << e.what();
  EXPECT_TRUE(contains(e.reason, "80 Hz")) << e.what();
  EXPECT_TRUE(contains(e.reason, "50 Hz")) << e.what();                // the Nyquist frequency
  EXPECT_TRUE(contains(e.reason, "alias to 20 Hz")) << e.what();       // where it would show up
  EXPECT_TRUE(contains(e.reason, "just above 160 Hz")) << e.what();    // the smallest rate that resolves it
  EXPECT_TRUE(contains(e.reason, "output.allow_aliasing")) << e.what();
  // 170 Hz resolves it: no error, no note
  EXPECT_TRUE(check_sampling(load_scenario_text(kFan80, "fan80.yaml", {"output.rate=170 Hz"})).empty());
  // exactly at Nyquist (160 Hz output): refused
  EXPECT_EQ(sampling_error(load_scenario_text(kFan80, "fan80.yaml", {"output.rate=160 Hz"})).key, "disturbers[0].speed");
}

TEST(SamplingCheck, OptInRecordsAliasedSamplesWithANote) {
  const Scenario s = load_scenario_text(kFan80, "fan80.yaml", {"output.allow_aliasing=true"});
  const std::vector<std::string> notes = check_sampling(s);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(contains(notes[0], "disturbers[0].speed")) << notes[0];
  EXPECT_TRUE(contains(notes[0], "aliased at 20 Hz")) << notes[0];
}

TEST(SamplingCheck, AValueFromSetIsReportedAsSuch) {
  const InputError e = sampling_error(load_scenario_text(kFan80, "fan80.yaml", {"disturbers[0].speed=4800 rpm"}));
  EXPECT_EQ(e.file, "");
  EXPECT_EQ(e.line, 0);
  EXPECT_EQ(e.key, "disturbers[0].speed");
}

TEST(SamplingCheck, EveryKnownExcitationIsChecked) {
  const std::string base = std::string(kFan80) +
                           "disturbances:\n"
                           "  station:\n"
                           "    sines: [{amplitude: 1 ug, frequency: 2 Hz}, {amplitude: 1 ug, frequency: 60 Hz}]\n"
                           "    random: [{psd_frequency: [1 Hz, 10 Hz], psd_value: {value: [1, 1], unit: ug^2/Hz}, f_max: 55 Hz}]\n"
                           "  forces: [{amplitude: 1 mN, frequency: 70 Hz}]\n";
  const Scenario s = load_scenario_text(base, "all.yaml", {"disturbers[0].speed=10 Hz"});
  const InputError e = sampling_error(s);
  EXPECT_EQ(e.key, "disturbances.station.sines[1].frequency");
  EXPECT_EQ(e.line, 15);  // the flow list of sines
  EXPECT_TRUE(contains(e.reason, "disturbances.station.random[0].f_max 55 Hz")) << e.what();
  EXPECT_TRUE(contains(e.reason, "disturbances.forces[0].frequency 70 Hz")) << e.what();
  EXPECT_TRUE(contains(e.reason, "just above 140 Hz")) << e.what();  // resolves all three
  EXPECT_EQ(check_sampling(load_scenario_text(base, "all.yaml", {"disturbers[0].speed=10 Hz", "output.rate=150 Hz"})).size(),
            0u);
  const std::vector<Excitation> x = known_excitations(s);
  ASSERT_EQ(x.size(), 5u);
  EXPECT_NEAR(x[0].frequency, 10.0, 1e-12);
}

TEST(SamplingCheck, CoarseCsvInputIsInterpolatedAndSaysSo) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream csv(dir + "/coarse.csv");
    csv << "time,ax,ay,az\n0,0,0,0\n0.5,1,0,0\n1.0,0,0,0\n";
  }
  const std::string text = std::string(kFan80) +
                           "disturbances:\n  station:\n    csv: {file: coarse.csv, columns: [ax, ay, az], unit: ug}\n";
  const Scenario s = load_scenario_text(text, dir + "/csv.yaml", {"disturbers[0].speed=10 Hz"});
  const std::vector<std::string> notes = check_sampling(s);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_TRUE(contains(notes[0], "interpolated")) << notes[0];
  EXPECT_TRUE(contains(notes[0], "0.5 s apart")) << notes[0];
  // output every 0.5 s: the CSV is not coarser (and a 0.1 Hz fan is below its 1 Hz Nyquist frequency)
  EXPECT_TRUE(check_sampling(load_scenario_text(text, dir + "/csv.yaml", {"disturbers[0].speed=0.1 Hz", "output.rate=2 Hz"}))
                  .empty());
}
