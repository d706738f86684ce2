// scenario.hpp is plain data: the arisim headers it reaches (transitively) are
// only the enums and the controller spec, which include no LTI toolkit and no
// controller class; every block of the controller spec is coefficient data.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "arisim/scenario/scenario.hpp"

namespace {

std::vector<std::string> arisim_includes(const std::string& header) {
  std::ifstream in(std::string(ARISIM_SOURCE_DIR) + "/include/arisim/" + header);
  EXPECT_TRUE(in.good()) << header;
  std::vector<std::string> out;
  const std::regex inc(R"re(^\s*#\s*include\s*["<]arisim/([^">]+)[">])re");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, inc)) out.push_back(m[1]);
  return out;
}

}  // namespace

TEST(ScenarioPlainData, ScenarioHeaderReachesNoControllerOrLtiHeader) {
  std::set<std::string> seen;
  std::vector<std::string> todo = {"scenario/scenario.hpp"};
  while (!todo.empty()) {
    const std::string h = todo.back();
    todo.pop_back();
    if (!seen.insert(h).second) continue;
    for (const auto& i : arisim_includes(h)) todo.push_back(i);
  }
  const std::set<std::string> allowed = {"scenario/scenario.hpp", "scenario/enums.hpp", "aris/controller_spec.hpp"};
  EXPECT_EQ(seen, allowed);
}

TEST(ScenarioPlainData, ControllerSpecBlocksAreCoefficientData) {
  using arisim::aris::TfSpec;
  static_assert(std::is_same<decltype(arisim::aris::ArisControllerSpec::elliptic), TfSpec>::value, "");
  static_assert(std::is_same<decltype(arisim::aris::ArisControllerSpec::accel_comp), TfSpec>::value, "");
  static_assert(std::is_same<decltype(arisim::aris::ArisControllerSpec::pk_mass), arisim::aris::PkMass>::value, "");
  const arisim::aris::ArisControllerSpec c;
  // the thesis readings (docs/aris.md Sec. 3): 3840/(s^2+113.1 s+3840), 20 (s+0.1)(s+0.4)/((s+0.04)^2 (s+0.628))
  EXPECT_FALSE(c.elliptic.zpk);
  EXPECT_EQ(c.elliptic.num, std::vector<double>({3840.0}));
  EXPECT_EQ(c.elliptic.den, std::vector<double>({1.0, 113.1, 3840.0}));
  EXPECT_TRUE(c.accel_comp.zpk);
  ASSERT_EQ(c.accel_comp.zeros.size(), 2u);
  ASSERT_EQ(c.accel_comp.poles.size(), 3u);
  EXPECT_EQ(c.accel_comp.zeros[0], std::complex<double>(-0.1, 0.0));
  EXPECT_EQ(c.accel_comp.poles[2], std::complex<double>(-0.628, 0.0));
  EXPECT_EQ(c.accel_comp.gain, 20.0);
  // one loop gain and one stiffness-compensation target (aris.loop_gain, aris.target_frequency)
  EXPECT_EQ(c.loop_gain, 1.0);
  EXPECT_EQ(c.pk_omega, 1.4);
}
