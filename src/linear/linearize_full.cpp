// Linearisation of the full Simbody model and sine dwell on it; see
// include/arisim/linear/linearize_full.hpp and docs/linear-model.md.
#include "arisim/linear/linearize_full.hpp"
#include "arisim/linear/modes.hpp"

#include "arisim/elements/stiffness.hpp"
#include "arisim/elements/umbilical.hpp"
#include "arisim/error.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/orbital_force.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/json/json.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <mutex>

namespace arisim::linear {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr double kFt = 0.3048;

// Reordered DOF k (0-2 translation, 3-5 rotation) -> mobilizer q/u index of a
// Free or Bushing mobilizer (q = [angles; translation], u likewise).
int mob_index(int k) { return k < 3 ? 3 + k : k - 3; }

const char* kDofSuffix[6] = {"x", "y", "z", "rx", "ry", "rz"};

Vec3 default_force_point(const Scenario& sc, const std::string& rack) {
  for (const auto& d : sc.disturbers)
    if (d.body == rack) return d.position;
  return Vec3(1.75, 1.59, 3.17) * kFt;  // thesis r_p, as build_thesis_model
}

Vec3 umbilical_centroid(const Scenario& sc, const std::string& rack) {
  Vec3 c = Vec3::Zero();
  int n = 0;
  for (const auto& u : sc.umbilicals)
    if (u.rack == rack) {
      c += u.point;
      ++n;
    }
  return n ? Vec3(c / n) : c;
}

void normalise(const Eigen::VectorXd& v, Eigen::VectorXd& out) {
  Eigen::Index imax = 0;
  v.cwiseAbs().maxCoeff(&imax);
  const double a = v(imax);
  out = a != 0.0 ? Eigen::VectorXd(v / a) : v;  // unit max abs, largest component positive
}

}  // namespace

// --- a flexible station's node channels
namespace {
const char* kAxis[3] = {"x", "y", "z"};
constexpr const char* kNodePrefix = "station.node.";

std::vector<std::string> node_names(const Scenario& sc) {
  std::vector<std::string> n;
  if (sc.station.mode == StationMode::Flexible)
    for (const auto& nd : sc.station.flexible.nodes) n.push_back(nd.name);
  return n;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// fixed: input_names() / output_names(); kind: "force" / "accel"
std::vector<std::string> with_node_channels(const Scenario& sc, const std::vector<std::string>& fixed,
                                            const char* kind) {
  std::vector<std::string> r = fixed;
  for (const auto& n : node_names(sc))
    for (const char* a : kAxis) r.push_back(std::string(kNodePrefix) + n + "." + kind + "." + a);
  return r;
}

int channel_index(const Scenario& sc, const std::vector<std::string>& names, const std::string& name,
                  const std::string& key, const char* what, const char* kind) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  const std::string pattern = std::string(kNodePrefix) + "NAME." + kind + ".x|y|z";
  if (name.rfind(kNodePrefix, 0) == 0) {
    if (sc.station.mode != StationMode::Flexible)
      throw InputError(sc.source_file, 0, key,
                       std::string(what) + " '" + name + "': the scenario's station is rigid (station.mode: " +
                           to_string(sc.station.mode) + "), so it has no nodes; station nodes and their channels " +
                           pattern + " exist with station.mode: flexible and station.nodes");
    // NAME.KIND.AXIS: the node is all but the last two parts
    const std::string rest = name.substr(std::string(kNodePrefix).size());
    const auto p2 = rest.rfind('.');
    const auto p1 = p2 == std::string::npos || p2 == 0 ? std::string::npos : rest.rfind('.', p2 - 1);
    const std::string node = p1 == std::string::npos ? rest : rest.substr(0, p1);
    const std::vector<std::string> known = node_names(sc);
    if (std::find(known.begin(), known.end(), node) == known.end())
      throw InputError(sc.source_file, 0, key,
                       std::string(what) + " '" + name + "': no station node named '" + node + "'; known nodes: " +
                           joined(known));
    const bool other_kind = p1 != std::string::npos && rest.substr(p1 + 1, p2 - p1 - 1) != kind;
    throw InputError(sc.source_file, 0, key,
                     std::string(what) + " '" + name + "': a node " + what + " is " + pattern +
                         (other_kind ? std::string(" (station.node.NAME.") + (std::string(kind) == "force" ? "accel" : "force") +
                                           " is an " + (std::string(kind) == "force" ? "output" : "input") + ")"
                                     : ""));
  }
  std::vector<std::string> fixed(names.begin(), names.end() - 3 * node_names(sc).size());
  std::string valid = joined(fixed);
  if (sc.station.mode == StationMode::Flexible)
    valid += ", " + pattern + " (NAME: " + joined(node_names(sc)) + ")";
  throw InputError(sc.source_file, 0, key, "unknown " + std::string(what) + " '" + name + "'; valid: " + valid);
}
}  // namespace

std::vector<std::string> full_input_names(const Scenario& sc) { return with_node_channels(sc, input_names(), "force"); }
std::vector<std::string> full_output_names(const Scenario& sc) {
  return with_node_channels(sc, output_names(), "accel");
}
int full_input_index(const Scenario& sc, const std::string& name, const std::string& key) {
  return channel_index(sc, full_input_names(sc), name, key, "input", "force");
}
int full_output_index(const Scenario& sc, const std::string& name, const std::string& key) {
  return channel_index(sc, full_output_names(sc), name, key, "output", "accel");
}

Scenario linearization_scenario(const Scenario& sc, bool prescribe_free_station, std::vector<std::string>* notes) {
  Scenario r = sc;
  auto note = [&](const std::string& s) {
    if (notes) notes->push_back(s);
  };
  const auto& sm = sc.station_motion;
  if (!sm.sines.empty() || !sm.random.empty() || sm.csv)
    note("station disturbances (sines/random/csv) removed: the linearisation is about the undriven equilibrium");
  r.station_motion = StationMotionSpec{};
  if (!sc.forces.empty()) note("point forces removed for the linearisation");
  r.forces.clear();
  bool imb = false;
  for (auto& d : r.disturbers) {
    if (d.imbalance_mass != 0.0) imb = true;
    d.imbalance_mass = 0.0;
  }
  if (imb) note("disturber imbalance masses set to 0 (balanced rotors) so that the plant is time-invariant");
  bool offs = false;
  for (auto& rk : r.racks) {
    offs = offs || !rk.initial_offset.isZero(0.0) || !rk.initial_rotation.isZero(0.0) ||
           !rk.initial_velocity.isZero(0.0) || !rk.initial_angular_velocity.isZero(0.0);
    rk.initial_offset.setZero();
    rk.initial_rotation.setZero();
    rk.initial_velocity.setZero();
    rk.initial_angular_velocity.setZero();
  }
  if (offs) note("rack initial offsets/velocities ignored (linearised at the equilibrium)");
  if (sc.station.mode == StationMode::Free && prescribe_free_station) {
    r.station.mode = StationMode::Prescribed;
    note("the scenario's station is free; it is prescribed (held at its TEA, driven by the station inputs) for this analysis");
  }
  return r;
}

Eigen::VectorXd full_outputs(const OrbitalModel& m, int rack_body, const Sample& smp) {
  const TermBody& b = m.bodies()[rack_body].term;
  const FrameState fs = m.orbit().at(smp.time());
  const StationModesForce* modes = m.station_modes();
  const int nodes = modes ? static_cast<int>(modes->nodes().size()) : 0;
  Eigen::VectorXd out(12 + 3 * nodes);
  // --- specific force and angular acceleration, as every recorded run has them
  const BodyMotion& mr = smp.motion(b.mobod);
  const CmAcceleration acc = cm_acceleration(b, mr, fs, specific_force_terms(m.scenario()));
  out.segment<3>(0) = acc.specific_force_B;
  out.segment<3>(3) = acc.angular_acceleration_B;
  // --- motion relative to the station: the station-fixed frame that coincides
  // with the rack's equilibrium frame (both mobilizers' inboard frames).
  const SimTK::MobilizedBody& st = m.bodies()[0].term.mobod;
  const SimTK::Transform X_S0R0 = ~st.getDefaultInboardFrame() * b.mobod.getDefaultInboardFrame();
  const SimTK::Transform X_GRref = smp.motion(st).X_GB * X_S0R0;
  const SimTK::Transform X_rel = ~X_GRref * mr.X_GB;
  out.segment<3>(6) = to_eigen(X_rel.p());
  out.segment<3>(9) = rotation_vector(to_eigen(X_rel.R().asMat33()));
  // --- a flexible station's nodes: the specific force at each node, its axes,
  // as a science point on the node records it (sim/outputs.cpp)
  if (nodes && !smp.ydot())
    throw RunError("station node outputs need the modal accelerations (Y') of the sample");
  for (int j = 0; j < nodes; ++j)
    out.segment<3>(12 + 3 * j) = point_specific_force(m.bodies()[0].term, modes->nodes()[j].r,
                                                      side_motion(modes->side(j, false), smp), fs,
                                                      specific_force_terms(m.scenario()));
  return out;
}

FullLinearModel linearize_full(const Scenario& sc, const FullLinearOptions& opt) {
  if (opt.rack_index < 0 || opt.rack_index >= static_cast<int>(sc.racks.size()))
    throw InputError(sc.source_file, 0, "racks",
                     "rack index " + std::to_string(opt.rack_index) + " out of range (" +
                         std::to_string(sc.racks.size()) + " racks)");
  FullLinearModel out;
  out.station_was_free = sc.station.mode == StationMode::Free;
  out.scenario = linearization_scenario(sc, opt.prescribe_free_station, &out.notes);
  out.station_prescribed_for_analysis = out.station_was_free && out.scenario.station.mode == StationMode::Prescribed;
  const RackSpec& rack = sc.racks[opt.rack_index];
  if (!opt.rack_aris)
    if (const ArisSpec* a = find_aris(out.scenario, rack.name); a && a->enabled) {
      const_cast<ArisSpec*>(a)->enabled = false;  // out.scenario is this function's own copy
      out.notes.push_back("the ARIS of rack '" + rack.name + "' is left out (open loop)");
    }
  out.rack = rack.name;
  out.force_point = opt.force_point ? *opt.force_point : default_force_point(sc, rack.name);
  out.angaccel_center = opt.angaccel_center ? *opt.angaccel_center : umbilical_centroid(sc, rack.name);

  const OrbitalModel model(out.scenario);
  const auto& bodies = model.bodies();
  const auto& matter = model.matter();
  const auto& system = model.system();
  out.rack_body = model.body_index(rack.name);

  // free bodies: the racks, then a free station
  std::vector<int> fb;
  for (size_t i = 1; i < bodies.size(); ++i)
    if (bodies[i].kind == "rack") fb.push_back(static_cast<int>(i));
  const bool station_prescribed = bodies[0].prescribed;
  if (!station_prescribed) fb.push_back(0);
  const int nb = static_cast<int>(fb.size());
  const int n = 6 * nb;
  out.n_mech = n;
  out.rigid_map = Eigen::MatrixXd::Zero(n, 6);
  out.station_states = station_prescribed;
  // controller states (ARIS on): after the mechanical and station states
  const std::vector<ArisForceImpl*>& elements = model.aris_elements();
  for (const ArisForceImpl* a : elements)
    if (a->sampled())
      throw InputError(sc.source_file, 0, "aris",
                       "the full linearisation needs continuous, noise-free controllers (no "
                       "aris.controller.sample_rate, no accelerometer noise); rack '" + a->rack() + "' has one of them");
  // continuous controllers: their z are the controller states only (ss = ss_axes
  // with w8 = Twtom Txtow a6, so the direct rows below use ss's a6 columns)
  const int c0 = 2 * n + (station_prescribed ? 12 : 0);
  int nc = 0;
  for (const ArisForceImpl* a : elements) {
    out.controllers.push_back({a->rack(), c0 + nc, a->controller_states()});
    nc += a->controller_states();
  }
  out.controller_states = nc;
  out.controller_start = c0;
  // a flexible station's modal states [eta; eta'], after the controllers'
  const StationModesForce* modes = model.station_modes();
  const int nmod = modes ? 2 * modes->modes() : 0;
  out.modal_start = c0 + nc;
  out.modal_states = nmod;
  const int ns = c0 + nc + nmod;
  const int nm = nmod / 2;
  const int nodes = modes ? static_cast<int>(modes->nodes().size()) : 0;
  const int nu_in = 9 + 3 * nodes, ny = 12 + 3 * nodes;  // the node channels after the fixed ones
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < 6; ++k) out.dofs.push_back(bodies[fb[i]].name + "." + kDofSuffix[k]);

  SimTK::State s0 = model.initial_state();
  system.realize(s0, SimTK::Stage::Acceleration);
  std::vector<int> zy0;  // each controller's first state in Y = [q; u; z]
  for (const ArisForceImpl* a : elements) zy0.push_back(a->y_start(s0));
  const int my0 = modes ? modes->y_start(s0) : 0;  // eta's first index in Y

  // xd = [x'; x''; xc'] (2 n + nc): the mechanical rows, then the controller's
  auto eval = [&](SimTK::State& s, Eigen::VectorXd& xd, Eigen::VectorXd& y) {
    system.realize(s, SimTK::Stage::Acceleration);  // not realize_acceleration: no re-prescribing
    xd.resize(2 * n + nc + nmod);
    for (int i = 0; i < nb; ++i) {
      const auto& mb = bodies[fb[i]].term.mobod;
      for (int k = 0; k < 6; ++k) {
        xd[6 * i + k] = mb.getOneQDot(s, mob_index(k));
        xd[n + 6 * i + k] = mb.getOneUDot(s, mob_index(k));
      }
    }
    const SimTK::Vector& yd = s.getYDot();
    for (size_t k = 0; k < elements.size(); ++k)
      for (int i = 0; i < out.controllers[k].states; ++i)
        xd[out.controllers[k].start - c0 + 2 * n + i] = yd[zy0[k] + i];
    for (int i = 0; i < nmod; ++i) xd[2 * n + nc + i] = yd[my0 + i];
    y = full_outputs(model, out.rack_body, RealizedSample(model, s));
  };
  // a derivative [d xd; d y] (as eval's xd and y) into column `col` of A and C
  auto store = [&](int col, const Eigen::VectorXd& d) {
    out.ss.A.block(0, col, 2 * n, 1) = d.head(2 * n);
    if (nc) out.ss.A.block(c0, col, nc, 1) = d.segment(2 * n, nc);
    if (nmod) out.ss.A.block(c0 + nc, col, nmod, 1) = d.segment(2 * n + nc, nmod);
    out.ss.C.col(col) = d.tail(ny);
  };
  // the central difference of two evaluations at +h and -h
  auto difference = [](const Eigen::VectorXd& xp, const Eigen::VectorXd& yp, const Eigen::VectorXd& xm,
                       const Eigen::VectorXd& ym, double h) {
    Eigen::VectorXd d(xp.size() + yp.size());
    d << (xp - xm) / (2.0 * h), (yp - ym) / (2.0 * h);
    return d;
  };
  // The state of each perturbed evaluation: one copy of s0 whose Y = [q; u; z]
  // is reset to s0's before each perturbation (realizing it recomputes every
  // stage from Y, the same numbers as a fresh copy: copying a State, ~30 us
  // with its caches, was half the cost of an evaluation).
  SimTK::State work = s0;
  auto at_s0 = [&]() -> SimTK::State& {
    work.updY() = s0.getY();
    return work;
  };
  {
    Eigen::VectorXd xd, y;
    SimTK::State s = s0;
    eval(s, xd, y);
    out.equilibrium_residual = xd.head(2 * n).cwiseAbs().maxCoeff();
    out.equilibrium_outputs = y;
  }

  aris::Lti& ss = out.ss;
  ss.A = Eigen::MatrixXd::Zero(ns, ns);
  ss.B = Eigen::MatrixXd::Zero(ns, nu_in);
  ss.C = Eigen::MatrixXd::Zero(ny, ns);
  ss.D = Eigen::MatrixXd::Zero(ny, nu_in);

  // --- rigid map: station displacement [dp; th] (station CM translation and
  // rotation, station axes) -> rack displacement [dr; dth] (rack equilibrium
  // axes) that follows the station rigidly.  The rack states are relative,
  // z = x - T y, so that a rigid station motion (y large at low frequency) is
  // differenced as one perturbation and does not cancel numerically.
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(n, 6);
  if (station_prescribed)
    for (int i = 0; i < nb; ++i) {
      const RackSpec& rk = out.scenario.racks[fb[i] - 1];
      const Mat3 R_RS = body123(rk.attitude).transpose();
      T.block<3, 3>(6 * i, 0) = R_RS;
      T.block<3, 3>(6 * i, 3) = -R_RS * skew(rk.position);
      T.block<3, 3>(6 * i + 3, 3) = R_RS;
    }

  // --- A, C: central differences, one state at a time
  struct Part {
    const SimTK::MobilizedBody* mb;
    bool is_u;
    int index;      // mobilizer q or u index
    double weight;  // perturbation = weight * h
  };
  struct Var {
    std::vector<Part> parts;
    double h;
    int column;          // state index
    int rigid_q = -1;    // y column k: station q_k moved, every rack placed exactly rigidly with it
  };
  std::vector<Var> vars;
  const double sc_h = opt.step_scale;
  for (int i = 0; i < nb; ++i) {
    const auto* mb = &bodies[fb[i]].term.mobod;
    for (int k = 0; k < 6; ++k) {
      vars.push_back({{{mb, false, mob_index(k), 1.0}}, sc_h * (k < 3 ? opt.length_step : opt.angle_step), 6 * i + k});
      vars.push_back({{{mb, true, mob_index(k), 1.0}}, sc_h * (k < 3 ? opt.velocity_step : opt.rate_step), n + 6 * i + k});
    }
  }
  if (station_prescribed) {
    const auto* smb = &bodies[0].term.mobod;
    for (int k = 0; k < 6; ++k) {
      // position: exact rigid placement (the umbilicals see no deformation at any
      // step, so a larger step is free of truncation error from them)
      Var vq;
      vq.h = sc_h * opt.rigid_step;
      vq.column = 2 * n + k;
      vq.parts.push_back({smb, false, mob_index(k), 1.0});
      vq.rigid_q = k;
      vars.push_back(vq);
      // velocity: u is linear at q = 0, so the T-weighted perturbation is exactly rigid
      Var vu;
      vu.h = sc_h * (k < 3 ? opt.velocity_step : opt.rate_step);
      vu.column = 2 * n + 6 + k;
      vu.parts.push_back({smb, true, mob_index(k), 1.0});  // Bushing u = qdot
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < 6; ++j)
          if (T(6 * i + j, k) != 0.0) vu.parts.push_back({&bodies[fb[i]].term.mobod, true, mob_index(j), T(6 * i + j, k)});
      vars.push_back(vu);
    }
  }
  // One central difference of the state derivative and the outputs in v with
  // step h: (f(+h) - f(-h)) / (2 h), as [xd; y].
  auto central = [&](const Var& v, double h) {
    Eigen::VectorXd xp, yp, xm, ym;
    for (int sgn : {+1, -1}) {
      SimTK::State& s = at_s0();
      for (const Part& p : v.parts) {
        const double d = sgn * p.weight * h;
        if (p.is_u) p.mb->setOneU(s, p.index, p.mb->getOneU(s0, SimTK::MobilizerUIndex(p.index)) + d);
        else p.mb->setOneQ(s, p.index, p.mb->getOneQ(s0, SimTK::MobilizerQIndex(p.index)) + d);
      }
      if (v.rigid_q >= 0) {
        system.realize(s, SimTK::Stage::Position);
        const auto& smb = bodies[0].term.mobod;
        const SimTK::Transform X_GS = smb.getBodyTransform(s);
        for (int i = 0; i < nb; ++i) {
          const auto& rmb = bodies[fb[i]].term.mobod;
          const SimTK::Transform X_S0R0 = ~smb.getInboardFrame(s) * rmb.getInboardFrame(s);
          rmb.setQToFitTransform(s, ~rmb.getInboardFrame(s) * (X_GS * X_S0R0));
        }
      }
      eval(s, sgn > 0 ? xp : xm, sgn > 0 ? yp : ym);
    }
    return difference(xp, yp, xm, ym, h);
  };
  // Richardson extrapolation of the central differences at h and h/2: the
  // h^2 truncation error (the umbilicals' and the 1-2-3 angles' third
  // derivatives: ~1e-11 of A at these steps, which the stiff closed loop
  // amplifies at 0.01 Hz to 7e-5 dB on weak pairs) cancels, leaving O(h^4).
  for (const Var& v : vars) store(v.column, (4.0 * central(v, 0.5 * v.h) - central(v, v.h)) / 3.0);
  // controller columns: the system is linear in xc (forces C_u xc, xc' = A xc +
  // B a6(force)), so the difference is exact up to roundoff at any step; the
  // step moves the actuator forces by ~1 N (state_atol(1): 1 N / largest gain)
  // (state_atol depends on the controller's realisation only, ss_axes' A and
  // its force rows: racks with the same controller design share it)
  auto same_design = [](const ArisForceImpl* a, const ArisForceImpl* b) {
    const aris::Lti &x = a->setup().controller.ss_axes, &y = b->setup().controller.ss_axes;
    return a->num_states() == b->num_states() && x.A == y.A && x.C.topRows(8) == y.C.topRows(8);
  };
  std::vector<std::vector<double>> units;
  for (size_t k = 0; k < elements.size(); ++k) {
    size_t j = 0;
    while (j < k && !same_design(elements[j], elements[k])) ++j;
    units.push_back(j < k ? units[j] : elements[k]->state_atol(1.0));
  }
  for (size_t k = 0; k < elements.size(); ++k) {
    const ArisForceImpl* aris = elements[k];
    const std::vector<double>& unit = units[k];
    const Eigen::VectorXd xc0 = aris->states(s0);
    for (int i = 0; i < out.controllers[k].states; ++i) {
      const double h = sc_h * unit[i];
      Eigen::VectorXd xp, yp, xm, ym;
      for (int sgn : {+1, -1}) {
        SimTK::State& s = at_s0();
        Eigen::VectorXd xc = xc0;
        xc[i] += sgn * h;
        aris->set_states(s, xc);
        eval(s, sgn > 0 ? xp : xm, sgn > 0 ? yp : ym);
      }
      store(out.controllers[k].start + i, difference(xp, yp, xm, ym, h));
    }
  }
  // modal columns: eta moves the nodes by Phi eta (the length step at the
  // largest shape), eta' likewise with the velocity step; Richardson as above
  if (modes) {
    const Eigen::VectorXd g = modes->shape_scale();
    for (int i = 0; i < nmod; ++i) {
      const double gi = g[i % nm] > 0.0 ? g[i % nm] : 1.0;
      const double h = sc_h * (i < nm ? opt.length_step : opt.velocity_step) / gi;
      auto central_z = [&](double hh) {
        Eigen::VectorXd xp, yp, xm, ym;
        for (int sgn : {+1, -1}) {
          SimTK::State& s = at_s0();
          s.updY()[my0 + i] += sgn * hh;
          eval(s, sgn > 0 ? xp : xm, sgn > 0 ? yp : ym);
        }
        return difference(xp, yp, xm, ym, hh);
      };
      store(c0 + nc + i, (4.0 * central_z(0.5 * h) - central_z(h)) / 3.0);
    }
  }
  out.rigid_map = T;
  if (station_prescribed) {
    for (int k = 0; k < 6; ++k) ss.A(2 * n + k, 2 * n + 6 + k) = 1.0;
    // z' = x' - T y': the y'_k column moved x' by T e_k
    ss.A.block(0, 2 * n + 6, n, 6) -= T;
  }

  // --- B, D
  const Mat3 R_SR = body123(rack.attitude);
  if (station_prescribed) {
    // y'' = Ty u: station CM translation and rotation (station axes)
    const Vec3 r_c = rack.position + R_SR * out.angaccel_center;  // centroid from the station CM
    Eigen::Matrix<double, 6, 9> Ty = Eigen::Matrix<double, 6, 9>::Zero();
    Ty.block<3, 3>(0, 0) = Mat3::Identity();
    Ty.block<3, 3>(0, 3) = skew(r_c);  // alpha x (0 - r_c) = r_c x alpha
    Ty.block<3, 3>(3, 3) = Mat3::Identity();
    ss.B.block(2 * n + 6, 0, 6, nu_in) = Ty;
    ss.B.block(n, 0, n, nu_in) -= T * Ty;  // z'' = x'' - T y''
  }
  {
    // accelerations are linear in applied forces: udot(F) - udot(0)
    const int nu_sys = s0.getNU();
    const int nbod = matter.getNumBodies();
    const SimTK::Vector mob(nu_sys, 0.0);
    const SimTK::Vector_<SimTK::SpatialVec> zero_bf(nbod, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
    SimTK::Vector udot0;
    SimTK::Vector_<SimTK::SpatialVec> A0;
    matter.calcAcceleration(s0, mob, zero_bf, udot0, A0);
    const auto& rmb = bodies[out.rack_body].term.mobod;
    const SimTK::Rotation& R_GR = rmb.getBodyRotation(s0);
    const Mat3 R_GRe = to_eigen(R_GR.asMat33());
    // the direct input dependence of each controller's rack's CM specific
    // force and angular acceleration (the controller's a6), rack axes
    // (3 columns more per extra force point, split off into extra_force_B/D below)
    const int nx = 3 * static_cast<int>(opt.extra_force_points.size());
    ss.B.conservativeResizeLike(Eigen::MatrixXd::Zero(ns, nu_in + nx));
    ss.D.conservativeResizeLike(Eigen::MatrixXd::Zero(ny, nu_in + nx));
    std::vector<Eigen::MatrixXd> D_aris(elements.size(), Eigen::MatrixXd::Zero(6, nu_in + nx));
    // the node outputs' direct dependence: full_outputs with the accelerations
    // udot and the modal accelerations eta'' (0: none) at s0 (affine in them)
    auto node_outputs = [&](const SimTK::Vector& udot, const Eigen::VectorXd& eta_ddot) {
      std::vector<BodyMotion> motion;
      simbody_motions(matter, s0, &udot, motion);
      SimTK::Vector ydot = s0.getYDot();
      for (int i = 0; i < nu_sys; ++i) ydot[s0.getNQ() + i] = udot[i];
      for (int i = 0; i < nm; ++i) ydot[my0 + nm + i] += eta_ddot[i];
      SimTK::State s = s0;
      const Sample smp(model, s, motion, true, &ydot[0]);
      return Eigen::VectorXd(full_outputs(model, out.rack_body, smp).tail(3 * nodes));
    };
    const Eigen::VectorXd no_modal_force = Eigen::VectorXd::Zero(nm);
    const Eigen::VectorXd y_node0 = nodes ? node_outputs(udot0, no_modal_force) : Eigen::VectorXd();
    // one input's columns of B and D: the accelerations the body forces bf and
    // the modal forces Q (a node force) give
    auto column = [&](int input, const SimTK::Vector_<SimTK::SpatialVec>& bf,
                      const Eigen::VectorXd& Q) {
      SimTK::Vector udot;
      SimTK::Vector_<SimTK::SpatialVec> Agb;
      matter.calcAcceleration(s0, mob, bf, udot, Agb);
      if (nm) ss.B.block(c0 + nc + nm, input, nm, 1) = Q;  // eta'' = Q + ...
      if (nodes) ss.D.block(12, input, 3 * nodes, 1) = node_outputs(udot, Q) - y_node0;
      for (int i = 0; i < nb; ++i) {
        const auto& mb = bodies[fb[i]].term.mobod;
        const int u0 = mb.getFirstUIndex(s0);
        for (int k = 0; k < 6; ++k) ss.B(n + 6 * i + k, input) = udot[u0 + mob_index(k)] - udot0[u0 + mob_index(k)];
      }
      const SimTK::MobilizedBodyIndex ix = rmb.getMobilizedBodyIndex();
      const SimTK::SpatialVec dA = Agb[ix] - A0[ix];
      ss.D.block<3, 1>(0, input) = R_GRe.transpose() * to_eigen(dA[1]);
      ss.D.block<3, 1>(3, input) = R_GRe.transpose() * to_eigen(dA[0]);
      for (size_t k = 0; k < elements.size(); ++k) {
        const auto& cmb = bodies[elements[k]->rack_body()].term.mobod;
        const SimTK::MobilizedBodyIndex ck = cmb.getMobilizedBodyIndex();
        const Mat3 R_GC = to_eigen(cmb.getBodyRotation(s0).asMat33());
        const SimTK::SpatialVec dC = Agb[ck] - A0[ck];
        D_aris[k].block<3, 1>(0, input) = R_GC.transpose() * to_eigen(dC[1]);
        D_aris[k].block<3, 1>(3, input) = R_GC.transpose() * to_eigen(dC[0]);
      }
    };
    // rack.force at force_point, then at each extra point (columns nu_in + 3 j + k)
    for (int j = -1; j < nx / 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const Vec3& point = j < 0 ? out.force_point : opt.extra_force_points[j];
        SimTK::Vector_<SimTK::SpatialVec> bf = zero_bf;
        rmb.applyForceToBodyPoint(s0, to_simtk(point), R_GR * to_simtk(Vec3(Vec3::Unit(k))), bf);
        column(j < 0 ? 6 + k : nu_in + 3 * j + k, bf, no_modal_force);
      }
    if (!station_prescribed) {
      // free station: the interface motion is applied as m a and I alpha (the model's Control)
      const BodyEntry& stb = bodies[0];
      const SimTK::Rotation& R_GS = stb.term.mobod.getBodyRotation(s0);
      for (int k = 0; k < 3; ++k) {
        SimTK::Vector_<SimTK::SpatialVec> bf = zero_bf;
        stb.term.mobod.applyForceToBodyPoint(s0, SimTK::Vec3(0), R_GS * to_simtk(Vec3(stb.term.mass * Vec3::Unit(k))),
                                             bf);
        column(k, bf, no_modal_force);
        bf = zero_bf;
        stb.term.mobod.applyBodyTorque(s0, R_GS * to_simtk(Vec3(stb.term.inertia_B * Vec3::Unit(k))), bf);
        column(3 + k, bf, no_modal_force);
      }
    }
    // a flexible station's node forces: at the node, in its axes, as a point
    // force on the node applies them (model/point_load_force.cpp): the rigid
    // station at the node, the modes through the node's shapes
    for (int j = 0; j < nodes; ++j) {
      const StationSide rigid = modes->side(j, false), driving = modes->side(j, true);
      const BodyMotion bm = rigid.motion(s0);
      const SimTK::Vec3 p_G = bm.station_location(to_simtk(modes->nodes()[j].r));
      for (int k = 0; k < 3; ++k) {
        const SimTK::Vec3 f_G = bm.R() * to_simtk(Vec3(Vec3::Unit(k)));
        SimTK::Vector_<SimTK::SpatialVec> bf = zero_bf;
        rigid.apply(s0, p_G, f_G, SimTK::Vec3(0), bf);
        column(9 + 3 * j + k, bf, driving.modal_force(s0, p_G, f_G, SimTK::Vec3(0)));
      }
    }
    // the controllers' inputs: a6 of their racks (the same terms), whose direct
    // dependence on the inputs is D_aris; zrel does not depend on the inputs directly
    for (size_t k = 0; k < elements.size(); ++k)
      ss.B.middleRows(out.controllers[k].start, out.controllers[k].states) =
          elements[k]->setup().controller.ss.B.leftCols(6) * D_aris[k];
    for (int j = 0; j < nx / 3; ++j) {
      out.extra_force_B.push_back(ss.B.middleCols(nu_in + 3 * j, 3));
      out.extra_force_D.push_back(ss.D.middleCols(nu_in + 3 * j, 3));
    }
    ss.B.conservativeResize(ns, nu_in);
    ss.D.conservativeResize(ny, nu_in);
  }

  ss.input_names = full_input_names(out.scenario);
  ss.output_names = full_output_names(out.scenario);
  // where each state lives in Simbody's Y (a free station: every state is one)
  if (!station_prescribed) {
    out.equilibrium_y = Eigen::Map<const Eigen::VectorXd>(&s0.getY()[0], s0.getNY());
    out.y_index.assign(ns, -1);
    for (int i = 0; i < nb; ++i) {
      const auto& mb = bodies[fb[i]].term.mobod;
      for (int k = 0; k < 6; ++k) {
        out.y_index[6 * i + k] = mb.getFirstQIndex(s0) + mob_index(k);
        out.y_index[n + 6 * i + k] = s0.getNQ() + mb.getFirstUIndex(s0) + mob_index(k);
      }
    }
    for (size_t k = 0; k < elements.size(); ++k)
      for (int i = 0; i < out.controllers[k].states; ++i) out.y_index[out.controllers[k].start + i] = zy0[k] + i;
    for (int i = 0; i < nmod; ++i) out.y_index[c0 + nc + i] = my0 + i;
  }
  const std::string zx = station_prescribed ? "z." : "x.", zv = station_prescribed ? "zdot." : "xdot.";
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < 6; ++k) ss.state_names.push_back(zx + out.dofs[6 * i + k]);
  for (int i = 0; i < nb; ++i)
    for (int k = 0; k < 6; ++k) ss.state_names.push_back(zv + out.dofs[6 * i + k]);
  if (station_prescribed) {
    for (int k = 0; k < 6; ++k) ss.state_names.push_back(std::string("y.station.") + kDofSuffix[k]);
    for (int k = 0; k < 6; ++k) ss.state_names.push_back(std::string("ydot.station.") + kDofSuffix[k]);
  }
  for (const auto& c : out.controllers)  // one ARIS: aris.xc.i; several: aris.RACK.xc.i
    for (int i = 0; i < c.states; ++i)
      ss.state_names.push_back((out.controllers.size() == 1 ? std::string("aris") : "aris." + c.rack) + ".xc." +
                          std::to_string(i));
  for (int i = 0; i < nmod; ++i)
    ss.state_names.push_back((i < nmod / 2 ? "station.eta." : "station.eta_dot.") + std::to_string(i % (nmod / 2)));
  return out;
}

FullStability full_loop_stability(const FullLinearModel& m, double slow_tolerance) {
  const int n = static_cast<int>(m.ss.A.rows());
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (!(m.station_states && i >= 2 * m.n_mech && i < 2 * m.n_mech + 12)) keep.push_back(i);
  Eigen::MatrixXd A(keep.size(), keep.size());
  for (size_t i = 0; i < keep.size(); ++i)
    for (size_t j = 0; j < keep.size(); ++j) A(i, j) = m.ss.A(keep[i], keep[j]);
  const Eigen::VectorXcd p = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  const double n_orbit = std::sqrt(m.scenario.orbit.mu / std::pow(m.scenario.orbit.semi_major_axis, 3));
  const bool free_station = !m.station_states;
  FullStability r;
  r.states = n;
  r.controllers = static_cast<int>(m.controllers.size());
  r.max_real = -INFINITY;
  r.slow_max_real = -INFINITY;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    if (free_station && std::abs(p[i]) < 2.0 * n_orbit) {
      r.slow_max_real = std::max(r.slow_max_real, p[i].real());
      r.stable = r.stable && p[i].real() < slow_tolerance * n_orbit;
      continue;
    }
    if (p[i].real() > r.max_real) r.max_real = p[i].real(), r.pole = p[i];
    r.stable = r.stable && p[i].real() < 1e-9 * std::max(1.0, std::abs(p[i]));
  }
  r.frequency_hz = std::abs(r.pole.imag()) / kTwoPi;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "linearised full model (%d ARIS loop%s closed, station %s, %d states) is %s: largest real part "
                "%.6g 1/s (pole %.6g %+.6gi rad/s, mode at %.6g Hz)",
                r.controllers, r.controllers == 1 ? "" : "s", free_station ? "free" : "prescribed", n,
                r.stable ? "stable" : "UNSTABLE", r.max_real, r.pole.real(), r.pole.imag(), r.frequency_hz);
  r.message = buf;
  if (free_station && std::isfinite(r.slow_max_real)) {
    std::snprintf(buf, sizeof buf, "; orbital poles of the composite CM (|p| < 2n): real part <= %.3g 1/s (bound %.3g)",
                  r.slow_max_real, slow_tolerance * n_orbit);
    r.message += buf;
  }
  return r;
}

FullModalResult full_modes(const FullLinearModel& m) {
  const int n = m.n_mech;
  FullModalResult r;
  r.dofs = m.dofs;
  const Eigen::MatrixXd& A = m.ss.A;
  const Eigen::MatrixXd Kbar = -A.block(0, n, n, n) * A.block(n, 0, n, n);
  Eigen::EigenSolver<Eigen::MatrixXd> es(Kbar);
  std::vector<std::pair<double, Eigen::VectorXd>> und;
  for (int j = 0; j < n; ++j) {
    const double w2 = es.eigenvalues()(j).real();
    Eigen::VectorXd sh;
    normalise(es.eigenvectors().col(j).real(), sh);
    und.emplace_back((w2 >= 0 ? std::sqrt(w2) : -std::sqrt(-w2)) / kTwoPi, sh);
  }
  std::sort(und.begin(), und.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& u : und) {
    r.undamped_hz.push_back(u.first);
    r.shapes.push_back(u.second);
  }
  Eigen::EigenSolver<Eigen::MatrixXd> ed(A.topLeftCorner(2 * n, 2 * n), false);
  const std::vector<std::complex<double>> lam(ed.eigenvalues().data(), ed.eigenvalues().data() + 2 * n);
  damped_modes(lam, r.damped_hz, r.damping_ratio);
  return r;
}

json::Json full_modes_json(const FullModalResult& r) {
  json::Json j = modal_json(r.undamped_hz, r.damped_hz, r.damping_ratio, r.shapes);
  j["dofs"] = r.dofs;
  return j;
}

void write_full_modes_json(std::ostream& os, const FullModalResult& r) { os << json::line(full_modes_json(r)) << "\n"; }

// ---------------------------------------------------------------------------

SineFit fit_sine(const std::vector<double>& t, const std::vector<double>& y, double omega) {
  const Eigen::Index N = static_cast<Eigen::Index>(t.size());
  Eigen::MatrixXd X(N, 3);
  Eigen::VectorXd Y(N);
  for (Eigen::Index i = 0; i < N; ++i) {
    X(i, 0) = 1.0;
    X(i, 1) = std::sin(omega * t[i]);
    X(i, 2) = std::cos(omega * t[i]);
    Y(i) = y[i];
  }
  const Eigen::Vector3d c = X.colPivHouseholderQr().solve(Y);
  SineFit f;
  f.c0 = c(0);
  f.a = c(1);
  f.b = c(2);
  f.rms = N > 0 ? std::sqrt((X * c - Y).squaredNorm() / N) : 0.0;
  return f;
}

SineDwellResult sine_dwell(const Scenario& sc, int input, int output, const std::vector<double>& freqs,
                           const FullLinearOptions& lo, const SineOptions& so, const SimRunner& run) {
  const std::vector<std::string> inputs = full_input_names(sc), outputs = full_output_names(sc);
  if (input < 0 || input >= static_cast<int>(inputs.size())) throw InputError("", 0, "input", "input index out of range");
  if (output < 0 || output >= static_cast<int>(outputs.size()))
    throw InputError("", 0, "output", "output index out of range");
  SineDwellResult res;
  // the linearisation gives the steady start, the centroid and the force point;
  // a station translation started by so.start needs none of them (and then
  // runs a sampled controller too, which the linearisation refuses)
  FullLinearModel lin;
  if (so.steady_start && so.start && input < 3) {
    if (lo.rack_index < 0 || lo.rack_index >= static_cast<int>(sc.racks.size()))
      throw InputError(sc.source_file, 0, "racks", "rack index " + std::to_string(lo.rack_index) + " out of range");
    lin.scenario = linearization_scenario(sc, lo.prescribe_free_station, &lin.notes);
  } else {
    lin = linearize_full(sc, lo);
  }
  res.notes = lin.notes;
  const Scenario& base = lin.scenario;
  const RackSpec& rack = base.racks[lo.rack_index];
  const int n = lin.n_mech;
  const Mat3 R_SR = body123(rack.attitude);
  const Vec3 r_c = rack.position + R_SR * lin.angaccel_center;
  for (double f : freqs)
    if (!(f > 0.0)) throw InputError("", 0, "frequency", "sine dwell frequencies must be > 0");
  std::mutex on_point_mu;  // on_point one call at a time when the dwells run in parallel
  // one dwell: its own scenario copy, model and integrator (nothing shared is written)
  const std::function<SineDwellPoint(size_t)> dwell = [&](size_t i) -> SineDwellPoint {
    const double f = freqs[i];
    const double w = kTwoPi * f, T = 1.0 / f;
    double amp = so.amplitude;
    if (!(amp > 0.0)) {
      if (input < 3) amp = w * w * 1e-4;
      else if (input < 6) amp = w * w * 1e-5;
      else if (input < 9) amp = std::max(0.01, rack.mass * w * w * 1e-5);
      else amp = std::max(0.01, base.station.mass * w * w * 1e-5);  // a node force: ~1e-5 m of the rigid station
    }
    Scenario rs = base;
    ModelStart start;  // the controllers' states at t = 0 (steady start)
    const int axis = input % 3;
    const Vec3 e = Vec3::Unit(axis);
    if (input < 6) {
      SineSpec s;
      s.kind = input < 3 ? MotionKind::Translation : MotionKind::Rotation;
      s.axis = e;
      s.amplitude = amp;
      s.frequency = f;
      rs.station_motion.sines.push_back(s);
      if (input >= 3) {
        const Vec3 d = r_c.cross(e);  // translation of the station CM per unit rotation about the centroid
        if (d.norm() > 0.0) {
          SineSpec t = s;
          t.kind = MotionKind::Translation;
          t.axis = d.normalized();
          t.amplitude = amp * d.norm();
          rs.station_motion.sines.push_back(t);
        }
      }
    } else {
      PointForceSpec pf;
      pf.name = "sine_dwell";
      pf.body = rack.name;
      pf.point = lin.force_point;
      if (input >= 9) {  // a node force (station.node.NAME.force): the point force a scenario puts on the node
        const StationNodeSpec& nd = base.station.flexible.nodes.at((input - 9) / 3);
        pf.body = "station";
        pf.node = nd.name;
        pf.point = nd.position;
      }
      pf.direction = e;
      pf.shape = ForceShape::Sine;
      pf.amplitude = amp;
      pf.frequency = f;
      rs.forces.push_back(pf);
    }
    if (so.steady_start && so.start) {
      so.start(rs, start, f, amp);
    } else if (so.steady_start) {
      // u = amp sin(w t) = Im(amp e^{jwt}): state s(t) = Im(X amp e^{jwt}), s(0) = amp Im X
      Eigen::MatrixXcd Mj = -lin.ss.A.cast<std::complex<double>>();
      Mj.diagonal().array() += std::complex<double>(0.0, w);
      const Eigen::VectorXcd X = Mj.partialPivLu().solve(lin.ss.B.col(input).cast<std::complex<double>>());
      const Eigen::VectorXd s0 = amp * X.imag();
      if (!lin.y_index.empty()) {  // a free station: every state of the linearisation is one of Y
        Eigen::VectorXd y = lin.equilibrium_y;
        for (Eigen::Index i = 0; i < s0.size(); ++i)
          if (lin.y_index[i] >= 0) y[lin.y_index[i]] += s0[i];
        start.y.assign(y.data(), y.data() + y.size());
      }
      // absolute rack state x = z + T y (y: the station's [y; y'] states)
      Eigen::VectorXd x = s0.head(n), xd = s0.segment(n, n);
      if (lin.station_states) {
        x += lin.rigid_map * s0.segment<6>(2 * n);
        xd += lin.rigid_map * s0.segment<6>(2 * n + 6);
      }
      int i = 0;
      for (auto& rk : rs.racks) {
        rk.initial_offset = x.segment<3>(6 * i);
        rk.initial_rotation = x.segment<3>(6 * i + 3);
        rk.initial_velocity = xd.segment<3>(6 * i);
        rk.initial_angular_velocity = xd.segment<3>(6 * i + 3);
        ++i;
      }
      for (const auto& c : lin.controllers)
        if (find_aris(rs, c.rack)) start.aris_states[c.rack].assign(s0.data() + c.start, s0.data() + c.start + c.states);
    }
    const int spp = std::max(8, so.samples_per_period);
    const int n_settle = std::max(so.min_settle_periods, static_cast<int>(std::ceil(so.settle_time / T - 1e-9)));
    const int periods = so.fit_periods > 0 ? so.fit_periods
                                           : std::max(std::max(1, so.min_fit_periods),
                                                    static_cast<int>(std::ceil(so.min_fit_time / T - 1e-9)));
    const double dt = T / spp;
    const long k0 = static_cast<long>(n_settle) * spp, k1 = k0 + static_cast<long>(periods) * spp;  // [k0, k1)
    const double t_end = (k1 - 1) * dt;
    rs.duration = t_end + 1.0;
    const OrbitalModel model(rs, start);  // its equilibrium solve ignores the drive (the loads are quiet during it)
    const int rb = model.body_index(rack.name);
    std::vector<double> tt, yy;
    tt.reserve(k1 - k0);
    yy.reserve(k1 - k0);
    long k = 0;
    run(model, t_end + 0.5 * dt, dt, [&](const Sample& s) {
      if (k >= k0 && k < k1) {
        tt.push_back(s.time());
        yy.push_back(full_outputs(model, rb, s)[output]);
      }
      ++k;
    });
    if (static_cast<long>(tt.size()) != k1 - k0)
      throw RunError("sine dwell at " + std::to_string(f) + " Hz: got " + std::to_string(tt.size()) +
                     " samples, expected " + std::to_string(k1 - k0));
    const SineFit fit = fit_sine(tt, yy, w);
    SineDwellPoint p;
    p.frequency_hz = f;
    p.amplitude = amp;
    p.h = std::complex<double>(fit.a, fit.b) / amp;
    p.settle_s = n_settle * T;
    p.fit_s = periods * T;
    p.periods = periods;
    p.residual_rel = fit.rms / std::max(std::hypot(fit.a, fit.b), 1e-300);
    p.dc = fit.c0;
    if (so.on_point) {
      const std::lock_guard<std::mutex> lock(on_point_mu);
      so.on_point(p);
    }
    return p;
  };
  if (so.map_dwells) {
    res.points = so.map_dwells(freqs.size(), dwell);
    if (res.points.size() != freqs.size()) throw RunError("sine dwell: the dwell map returned the wrong count");
  } else {
    for (size_t i = 0; i < freqs.size(); ++i) res.points.push_back(dwell(i));
  }
  std::vector<std::complex<double>> hs;
  for (const auto& p : res.points) hs.push_back(p.h);
  res.resp = make_freqresp(inputs[input], outputs[output], freqs, hs);
  return res;
}

}  // namespace arisim::linear
