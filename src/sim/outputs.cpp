#include "arisim/sim/outputs.hpp"

#include <algorithm>
#include <cstdio>

#include "arisim/model/aris_force.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/elements/umbilical.hpp"

namespace arisim {

BodySample sample_body(const OrbitalModel& m, int body, const Sample& smp, const FrameState& fs,
                       const TermSwitches& on) {
  const TermBody& b = m.bodies()[body].term;
  const BodyMotion& mo = smp.motion(b.mobod);
  const Mat3 R_GB = to_eigen(mo.R().asMat33());
  const SimTK::Vec3 com(to_simtk(b.com_B));
  BodySample o;
  o.position = to_eigen(mo.station_location(com));
  o.velocity = to_eigen(mo.station_velocity(com));
  const Eigen::Quaterniond q(R_GB);
  o.attitude << q.w(), q.x(), q.y(), q.z();
  o.angular_velocity = R_GB.transpose() * to_eigen(mo.w());
  const CmAcceleration acc = cm_acceleration(b, mo, fs, on);
  o.specific_force_cm = acc.specific_force_B;
  o.angular_acceleration = acc.angular_acceleration_B;
  return o;
}

Vec3 point_specific_force(const OrbitalModel& m, int body, const Vec3& point_B, const Sample& s,
                          const FrameState& fs, const TermSwitches& on) {
  const TermBody& b = m.bodies()[body].term;
  return point_specific_force(b, point_B, s.motion(b.mobod), fs, on);
}

RelativePose relative_pose(const OrbitalModel& m, int rack_body, const RackSpec& r, const Sample& smp) {
  // the interface: on a flexible station, carried by the rack's node
  const BodyMotion st = side_motion(m.station_side(m.rack_node(r), true), smp);
  const TermBody& rb = m.bodies()[rack_body].term;
  const BodyMotion& rk = smp.motion(rb.mobod);
  const Mat3 R_GS = to_eigen(st.R().asMat33()), R_GR = to_eigen(rk.R().asMat33());
  const Mat3 R_SI = to_eigen(rotation_123(r.attitude).asMat33());  // the interface: the rack's nominal axes
  const Vec3 cm_G = to_eigen(rk.station_location(to_simtk(rb.com_B)));
  const Vec3 cm_S = R_GS.transpose() * (cm_G - to_eigen(st.X_GB.p()));
  RelativePose p;
  p.position = R_SI.transpose() * (cm_S - r.position);
  p.rotation = rotation_vector(R_SI.transpose() * R_GS.transpose() * R_GR);
  return p;
}

std::string aris_output_group(size_t controllers, const std::string& rack) {
  return controllers == 1 ? std::string("/aris") : "/aris/" + rack;
}

OutputWriter::OutputWriter(const OrbitalModel& model, Recorder& rec)
    : m_(model), rec_(rec), f_terms_(specific_force_terms(model.scenario())) {
  time_id_ = rec_.add_series("/time", 1, "s", "", "simulation time since the start of the run");
  const std::string fmode = to_string(model.scenario().output.specific_force);
  for (size_t i = 0; i < m_.bodies().size(); ++i) {
    const auto& b = m_.bodies()[i];
    if (b.kind == "rotor") continue;
    const std::string g = "/" + b.name;
    BodyIds ids;
    ids.body = static_cast<int>(i);
    const std::string body = body_frame(b.name);
    ids.pos = rec_.add_series(g + "/position", 3, "m", "LVLH", "CM position from the composite CM");
    ids.vel = rec_.add_series(g + "/velocity", 3, "m/s", "LVLH", "CM velocity relative to LVLH");
    ids.att = rec_.add_series(g + "/attitude", 4, "1", body + "->LVLH",
                              "quaternion w,x,y,z that rotates " + body + " components into LVLH components "
                              "(v_LVLH = q v_body q*): the attitude of " + body + " relative to LVLH");
    ids.w = rec_.add_series(g + "/angular_velocity", 3, "rad/s", body, "angular velocity relative to LVLH");
    ids.f = rec_.add_series(g + "/specific_force_cm", 3, "m/s^2", body,
                            "specific force at the CM (what an accelerometer reads), mode " + fmode);
    ids.alpha = rec_.add_series(g + "/angular_acceleration", 3, "rad/s^2", body, "angular acceleration, inertial (relative to LVLH when rotational_coupling is off in consistent mode)");
    bodies_.push_back(ids);
    if (b.kind == "rack") {
      const RackSpec* spec = nullptr;
      for (const auto& r : model.scenario().racks)
        if (r.name == b.name) spec = &r;
      RackIds rk;
      rk.body = static_cast<int>(i);
      rk.spec = spec;
      const std::string in = "interface:" + b.name;
      rk.pos = rec_.add_series(g + "/relative_position", 3, "m", in,
                               "CM displacement from the station interface frame (the rack's nominal pose fixed "
                               "in the station), interface axes: the sway an ARIS analyst checks");
      rk.rot = rec_.add_series(g + "/relative_rotation", 3, "rad", in,
                               "rotation vector of the rack frame relative to the station interface frame, "
                               "interface axes");
      rk.sway = SwayMonitor{b.name, spec ? spec->sway_limit : 0.0};
      rk.sway.declare(rec_);
      racks_.push_back(rk);
    }
  }
  for (const auto& p : model.scenario().points) {
    const int bi = m_.body_index(p.body);
    const bool on_node = !p.node.empty();
    const int id = rec_.add_series("/points/" + p.name + "/specific_force", 3, "m/s^2",
                                   on_node ? "node:" + p.node : "body:" + p.body,
                                   on_node ? "specific force at the point carried by station node '" + p.node +
                                                 "' (rigid and modal motion), the node's axes, mode " + fmode
                                           : "specific force at the point (what an accelerometer reads), mode " + fmode);
    rec_.set_attribute("/points/" + p.name, "position_body_m",
                       std::vector<double>{p.position.x(), p.position.y(), p.position.z()});
    points_.push_back({bi, id, p.position, on_node ? m_.station_side(p.node, false) : StationSide()});
  }
  if (const StationModesForce* sm = m_.station_modes()) {
    eta_id_ = rec_.add_series("/station/modes/eta", sm->modes(), "kg^(1/2) m", "",
                              "modal coordinates of the flexible station's modes (mass-normalised)");
    eta_dot_id_ = rec_.add_series("/station/modes/eta_dot", sm->modes(), "kg^(1/2) m/s", "",
                                  "rates of the modal coordinates");
  }
  for (const auto& u : m_.umbilicals())
    elements_.push_back(rec_.add_series("/elements/" + u.name + "/force_torque", 6, "N,N,N,N*m,N*m,N*m",
                                        "umbilical F (station side, rack equilibrium axes)",
                                        "wrench on the rack at the connection point [force; torque]"));
  if (!m_.aris_elements().empty()) {  // the units of the attributes written at the end of a run
    rec_.set_attribute("/aris", "saturated_samples_units", "1 (a count of output samples)");
    rec_.set_attribute(aris_output_group(m_.aris_elements().size(), m_.aris_elements()[0]->rack()),
                       "sample_rate_units", "Hz");
  }
  for (const ArisForceImpl* a : m_.aris_elements()) {
    const std::string g = aris_output_group(m_.aris_elements().size(), a->rack());
    if (m_.aris_elements().size() > 1) rec_.set_attribute(g, "sample_rate_units", "Hz");
    ArisIds ids{a, -1, -1};
    ids.force = rec_.add_series(g + "/actuator_force", 8, "N", "along each pushrod (rdnorm_j, rack axes)",
                                "force each ARIS actuator pushes on rack '" + a->rack() + "', after the force limit");
    if (a->record_states())
      ids.states = rec_.add_series(g + "/controller_states", a->num_states(), "1", "",
                                   "controller z states (xc, then held commands and noise when sampled)");
    aris_.push_back(ids);
  }
}

void OutputWriter::write(const Sample& smp) {
  const double t = smp.time();
  const FrameState fs = m_.orbit().at(t);
  rec_.append(time_id_, &t);
  for (const auto& ids : bodies_) {
    const BodySample o = sample_body(m_, ids.body, smp, fs, f_terms_);
    rec_.append(ids.pos, o.position.data());
    rec_.append(ids.vel, o.velocity.data());
    rec_.append(ids.att, o.attitude.data());
    rec_.append(ids.w, o.angular_velocity.data());
    rec_.append(ids.f, o.specific_force_cm.data());
    rec_.append(ids.alpha, o.angular_acceleration.data());
  }
  for (auto& rk : racks_) {
    if (!rk.spec) continue;
    const RelativePose p = relative_pose(m_, rk.body, *rk.spec, smp);
    rec_.append(rk.pos, p.position.data());
    rec_.append(rk.rot, p.rotation.data());
    rk.sway.add(p.position);
  }
  for (const auto& p : points_) {
    const Vec3 f = p.side.on_node() ? point_specific_force(m_.bodies()[p.body].term, p.point, side_motion(p.side, smp),
                                                           fs, f_terms_)
                                    : point_specific_force(m_, p.body, p.point, smp, fs, f_terms_);
    rec_.append(p.id, f.data());
  }
  if (const StationModesForce* sm = m_.station_modes()) {
    const Eigen::VectorXd e = sm->eta(smp.raw_state()), ed = sm->eta_dot(smp.raw_state());
    rec_.append(eta_id_, e.data());
    rec_.append(eta_dot_id_, ed.data());
  }
  for (size_t k = 0; k < elements_.size(); ++k) {
    const UmbilicalForceImpl& u = *m_.umbilicals()[k].impl;
    const Vec6 w = u.read(side_motion(u.station_side(), smp), smp.motion(u.rack())).wrench;
    rec_.append(elements_[k], w.data());
  }
  bool saturated = false;
  for (const ArisIds& ids : aris_) {
    const ArisForceImpl* a = ids.element;
    const Vec8 cmd = a->actuator_commands(smp);
    const Vec8 u = a->limit(cmd);
    rec_.append(ids.force, u.data());
    saturated = saturated || a->count_saturated(cmd) > 0;
    if (ids.states >= 0) {
      const Eigen::VectorXd x = a->states(smp.raw_state());
      rec_.append(ids.states, x.data());
    }
  }
  if (saturated) ++saturated_;
}

std::vector<std::string> OutputWriter::finish() {
  std::vector<std::string> notes;
  for (const auto& rk : racks_)
    if (const std::string w = rk.sway.finish(rec_); !w.empty()) notes.push_back(w);
  return notes;
}

void SwayMonitor::add(const Vec3& relative_position) {
  const double n = relative_position.norm();
  max_norm = std::max(max_norm, n);
  if (limit > 0.0 && n > limit) ++exceeded;
}

void SwayMonitor::declare(Recorder& rec) const {
  if (limit <= 0.0) return;
  const std::string ds = "/" + rack + "/relative_position";
  rec.set_attribute(ds, "sway_limit", limit);
  rec.set_attribute(ds, "sway_limit_units", "m");
}

std::string SwayMonitor::finish(Recorder& rec) const {
  const std::string ds = "/" + rack + "/relative_position";
  rec.set_attribute(ds, "max_norm", max_norm);
  rec.set_attribute(ds, "max_norm_units", "m");
  if (limit <= 0.0) return "";
  rec.set_attribute(ds, "sway_limit_exceeded", exceeded > 0 ? 1.0 : 0.0);
  rec.set_attribute(ds, "sway_limit_exceeded_samples", static_cast<double>(exceeded));
  if (exceeded == 0) return "";
  char b[320];
  std::snprintf(b, sizeof b,
                "warning: rack '%s' leaves its sway space: |relative_position| up to %.4g m against "
                "racks[].sway_limit %.4g m in %ld samples (%s attribute sway_limit_exceeded)",
                rack.c_str(), max_norm, limit, exceeded, ds.c_str());
  return b;
}

std::string body_frame(const std::string& body) { return "body:" + body; }

}  // namespace arisim
