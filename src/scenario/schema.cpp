// The scenario schema table (scenario/schema.hpp).  Defaults are printed from
// default-constructed specs, so that the table cannot drift from scenario.hpp.
// The text of every enumerated key's values (scenario/enums.hpp) is declared
// here once: the tables below give the Enum keys their choices, the loader its
// parse and every printer its text (to_string).
#include "arisim/scenario/schema.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <sstream>

#include "arisim/aris/controller_spec.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

// The one table per enum: value and text, in the order the reference lists them.
#define ARISIM_ENUM_TABLE(E, ...)                                  \
  template <>                                                      \
  const std::vector<EnumName<E>>& enum_names<E>() {                \
    static const std::vector<EnumName<E>> t = {__VA_ARGS__};       \
    return t;                                                      \
  }
ARISIM_ENUM_TABLE(IntegratorMethod, {IntegratorMethod::Dopri5, "dopri5"}, {IntegratorMethod::Rkm, "rkm"},
                  {IntegratorMethod::Cpodes, "cpodes"}, {IntegratorMethod::CvodeBdf, "cvode_bdf"},
                  {IntegratorMethod::CvodeAdams, "cvode_adams"}, {IntegratorMethod::ArkodeErk, "arkode_erk"},
                  {IntegratorMethod::ArkodeDirk, "arkode_dirk"}, {IntegratorMethod::ArkodeImex, "arkode_imex"},
                  {IntegratorMethod::Etdrk4, "etdrk4"}, {IntegratorMethod::Encke, "encke"})
ARISIM_ENUM_TABLE(SpecificForceMode, {SpecificForceMode::Consistent, "consistent"},
                  {SpecificForceMode::Kinematic, "kinematic"})
ARISIM_ENUM_TABLE(AccelerationSource, {AccelerationSource::Evaluated, "evaluated"},
                  {AccelerationSource::Interpolated, "interpolated"})
ARISIM_ENUM_TABLE(StationMode, {StationMode::Prescribed, "prescribed"}, {StationMode::Free, "free"},
                  {StationMode::Flexible, "flexible"})
ARISIM_ENUM_TABLE(StationCoupling, {StationCoupling::TwoWay, "two_way"}, {StationCoupling::OneWay, "one_way"})
ARISIM_ENUM_TABLE(StationInterface, {StationInterface::PerNode, "per_node"},
                  {StationInterface::RigidPatch, "rigid_patch"})
ARISIM_ENUM_TABLE(PreloadMode, {PreloadMode::Spring, "spring"}, {PreloadMode::Station, "station"},
                  {PreloadMode::Rack, "rack"}, {PreloadMode::None, "none"})
ARISIM_ENUM_TABLE(DisturberModel, {DisturberModel::Body, "body"}, {DisturberModel::Force, "force"})
ARISIM_ENUM_TABLE(MotionKind, {MotionKind::Translation, "translation"}, {MotionKind::Rotation, "rotation"})
ARISIM_ENUM_TABLE(ForceShape, {ForceShape::Sine, "sine"}, {ForceShape::Step, "step"},
                  {ForceShape::Impulse, "impulse"}, {ForceShape::Harmonics, "harmonics"})
ARISIM_ENUM_TABLE(AccelerometerLocation, {AccelerometerLocation::Heads, "heads"}, {AccelerometerLocation::Cm, "cm"})
ARISIM_ENUM_TABLE(aris::PkMass, {aris::PkMass::Diagonal, "diagonal"}, {aris::PkMass::Full, "full"})
#undef ARISIM_ENUM_TABLE

namespace schema {
namespace {

namespace u = units;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}
std::string num(double v, const u::Dimension& d) {
  const std::string t = unit_text(d);
  return num(v) + (t == "1" ? "" : " " + t);
}
std::string vec(const Vec3& v, const u::Dimension& d) {
  const std::string t = unit_text(d);
  return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]" + (t == "1" ? "" : " " + t);
}
std::string flag(bool b) { return b ? "true" : "false"; }

const std::vector<u::Dimension> kStiffness6 = {u::kStiffness, u::kForcePerAngle, u::kForce, u::kRotStiffness};
const std::vector<u::Dimension> kDamping6 = {u::kDampingTr, u::kDampingCross, u::kImpulse, u::kDampingRot};

class Table {
 public:
  std::vector<Key> v;

  Key& add(const std::string& path, Type t, std::vector<u::Dimension> dims, const std::string& def,
           const std::string& desc) {
    Key k;
    k.path = path;
    k.type = t;
    k.dims = std::move(dims);
    k.default_text = def;
    k.description = desc;
    v.push_back(k);
    return v.back();
  }
  Key& number(const std::string& p, const u::Dimension& d, const std::string& def, const std::string& desc) {
    return add(p, Type::Number, {d}, def, desc);
  }
  Key& integer(const std::string& p, const std::string& def, const std::string& desc) {
    return add(p, Type::Integer, {}, def, desc);
  }
  Key& boolean(const std::string& p, bool def, const std::string& desc) {
    return add(p, Type::Bool, {}, flag(def), desc);
  }
  Key& string(const std::string& p, const std::string& def, const std::string& desc) {
    return add(p, Type::String, {}, def, desc);
  }
  Key& name(const std::string& p, const std::string& def, const std::string& desc) {
    return add(p, Type::Name, {}, def, desc);
  }
  Key& choice(const std::string& p, std::vector<std::string> choices, const std::string& def, const std::string& desc) {
    Key& k = add(p, Type::Enum, {}, def, desc);
    k.choices = std::move(choices);
    return k;
  }
  // An enumerated scenario key: its choices from E's table, its default the text of def.
  template <class E>
  Key& choice(const std::string& p, E def, const std::string& desc) {
    return choice(p, enum_texts<E>(), to_string(def), desc);
  }
  Key& vector3(const std::string& p, const u::Dimension& d, const std::string& def, const std::string& desc) {
    return add(p, Type::Vector3, {d}, def, desc);
  }
  Key& mapping(const std::string& p, const std::string& desc) { return add(p, Type::Mapping, {}, "", desc); }
  Key& list(const std::string& p, const std::string& desc) { return add(p, Type::List, {}, "[]", desc); }
};

Key& req(Key& k) {
  k.required = true;
  return k;
}
Key& yaml_only(Key& k) {
  k.in_json = false;
  return k;
}
Key& json_only(Key& k) {
  k.in_yaml = false;
  return k;
}

void top_level(Table& t) {
  const Scenario d;
  t.string("name", "the file name without extension", "scenario name (HDF5 root attribute)");
  t.string("description", "", "free text");
  yaml_only(t.choice("bare_numbers", {"none", "si"}, "none",
                     "none: a dimensional value given as a bare number is an error (it needs its unit); si: it is "
                     "taken in SI units (kg, m, s, rad, N, Hz, rad/s), in this file and in --set values"));
  t.number("duration", u::kTime, num(d.duration, u::kTime), "simulated time [s]");
  json_only(t.mapping("units", "the unit of each quantity key in this JSON (resolved output only)"));
  json_only(t.string("source_file", "", "path of the scenario file as given"));
  json_only(t.add("overrides", Type::StringList, {}, "[]", "the --set KEY=VALUE strings applied to the file"));
  json_only(t.string("source_text", "", "the scenario file's text as given"));
}

void orbit(Table& t) {
  const OrbitSpec d;
  req(t.mapping("orbit", "the reference orbit of the composite centre of mass"));
  Key& alt = yaml_only(t.number("orbit.altitude", u::kLength, "",
                                "altitude of the semi-major axis above earth_radius [m] (or semi_major_axis)"));
  alt.excludes = {"semi_major_axis"};
  t.number("orbit.semi_major_axis", u::kLength, "", "semi-major axis [m] (or altitude)").excludes = {"altitude"};
  t.number("orbit.eccentricity", u::kDimensionless, num(d.eccentricity), "eccentricity, in [0, 1)");
  t.number("orbit.true_anomaly", u::kAngle, num(d.true_anomaly, u::kAngle), "true anomaly at t = 0 [rad]");
  t.number("orbit.mu", u::kGravParam, num(d.mu, u::kGravParam), "gravitational parameter [m^3/s^2]");
  t.number("orbit.earth_radius", u::kLength, num(d.earth_radius, u::kLength),
           "Earth radius (altitude reference, perigee check) [m]");
}

void terms(Table& t) {
  t.mapping("terms", "switches of the orbital terms (all on by default)");
  for (const auto& info : kTermTable)  // the one table of switchable terms
    t.boolean(std::string("terms.") + info.name, true, std::string(info.equation) + "; thesis: " + info.thesis);
}

void integrator_output(Table& t) {
  const IntegratorSpec i;
  t.mapping("integrator", "the time integrator and its tolerances");
  t.choice("integrator.method", i.method,
           "integration method (docs/performance.md compares them); etdrk4: exponential time differencing "
           "about the model's linearisation (linear part exact, fixed steps, no error control); encke: the same "
           "linear part and the station motion's linear response exact at every output time, the rest sampled "
           "once per max_step (no error control)");
  t.number("integrator.accuracy", u::kDimensionless, num(i.accuracy), "relative tolerance, < 1");
  t.number("integrator.length_scale", u::kLength, num(i.length_scale, u::kLength),
           "absolute position scale [m]: atol_q = accuracy * length_scale");
  t.number("integrator.angle_scale", u::kAngle, num(i.angle_scale, u::kAngle), "absolute angle scale [rad]");
  t.number("integrator.time_scale", u::kTime, num(i.time_scale, u::kTime),
           "time scale [s]: atol_u = atol_q / time_scale");
  t.number("integrator.max_step", u::kTime, num(i.max_step, u::kTime),
           "largest step [s] (etdrk4: its fixed step, cut to a whole fraction of the output interval; encke: its "
           "macro step, rounded to whole substeps (the output interval or a whole fraction of it), at most 4096 of them)");

  const OutputSpec o;
  t.mapping("output", "what is recorded and how often");
  t.number("output.rate", u::kFrequency, num(o.rate, u::kFrequency), "samples per second [Hz]");
  t.integer("output.chunk", std::to_string(o.chunk), "samples per HDF5 chunk");
  t.choice("output.specific_force", o.specific_force,
           "consistent: contact force / mass (a term that is off is off in f too); kinematic: a_inertial - g");
  t.number("output.checkpoint_interval", u::kTime, "0 (none)",
           "write OUTPUT.ckpt this often for run --resume [s] (in the JSON only when set)");
  t.choice("output.accelerations", o.accelerations,
           "a sample's accelerations: dynamics evaluated at the sample, or the integrator's interpolant "
           "(in the JSON only when not the default)");
  t.boolean("output.allow_aliasing", o.allow_aliasing,
            "record even when a known excitation is at or above the Nyquist frequency rate/2 (its samples alias); "
            "without it validate and run refuse such a scenario");
}

void station(Table& t) {
  const StationSpec s;
  t.mapping("station", "the station body");
  t.choice("station.mode", s.mode,
           "prescribed: the station follows the reference orbit; free: it moves under the racks' reactions; "
           "flexible: free, plus structural modes seen at station.nodes (docs/model.md Sec. 4.4)");
  t.number("station.mass", u::kMass, num(s.mass, u::kMass), "station mass [kg]");
  t.add("station.inertia", Type::Matrix3, {u::kInertia}, "identity kg m^2", "inertia about the CM, station axes [kg m^2]");
  t.vector3("station.attitude", u::kAngle, vec(s.attitude, u::kAngle),
            "torque equilibrium attitude, body-fixed 1-2-3 angles LVLH -> station [rad]");
  t.mapping("station.attitude_control", "attitude control gains (free mode)");
  t.vector3("station.attitude_control.kp", u::kRotStiffness, vec(s.attitude_kp, u::kRotStiffness),
            "proportional gain per station axis [N m/rad], >= 0");
  t.vector3("station.attitude_control.kd", u::kDampingRot, vec(s.attitude_kd, u::kDampingRot),
            "derivative gain per station axis [N m s/rad], >= 0");
  t.vector3("station.external_force", u::kForce, vec(s.external_force, u::kForce),
            "constant force (drag) in LVLH [N]");
  // station.mode: flexible (docs/model.md Sec. 5.9); not in the resolved JSON
  const StationModalSpec f;
  yaml_only(t.choice("station.coupling", f.coupling,
                     "flexible: two_way (every station-side force drives the modes) | one_way (the racks' umbilicals "
                     "and actuators do not: the modal motion without the racks' reaction, imposed on them)"));
  yaml_only(t.choice("station.interface", f.interface,
                     "flexible: per_node (each attachment on its own node) | rigid_patch (every attachment of a rack "
                     "moves with the rack's station_node, its translation carried rigidly to the attachment point)"));
  yaml_only(t.list("station.nodes", "flexible: named station points that move with the modes (rack interfaces, "
                                    "disturber mounts, science points)"));
  yaml_only(req(t.name("station.nodes[].name", "", "node name")));
  yaml_only(req(t.vector3("station.nodes[].position", u::kLength, "", "from the station CM, station axes [m]")));
  yaml_only(t.list("station.modes",
                   "flexible: the station's free-free structural modes, inline; or {file: PATH}: a modal file "
                   "(.h5: nodes and modes inside; .csv: a long-format table, node names and positions from "
                   "station.nodes; path relative to the scenario file; format and units: docs/station-modes-format.md)"));
  yaml_only(req(t.number("station.modes[].frequency", u::kFrequency, "", "natural frequency [Hz], > 0")));
  yaml_only(t.number("station.modes[].damping_ratio", u::kDimensionless, "0", "modal damping ratio [-], >= 0"));
  yaml_only(req(t.number("station.modes[].modal_mass", u::kMass, "",
                         "generalised mass of the shape as given [kg]; the model divides the shape by its square root")));
  yaml_only(req(t.mapping("station.modes[].shape",
                          "per node NAME: {translation: [x, y, z] (dimensionless, m per m of modal coordinate), "
                          "rotation: [x, y, z] rad/m}, station axes; a node not listed has zero shape")));
}

void aris(Table& t, const std::string& p);

void racks(Table& t) {
  const RackSpec r;
  req(t.list("racks", "the payload racks (at least one)"));
  t.name("racks[].name", r.name, "rack name (HDF5 group /NAME); not station or elements");
  req(t.number("racks[].mass", u::kMass, "", "rack mass [kg]"));
  req(t.add("racks[].inertia", Type::Matrix3, {u::kInertia}, "", "inertia about the CM, rack axes [kg m^2]"));
  t.vector3("racks[].position", u::kLength, vec(r.position, u::kLength),
            "rack CM from the station CM, station axes [m]");
  t.vector3("racks[].attitude", u::kAngle, vec(r.attitude, u::kAngle), "1-2-3 angles station -> rack [rad]");
  t.vector3("racks[].external_force", u::kForce, vec(r.external_force, u::kForce),
            "constant force in LVLH [N] (a rack inside the station has none)");
  t.vector3("racks[].initial_offset", u::kLength, vec(r.initial_offset, u::kLength),
            "CM offset from equilibrium at t = 0, rack axes [m]");
  t.vector3("racks[].initial_rotation", u::kAngle, vec(r.initial_rotation, u::kAngle),
            "rotation vector from equilibrium at t = 0, rack axes [rad]");
  t.vector3("racks[].initial_velocity", u::kVelocity, vec(r.initial_velocity, u::kVelocity),
            "CM velocity relative to LVLH at t = 0, rack axes [m/s]");
  t.vector3("racks[].initial_angular_velocity", u::kAngularRate, vec(r.initial_angular_velocity, u::kAngularRate),
            "angular velocity relative to LVLH at t = 0, rack axes [rad/s]");
  t.number("racks[].sway_limit", u::kLength, "0 (none)",
           "sway space [m]: a run flags samples whose relative_position norm exceeds it");
  yaml_only(t.name("racks[].station_node", "", "flexible station: the node the rack's attachments sit on (default: "
                                              "the first node; rigid_patch moves all of them with it)"));
  aris(t, "racks[].aris");
}

void umbilicals(Table& t) {
  const UmbilicalSpec s;
  t.list("umbilicals", "6-DOF spring-dampers between the station and a rack");
  t.name("umbilicals[].name", s.name, "umbilical name (HDF5 /elements/NAME)");
  t.string("umbilicals[].rack", s.rack, "the rack it holds");
  t.vector3("umbilicals[].point", u::kLength, vec(s.point, u::kLength),
            "connection point (the thesis's centroid d) from the rack CM, rack axes [m]");
  Key& k = req(t.add("umbilicals[].stiffness", Type::Matrix6, kStiffness6, "",
                     "6x6 stiffness, blocks [N/m, N/rad; N, N m/rad] (or k_translation and k_rotation)"));
  k.excludes = {"k_translation", "k_rotation"};
  yaml_only(t.vector3("umbilicals[].k_translation", u::kStiffness, "", "diagonal translation stiffness [N/m]"))
      .excludes = {"stiffness"};
  yaml_only(t.vector3("umbilicals[].k_rotation", u::kRotStiffness, "", "diagonal rotation stiffness [N m/rad]"))
      .excludes = {"stiffness"};
  t.add("umbilicals[].damping", Type::Matrix6, kDamping6, "zero",
        "6x6 damping, blocks [N s/m, N s/rad; N s, N m s/rad] (or damping_ratio)")
      .excludes = {"damping_ratio"};
  t.number("umbilicals[].damping_ratio", u::kDimensionless, "none",
           "modal damping ratio of the rack modes (Appendix D) instead of a matrix; null in the JSON when absent")
      .excludes = {"damping"};
  t.choice("umbilicals[].preload", s.preload,
           "spring: rest offset inside the spring; station / rack: constant wrench in those axes; none");
  t.mapping("umbilicals[].amplitude_dependence", "stiffer for small motions (elements/amplitude_stiffness.hpp)");
  req(t.number("umbilicals[].amplitude_dependence.small_motion_factor", u::kDimensionless, "",
               "K_small / K_large on the diagonal, >= 1"));
  req(t.number("umbilicals[].amplitude_dependence.transition", u::kLength, "", "transition amplitude x0 [m], > 0"));
  t.number("umbilicals[].amplitude_dependence.rotation_transition", u::kAngle, "0 (rotations linear)",
           "transition of the rotations [rad]");
  yaml_only(t.name("umbilicals[].station_node", "", "flexible station, per_node: the node of the station side "
                                                  "(default: the rack's station_node)"));
}

void disturbers(Table& t) {
  const DisturberSpec d;
  t.list("disturbers", "imbalanced rotors on a body");
  t.name("disturbers[].name", d.name, "disturber name");
  t.string("disturbers[].body", d.body, "a rack name or station").excludes = {"host"};
  yaml_only(t.string("disturbers[].host", "", "a synonym of body")).excludes = {"body"};
  yaml_only(t.name("disturbers[].node", "", "flexible station, body station: the node it is mounted on (position "
                                           "defaults to the node's; model: force only)"));
  t.vector3("disturbers[].position", u::kLength, vec(d.position, u::kLength),
            "rotor centre from the body's CM, body axes [m]");
  t.vector3("disturbers[].axis", u::kDimensionless, vec(d.axis, u::kDimensionless), "spin axis, body axes (normalised)");
  req(t.number("disturbers[].speed", u::kAngularRate, "", "spin speed [rad/s]; also rpm, or Hz read as rev/s"));
  t.number("disturbers[].imbalance_mass", u::kMass, "0.5 % of rotor_mass", "imbalance point mass m_p [kg]");
  t.number("disturbers[].eccentricity", u::kLength, "0.5 % of rotor_radius", "imbalance radius e [m]");
  t.number("disturbers[].rotor_mass", u::kMass, num(d.rotor_mass, u::kMass), "balanced rotor mass [kg]");
  t.number("disturbers[].rotor_radius", u::kLength, num(d.rotor_radius, u::kLength), "rotor radius [m]");
  t.number("disturbers[].axial_inertia", u::kInertia, "uniform disc m r^2 / 2",
           "balanced part about the spin axis [kg m^2]");
  t.number("disturbers[].transverse_inertia", u::kInertia, "uniform disc m r^2 / 4",
           "balanced part about a transverse axis [kg m^2]");
  t.number("disturbers[].phase", u::kAngle, num(d.phase, u::kAngle), "rotor angle at t = 0 [rad]");
  t.choice("disturbers[].model", d.model,
           "body: a rotor body in the multibody model; force: the prescribed m e W^2 force");
  t.number("disturbers[].start", u::kTime, num(d.start, u::kTime), "time the rotor starts to spin [s]");
  t.number("disturbers[].ramp", u::kTime, num(d.ramp, u::kTime),
           "spin-up time [s]: the speed rises smoothly (C2 quintic) from 0 to speed; 0: at once");
}

void disturbances(Table& t) {
  t.mapping("disturbances", "station motion and point forces");
  t.mapping("disturbances.station", "prescribed station accelerations");
  const SineSpec s;
  t.list("disturbances.station.sines", "sinusoidal station accelerations");
  t.choice("disturbances.station.sines[].kind", s.kind, "translation or rotation");
  t.vector3("disturbances.station.sines[].axis", u::kDimensionless, vec(s.axis, u::kDimensionless),
            "direction, station axes (normalised)");
  req(t.add("disturbances.station.sines[].amplitude", Type::Number, {u::kAcceleration, u::kAngularAcceleration}, "",
            "amplitude [m/s^2] (translation) or [rad/s^2] (rotation)"));
  req(t.number("disturbances.station.sines[].frequency", u::kFrequency, "", "frequency [Hz]"));
  t.number("disturbances.station.sines[].phase", u::kAngle, num(s.phase, u::kAngle), "phase [rad]");
  t.number("disturbances.station.sines[].start", u::kTime, num(s.start, u::kTime),
           "time the sine begins [s] (needs a ramp when > 0)");
  t.number("disturbances.station.sines[].ramp", u::kTime, num(s.ramp, u::kTime),
           "amplitude rise time [s] (C2 quintic envelope; position, velocity and acceleration stay consistent)");

  const RandomSpec r;
  t.list("disturbances.station.random", "band-limited random station accelerations from a one-sided PSD");
  t.choice("disturbances.station.random[].kind", r.kind, "translation or rotation");
  t.vector3("disturbances.station.random[].axis", u::kDimensionless, vec(r.axis, u::kDimensionless),
            "direction, station axes (normalised)");
  req(t.add("disturbances.station.random[].psd_frequency", Type::NumberList, {u::kFrequency}, "",
            "PSD frequencies, strictly increasing [Hz]"));
  req(t.add("disturbances.station.random[].psd_value", Type::NumberList, {u::kPsdAccel, u::kPsdAngAccel}, "",
            "PSD values [(m/s^2)^2/Hz] or [(rad/s^2)^2/Hz], >= 0"));
  t.number("disturbances.station.random[].f_min", u::kFrequency, num(r.f_min, u::kFrequency), "lowest frequency [Hz]");
  t.number("disturbances.station.random[].f_max", u::kFrequency, num(r.f_max, u::kFrequency), "highest frequency [Hz]");
  t.integer("disturbances.station.random[].components", std::to_string(r.components),
            "number of sines the noise is built from");
  t.integer("disturbances.station.random[].seed", std::to_string(r.seed), "random seed");

  const CsvSeriesSpec c;
  t.mapping("disturbances.station.csv", "a measured acceleration history (null in the JSON when absent)");
  req(t.string("disturbances.station.csv.file", "", "CSV file, relative to the scenario file's folder"));
  t.string("disturbances.station.csv.time_column", c.time_column, "column with the time [s]");
  req(t.add("disturbances.station.csv.columns", Type::StringList, {}, "",
            "the three acceleration columns x, y, z (station axes)"));
  yaml_only(req(t.string("disturbances.station.csv.unit", "",
                         "unit of the acceleration columns, an acceleration (m/s^2, ug, milli_g, g0)")));
  json_only(t.number("disturbances.station.csv.scale", u::kDimensionless, num(c.scale),
                     "SI value of one unit of the columns (from unit)"));
  json_only(t.integer("disturbances.station.csv.samples", "", "number of samples read"));
  json_only(t.add("disturbances.station.csv.t", Type::NumberList, {u::kTime}, "", "sample times [s]"));
  json_only(t.add("disturbances.station.csv.a", Type::NumberList, {u::kAcceleration}, "",
                  "samples, one [x, y, z] per time [m/s^2]"));

  const PointForceSpec f;
  t.list("disturbances.forces", "point forces on a body");
  t.name("disturbances.forces[].name", f.name, "force name");
  t.string("disturbances.forces[].body", f.body, "a rack name or station");
  yaml_only(t.name("disturbances.forces[].node", "", "flexible station, body station: the node it acts at (point "
                                                    "defaults to the node's; point and direction move with the node)"));
  t.vector3("disturbances.forces[].point", u::kLength, vec(f.point, u::kLength), "point from the body CM, body axes [m]");
  t.vector3("disturbances.forces[].direction", u::kDimensionless, vec(f.direction, u::kDimensionless),
            "direction, body axes (normalised)");
  t.choice("disturbances.forces[].shape", f.shape, "time shape");
  t.add("disturbances.forces[].amplitude", Type::Number, {u::kForce, u::kImpulse}, "required (not for harmonics)",
        "amplitude [N] (impulse: area [N s]); a harmonics force gives one per harmonic instead");
  t.number("disturbances.forces[].frequency", u::kFrequency, "",
           "frequency [Hz] (required for a sine; harmonics: the fundamental)");
  t.number("disturbances.forces[].phase", u::kAngle, num(f.phase, u::kAngle),
           "phase [rad] (sine; a harmonics force gives one per harmonic)");
  t.number("disturbances.forces[].start", u::kTime, num(f.start, u::kTime),
           "step or impulse time [s]; a sine or harmonics force is zero before it");
  t.number("disturbances.forces[].duration", u::kTime, num(f.duration, u::kTime), "impulse width [s]");
  t.number("disturbances.forces[].ramp", u::kTime, num(f.ramp, u::kTime),
           "sine, harmonics or step: amplitude rise time from start [s] (C2 quintic envelope; 0: at once)");
  t.list("disturbances.forces[].harmonics",
         "shape harmonics (required there): an exercise-like periodic force, harmonic k+1 at (k+1) frequency");
  req(t.number("disturbances.forces[].harmonics[].amplitude", u::kForce, "", "amplitude of the harmonic [N]"));
  t.number("disturbances.forces[].harmonics[].phase", u::kAngle, num(ForceHarmonicSpec().phase, u::kAngle),
           "phase of the harmonic [rad]: amplitude sin(2 pi (k+1) frequency t + phase)");
}

void points(Table& t) {
  const PointSpec p;
  t.list("points", "science points where the specific force is recorded");
  req(t.name("points[].name", "", "point name (HDF5 /points/NAME)"));
  t.string("points[].body", p.body, "a rack name or station");
  yaml_only(t.name("points[].node", "", "flexible station, body station: the node whose motion the point follows "
                                       "(position defaults to the node's; specific force in the node's axes)"));
  t.vector3("points[].position", u::kLength, vec(p.position, u::kLength), "from the body CM, body axes [m]");
}

// One LTI block of the ARIS controller: the YAML forms, and the resolved
// polynomials that the JSON writes.
void transfer_function(Table& t, const std::string& p, const std::string& what) {
  t.mapping(p, what + ": {num, den}, {zeros, poles, gain} or {elliptic: {...}} (default: the thesis reading)");
  t.add(p + ".num", Type::NumberList, {u::kDimensionless}, "", "numerator coefficients, highest power of s first");
  t.add(p + ".den", Type::NumberList, {u::kDimensionless}, "", "denominator coefficients, highest power of s first");
  yaml_only(t.add(p + ".zeros", Type::NumberList, {u::kAngularRate}, "[]",
                  "zeros [rad/s]: a real number or [re, im] for the pair re +- j im"));
  yaml_only(t.add(p + ".poles", Type::NumberList, {u::kAngularRate}, "[]",
                  "poles [rad/s]: a real number or [re, im] for the pair re +- j im"));
  yaml_only(t.number(p + ".gain", u::kDimensionless, "", "gain of the zero-pole form (not zero)"));
  yaml_only(t.mapping(p + ".elliptic", "an elliptic low-pass designed here"));
  yaml_only(req(t.integer(p + ".elliptic.order", "", "filter order, 1..16")));
  yaml_only(req(t.number(p + ".elliptic.passband", u::kFrequency, "", "passband edge [Hz]")));
  yaml_only(req(t.number(p + ".elliptic.ripple", u::kDimensionless, "", "passband ripple [dB]")));
  yaml_only(req(t.number(p + ".elliptic.stopband", u::kDimensionless, "", "stopband attenuation [dB]")));
}

// The ARIS keys under `p`: the top-level "aris" (which names its rack; one ARIS
// an object in the resolved JSON, several a list of them) or a rack's own
// "racks[].aris" (the same keys but rack; the JSON writes it as the top-level form).
void aris(Table& t, const std::string& p) {
  const size_t first = t.v.size();
  const bool own = p != "aris";
  const ArisSpec a;
  const aris::ArisControllerSpec& c = a.controller;
  if (own)
    t.mapping(p, "this rack's ARIS: the keys of aris but rack (in the resolved JSON under aris)");
  else
    t.mapping(p, "the ARIS active isolation controller on one rack (docs/aris.md); several racks' ARIS: "
                 "racks[].aris (the resolved JSON: one an object, several a list of objects)");
  t.boolean(p + ".enabled", a.enabled, "whether the controller acts");
  if (!own) t.string(p + ".rack", a.rack, "the isolated rack");
  t.number(p + ".loop_gain", u::kDimensionless, num(c.loop_gain),
           "loop gain (1 production/robust, 2 RME high gain), not zero");
  t.number(p + ".target_frequency", u::kAngularRate, num(c.pk_omega, u::kAngularRate),
           "stiffness-compensation target frequency [rad/s]");
  t.add(p + ".failed_actuators", Type::IntegerList, {}, "[]", "failed actuators, numbers 1..8");
  t.boolean(p + ".passive_stiffness", a.passive_stiffness, "the actuators' flex-joint stiffness at the CM");
  t.mapping(p + ".controller", "the controller's blocks (defaults: the thesis readings)");
  const char* blocks[][2] = {{"elliptic", "elliptic-filter approximation (x8)"},
                             {"accel_filter", "acceleration filter (x8)"},
                             {"accel_comp", "acceleration compensator (x6)"},
                             {"lag", "lag filter after the compensator (x6)"},
                             {"pos_analog", "position analog filter (x8)"},
                             {"pos_filter", "position filter (x6)"},
                             {"actuator", "actuator dynamics (x8)"}};
  for (const auto& b : blocks) transfer_function(t, p + ".controller." + b[0], b[1]);
  t.mapping(p + ".controller.pid", "PID (x6): P + I/s + D s/(1 + s/derivative_pole)");
  t.number(p + ".controller.pid.p", u::kDimensionless, num(c.kp), "proportional gain");
  t.number(p + ".controller.pid.i", u::kDimensionless, num(c.ki), "integral gain");
  t.number(p + ".controller.pid.d", u::kDimensionless, num(c.kd), "derivative gain");
  t.number(p + ".controller.pid.derivative_pole", u::kAngularRate, num(c.deriv_pole, u::kAngularRate),
           "derivative filter pole [rad/s]");
  t.mapping(p + ".controller.pk", "stiffness compensation matrix");
  t.choice(p + ".controller.pk.mass", c.pk_mass,
           "diagonal: pk_ii = w^2 M_ii - K_ii (thesis code); full: pk = w^2 M - K");
  t.add(p + ".controller.pk.zero", Type::IntegerList, {}, "[]", "entries forced to 0, each [i, j] (0-based, 0..5)");
  t.vector3(p + ".controller.cg", u::kLength, vec(c.cg, u::kLength), "CG decoupling: CM minus rack-centre origin [m]");
  t.boolean(p + ".controller.accel_loop", c.accel_loop, "the acceleration loop");
  t.boolean(p + ".controller.position_loop", c.position_loop, "the position loop");
  t.boolean(p + ".controller.stiffness_compensation", c.stiffness_compensation, "the stiffness compensation");
  t.number(p + ".controller.sample_rate", u::kFrequency, "0 (continuous)",
           "sample rate of the digital controller (ZOH) [Hz]");
  t.add(p + ".force_limit", Type::NumberList, {u::kForce}, "[] (none)",
        "per-actuator limit on the commanded force [N]: one for all, or a list of 8");
  t.boolean(p + ".record_states", a.record_states, "write /aris/controller_states");
  yaml_only(t.add(p + ".actuator_nodes", Type::StringList, {}, "[] (the rack's node)",
                  "flexible station, per_node: the station node of each actuator's lower end (8 names)"));
  t.mapping(p + ".sensors", "the controller's sensors");
  const ArisSpec::Accelerometers& s = a.accelerometers;
  const std::string ac = p + ".sensors.accelerometers";
  t.mapping(ac, "the 8 sensing axes");
  t.choice(ac + ".location", s.location,
           "heads: specific force at each head point; cm: the CM's, through Txtow");
  t.number(ac + ".noise_density", u::kAcceleration, num(s.noise_density, u::kAcceleration),
           "white noise density per axis [(m/s^2)/sqrt(Hz)], given as an acceleration");
  t.number(ac + ".bias", u::kAcceleration, num(s.bias, u::kAcceleration), "bias added to every axis [m/s^2]");
  t.number(ac + ".quantization", u::kAcceleration, "0 (none)", "quantization step [m/s^2 per count]");
  t.integer(ac + ".seed", std::to_string(s.seed), "seed of the noise sequence");
  t.number(ac + ".noise_rate", u::kFrequency, "0 (sample_rate, else 1 kHz)",
           "rate of the piecewise-constant noise [Hz]");
  if (own)
    for (size_t i = first; i < t.v.size(); ++i) t.v[i].in_json = false;
}

std::vector<Key> build() {
  Table t;
  top_level(t);
  orbit(t);
  terms(t);
  integrator_output(t);
  station(t);
  racks(t);
  umbilicals(t);
  disturbers(t);
  disturbances(t);
  points(t);
  aris(t, "aris");
  return t.v;
}

std::string parent_of(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

std::string leaf_of(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}


std::vector<std::string> children(const std::string& pattern, bool yaml) {
  std::vector<std::string> out;
  for (const Key& k : keys())
    if (parent_of(k.path) == pattern && (yaml ? k.in_yaml : k.in_json)) out.push_back(leaf_of(k.path));
  return out;
}

std::string cell(std::string s) {  // Markdown table cell
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

}  // namespace

const std::vector<Key>& keys() {
  static const std::vector<Key> table = build();
  return table;
}

const Key* find(const std::string& pattern) {
  for (const Key& k : keys())
    if (k.path == pattern) return &k;
  return nullptr;
}

std::string pattern_of(const std::string& path) {
  std::string o;
  for (size_t i = 0; i < path.size(); ++i) {
    o += path[i];
    if (path[i] == '[') {
      while (i + 1 < path.size() && path[i + 1] != ']') ++i;
    }
  }
  return o;
}

std::vector<std::string> yaml_children(const std::string& pattern) { return children(pattern, true); }
std::vector<std::string> json_children(const std::string& pattern) { return children(pattern, false); }

std::string type_name(Type t) {
  switch (t) {
    case Type::Number: return "number";
    case Type::Integer: return "integer";
    case Type::Bool: return "bool";
    case Type::String: return "string";
    case Type::Name: return "name";
    case Type::Enum: return "enum";
    case Type::Vector3: return "vector3";
    case Type::Matrix3: return "matrix3";
    case Type::Matrix6: return "matrix6";
    case Type::NumberList: return "number list";
    case Type::IntegerList: return "integer list";
    case Type::StringList: return "string list";
    case Type::Mapping: return "mapping";
    case Type::List: return "list";
  }
  return "?";
}

std::string unit_text(const units::Dimension& d) {
  struct Named {
    u::Dimension d;
    const char* text;
  };
  static const Named named[] = {
      {u::kDimensionless, "1"},        {u::kMass, "kg"},
      {u::kLength, "m"},               {u::kTime, "s"},
      {u::kAngle, "rad"},              {u::kFrequency, "Hz"},
      {u::kAngularRate, "rad/s"},      {u::kVelocity, "m/s"},
      {u::kAcceleration, "m/s^2"},     {u::kAngularAcceleration, "rad/s^2"},
      {u::kForce, "N"},                {u::kTorque, "N m"},
      {u::kImpulse, "N s"},            {u::kStiffness, "N/m"},
      {u::kForcePerAngle, "N/rad"},    {u::kRotStiffness, "N m/rad"},
      {u::kDampingTr, "N s/m"},        {u::kDampingCross, "N s/rad"},
      {u::kDampingRot, "N m s/rad"},   {u::kInertia, "kg m^2"},
      {u::kGravParam, "m^3/s^2"},      {u::kPsdAccel, "(m/s^2)^2/Hz"},
      {u::kPsdAngAccel, "(rad/s^2)^2/Hz"}};
  for (const auto& n : named)
    if (n.d.same(d)) return n.text;
  return u::si_unit_name(d);
}

std::string unit_of(const std::string& pattern) {
  const Key* k = find(pattern);
  return k && !k->dims.empty() ? unit_text(k->dims.front()) : "";
}

namespace {

std::string join_units(const std::vector<std::string>& v) {
  std::string o;
  for (const auto& x : v) o += (o.empty() ? "" : ", ") + x;
  return o;
}

// "mass: kg, slug, g, lbm" -- the dimension and units it accepts.
std::string accepted_units(const u::Dimension& d) {
  if (d.same(u::kDimensionless)) return "1 (a plain number)";
  const auto ex = u::example_units(d);
  std::vector<std::string> names = {ex.first};
  if (ex.second != ex.first) names.push_back(ex.second);
  for (const auto& n : u::unit_names_of(d))
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  std::string o = u::dimension_name(d) + ": " + join_units(names);
  if (d.angle_optional) o += " (also without /rad)";
  return o;
}

std::string units_cell(const Key& k) {
  if (k.type == Type::Enum) {
    std::string o;
    for (const auto& c : k.choices) o += (o.empty() ? "" : " | ") + c;
    return o;
  }
  if (k.path == "disturbers[].speed") return "angular rate or frequency: rpm, rad/s, Hz (revolutions per second)";
  std::string o;
  for (const auto& d : k.dims) o += (o.empty() ? "" : k.type == Type::Matrix6 ? "; " : " or ") + accepted_units(d);
  return o;
}

std::string note_of(const Key& k) {
  std::string note;
  if (!k.in_yaml) note = " *(output)*";
  if (!k.in_json) note = " *(input only)*";
  if (!k.excludes.empty()) {
    note += " Excludes";
    for (const auto& e : k.excludes) note += " `" + e + "`";
    note += ".";
  }
  return note;
}

bool listed(const Key& k) { return k.path.rfind("racks[].aris.", 0) != 0; }  // a rack's ARIS: the keys of aris

const char* kValueForms = R"(
A dimensional value always carries its unit: `mass: 54.916 slug`, `rate: 100 Hz`,
`position: [0 m, 3 m, 1.5 m]`.  Forms: a scalar `"86.4 lbf/ft"` or
`{value: 86.4, unit: lbf/ft}`; a vector `[a U, b U, c U]` or `{value: [a, b, c], unit: U}`;
a 3x3 matrix `[[..], [..], [..]]` of quantities, `{value: [[..], ..], unit: U}` or
`{diagonal: [a, b, c], unit: U}`; a 6x6 matrix `{value: 6x6, units: thesis}` (slug, ft,
lbf, s, rad per block) or `units: si`.  Zero needs no unit.  A bare number where a unit
is needed is an error (`racks[0].mass: needs a unit of mass, e.g. '30 kg' or '2.05565 slug'`),
in the file and in `--set` values, unless the file's top level says `bare_numbers: si`:
then bare numbers are SI (kg, m, s, rad, N, Hz, rad/s), in the file and in `--set`.
`arisim units` lists every unit name with its dimension and SI factor; units combine with
`*`, `/`, spaces and integer powers (`lbf*ft/rad`, `(m/s^2)^2/Hz`, `kg m^2`).
)";

const char* kCsvSection = R"(
## The CSV input (`disturbances.station.csv`)

A measured station acceleration history, applied at the station like the sines.  The
file has a header line of column names, then one sample per line, fields separated by
`,`; blank lines and lines starting with `#` are skipped.  `time_column` (default
`time`) holds the time in seconds, strictly increasing, at least two samples;
`columns` names the x, y and z acceleration columns (station axes); `unit`, required,
is the unit of those columns (an acceleration: `ug`, `milli_g`, `g0`, `m/s^2`).
Between samples the acceleration is interpolated linearly; before the first sample it
is zero, after the last it keeps the last sample's value.  Errors name the CSV file and
its line.

```yaml
disturbances:
  station:
    csv:
      file: station_accel.csv     # relative to the scenario file's folder
      time_column: time
      columns: [ax, ay, az]
      unit: ug
```

```
time,ax,ay,az
# seconds, then micro-g
0.0,0.10,0.00,-0.02
0.1,0.12,0.01,-0.02
0.2,0.09,0.00,-0.01
```
)";

const char* kSweepSection = R"(
## Sweep files (`arisim sweep SWEEP.yaml`)

A sweep file names a base scenario and the cases made from it (docs/studies.md).  Every
case is the base scenario loaded with `--set`-style overrides `key.path=value`, so the
values follow the rules above: a dimensional value needs its unit, unless the sweep file
says `bare_numbers: si` (then its bare values are SI; the base scenario's own rule is
unchanged).

| key | type | description |
|---|---|---|
| `base` | string | required: the scenario every case starts from, relative to the sweep file |
| `bare_numbers` | enum | `si`: bare numbers in this file's values are SI |
| `duration` | number (time) | run length of every case |
| `overrides` | list | `key.path=value` strings (or `{key.path: value}`) applied to every case |
| `study.grid` | mapping | `{key.path: [v1, v2, ...], ...}`: every combination, the first key slowest |
| `study.random` | mapping | `{samples: N, seed: S, parameters: {key.path: {distribution: uniform \| normal \| log_uniform, min, max \| mean, std, unit}}}`; `unit` is required for a dimensional key |
| `study.cases` | list | `[{name: N, set: ["key.path=value", ...]}, ...]` |
| `outputs.signals` | string list | `rack`, `station` or `points/NAME` (default: every rack and rack point) |
| `outputs.requirement` | enum | `iss` (default) or `thesis` |
| `outputs.discard` | number (time) | dropped from the start of every statistic |
| `outputs.time_histories` | bool | keep each case's HDF5 run file |
| `outputs.terms` | string list | term ratios to compute per case |

```yaml
base: baseline_aris.yaml
duration: 30 s
overrides:
  - output.rate=50 Hz
study:
  grid:
    disturbers[0].speed: [0.5 Hz, 1 Hz, 2 Hz]
    aris.enabled: [true, false]
outputs:
  discard: 10 s
```
)";

}  // namespace

std::string schema_reference_markdown() {
  std::ostringstream o;
  o << "# Scenario key reference\n\n"
       "Every key a scenario file may hold, generated from the schema table "
       "(`include/arisim/scenario/schema.hpp`; `arisim keys [PREFIX]` prints the same). `racks[].mass` is the key "
       "`mass` of each entry of the list `racks`. Keys marked *output* appear only in the resolved JSON "
       "(which `arisim validate` prints); `arisim template passive|aris|disturber` prints a commented scenario to start "
       "from.\n"
    << kValueForms;
  std::string section = "-";
  for (const Key& k : keys()) {
    if (!listed(k)) continue;
    const std::string top = k.path.substr(0, k.path.find_first_of(".["));
    const Key* tk = find(top);
    const bool has_children = !yaml_children(top).empty() || !yaml_children(top + "[]").empty() ||
                              !json_children(top).empty() || !json_children(top + "[]").empty();
    const std::string sec = tk && has_children ? top : "";  // a block with keys below it: its own table
    if (sec != section) {
      section = sec;
      o << "\n## " << (sec.empty() ? "Top level" : "`" + sec + "`") << "\n\n"
        << "| key | type | dimension and units, or values | default | description |\n|---|---|---|---|---|\n";
    }
    const std::string def = k.required ? "required" : k.default_text;
    o << "| `" << k.path << "` | " << type_name(k.type) << " | " << cell(units_cell(k)) << " | " << cell(def)
      << " | " << cell(k.description) << note_of(k) << " |\n";
  }
  o << kCsvSection << kSweepSection;
  return o.str();
}

std::string schema_reference_text(const std::string& prefix) {
  std::ostringstream o;
  int n = 0;
  for (const Key& k : keys()) {
    if (!listed(k) || k.path.rfind(prefix, 0) != 0) continue;
    ++n;
    o << k.path << "  (" << type_name(k.type);
    const std::string uc = units_cell(k);
    if (!uc.empty() && uc != "1 (a plain number)") o << "; " << (k.type == Type::Enum ? "one of " : "") << uc;
    o << ")";
    if (k.required) o << "  required";
    else if (!k.default_text.empty()) o << "  default " << k.default_text;
    o << "\n    " << k.description << note_of(k) << "\n";
  }
  if (n == 0) throw std::invalid_argument("no key starts with '" + prefix + "' (try `arisim keys` for all)");
  return o.str();
}

}  // namespace schema
}  // namespace arisim
