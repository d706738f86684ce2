// validate and run refuse an excitation at or above the output Nyquist
// frequency (exit 2, "Nyquist", the key), and run it with output.allow_aliasing.
#include <gtest/gtest.h>

#include <filesystem>

#include "arisim/io/recorder.hpp"
#include "common/cli_run.hpp"

using arisim::test::run_arisim_argv;

namespace {
const std::string kScenario = std::string(ARISIM_SOURCE_DIR) + "/scenarios/rotating_disturber.yaml";
bool has(const std::string& s, const std::string& p) { return s.find(p) != std::string::npos; }
}  // namespace

TEST(Nyquist, EightyHertzFanAtOneHundredHertzExitsTwoInValidateAndRun) {
  const std::vector<std::string> fan80 = {"--set", "disturbers[0].speed=80 Hz", "--set", "output.rate=100 Hz"};
  std::vector<std::string> v = {"validate", kScenario};
  v.insert(v.end(), fan80.begin(), fan80.end());
  const auto rv = run_arisim_argv(v);
  EXPECT_EQ(rv.status, 2) << rv.output();
  EXPECT_TRUE(has(rv.err, "Nyquist")) << rv.err;
  EXPECT_TRUE(has(rv.err, "disturbers[0].speed")) << rv.err;
  EXPECT_TRUE(has(rv.err, "160 Hz")) << rv.err;

  const std::string out = ::testing::TempDir() + "/fan80.h5";
  std::filesystem::remove(out);  // from an earlier run of this test
  std::vector<std::string> r = {"run", kScenario, "--duration", "0.5", "--no-progress", "-o", out};
  r.insert(r.end(), fan80.begin(), fan80.end());
  const auto rr = run_arisim_argv(r);
  EXPECT_EQ(rr.status, 2) << rr.output();
  EXPECT_TRUE(has(rr.err, "Nyquist")) << rr.err;
  EXPECT_TRUE(has(rr.err, "disturbers[0].speed")) << rr.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written for a refused run";

  // the opt-in: it runs, and says that the fan is aliased
  r.insert(r.end(), {"--set", "output.allow_aliasing=true"});
  const auto ok = run_arisim_argv(r);
  EXPECT_EQ(ok.status, 0) << ok.output();
  EXPECT_TRUE(has(ok.err, "aliased at 20 Hz")) << ok.err;
  EXPECT_EQ(arisim::h5_read_number_attribute(out, "/", "complete").value_or(-1), 1.0);
  v.insert(v.end(), {"--set", "output.allow_aliasing=true"});
  const auto vok = run_arisim_argv(v);
  EXPECT_EQ(vok.status, 0) << vok.output();
  EXPECT_TRUE(has(vok.err, "aliased at 20 Hz")) << vok.err;
}

// The aliased case, run with its opt-in, is exactly the silent wrong answer the
// check exists for: analyze then sees the 80 Hz fan in the 20 Hz band, flags it
// as exceeding, and --check makes the exit status say so (1).  A 20 kg rotor
// (m_p e Omega^2 = 12.6 N at 80 Hz) puts about 1600 ug in the 19.95 Hz band
// against its 359 ug limit.
TEST(Nyquist, AliasedFanRunWithItsOptInFailsAnalyzeCheck) {
  const std::string out = ::testing::TempDir() + "/fan80_check.h5";
  std::filesystem::remove(out);
  const auto ok = run_arisim_argv({"run", kScenario, "--duration", "20 s", "--no-progress", "-o", out, "--set",
                                   "disturbers[0].speed=80 Hz", "--set", "output.rate=100 Hz", "--set",
                                   "output.allow_aliasing=true", "--set", "disturbers[0].rotor_mass=20 kg"});
  ASSERT_EQ(ok.status, 0) << ok.output();
  const auto a = run_arisim_argv({"analyze", out, "--signal", "/rack/specific_force_cm", "--segment", "10 s",
                                  "--check", "--json", "--no-write"});
  EXPECT_EQ(a.status, 1) << a.output();
  EXPECT_TRUE(has(a.out, "\"exceeds\": true") || has(a.out, "\"exceeds\":true")) << a.out.substr(0, 2000);
  // the band that exceeds is the alias (20 Hz), not the fan's own 80 Hz, which 100 Hz sampling cannot show
  const auto txt = run_arisim_argv({"analyze", out, "--signal", "/rack/specific_force_cm", "--segment", "10 s",
                                    "--no-write"});
  EXPECT_EQ(txt.status, 0) << txt.output();
  EXPECT_TRUE(has(txt.out, "EXCEEDS")) << txt.out;
}
