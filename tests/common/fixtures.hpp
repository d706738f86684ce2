// The thesis's baseline heavy rack (Appendix B, SIM_BSLN.m) on the full
// umbilical set, built in code (SI), for the tests of every module.  The
// values are those of scenarios/baseline_passive.yaml, converted as the units
// module converts them; tests/scenario/test_fixtures.cpp checks that the two
// agree, so that the fixture cannot drift from the shipped scenario.
#pragma once

#include <cmath>

#include "arisim/scenario/scenario.hpp"
#include "common/thesis_units.hpp"

namespace arisim::test {

// The rack and its umbilical set (Appendix B).
constexpr double kMassSlug = 54.916;  // M_R [slug]
inline Mat3 baseline_inertia_si() {   // I_R about the rack CM, rack axes [kg m^2]
  Mat3 i;
  i << 183, -0.0076831, 0.11565, -0.0076831, 194.99, -7.1478, 0.11565, -7.1478, 81.279;
  return i * kSlugFt2;
}
inline Vec3 baseline_ktr_si() { return Vec3(86.4, 104.4, 104.4) * kLbfPerFt; }   // K_tr [N/m]
inline Vec3 baseline_ktor_si() { return Vec3(53.17, 109.27, 78.56) * kLbfFt; }   // K_tor [N m/rad]
inline Vec3 baseline_d_si() { return Vec3(-0.363, -0.342, -2.42) * kFt; }        // centroid d from the rack CM [m]
inline Vec3 baseline_rp_si() { return Vec3(1.75, 1.59, 3.17) * kFt; }            // science point r_p (experiment) [m]

// The orbit of scenarios/baseline_passive.yaml: circular, altitude 400 km.
inline OrbitSpec baseline_orbit() {
  OrbitSpec o;
  o.semi_major_axis = o.earth_radius + 400e3;
  o.eccentricity = 0.0;
  return o;
}

// The rack at the station CM on its umbilical set (damping ratio zeta for every
// mode), station prescribed at zero attitude, baseline orbit: the setting of
// the thesis's linear model.
inline Scenario baseline_scenario(double zeta = 0.015) {
  Scenario s;
  s.name = "baseline";
  s.orbit = baseline_orbit();
  RackSpec r;
  r.name = "rack";
  r.mass = kMassSlug * kSlug;
  r.inertia = baseline_inertia_si();
  r.position = Vec3::Zero();
  s.racks.push_back(r);
  UmbilicalSpec u;
  u.name = "umbilical";
  u.rack = "rack";
  u.point = baseline_d_si();
  u.stiffness.setZero();
  u.stiffness.block<3, 3>(0, 0) = baseline_ktr_si().asDiagonal();
  u.stiffness.block<3, 3>(3, 3) = baseline_ktor_si().asDiagonal();
  u.damping_ratio = zeta;
  u.preload = PreloadMode::Spring;
  s.umbilicals.push_back(u);
  return s;
}

// scenarios/baseline_passive.yaml without its disturbance and science point:
// the station prescribed at the illustrative TEA (-2, -3, 1) deg with its mass
// and inertia, the rack CM at (0, 3, 1.5) m from the station CM; 100 s, 10 Hz
// output (the shipped file has 100 Hz).
inline Scenario baseline() {
  Scenario s = baseline_scenario(0.015);
  s.name = "test_baseline";
  s.duration = 100.0;
  s.station.mode = StationMode::Prescribed;
  s.station.mass = 4.0e5;
  s.station.inertia = Vec3(1.02e8, 0.91e8, 1.64e8).asDiagonal();
  s.station.attitude = Vec3(-2.0, -3.0, 1.0) * M_PI / 180.0;
  s.racks[0].position = Vec3(0.0, 3.0, 1.5);
  s.output.rate = 10.0;
  return s;
}

}  // namespace arisim::test
