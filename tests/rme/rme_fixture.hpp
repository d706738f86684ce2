// A temporary RME setup built in code (digest Sec. 4) until scenarios/rme_*.yaml
// exist: baseline_aris.yaml with the RME rack (M_R 27.6 slug, I_R), the
// measured aggregate stiffness Kmu (minimum umbilical, actuators included) as
// one umbilical at the CM with stiffness Kmu - K_act (so that the plant's
// K = K_umb + K_act = Kmu), actuator #8 failed, loop gain 2 (high gain).
// Not modelled here (no scenario keys yet): the CG decoupling and the RME pk zeros.
#pragma once

#include <string>

#include "arisim/aris/geometry.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/scenario/loader.hpp"

namespace arisim::test {

inline Mat6 rme_kmu_thesis_units() {
  Mat6 k;
  k << 64.5, 3.6, 2.6, 4.5, -194, 31, 3.6, 54.5, 0, 145, -12, -17, 2.6, 0, 49.2, -20, 11, 5, 4.5, 145, -20, 503, -29,
      -54, -194, -12, 11, -29, 662, -86, 31, -17, 5, -54, -86, 72.4;
  return k;
}

inline Scenario rme_fixture() {
  constexpr double kSlug = 14.5939029372, kFt = 0.3048;
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml",
                             {"aris.loop_gain=2", "aris.failed_actuators=[8]"});
  s.name = "rme_fixture";
  RackSpec& r = s.racks[0];
  r.mass = 27.6 * kSlug;
  r.inertia << 113, 2.7, 2, 2.7, 123, 5.7, 2, 5.7, 47;
  r.inertia *= kSlug * kFt * kFt;
  UmbilicalSpec& u = s.umbilicals[0];
  u.point = Vec3::Zero();
  u.stiffness.setZero();
  const Mat6 K_act = build_aris_setup(s).geometry.K_act;
  u.stiffness = aris::stiffness_from_thesis_units(rme_kmu_thesis_units()) - K_act;
  u.stiffness = 0.5 * (u.stiffness + u.stiffness.transpose()).eval();
  u.damping_ratio = 0.015;
  return s;
}

}  // namespace arisim::test
