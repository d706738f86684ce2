// scenario_to_json: the resolved Scenario (SI) as pretty JSON, keys as in YAML
// (the schema table, scenario/schema.hpp, lists them), with a "units" object
// naming the unit of each quantity key.
#include "arisim/aris/controller.hpp"
#include "arisim/json/json.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/scenario/scenario_json.hpp"

namespace arisim {
namespace {

using json::Json;
using json::array;
using json::matrix;

Json units_note() {
  Json j;
  j["note"] = "SI throughout; angles in rad; frequencies in Hz (cycles/s); rotor speeds in rad/s";
  const char* table[][2] = {
      {"duration, start, ramp, time_scale, max_step, checkpoint_interval, t", "s"}, {"mass, imbalance_mass, rotor_mass", "kg"},
      {"inertia, axial_inertia, transverse_inertia", "kg m^2"},
      {"position, point, semi_major_axis, earth_radius, eccentricity (disturber), rotor_radius, length_scale, sway_limit", "m"},
      {"attitude, true_anomaly, phase, initial_rotation, angle_scale", "rad"},
      {"initial_velocity", "m/s"}, {"initial_angular_velocity, speed", "rad/s"},
      {"external_force, amplitude (force)", "N"}, {"amplitude (impulse)", "N s"},
      {"amplitude (translation sine), a", "m/s^2"}, {"amplitude (rotation sine)", "rad/s^2"},
      {"psd_value", "(m/s^2)^2/Hz or (rad/s^2)^2/Hz"}, {"rate, frequency, psd_frequency, f_min, f_max", "Hz"},
      {"mu", "m^3/s^2"}, {"kp", "N m/rad"}, {"kd", "N m s/rad"},
      {"stiffness", "blocks [N/m, N/rad; N, N m/rad]"}, {"damping", "blocks [N s/m, N s/rad; N s, N m s/rad]"}};
  for (const auto& row : table) j[row[0]] = row[1];
  return j;
}

Json orbit(const OrbitSpec& o) {
  Json j;
  j["semi_major_axis"] = o.semi_major_axis;
  j["eccentricity"] = o.eccentricity;
  j["true_anomaly"] = o.true_anomaly;
  j["mu"] = o.mu;
  j["earth_radius"] = o.earth_radius;
  return j;
}

Json terms(const TermSwitches& t) {
  Json j = Json::object();
  for (const auto& info : kTermTable) j[info.name] = t.*info.flag;  // the one term table
  return j;
}

Json integrator(const IntegratorSpec& i) {
  Json j;
  j["method"] = to_string(i.method);
  j["accuracy"] = i.accuracy;
  j["length_scale"] = i.length_scale;
  j["angle_scale"] = i.angle_scale;
  j["time_scale"] = i.time_scale;
  j["max_step"] = i.max_step;
  return j;
}

Json output(const OutputSpec& o) {
  Json j;
  j["rate"] = o.rate;
  j["chunk"] = o.chunk;
  j["specific_force"] = to_string(o.specific_force);
  if (o.checkpoint_interval > 0) j["checkpoint_interval"] = o.checkpoint_interval;  // only when set
  if (o.accelerations != AccelerationSource::Evaluated) j["accelerations"] = to_string(o.accelerations);        // only when set
  j["allow_aliasing"] = o.allow_aliasing;
  return j;
}

Json station(const StationSpec& s) {
  Json j;
  j["mode"] = to_string(s.mode);
  j["mass"] = s.mass;
  j["inertia"] = matrix(s.inertia);
  j["attitude"] = array(s.attitude);
  j["attitude_control"] = {{"kp", array(s.attitude_kp)}, {"kd", array(s.attitude_kd)}};
  j["external_force"] = array(s.external_force);
  return j;
}

Json rack(const RackSpec& r) {
  Json j;
  j["name"] = r.name;
  j["mass"] = r.mass;
  j["inertia"] = matrix(r.inertia);
  j["position"] = array(r.position);
  j["attitude"] = array(r.attitude);
  j["external_force"] = array(r.external_force);
  j["initial_offset"] = array(r.initial_offset);
  j["initial_rotation"] = array(r.initial_rotation);
  j["initial_velocity"] = array(r.initial_velocity);
  j["initial_angular_velocity"] = array(r.initial_angular_velocity);
  j["sway_limit"] = r.sway_limit;
  return j;
}

Json umbilical(const UmbilicalSpec& u) {
  Json j;
  j["name"] = u.name;
  j["rack"] = u.rack;
  j["point"] = array(u.point);
  j["stiffness"] = matrix(u.stiffness);
  j["damping"] = matrix(u.damping);
  j["damping_ratio"] = u.damping_ratio ? Json(*u.damping_ratio) : Json(nullptr);
  j["preload"] = to_string(u.preload);
  if (u.amplitude_dependence) {
    const AmplitudeDependenceSpec& a = *u.amplitude_dependence;
    j["amplitude_dependence"] = {{"small_motion_factor", a.small_motion_factor},
                                 {"transition", a.transition},
                                 {"rotation_transition", a.rotation_transition}};
  }
  return j;
}

Json disturber(const DisturberSpec& d) {
  Json j;
  j["name"] = d.name;
  j["body"] = d.body;
  j["position"] = array(d.position);
  j["axis"] = array(d.axis);
  j["speed"] = d.speed;
  j["imbalance_mass"] = d.imbalance_mass;
  j["eccentricity"] = d.eccentricity;
  j["rotor_mass"] = d.rotor_mass;
  j["rotor_radius"] = d.rotor_radius;
  j["axial_inertia"] = d.axial_inertia;
  j["transverse_inertia"] = d.transverse_inertia;
  j["phase"] = d.phase;
  j["model"] = to_string(d.model);
  j["start"] = d.start;
  j["ramp"] = d.ramp;
  return j;
}

Json sine(const SineSpec& s) {
  Json j;
  j["kind"] = to_string(s.kind);
  j["axis"] = array(s.axis);
  j["amplitude"] = s.amplitude;
  j["frequency"] = s.frequency;
  j["phase"] = s.phase;
  j["start"] = s.start;
  j["ramp"] = s.ramp;
  return j;
}

Json random_motion(const RandomSpec& r) {
  Json j;
  j["kind"] = to_string(r.kind);
  j["axis"] = array(r.axis);
  j["psd_frequency"] = array(r.psd_frequency);
  j["psd_value"] = array(r.psd_value);
  j["f_min"] = r.f_min;
  j["f_max"] = r.f_max;
  j["components"] = r.components;
  j["seed"] = r.seed;
  return j;
}

Json csv(const CsvSeriesSpec& c) {
  Json j;
  j["file"] = c.file;
  j["time_column"] = c.time_column;
  j["columns"] = c.columns;
  j["scale"] = c.scale;
  j["samples"] = c.t.size();
  j["t"] = array(c.t);
  Json a = Json::array();
  for (const Vec3& v : c.a) a.push_back(array(v));
  j["a"] = std::move(a);
  return j;
}

Json station_motion(const StationMotionSpec& m) {
  Json j;
  j["sines"] = Json::array();
  for (const auto& s : m.sines) j["sines"].push_back(sine(s));
  j["random"] = Json::array();
  for (const auto& r : m.random) j["random"].push_back(random_motion(r));
  j["csv"] = m.csv ? csv(*m.csv) : Json(nullptr);
  return j;
}

Json force(const PointForceSpec& f) {
  Json j;
  j["name"] = f.name;
  j["body"] = f.body;
  j["point"] = array(f.point);
  j["direction"] = array(f.direction);
  j["shape"] = to_string(f.shape);
  j["amplitude"] = f.amplitude;
  j["frequency"] = f.frequency;
  j["phase"] = f.phase;
  j["start"] = f.start;
  j["duration"] = f.duration;
  j["ramp"] = f.ramp;
  j["harmonics"] = Json::array();
  for (const auto& h : f.harmonics) j["harmonics"].push_back({{"amplitude", h.amplitude}, {"phase", h.phase}});
  return j;
}

Json point(const PointSpec& p) {
  Json j;
  j["name"] = p.name;
  j["body"] = p.body;
  j["position"] = array(p.position);
  return j;
}

Json aris_section(const ArisSpec& a) {
  Json j;
  j["enabled"] = a.enabled;
  j["rack"] = a.rack;
  j["loop_gain"] = a.controller.loop_gain;
  j["target_frequency"] = a.controller.pk_omega;
  j["failed_actuators"] = a.failed_actuators;
  j["passive_stiffness"] = a.passive_stiffness;
  const aris::ArisControllerSpec& c = a.controller;
  Json cj;
  const std::pair<const char*, const aris::TfSpec*> blocks[] = {
      {"elliptic", &c.elliptic},   {"accel_filter", &c.accel_filter}, {"accel_comp", &c.accel_comp},
      {"lag", &c.lag},             {"pos_analog", &c.pos_analog},     {"pos_filter", &c.pos_filter},
      {"actuator", &c.actuator}};
  for (const auto& b : blocks)  // resolved polynomial form, highest power first
  {
    const aris::TransferFunction tf = aris::transfer_function(*b.second);
    cj[b.first] = {{"num", array(tf.num())}, {"den", array(tf.den())}};
  }
  cj["pid"] = {{"p", c.kp}, {"i", c.ki}, {"d", c.kd}, {"derivative_pole", c.deriv_pole}};
  Json zero = Json::array();
  for (const auto& e : c.pk_zero) zero.push_back({static_cast<double>(e.first), static_cast<double>(e.second)});
  cj["pk"] = {{"mass", to_string(c.pk_mass)}, {"zero", std::move(zero)}};
  cj["cg"] = array(c.cg);
  cj["accel_loop"] = c.accel_loop;
  cj["position_loop"] = c.position_loop;
  cj["stiffness_compensation"] = c.stiffness_compensation;
  cj["sample_rate"] = c.sample_rate;
  j["controller"] = std::move(cj);
  j["force_limit"] = array(a.force_limit);
  j["record_states"] = a.record_states;
  const ArisSpec::Accelerometers& s = a.accelerometers;
  j["sensors"] = {{"accelerometers",
                   {{"location", to_string(s.location)},
                    {"noise_density", s.noise_density},
                    {"bias", s.bias},
                    {"quantization", s.quantization},
                    {"seed", s.seed},
                    {"noise_rate", s.noise_rate}}}};
  return j;
}

template <class T, class F>
Json list(const std::vector<T>& v, F f) {
  Json a = Json::array();
  for (const auto& e : v) a.push_back(f(e));
  return a;
}

}  // namespace

json::Json scenario_json(const Scenario& s) {
  Json j;
  j["units"] = units_note();
  j["name"] = s.name;
  j["description"] = s.description;
  j["source_file"] = s.source_file;
  j["overrides"] = s.overrides;
  j["duration"] = s.duration;
  j["orbit"] = orbit(s.orbit);
  j["terms"] = terms(s.terms);
  j["integrator"] = integrator(s.integrator);
  j["output"] = output(s.output);
  j["station"] = station(s.station);
  j["racks"] = list(s.racks, rack);
  j["umbilicals"] = list(s.umbilicals, umbilical);
  j["disturbers"] = list(s.disturbers, disturber);
  j["disturbances"] = {{"station", station_motion(s.station_motion)}, {"forces", list(s.forces, force)}};
  j["points"] = list(s.points, point);
  // only when given (older outputs stay unchanged): one ARIS an object, as
  // always; several a list of such objects in rack order, each naming its rack
  if (s.aris.size() == 1) j["aris"] = aris_section(s.aris.front());
  if (s.aris.size() > 1) j["aris"] = list(s.aris, aris_section);
  j["source_text"] = s.source_text;
  return j;
}

std::string scenario_to_json(const Scenario& s) { return json::pretty(scenario_json(s)) + "\n"; }

}  // namespace arisim
