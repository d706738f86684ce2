// Small flexible stations built in code for the tests of the flexible station
// (station.mode: flexible) and of its frequency-domain views.
#pragma once

#include <utility>
#include <vector>

#include "arisim/scenario/scenario.hpp"
#include "common/fixtures.hpp"

namespace arisim::test {

// A free station of mass Ms with one node "site" at its CM and the given modes
// (frequency [Hz], mass-normalised translation shape along `axis` (0 x, 1 y,
// 2 z) at the node [kg^-1/2]; damping ratio `zeta` for each); one rack "rack"
// of mass m at the station CM on a diagonal umbilical at its CM (translation
// stiffness k on every axis, rotation 100 N m/rad), no preload; no orbital
// terms, no attitude control; integrator accuracy 1e-12.
inline Scenario one_node_station(double Ms, double m, double k, const std::vector<std::pair<double, double>>& modes,
                                 int axis = 2, double zeta = 0.0) {
  Scenario s;
  s.name = "flex_one_axis";
  s.orbit = baseline_orbit();
  TermSwitches& t = s.terms;
  t.tidal_gravity = t.centripetal = t.coriolis = t.tangential = false;
  t.gravity_gradient_torque = t.gravity_gradient_force = t.rotational_coupling = t.external_forces = false;
  s.station.mode = StationMode::Flexible;
  s.station.mass = Ms;
  s.station.inertia = Vec3(1e7, 1e7, 1e7).asDiagonal();
  s.station.flexible.nodes.push_back({"site", Vec3::Zero()});
  for (const auto& [f, phi] : modes) {
    StationModeSpec md;
    md.frequency = f;
    md.damping_ratio = zeta;
    md.shape.assign(1, Vec6::Zero());
    md.shape[0][axis] = phi;
    s.station.flexible.modes.push_back(md);
  }
  RackSpec r;
  r.name = "rack";
  r.mass = m;
  r.inertia = Vec3(200, 200, 100).asDiagonal();
  s.racks.push_back(r);
  UmbilicalSpec u;
  u.rack = "rack";
  u.stiffness = Mat6::Zero();
  u.stiffness.diagonal() << k, k, k, 100.0, 100.0, 100.0;
  u.preload = PreloadMode::None;
  s.umbilicals.push_back(u);
  s.integrator.accuracy = 1e-12;
  s.integrator.max_step = 0.05;
  s.output.rate = 20.0;
  return s;
}

}  // namespace arisim::test
