// The term study's station entries (station_feedback, station_local_rigidity):
// absent on a rigid station; on a flexible one each is the difference of two
// runs of the same assembly with only station.coupling or station.interface
// changed, the given scenario reused where it already is one of the two.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "arisim/analysis/term_study.hpp"
#include "arisim/model/check_buildable.hpp"
#include "arisim/scenario/loader.hpp"
#include "common/fixtures.hpp"

using namespace arisim;
using analysis::TermComparison;
using analysis::TermStudyPlan;

namespace {

const TermComparison* row(const TermStudyPlan& p, const std::string& name) {
  for (const auto& r : p.rows)
    if (r.name == name) return &r;
  return nullptr;
}

// A flexible station of one mode at the rack's node (the plan needs no model).
Scenario flexible(StationCoupling c, StationInterface i) {
  Scenario s = test::baseline();
  s.station.mode = StationMode::Flexible;
  s.station.flexible.nodes.push_back({"rack_site", s.racks[0].position});
  StationModeSpec m;
  m.frequency = 0.8;
  m.damping_ratio = 0.01;
  Vec6 phi = Vec6::Zero();
  phi(2) = 1e-2;
  m.shape.push_back(phi);
  s.station.flexible.modes.push_back(m);
  s.station.flexible.coupling = c;
  s.station.flexible.interface = i;
  return s;
}

// The variant differs from the base in the one switch only.
void expect_only_switch_differs(const Scenario& base, Scenario v) {
  v.station.flexible.coupling = base.station.flexible.coupling;
  v.station.flexible.interface = base.station.flexible.interface;
  EXPECT_EQ(scenario_to_json(v), scenario_to_json(base));
  ASSERT_EQ(v.station.flexible.modes.size(), base.station.flexible.modes.size());
  EXPECT_EQ(v.station.flexible.modes[0].shape[0], base.station.flexible.modes[0].shape[0]);
  EXPECT_EQ(v.station.flexible.nodes[0].name, base.station.flexible.nodes[0].name);
  EXPECT_EQ(v.station.mode, StationMode::Flexible);
}

}  // namespace

TEST(StationTerms, AbsentOnARigidStation) {
  for (StationMode mode : {StationMode::Prescribed, StationMode::Free}) {
    Scenario s = test::baseline();
    s.station.mode = mode;
    const TermStudyPlan p = analysis::term_study_plan(s);
    EXPECT_EQ(p.runs.size(), analysis::term_case_names().size() + 1);
    for (const auto& n : analysis::station_term_names()) EXPECT_EQ(row(p, n), nullptr) << n;
  }
  // and in a study that runs
  Scenario s = test::baseline();
  s.duration = 1.0;
  analysis::TermStudyOptions opt;
  opt.jobs = 2;
  const analysis::TermStudy st = analysis::run_term_study(s, opt);
  ASSERT_FALSE(st.rows.empty());
  for (const auto& r : st.rows) EXPECT_EQ(r.name.rfind("station_", 0), std::string::npos) << r.name;
  EXPECT_EQ(st.cases.size(), analysis::term_case_names().size() + 1);
}

TEST(StationTerms, TwoWayPerNodeBaseIsTheMinuendOfBoth) {
  const Scenario base = flexible(StationCoupling::TwoWay, StationInterface::PerNode);
  const TermStudyPlan p = analysis::term_study_plan(base);
  // the orbital terms as on a rigid station, then one extra run per entry
  ASSERT_EQ(p.runs.size(), analysis::term_case_names().size() + 3);
  const TermComparison* fb = row(p, "station_feedback");
  const TermComparison* lr = row(p, "station_local_rigidity");
  ASSERT_NE(fb, nullptr);
  ASSERT_NE(lr, nullptr);
  // two_way minus one_way: the given scenario (two-way) minus its one-way twin
  EXPECT_EQ(fb->minuend, 0u);
  const Scenario& one = p.runs[fb->subtrahend].scenario;
  EXPECT_EQ(one.station.flexible.coupling, StationCoupling::OneWay);
  EXPECT_EQ(one.station.flexible.interface, StationInterface::PerNode);
  EXPECT_FALSE(p.runs[fb->subtrahend].thesis_linear);
  expect_only_switch_differs(base, one);
  // per_node minus rigid_patch
  EXPECT_EQ(lr->minuend, 0u);
  const Scenario& patch = p.runs[lr->subtrahend].scenario;
  EXPECT_EQ(patch.station.flexible.interface, StationInterface::RigidPatch);
  EXPECT_EQ(patch.station.flexible.coupling, StationCoupling::TwoWay);
  expect_only_switch_differs(base, patch);
  EXPECT_NE(fb->subtrahend, lr->subtrahend);
  // each orbital row against the given scenario
  for (const auto& n : analysis::term_case_names()) {
    const TermComparison* r = row(p, n);
    ASSERT_NE(r, nullptr) << n;
    EXPECT_EQ(r->subtrahend, 0u);
    EXPECT_EQ(p.runs[r->minuend].name, n);
  }
  // run names are distinct (they name the case files)
  for (size_t i = 0; i < p.runs.size(); ++i)
    for (size_t j = i + 1; j < p.runs.size(); ++j) EXPECT_NE(p.runs[i].name, p.runs[j].name);
}

TEST(StationTerms, OneWayRigidPatchBaseIsTheSubtrahendOfBoth) {
  const Scenario base = flexible(StationCoupling::OneWay, StationInterface::RigidPatch);
  const TermStudyPlan p = analysis::term_study_plan(base);
  const TermComparison* fb = row(p, "station_feedback");
  const TermComparison* lr = row(p, "station_local_rigidity");
  ASSERT_NE(fb, nullptr);
  ASSERT_NE(lr, nullptr);
  // still two_way minus one_way, per_node minus rigid_patch: the sign does not follow the base
  EXPECT_EQ(fb->subtrahend, 0u);
  const Scenario& two = p.runs[fb->minuend].scenario;
  EXPECT_EQ(two.station.flexible.coupling, StationCoupling::TwoWay);
  EXPECT_EQ(two.station.flexible.interface, StationInterface::RigidPatch);  // the other switch as given
  expect_only_switch_differs(base, two);
  EXPECT_EQ(lr->subtrahend, 0u);
  const Scenario& per = p.runs[lr->minuend].scenario;
  EXPECT_EQ(per.station.flexible.interface, StationInterface::PerNode);
  EXPECT_EQ(per.station.flexible.coupling, StationCoupling::OneWay);
  expect_only_switch_differs(base, per);
}

TEST(StationTerms, MixedBaseReusesItOnceEach) {
  const Scenario base = flexible(StationCoupling::OneWay, StationInterface::PerNode);
  const TermStudyPlan p = analysis::term_study_plan(base);
  const TermComparison* fb = row(p, "station_feedback");
  const TermComparison* lr = row(p, "station_local_rigidity");
  ASSERT_NE(fb, nullptr);
  ASSERT_NE(lr, nullptr);
  EXPECT_EQ(fb->subtrahend, 0u);
  EXPECT_EQ(p.runs[fb->minuend].scenario.station.flexible.coupling, StationCoupling::TwoWay);
  EXPECT_EQ(lr->minuend, 0u);
  EXPECT_EQ(p.runs[lr->subtrahend].scenario.station.flexible.interface, StationInterface::RigidPatch);
  EXPECT_EQ(p.runs[lr->subtrahend].scenario.station.flexible.coupling, StationCoupling::OneWay);
  // the thesis's statements for the two entries (no number)
  EXPECT_EQ(analysis::station_term_names(), (std::vector<std::string>{"station_feedback", "station_local_rigidity"}));
}

// disturber_coupling swaps rotor bodies and prescribed forces; a disturber on a
// flexible station's node cannot be a rotor body, so it stays a force there and
// the case builds (it failed the whole study on the shipped flexible scenario).
TEST(StationTerms, DisturberCouplingKeepsANodeDisturberAForce) {
  const Scenario sc = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/flexible_station.yaml");
  ASSERT_EQ(sc.station.mode, StationMode::Flexible);
  const TermStudyPlan p = analysis::term_study_plan(sc);
  const analysis::TermRun* dc = nullptr;
  for (const auto& r : p.runs)
    if (r.name == "disturber_coupling") dc = &r;
  ASSERT_NE(dc, nullptr);
  bool on_node = false;
  for (size_t i = 0; i < sc.disturbers.size(); ++i)
    if (!sc.disturbers[i].node.empty()) {
      on_node = true;
      EXPECT_EQ(dc->scenario.disturbers[i].model, sc.disturbers[i].model) << sc.disturbers[i].name;
    }
  EXPECT_TRUE(on_node) << "the shipped case has a disturber on a station node";
  EXPECT_NO_THROW(check_buildable(dc->scenario));
}

// Two racks: the orbital terms get a row for each rack; the thesis model covers
// one rack, so thesis_linear has a row for that one only (the study failed on
// a second rack's missing dataset).
TEST(StationTerms, TwoRacksEachGetTheirRowsAndThesisOnlyItsRack) {
  Scenario s = test::baseline();
  s.duration = 1.0;
  RackSpec b = s.racks[0];
  b.name = "rack_b";
  b.position.y() = -b.position.y();
  s.racks.push_back(b);
  UmbilicalSpec u = s.umbilicals[0];
  u.name = "umbilical_b";
  u.rack = "rack_b";
  s.umbilicals.push_back(u);
  s.points.clear();
  analysis::TermStudyOptions opt;
  opt.jobs = 2;
  const analysis::TermStudy st = analysis::run_term_study(s, opt);
  auto rows_for = [&](const std::string& name, const std::string& sig) {
    return std::count_if(st.rows.begin(), st.rows.end(),
                         [&](const analysis::TermRow& r) { return r.name == name && r.signal == sig; });
  };
  EXPECT_EQ(rows_for("coriolis", "/" + s.racks[0].name + "/specific_force_cm"), 1);
  EXPECT_EQ(rows_for("coriolis", "/rack_b/specific_force_cm"), 1);
  EXPECT_EQ(rows_for("thesis_linear", "/" + s.racks[0].name + "/specific_force_cm"), 1);
  EXPECT_EQ(rows_for("thesis_linear", "/rack_b/specific_force_cm"), 0);
}
