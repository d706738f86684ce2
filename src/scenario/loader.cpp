// Scenario loader: one small reader per YAML section, validation as we go.
// Sections are read in dependency order (racks before the umbilicals,
// disturbers, forces and points that name them), whatever the file's order.
#include "arisim/scenario/loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>

#include "arisim/aris/geometry.hpp"
#include "arisim/aris/lti.hpp"
#include "arisim/error.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/schema.hpp"
#include "arisim/scenario/station_modes_file.hpp"
#include "loader_parts.hpp"

namespace arisim {
namespace scen {
namespace {

namespace u = units;

// A mapping of the scenario: the keys it may hold come from the schema table.
MapView scenario_map(const Ctx& c) { return MapView(c, schema::yaml_children(schema::pattern_of(c.path()))); }

// An enum value: its choices come from the schema table (whose Enum keys take
// them from E's table, scenario/enums.hpp); the text is parsed to E here, once.
template <class E>
E read_enum(const Ctx& c) {
  const schema::Key* k = schema::find(schema::pattern_of(c.path()));
  if (!k || k->type != schema::Type::Enum) throw std::logic_error("no enum key '" + c.path() + "' in the schema table");
  const std::optional<E> v = enum_from_string<E>(read_choice(c, k->choices));
  if (!v) throw std::logic_error("key '" + c.path() + "': the schema's choices are not E's table");
  return *v;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

// Names of the bodies a disturber, force or point may sit on (and a flexible
// station's nodes).
struct Bodies {
  std::vector<std::string> racks;
  bool flexible = false;           // station.mode: flexible
  std::vector<std::string> nodes;  // its station.nodes names
  const StationModalSpec* modal = nullptr;  // its nodes' positions
  bool has(const std::string& b) const {
    return b == "station" || std::find(racks.begin(), racks.end(), b) != racks.end();
  }
  std::string list() const {
    std::string s = "station";
    for (const auto& r : racks) s += ", " + r;
    return s;
  }
};

std::string read_body(const MapView& m, const Bodies& bodies, const std::string& fallback) {
  const auto c = m.get("body");
  const std::string b = c ? read_string(*c) : fallback;
  if (!bodies.has(b)) {
    const std::string reason = "no body named '" + b + "' (bodies: " + bodies.list() + ")";
    if (c) c->fail(reason);
    m.ctx().fail_key("body", reason);
  }
  return b;
}

// A name unique within its list.
std::string unique_name(const MapView& m, const std::string& fallback, std::set<std::string>& seen,
                        const std::string& what) {
  const auto c = m.get("name");
  const std::string n = c ? read_name(*c) : fallback;
  if (!seen.insert(n).second) {
    const std::string reason = "duplicate " + what + " name '" + n + "'";
    if (c) c->fail(reason);
    m.ctx().fail_key("name", reason);
  }
  return n;
}

// A station node's name (racks[i].station_node, umbilicals[i].station_node,
// disturbers/forces/points[i].node, aris.actuator_nodes[j]): a flexible
// station's node.
std::string read_node(const Ctx& c, const Bodies& bodies) {
  const std::string n = read_name(c);
  if (!bodies.flexible) c.fail("names a station node, but the station is not flexible (station.mode: flexible)");
  if (std::find(bodies.nodes.begin(), bodies.nodes.end(), n) == bodies.nodes.end()) {
    std::string have;
    for (const auto& x : bodies.nodes) have += (have.empty() ? "" : ", ") + x;
    c.fail("no station node named '" + n + "' (station.nodes: " + have + ")");
  }
  return n;
}

// The position of node `name` (read_node checked it).
Vec3 node_position(const StationModalSpec& m, const std::string& name) {
  for (const auto& n : m.nodes)
    if (n.name == name) return n.position;
  return Vec3::Zero();
}

// disturbers/forces/points[i].node: on the station body only.
std::string read_body_node(const MapView& m, const Bodies& bodies, const std::string& body) {
  const auto v = m.get("node");
  if (!v) return "";
  if (body != "station") v->fail("a node is a station node: give it with body: station (body is '" + body + "')");
  return read_node(*v, bodies);
}

void read_orbit(const Ctx& c, OrbitSpec& o) {
  const MapView m = scenario_map(c);
  if (auto v = m.get("mu")) o.mu = read_positive(*v, u::kGravParam);
  if (auto v = m.get("earth_radius")) o.earth_radius = read_positive(*v, u::kLength);
  if (auto v = m.get("eccentricity")) {
    o.eccentricity = read_scalar(*v, u::kDimensionless);
    if (!(o.eccentricity >= 0 && o.eccentricity < 1))
      v->fail("eccentricity must be in [0, 1) (a closed orbit), got " + fmt(o.eccentricity));
  }
  if (auto v = m.get("true_anomaly")) o.true_anomaly = read_scalar(*v, u::kAngle);
  const auto alt = m.get("altitude"), sma = m.get("semi_major_axis");
  if (alt && sma) sma->fail("give either altitude or semi_major_axis, not both");
  if (!alt && !sma) m.fail_missing("altitude", "or 'semi_major_axis'");
  const Ctx& at = alt ? *alt : *sma;
  o.semi_major_axis = alt ? read_scalar(*alt, u::kLength) + o.earth_radius : read_scalar(*sma, u::kLength);
  const double perigee = o.semi_major_axis * (1 - o.eccentricity);
  if (!(perigee > o.earth_radius))
    at.fail("perigee radius a(1-e) = " + fmt(perigee / 1e3) + " km is inside the Earth (earth_radius " +
            fmt(o.earth_radius / 1e3) + " km)");
}

void read_terms(const Ctx& c, TermSwitches& t) {
  // the one table of switchable terms (orbit/terms.hpp)
  std::vector<std::pair<const char*, bool*>> table;
  for (const auto& info : kTermTable) table.push_back({info.name, &(t.*info.flag)});
  const MapView m = scenario_map(c);
  for (const auto& e : table)
    if (auto v = m.get(e.first)) *e.second = read_bool(*v);
}

void read_integrator(const Ctx& c, IntegratorSpec& s) {
  const MapView m = scenario_map(c);
  if (auto v = m.get("method"))
    s.method = read_enum<IntegratorMethod>(*v);
  if (auto v = m.get("accuracy")) {
    s.accuracy = read_positive(*v, u::kDimensionless);
    if (s.accuracy >= 1) v->fail("accuracy is a relative tolerance and must be < 1, got " + fmt(s.accuracy));
  }
  if (auto v = m.get("length_scale")) s.length_scale = read_positive(*v, u::kLength);
  if (auto v = m.get("angle_scale")) s.angle_scale = read_positive(*v, u::kAngle);
  if (auto v = m.get("time_scale")) s.time_scale = read_positive(*v, u::kTime);
  if (auto v = m.get("max_step")) s.max_step = read_positive(*v, u::kTime);
}

void read_output(const Ctx& c, OutputSpec& s) {
  const MapView m = scenario_map(c);
  if (auto v = m.get("rate")) s.rate = read_positive(*v, u::kFrequency);
  if (auto v = m.get("chunk")) s.chunk = static_cast<int>(read_int(*v, 1, 1 << 24));
  if (auto v = m.get("specific_force")) s.specific_force = read_enum<SpecificForceMode>(*v);
  if (auto v = m.get("checkpoint_interval")) s.checkpoint_interval = read_positive(*v, u::kTime);
  if (auto v = m.get("accelerations")) s.accelerations = read_enum<AccelerationSource>(*v);
  if (auto v = m.get("allow_aliasing")) s.allow_aliasing = read_bool(*v);
}

// start: and ramp: of an excitation (disturbance/envelope.hpp), both >= 0.
void read_envelope(const MapView& m, double& start, double& ramp) {
  if (auto v = m.get("start")) start = read_nonnegative(*v, u::kTime);
  if (auto v = m.get("ramp")) ramp = read_nonnegative(*v, u::kTime);
}

Vec3 read_gains(const Ctx& c, const u::Dimension& d) {
  const Vec3 g = read_vec3(c, d);
  if ((g.array() < 0).any()) c.fail("gains must not be negative");
  return g;
}

std::string folder_join(const std::string& dir, const std::string& file);

// station.modes[k] (inline): frequency, damping_ratio, modal_mass and the
// shape per node, stored mass-normalised (shape / sqrt(modal_mass)).
StationModeSpec read_station_mode(const Ctx& c, const std::vector<StationNodeSpec>& nodes) {
  const MapView m = scenario_map(c);
  StationModeSpec k;
  k.frequency = read_positive(m.require("frequency", "e.g. 0.8 Hz"), u::kFrequency);
  if (auto v = m.get("damping_ratio")) k.damping_ratio = read_nonnegative(*v, u::kDimensionless);
  const double mass = read_positive(m.require("modal_mass", "the generalised mass of the shape as given, e.g. 1e4 kg"),
                                    u::kMass);
  k.shape.assign(nodes.size(), Vec6::Zero());
  const Ctx sc = m.require("shape", "per node: {translation: [..], rotation: [.. rad/m]}");
  std::vector<std::string> names;
  for (const auto& n : nodes) names.push_back(n.name);
  const MapView sm(sc, names);  // an unknown node is an unknown key
  const double scale = 1.0 / std::sqrt(mass);
  for (size_t i = 0; i < nodes.size(); ++i) {
    const auto e = sm.get(nodes[i].name);
    if (!e) continue;  // a node not listed: zero shape
    const MapView nm(*e, {"translation", "rotation"});
    if (auto v = nm.get("translation")) k.shape[i].head<3>() = scale * read_vec3(*v, u::kDimensionless);
    if (auto v = nm.get("rotation")) k.shape[i].tail<3>() = scale * read_vec3(*v, u::kAngle / u::kLength);
  }
  return k;
}

// station.coupling, interface, nodes, modes (station.mode: flexible only).
void read_flexible_station(const MapView& m, StationSpec& s) {
  StationModalSpec& f = s.flexible;
  const bool flexible = s.mode == StationMode::Flexible;
  for (const char* key : {"coupling", "interface", "nodes", "modes"})
    if (auto v = m.get(key); v && !flexible)
      v->fail(std::string("'") + key + "' describes a flexible station: give it with station.mode: flexible");
  if (!flexible) return;
  if (auto v = m.get("coupling")) f.coupling = read_enum<StationCoupling>(*v);
  if (auto v = m.get("interface")) f.interface = read_enum<StationInterface>(*v);
  std::set<std::string> names;
  if (auto v = m.get("nodes"))
    for (const auto& e : read_seq(*v)) {
      const MapView nm = scenario_map(e);
      StationNodeSpec n;
      nm.require("name", "e.g. rack_site_a");
      n.name = unique_name(nm, "", names, "station node");
      n.position = read_vec3(nm.require("position", "from the station CM, station axes, e.g. [10 m, 2 m, 0 m]"),
                             u::kLength);
      f.nodes.push_back(n);
    }
  const Ctx mc = m.require("modes", "a list of modes, or {file: station_modes.h5}");
  if (mc.node().IsMap()) {
    const MapView fm(mc, {"file"});
    const Ctx fc = fm.require("file", "a modal file, .h5 or .csv (docs/scenario-reference.md)");
    f.file = folder_join(fc.source().dir, read_string(fc));
    read_station_modes_file(f.file, fc.source().file, fc.line(), f);
  } else {
    if (f.nodes.empty()) m.require("nodes").fail("a flexible station needs at least one node");
    for (const auto& e : read_seq(mc)) f.modes.push_back(read_station_mode(e, f.nodes));
  }
  if (f.nodes.empty()) mc.fail("a flexible station needs at least one node (station.nodes, or the modal file's)");
  if (f.modes.empty()) mc.fail("a flexible station needs at least one mode");
}

void read_station(const Ctx& c, StationSpec& s) {
  const MapView m = scenario_map(c);
  if (auto v = m.get("mode")) s.mode = read_enum<StationMode>(*v);
  if (auto v = m.get("mass")) s.mass = read_positive(*v, u::kMass);
  if (auto v = m.get("inertia")) {
    s.inertia = read_mat3(*v, u::kInertia);
    check_inertia(*v, s.inertia);
  }
  if (auto v = m.get("attitude")) s.attitude = read_vec3(*v, u::kAngle);
  if (auto v = m.get("attitude_control")) {
    const MapView ac = scenario_map(*v);
    if (auto k = ac.get("kp")) s.attitude_kp = read_gains(*k, u::kRotStiffness);
    if (auto k = ac.get("kd")) s.attitude_kd = read_gains(*k, u::kDampingRot);
  }
  if (auto v = m.get("external_force")) s.external_force = read_vec3(*v, u::kForce);
  read_flexible_station(m, s);
}

// aris_block: receives racks[i].aris (read after every rack is known).
RackSpec read_rack(const Ctx& c, std::set<std::string>& names, std::optional<Ctx>& aris_block, const Bodies& bodies) {
  const MapView m = scenario_map(c);
  aris_block = m.get("aris");
  RackSpec r;
  r.name = unique_name(m, r.name, names, "rack");
  if (r.name == "station" || r.name == "elements") m.require("name").fail("rack name '" + r.name + "' is reserved");
  r.mass = read_positive(m.require("mass"), u::kMass);
  const Ctx ic = m.require("inertia");
  r.inertia = read_mat3(ic, u::kInertia);
  check_inertia(ic, r.inertia);
  if (auto v = m.get("position")) r.position = read_vec3(*v, u::kLength);
  if (auto v = m.get("attitude")) r.attitude = read_vec3(*v, u::kAngle);
  if (auto v = m.get("external_force")) r.external_force = read_vec3(*v, u::kForce);
  if (auto v = m.get("initial_offset")) r.initial_offset = read_vec3(*v, u::kLength);
  if (auto v = m.get("initial_rotation")) r.initial_rotation = read_vec3(*v, u::kAngle);
  if (auto v = m.get("initial_velocity")) r.initial_velocity = read_vec3(*v, u::kVelocity);
  if (auto v = m.get("initial_angular_velocity")) r.initial_angular_velocity = read_vec3(*v, u::kAngularRate);
  if (auto v = m.get("sway_limit")) r.sway_limit = read_positive(*v, u::kLength);
  if (auto v = m.get("station_node")) r.station_node = read_node(*v, bodies);
  return r;
}

const std::array<u::Dimension, 4> kStiffnessBlocks = {u::kStiffness, u::kForcePerAngle, u::kForce, u::kRotStiffness};
const std::array<u::Dimension, 4> kDampingBlocks = {u::kDampingTr, u::kDampingCross, u::kImpulse, u::kDampingRot};

Mat6 read_umbilical_stiffness(const MapView& m) {
  const auto full = m.get("stiffness"), ktr = m.get("k_translation"), krot = m.get("k_rotation");
  if (full && (ktr || krot))
    full->fail("give either 'stiffness' (6x6) or 'k_translation' and 'k_rotation', not both");
  if (full) {
    const Mat6 k = read_mat6(*full, kStiffnessBlocks);
    check_sym_psd(*full, k, "stiffness matrix");
    return k;
  }
  if (!ktr && !krot) m.fail_missing("stiffness", "or 'k_translation' and 'k_rotation'");
  if (!ktr) m.fail_missing("k_translation", "'k_rotation' is given");
  if (!krot) m.fail_missing("k_rotation", "'k_translation' is given");
  const Vec3 kt = read_vec3(*ktr, u::kStiffness), kr = read_vec3(*krot, u::kRotStiffness);
  if ((kt.array() < 0).any()) ktr->fail("stiffness must not be negative");
  if ((kr.array() < 0).any()) krot->fail("stiffness must not be negative");
  Mat6 k = Mat6::Zero();
  k.diagonal() << kt, kr;
  return k;
}

// umbilicals[i].amplitude_dependence (elements/amplitude_stiffness.hpp)
AmplitudeDependenceSpec read_amplitude_dependence(const Ctx& c) {
  const MapView m = scenario_map(c);
  AmplitudeDependenceSpec a;
  const Ctx fc = m.require("small_motion_factor", "K_small / K_large, >= 1");
  a.small_motion_factor = read_positive(fc, u::kDimensionless);
  if (a.small_motion_factor < 1.0) fc.fail("must be >= 1 (the umbilical is stiffer for small motions)");
  a.transition = read_positive(m.require("transition", "a length, e.g. 1 mm"), u::kLength);
  if (auto v = m.get("rotation_transition")) a.rotation_transition = read_positive(*v, u::kAngle);
  return a;
}

UmbilicalSpec read_umbilical(const Ctx& c, const Bodies& bodies, std::set<std::string>& names) {
  const MapView m = scenario_map(c);
  UmbilicalSpec s;
  s.name = unique_name(m, s.name, names, "umbilical");
  const auto rc = m.get("rack");
  s.rack = rc ? read_string(*rc) : s.rack;
  if (std::find(bodies.racks.begin(), bodies.racks.end(), s.rack) == bodies.racks.end()) {
    std::string have;
    for (const auto& r : bodies.racks) have += (have.empty() ? "" : ", ") + r;
    const std::string reason = "no rack named '" + s.rack + "' (racks: " + have + ")";
    if (rc) rc->fail(reason);
    c.fail_key("rack", reason);
  }
  if (auto v = m.get("point")) s.point = read_vec3(*v, u::kLength);
  s.stiffness = read_umbilical_stiffness(m);
  const auto dm = m.get("damping"), dr = m.get("damping_ratio");
  if (dm && dr) dr->fail("give either 'damping' (6x6) or 'damping_ratio', not both");
  if (dm) {
    s.damping = read_mat6(*dm, kDampingBlocks);
    check_sym_psd(*dm, s.damping, "damping matrix");
  }
  if (dr) s.damping_ratio = read_nonnegative(*dr, u::kDimensionless);
  if (auto v = m.get("preload")) s.preload = read_enum<PreloadMode>(*v);
  if (auto v = m.get("amplitude_dependence")) s.amplitude_dependence = read_amplitude_dependence(*v);
  if (auto v = m.get("station_node")) s.station_node = read_node(*v, bodies);
  return s;
}

DisturberSpec read_disturber(const Ctx& c, const Bodies& bodies, std::set<std::string>& names) {
  const MapView m = scenario_map(c);
  DisturberSpec d;
  d.name = unique_name(m, d.name, names, "disturber");
  if (auto h = m.get("host")) {  // a synonym of body
    if (m.has("body")) h->fail("give either 'body' or its synonym 'host', not both");
    d.body = read_string(*h);
    if (!bodies.has(d.body)) h->fail("no body named '" + d.body + "' (bodies: " + bodies.list() + ")");
  } else {
    d.body = read_body(m, bodies, d.body);
  }
  d.node = read_body_node(m, bodies, d.body);
  if (!d.node.empty()) d.position = node_position(*bodies.modal, d.node);  // unless given
  if (auto v = m.get("position")) d.position = read_vec3(*v, u::kLength);
  if (auto v = m.get("axis")) d.axis = read_axis(*v);
  d.speed = read_angular_speed(m.require("speed", "rad/s, rpm, or Hz = revolutions per second"));
  if (auto v = m.get("rotor_mass")) d.rotor_mass = read_nonnegative(*v, u::kMass);
  if (auto v = m.get("rotor_radius")) d.rotor_radius = read_nonnegative(*v, u::kLength);
  // Appendix C: m_p = 0.5 % of the rotor mass, e = 0.5 % of its radius.
  if (auto v = m.get("imbalance_mass")) d.imbalance_mass = read_nonnegative(*v, u::kMass);
  else if (m.has("rotor_mass")) d.imbalance_mass = 0.005 * d.rotor_mass;
  else m.fail_missing("imbalance_mass", "or 'rotor_mass' for the Appendix C rule m_p = 0.5% of the rotor mass");
  if (auto v = m.get("eccentricity")) d.eccentricity = read_nonnegative(*v, u::kLength);
  else if (m.has("rotor_radius")) d.eccentricity = 0.005 * d.rotor_radius;
  else m.fail_missing("eccentricity", "or 'rotor_radius' for the Appendix C rule e = 0.5% of the radius");
  // Balanced rotor: a uniform disc unless given.
  const double disc = d.rotor_mass * d.rotor_radius * d.rotor_radius;
  d.axial_inertia = 0.5 * disc;
  d.transverse_inertia = 0.25 * disc;
  if (auto v = m.get("axial_inertia")) d.axial_inertia = read_nonnegative(*v, u::kInertia);
  if (auto v = m.get("transverse_inertia")) d.transverse_inertia = read_nonnegative(*v, u::kInertia);
  if (auto v = m.get("phase")) d.phase = read_scalar(*v, u::kAngle);
  if (auto v = m.get("model")) d.model = read_enum<DisturberModel>(*v);
  read_envelope(m, d.start, d.ramp);
  if (d.start > 0.0 && d.ramp <= 0.0 && d.model == DisturberModel::Body)
    m.require("start").fail("a rotor body (model: body) that starts later needs a ramp > 0 (e.g. 'ramp: 10 s'): "
                            "its speed cannot jump (the drive torque would be an impulse); or use model: force");
  return d;
}

MotionKind read_kind(const MapView& m) {
  const auto v = m.get("kind");
  return v ? read_enum<MotionKind>(*v) : SineSpec().kind;
}

SineSpec read_sine(const Ctx& c) {
  const MapView m = scenario_map(c);
  SineSpec s;
  s.kind = read_kind(m);
  if (auto v = m.get("axis")) s.axis = read_axis(*v);
  s.amplitude = read_scalar(m.require("amplitude"),
                            s.kind == MotionKind::Rotation ? u::kAngularAcceleration : u::kAcceleration);
  s.frequency = read_positive(m.require("frequency"), u::kFrequency);
  if (auto v = m.get("phase")) s.phase = read_scalar(*v, u::kAngle);
  read_envelope(m, s.start, s.ramp);
  if (s.start > 0.0 && s.ramp <= 0.0)
    m.require("start").fail("a station sine that starts later needs a ramp > 0 (e.g. 'ramp: 10 s'): without one "
                            "the prescribed station position would jump at the start");
  return s;
}

RandomSpec read_random(const Ctx& c) {
  const MapView m = scenario_map(c);
  RandomSpec r;
  r.kind = read_kind(m);
  if (auto v = m.get("axis")) r.axis = read_axis(*v);
  const Ctx fc = m.require("psd_frequency"), vc = m.require("psd_value");
  r.psd_frequency = read_list(fc, u::kFrequency);
  r.psd_value = read_list(vc, r.kind == MotionKind::Rotation ? u::kPsdAngAccel : u::kPsdAccel);
  if (r.psd_frequency.empty()) fc.fail("needs at least one frequency");
  if (r.psd_value.size() != r.psd_frequency.size())
    vc.fail("has " + std::to_string(r.psd_value.size()) + " values for " + std::to_string(r.psd_frequency.size()) +
            " frequencies");
  for (size_t i = 0; i < r.psd_frequency.size(); ++i) {
    if (r.psd_frequency[i] < 0) fc.fail("frequency " + std::to_string(i) + " is negative");
    if (i > 0 && !(r.psd_frequency[i] > r.psd_frequency[i - 1]))
      fc.fail("frequencies must increase strictly: entry " + std::to_string(i) + " (" + fmt(r.psd_frequency[i]) +
              " Hz) is not above entry " + std::to_string(i - 1) + " (" + fmt(r.psd_frequency[i - 1]) + " Hz)");
    if (r.psd_value[i] < 0) vc.fail("PSD value at entry " + std::to_string(i) + " is negative (" + fmt(r.psd_value[i]) + ")");
  }
  if (auto v = m.get("f_min")) r.f_min = read_nonnegative(*v, u::kFrequency);
  if (auto v = m.get("f_max")) r.f_max = read_positive(*v, u::kFrequency);
  if (!(r.f_max > r.f_min))
    c.fail_key(m.has("f_max") ? "f_max" : "f_min", "f_max (" + fmt(r.f_max) + " Hz) must exceed f_min (" + fmt(r.f_min) + " Hz)");
  if (auto v = m.get("components")) r.components = static_cast<int>(read_int(*v, 1, 1000000));
  if (auto v = m.get("seed")) r.seed = static_cast<unsigned>(read_int(*v, 0, 4294967295L));
  return r;
}

std::string folder_join(const std::string& dir, const std::string& file) {
  if (file.empty() || file[0] == '/' || dir.empty()) return file;
  return dir + "/" + file;
}

CsvSeriesSpec read_csv_spec(const Ctx& c) {
  const MapView m = scenario_map(c);
  CsvSeriesSpec s;
  const Ctx fc = m.require("file");
  s.file = folder_join(c.source().dir, read_string(fc));
  if (auto v = m.get("time_column")) s.time_column = read_string(*v);
  const Ctx cc = m.require("columns", "the three acceleration columns x, y, z");
  for (const auto& e : read_seq(cc)) s.columns.push_back(read_string(e));
  if (s.columns.size() != 3) cc.fail("expected 3 column names (x, y, z), got " + std::to_string(s.columns.size()));
  {
    const Ctx v = m.require("unit", "the unit of the acceleration columns, e.g. 'ug' or 'm/s^2'");
    try {
      s.scale = u::unit_factor(read_string(v), u::kAcceleration);
    } catch (const std::invalid_argument& e) {
      v.fail(e.what());
    }
  }
  load_csv(s, fc);
  return s;
}

void read_station_motion(const Ctx& c, StationMotionSpec& s) {
  const MapView m = scenario_map(c);
  if (auto v = m.get("sines"))
    for (const auto& e : read_seq(*v)) s.sines.push_back(read_sine(e));
  if (auto v = m.get("random"))
    for (const auto& e : read_seq(*v)) s.random.push_back(read_random(e));
  if (auto v = m.get("csv")) s.csv = read_csv_spec(*v);
}

// disturbances.forces[i].harmonics: harmonic k+1 of the fundamental, one {amplitude, phase} each.
void read_harmonics(const MapView& m, PointForceSpec& f) {
  const Ctx list = m.require("harmonics", "a harmonics force needs a list of {amplitude, phase}");
  for (const auto& e : read_seq(list)) {
    const MapView h = scenario_map(e);
    ForceHarmonicSpec k;
    k.amplitude = read_scalar(h.require("amplitude"), u::kForce);
    if (auto v = h.get("phase")) k.phase = read_scalar(*v, u::kAngle);
    f.harmonics.push_back(k);
  }
  if (f.harmonics.empty()) list.fail("a harmonics force needs at least one harmonic");
}

PointForceSpec read_force(const Ctx& c, const Bodies& bodies, std::set<std::string>& names) {
  const MapView m = scenario_map(c);
  PointForceSpec f;
  f.name = unique_name(m, f.name, names, "force");
  f.body = read_body(m, bodies, f.body);
  f.node = read_body_node(m, bodies, f.body);
  if (!f.node.empty()) f.point = node_position(*bodies.modal, f.node);  // unless given
  if (auto v = m.get("point")) f.point = read_vec3(*v, u::kLength);
  if (auto v = m.get("direction")) f.direction = read_axis(*v);
  if (auto v = m.get("shape")) f.shape = read_enum<ForceShape>(*v);
  const bool harmonics = f.shape == ForceShape::Harmonics;
  if (!harmonics)
    f.amplitude = read_scalar(m.require("amplitude"), f.shape == ForceShape::Impulse ? u::kImpulse : u::kForce);
  else if (auto v = m.get("amplitude"))
    v->fail("a harmonics force has no amplitude of its own: give each harmonic its amplitude (harmonics[k].amplitude)");
  if (auto v = m.get("frequency")) f.frequency = read_nonnegative(*v, u::kFrequency);
  else if (f.shape == ForceShape::Sine) m.fail_missing("frequency", "a sine force needs one");
  else if (harmonics) m.fail_missing("frequency", "a harmonics force needs its fundamental frequency");
  if (harmonics) read_harmonics(m, f);
  else if (auto v = m.get("harmonics")) v->fail("harmonics are for shape: harmonics (this force's shape is " + to_string(f.shape) + ")");
  if (auto v = m.get("phase")) {
    if (harmonics) v->fail("a harmonics force has no phase of its own: give each harmonic its phase (harmonics[k].phase)");
    f.phase = read_scalar(*v, u::kAngle);
  }
  if (auto v = m.get("start")) f.start = read_nonnegative(*v, u::kTime);
  if (auto v = m.get("duration")) f.duration = read_positive(*v, u::kTime);
  if (auto v = m.get("ramp")) {
    f.ramp = read_nonnegative(*v, u::kTime);
    if (f.shape == ForceShape::Impulse) v->fail("an impulse has no ramp (it lasts 'duration'); ramps are for sine and step forces");
  }
  return f;
}

void read_disturbances(const Ctx& c, Scenario& s, const Bodies& bodies) {
  const MapView m = scenario_map(c);
  if (auto v = m.get("station")) read_station_motion(*v, s.station_motion);
  std::set<std::string> names;
  if (auto v = m.get("forces"))
    for (const auto& e : read_seq(*v)) s.forces.push_back(read_force(e, bodies, names));
}

PointSpec read_point(const Ctx& c, const Bodies& bodies, std::set<std::string>& names) {
  const MapView m = scenario_map(c);
  PointSpec p;
  p.name = read_name(m.require("name"));
  if (!names.insert(p.name).second) m.require("name").fail("duplicate point name '" + p.name + "'");
  p.body = read_body(m, bodies, p.body);
  p.node = read_body_node(m, bodies, p.body);
  if (!p.node.empty()) p.position = node_position(*bodies.modal, p.node);  // unless given
  if (auto v = m.get("position")) p.position = read_vec3(*v, u::kLength);
  return p;
}

// "0.5 dB" or 0.5 -> 0.5 (a level in decibels).
double read_db(const Ctx& c) {
  if (c.node().IsScalar()) {
    std::string t = c.node().Scalar();
    const size_t n = t.size();
    if (n > 2 && (t.compare(n - 2, 2, "dB") == 0 || t.compare(n - 2, 2, "db") == 0)) {
      YAML::Node stripped(t.substr(0, n - 2));
      return read_positive(Ctx(stripped, c.path(), &c.source(), c.line()), u::kDimensionless);
    }
  }
  return read_positive(c, u::kDimensionless);
}

// Roots [rad/s]: each entry a real number or an [re, im] pair (im != 0 stands
// for the conjugate pair re +- j im).
std::vector<aris::cplx> read_roots(const Ctx& c) {
  std::vector<aris::cplx> r;
  for (const auto& e : read_seq(c)) {
    if (e.node().IsSequence()) {
      const std::vector<double> v = read_list(e, u::kAngularRate);
      if (v.size() != 2) e.fail("a complex root is [re, im], got " + std::to_string(v.size()) + " numbers");
      r.emplace_back(v[0], v[1]);
      if (v[1] != 0.0) r.emplace_back(v[0], -v[1]);
    } else {
      r.emplace_back(read_scalar(e, u::kAngularRate), 0.0);
    }
  }
  return r;
}

// One LTI block: {num, den} | {zeros, poles, gain} | {elliptic: {order, passband, ripple, stopband}}.
// Checked by building its transfer function (improper, zero denominator, ...);
// kept as the data given (the elliptic design as its zeros, poles and gain).
aris::TfSpec read_tf(const Ctx& c, const std::string& name) {
  const MapView m = scenario_map(c);
  const bool poly = m.has("num") || m.has("den"), zpk = m.has("zeros") || m.has("poles") || m.has("gain"),
             ell = m.has("elliptic");
  if (int(poly) + int(zpk) + int(ell) != 1)
    c.fail("give one of {num, den}, {zeros, poles, gain} or {elliptic: {...}}");
  try {
    if (poly) {
      const std::vector<double> num = read_list(m.require("num"), u::kDimensionless);
      const std::vector<double> den = read_list(m.require("den"), u::kDimensionless);
      if (num.empty()) m.require("num").fail("needs at least one coefficient");
      if (den.empty()) m.require("den").fail("needs at least one coefficient");
      static_cast<void>(aris::TransferFunction(num, den, name));
      return aris::tf_poly(num, den, name);
    }
    if (zpk) {
      std::vector<aris::cplx> z, p;
      if (auto v = m.get("zeros")) z = read_roots(*v);
      if (auto v = m.get("poles")) p = read_roots(*v);
      const double k = read_scalar(m.require("gain"), u::kDimensionless);
      if (k == 0.0) m.require("gain").fail("gain must not be zero");
      static_cast<void>(aris::TransferFunction::from_zpk(z, p, k, name));
      return aris::tf_zpk(z, p, k, name);
    }
    const MapView e = scenario_map(m.require("elliptic"));
    const int order = static_cast<int>(read_int(e.require("order"), 1, 16));
    const double fp = read_positive(e.require("passband"), u::kFrequency);
    const double rp = read_db(e.require("ripple"));
    const double rs = read_db(e.require("stopband"));
    if (!(rs > rp)) e.require("stopband").fail("stopband attenuation must exceed the passband ripple");
    const aris::TransferFunction t = aris::elliptic_lowpass(order, fp, rp, rs);
    return aris::tf_zpk(t.zeros(), t.poles(), t.gain(), name);
  } catch (const std::invalid_argument& e) {
    c.fail(e.what());
  }
}

void read_aris_controller(const Ctx& c, aris::ArisControllerSpec& s) {
  const MapView m = scenario_map(c);
  const std::pair<const char*, aris::TfSpec*> blocks[] = {
      {"elliptic", &s.elliptic},     {"accel_filter", &s.accel_filter}, {"accel_comp", &s.accel_comp},
      {"lag", &s.lag},               {"pos_analog", &s.pos_analog},     {"pos_filter", &s.pos_filter},
      {"actuator", &s.actuator}};
  for (const auto& b : blocks)
    if (auto v = m.get(b.first)) *b.second = read_tf(*v, b.first);
  if (auto v = m.get("pid")) {
    const MapView p = scenario_map(*v);
    if (auto x = p.get("p")) s.kp = read_scalar(*x, u::kDimensionless);
    if (auto x = p.get("i")) s.ki = read_scalar(*x, u::kDimensionless);
    if (auto x = p.get("d")) s.kd = read_scalar(*x, u::kDimensionless);
    if (auto x = p.get("derivative_pole")) s.deriv_pole = read_positive(*x, u::kAngularRate);
  }
  if (auto v = m.get("pk")) {
    const MapView p = scenario_map(*v);
    if (auto x = p.get("mass")) s.pk_mass = read_enum<aris::PkMass>(*x);
    if (auto x = p.get("zero")) {
      s.pk_zero.clear();
      for (const auto& e : read_seq(*x)) {
        const std::vector<Ctx> ij = read_seq(e);
        if (ij.size() != 2) e.fail("an entry is [i, j] (0-based row and column, 0..5)");
        s.pk_zero.emplace_back(static_cast<int>(read_int(ij[0], 0, 5)), static_cast<int>(read_int(ij[1], 0, 5)));
      }
    }
  }
  if (auto v = m.get("cg")) s.cg = read_vec3(*v, u::kLength);
  if (auto v = m.get("accel_loop")) s.accel_loop = read_bool(*v);
  if (auto v = m.get("position_loop")) s.position_loop = read_bool(*v);
  if (auto v = m.get("stiffness_compensation")) s.stiffness_compensation = read_bool(*v);
  if (auto v = m.get("sample_rate")) s.sample_rate = read_positive(*v, u::kFrequency);
}

void read_aris_sensors(const Ctx& c, ArisSpec::Accelerometers& a) {
  const MapView m = scenario_map(c);
  if (auto v = m.get("accelerometers")) {
    const MapView ac = scenario_map(*v);
    if (auto x = ac.get("location")) a.location = read_enum<AccelerometerLocation>(*x);
    // noise_density: an acceleration per sqrt(Hz), given as an acceleration ("1 ug", "1e-5 m/s^2")
    if (auto x = ac.get("noise_density")) a.noise_density = read_nonnegative(*x, u::kAcceleration);
    if (auto x = ac.get("bias")) a.bias = read_scalar(*x, u::kAcceleration);
    if (auto x = ac.get("quantization")) a.quantization = read_nonnegative(*x, u::kAcceleration);
    if (auto x = ac.get("seed")) a.seed = read_int(*x, 0, 4294967295L);
    if (auto x = ac.get("noise_rate")) a.noise_rate = read_positive(*x, u::kFrequency);
  }
}

// The top-level aris: (own_rack null: its rack: names the rack) or racks[i].aris
// (own_rack: that rack's name; no rack: key, which is let through the key check
// only to be refused below with the reason).
ArisSpec read_aris(const Ctx& c, const Bodies& bodies, const std::string* own_rack) {
  std::vector<std::string> keys = schema::yaml_children(schema::pattern_of(c.path()));
  if (own_rack) keys.push_back("rack");
  const MapView m(c, keys);
  ArisSpec a;
  if (auto v = m.get("enabled")) a.enabled = read_bool(*v);
  const auto rc = m.get("rack");
  if (own_rack && rc) rc->fail("racks[i].aris isolates its own rack ('" + *own_rack + "'): leave 'rack' out");
  if (own_rack) a.rack = *own_rack;
  if (rc) a.rack = read_string(*rc);
  if (std::find(bodies.racks.begin(), bodies.racks.end(), a.rack) == bodies.racks.end()) {
    std::string have;
    for (const auto& r : bodies.racks) have += (have.empty() ? "" : ", ") + r;
    const std::string reason = "no rack named '" + a.rack + "' (racks: " + have + ")";
    if (rc) rc->fail(reason);
    c.fail_key("rack", reason);
  }
  // loop_gain may be any nonzero number: a negative one is a (deliberately) wrong sign,
  // which the stability check before a run reports
  if (auto v = m.get("loop_gain")) {
    a.controller.loop_gain = read_scalar(*v, u::kDimensionless);
    if (a.controller.loop_gain == 0.0) v->fail("must not be zero (switch the loop off with controller.accel_loop: false)");
  }
  if (auto v = m.get("target_frequency")) a.controller.pk_omega = read_positive(*v, u::kAngularRate);
  if (auto v = m.get("failed_actuators")) {
    std::set<long> seen;
    aris::ArisGeometrySpec gs = aris::thesis_geometry_spec();
    for (const auto& e : read_seq(*v)) {
      const long k = read_int(e, 1, 8);
      if (!seen.insert(k).second) e.fail("actuator " + std::to_string(k) + " is listed twice");
      a.failed_actuators.push_back(static_cast<int>(k));
      gs.failed[k - 1] = true;
    }
    try {
      aris::build_geometry(gs);  // the remaining actuators must still span the 6 rack motions
    } catch (const InputError& e) {
      v->fail("singular actuator geometry: " + e.reason);
    }
  }
  if (auto v = m.get("passive_stiffness")) a.passive_stiffness = read_bool(*v);
  if (auto v = m.get("controller")) read_aris_controller(*v, a.controller);
  if (auto v = m.get("force_limit")) {
    if (v->node().IsSequence()) {
      a.force_limit = read_list(*v, u::kForce);
      if (a.force_limit.size() != 8)
        v->fail("give one limit for all actuators or a list of 8, got " + std::to_string(a.force_limit.size()));
    } else {
      a.force_limit.assign(8, read_positive(*v, u::kForce));
    }
    for (double f : a.force_limit)
      if (!(f > 0.0)) v->fail("limits must be > 0");
  }
  if (auto v = m.get("sensors")) read_aris_sensors(*v, a.accelerometers);
  if (auto v = m.get("record_states")) a.record_states = read_bool(*v);
  if (auto v = m.get("actuator_nodes")) {
    for (const auto& e : read_seq(*v)) a.actuator_nodes.push_back(read_node(e, bodies));
    if (a.actuator_nodes.size() != 8)
      v->fail("give the station node of each of the 8 actuators, got " + std::to_string(a.actuator_nodes.size()));
  }
  return a;
}

// Every rack's ARIS, in rack order: racks[i].aris, and the top-level aris: for
// the rack its rack: names (one block per rack).
void read_all_aris(const std::optional<Ctx>& top, const std::vector<std::optional<Ctx>>& rack_aris,
                   const Bodies& bodies, Scenario& s) {
  std::optional<ArisSpec> top_spec;
  if (top) top_spec = read_aris(*top, bodies, nullptr);
  for (size_t i = 0; i < s.racks.size(); ++i) {
    const std::string& name = s.racks[i].name;
    if (top_spec && top_spec->rack == name && rack_aris[i])
      rack_aris[i]->fail("rack '" + name + "' has an ARIS already, from the top-level aris:" +
                         (top->line() > 0 ? " (line " + std::to_string(top->line()) + ")" : std::string()) +
                         "; give each rack's ARIS once, in one of the two forms");
    if (rack_aris[i]) s.aris.push_back(read_aris(*rack_aris[i], bodies, &name));
    else if (top_spec && top_spec->rack == name) s.aris.push_back(*top_spec);
  }
}

std::string stem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = base.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? base : base.substr(0, dot);
}

}  // namespace

Scenario build_scenario(const Ctx& root) {
  const MapView m = scenario_map(root);
  Scenario s;
  s.name = stem(root.source().file);
  if (auto v = m.get("name")) s.name = read_string(*v);
  if (auto v = m.get("description")) s.description = read_string(*v);
  if (auto v = m.get("duration")) s.duration = read_positive(*v, u::kTime);
  read_orbit(m.require("orbit"), s.orbit);
  if (auto v = m.get("terms")) read_terms(*v, s.terms);
  if (auto v = m.get("integrator")) read_integrator(*v, s.integrator);
  if (auto v = m.get("output")) read_output(*v, s.output);
  if (auto v = m.get("station")) read_station(*v, s.station);

  Bodies bodies;
  bodies.flexible = s.station.mode == StationMode::Flexible;
  for (const auto& n : s.station.flexible.nodes) bodies.nodes.push_back(n.name);
  bodies.modal = &s.station.flexible;
  const Ctx rc = m.require("racks", "a list with at least one rack");
  std::set<std::string> names;
  std::vector<std::optional<Ctx>> rack_aris;  // racks[i].aris, per rack
  for (const auto& e : read_seq(rc)) {
    rack_aris.emplace_back();
    s.racks.push_back(read_rack(e, names, rack_aris.back(), bodies));
  }
  if (s.racks.empty()) rc.fail("needs at least one rack");
  for (const auto& r : s.racks) bodies.racks.push_back(r.name);

  names.clear();
  if (auto v = m.get("umbilicals"))
    for (const auto& e : read_seq(*v)) s.umbilicals.push_back(read_umbilical(e, bodies, names));
  names.clear();
  if (auto v = m.get("disturbers"))
    for (const auto& e : read_seq(*v)) s.disturbers.push_back(read_disturber(e, bodies, names));
  if (auto v = m.get("disturbances")) read_disturbances(*v, s, bodies);
  names.clear();
  if (auto v = m.get("points"))
    for (const auto& e : read_seq(*v)) s.points.push_back(read_point(e, bodies, names));
  read_all_aris(m.get("aris"), rack_aris, bodies, s);
  return s;
}

}  // namespace scen

// The largest scenario text read: yaml-cpp's node tree takes about 60 times
// the text (an 89 MB file took 5 GB), so a bound on the text bounds the
// memory of a load; long data belongs in a CSV file (disturbances.*.csv),
// which is read without the tree.
constexpr size_t kMaxScenarioBytes = size_t{8} << 20;

Scenario load_scenario_text(const std::string& text, const std::string& name_for_messages,
                            const std::vector<std::string>& overrides) {
  if (text.size() > kMaxScenarioBytes)
    throw InputError(name_for_messages, 0, "",
                     "a scenario of " + std::to_string(text.size()) + " bytes is larger than the " +
                         std::to_string(kMaxScenarioBytes) + " bytes (8 MiB) a scenario may have (long data "
                         "belongs in a CSV file, e.g. disturbances.station.csv)");
  scen::Source src;
  src.file = name_for_messages;
  const size_t slash = name_for_messages.find_last_of('/');
  if (slash != std::string::npos) src.dir = name_for_messages.substr(0, slash == 0 ? 1 : slash);
  YAML::Node root = scen::parse_document(text, src);
  scen::apply_overrides(root, overrides, src);
  src.bare_si = scen::read_bare_numbers(scen::Ctx(root, "", &src));
  Scenario s = scen::build_scenario(scen::Ctx(root, "", &src));
  s.source_file = name_for_messages;
  s.source_text = text;
  s.overrides = overrides;
  return s;
}

Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open scenario file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return load_scenario_text(ss.str(), path, overrides);
}

}  // namespace arisim
