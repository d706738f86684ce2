// Scenario: the validated description of one run, in SI units throughout.
//
// The YAML loader (scenario/loader.hpp) is the only producer of this struct;
// every downstream step (model builder, thesis linear model, analysis) reads it
// and nothing else.  Every field below names the YAML key it comes from; the
// schema table (scenario/schema.hpp) declares each key once, with its type,
// unit, default and description.
//
// Frames (see docs/model.md):
//   L  LVLH, Simbody's Ground; origin at the composite centre of mass;
//      z toward nadir, y = -(orbit normal), x = y cross z (along-track for a
//      circular orbit).  The orbit rate is omega_L = (0, -n, 0).
//   S  station body frame (principal axes), origin at the station CM.
//   R  rack body frame, origin at the rack CM.
// Positions of racks and disturbers are given relative to the station CM in
// station axes (as the thesis gives them); the builder shifts everything so that
// the composite CM sits at the LVLH origin.
#pragma once

#include <Eigen/Dense>

#include "arisim/scenario/enums.hpp"  // the enumerated keys (and aris/controller_spec.hpp)

#include <optional>
#include <string>
#include <vector>

namespace arisim {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kG0 = 9.80665;            // m/s^2 per g0 (standard gravity)
constexpr double kMicroG = 9.80665e-6;     // m/s^2 per micro-g
constexpr double kMuEarth = 3.986004418e14;  // m^3/s^2
constexpr double kEarthRadius = 6378137.0;   // m, equatorial (WGS-84)

// YAML: orbit:
struct OrbitSpec {
  double mu = kMuEarth;            // orbit.mu            [m^3/s^2]
  double semi_major_axis = 0.0;    // orbit.semi_major_axis, or orbit.altitude + earth_radius [m]
  double eccentricity = 0.0;       // orbit.eccentricity  [-]
  double true_anomaly = 0.0;       // orbit.true_anomaly  [rad] at t = 0
  double earth_radius = kEarthRadius;  // orbit.earth_radius [m]
};

// YAML: terms:  (each orbital term, all on by default; names are fixed, the
// term study and the docs use the same table: orbit/terms.hpp kTermTable)
struct TermSwitches {
  bool tidal_gravity = true;            // m [g(R0+p) - g(R0)]
  bool centripetal = true;              // -m w x (w x p)
  bool coriolis = true;                 // -2 m w x v
  bool tangential = true;               // -m w' x p
  bool gravity_gradient_torque = true;  // 3 mu / R^5 (R x I R)
  bool gravity_gradient_force = true;   // extended-body force, gradient of the GG potential in position
  bool rotational_coupling = true;      // -I w' - I(w x W) - w x (I W) - W x (I w) - w x (I w)
  bool external_forces = true;          // quasi-steady forces (drag) on bodies and on the frame
};

// YAML: integrator:
struct IntegratorSpec {
  IntegratorMethod method = IntegratorMethod::Dopri5;  // integrator.method: dopri5 | rkm | cpodes | cvode_* | arkode_*
  double accuracy = 1e-9;         // integrator.accuracy   relative tolerance [-]
  double length_scale = 1e-3;     // integrator.length_scale   absolute position scale [m]; atol_q = accuracy*length_scale
  double angle_scale = 1e-3;      // integrator.angle_scale    [rad]
  double time_scale = 1.0;        // integrator.time_scale     [s]; atol_u = atol_q / time_scale
  double max_step = 0.5;          // integrator.max_step   [s] (accuracy, not this bound, should set the step)
};

// YAML: output:
struct OutputSpec {
  double rate = 100.0;        // output.rate    samples per second [Hz]
  int chunk = 1024;           // output.chunk   samples per HDF5 chunk
  // output.specific_force: consistent (f = contact force / mass; a term that is
  // off is off in f too) or kinematic (f = a_inertial - g with every term).
  SpecificForceMode specific_force = SpecificForceMode::Consistent;
  // output.checkpoint_interval [s]: write OUTPUT.ckpt this often so that
  // `arisim run --resume OUTPUT` can continue an interrupted run (0: none).
  double checkpoint_interval = 0.0;
  // output.accelerations: where an output sample's accelerations (udot) come from.
  // evaluated: the dynamics evaluated at the interpolated state (one force
  // and forward-dynamics evaluation per sample); interpolated: the
  // integrator's own interpolant of u' (dopri5, SUNDIALS; Simbody's
  // integrators always evaluate), about 3x cheaper per sample, its accuracy
  // that of the interpolant (docs/performance.md).
  AccelerationSource accelerations = AccelerationSource::Evaluated;
  // output.allow_aliasing: record a scenario whose known excitations lie at or
  // above the Nyquist frequency rate/2 (their samples alias); refused otherwise.
  bool allow_aliasing = false;
};

// The flexible station (station.mode: flexible): the free rigid station plus
// N structural modes of the station alone, free-free and mass-normalised, seen
// at named nodes (rack interfaces, disturber mounts, science points).  The
// modal coordinate eta_k [kg^1/2 m] moves node n by
//   translation  sum_k phi_k(n) eta_k   (phi [kg^-1/2],           station axes)
//   rotation     sum_k psi_k(n) eta_k   (psi [rad kg^-1/2 m^-1],  station axes)
// relative to the rigid station frame, and obeys
//   eta_k'' + 2 zeta_k w_k eta_k' + w_k^2 eta_k = sum_n [phi_k(n); psi_k(n)] . [F_n; T_n]
// with F_n, T_n the force and torque the attachments apply to the station at node n.
// YAML: station.nodes[i]
struct StationNodeSpec {
  std::string name;                  // station.nodes[i].name
  Vec3 position = Vec3::Zero();      // station.nodes[i].position: from station CM, station axes [m]
};
// YAML: station.modes[k] (inline) or one mode of station.modes.file
struct StationModeSpec {
  double frequency = 0.0;            // frequency [Hz] (> 0)
  double damping_ratio = 0.0;        // damping_ratio [-] (>= 0)
  // Mass-normalised shape at each node, in the order of StationModalSpec::nodes:
  // [phi (translation) kg^-1/2; psi (rotation) rad kg^-1/2 m^-1], station axes.
  std::vector<Vec6> shape;
};
struct StationModalSpec {
  std::vector<StationNodeSpec> nodes;
  std::vector<StationModeSpec> modes;
  std::string file;                  // station.modes.file, as resolved by the loader (empty: inline)
  StationCoupling coupling = StationCoupling::TwoWay;        // station.coupling: two_way | one_way
  StationInterface interface = StationInterface::PerNode;    // station.interface: per_node | rigid_patch
};

// YAML: station:
struct StationSpec {
  StationMode mode = StationMode::Prescribed;  // station.mode: prescribed | free
  double mass = 4.0e5;              // station.mass [kg]
  Mat3 inertia = Mat3::Identity();  // station.inertia [kg m^2], about CM, station axes
  Vec3 attitude = Vec3::Zero();     // station.attitude: TEA as body-fixed 1-2-3 angles L->S [rad]
  Vec3 attitude_kp = Vec3::Zero();  // station.attitude_control.kp [N m/rad] per station axis (free mode)
  Vec3 attitude_kd = Vec3::Zero();  // station.attitude_control.kd [N m s/rad] (free mode)
  Vec3 external_force = Vec3::Zero();  // station.external_force: constant force (drag) in LVLH [N]
  // station.mode: flexible -- the free rigid station plus structural modes.
  StationModalSpec flexible;
};

// YAML: racks: [ {name: rack, ...}, ... ]
struct RackSpec {
  std::string name = "rack";        // racks[i].name   (HDF5 group /NAME)
  double mass = 0.0;                // racks[i].mass [kg]
  Mat3 inertia = Mat3::Zero();      // racks[i].inertia [kg m^2] about CM, rack axes (need not be principal)
  Vec3 position = Vec3::Zero();     // racks[i].position: rack CM from station CM, station axes [m]
  Vec3 attitude = Vec3::Zero();     // racks[i].attitude: 1-2-3 angles S->R [rad]
  Vec3 external_force = Vec3::Zero();  // racks[i].external_force: constant force in LVLH [N] (a rack inside the station has none)
  Vec3 initial_offset = Vec3::Zero();    // racks[i].initial_offset: CM offset from equilibrium, rack axes [m]
  Vec3 initial_rotation = Vec3::Zero();  // racks[i].initial_rotation: rotation vector from equilibrium, rack axes [rad]
  Vec3 initial_velocity = Vec3::Zero();  // racks[i].initial_velocity: CM velocity relative to LVLH, rack axes [m/s]
  Vec3 initial_angular_velocity = Vec3::Zero();  // racks[i].initial_angular_velocity: rel. LVLH, rack axes [rad/s]
  // racks[i].sway_limit [m]: the rack's sway space; a run flags samples whose
  // CM displacement from the station interface exceeds it (0: none).
  double sway_limit = 0.0;
  // racks[i].station_node (flexible station): the node the rack's attachments
  // sit on unless an umbilical or the ARIS names its own; rigid_patch moves all
  // of them with it.  Empty: the first node.
  std::string station_node;
};

// YAML: umbilicals[i].amplitude_dependence: {small_motion_factor: 2, transition: 1 mm,
// rotation_transition: 1 mrad}.  The law is in elements/amplitude_stiffness.hpp.
struct AmplitudeDependenceSpec {
  double small_motion_factor = 1.0;  // small_motion_factor: K_small / K_large on the diagonal [-] (>= 1)
  double transition = 0.0;           // transition: x0 of the translations [m] (> 0)
  double rotation_transition = 0.0;  // rotation_transition: x0 of the rotations [rad]; 0 (absent): rotations linear
};

// YAML: umbilicals: [ {name: umbilical, rack: rack, ...} ]
// A 6-DOF spring-damper between a frame F on the station and a frame M on the
// rack that coincide at equilibrium.  Its 6x6 stiffness relates the wrench
// [force; torque at the connection point] to [translation; rotation vector] of M
// relative to F.
struct UmbilicalSpec {
  std::string name = "umbilical";   // umbilicals[i].name (HDF5 /elements/NAME)
  std::string rack = "rack";        // umbilicals[i].rack
  Vec3 point = Vec3::Zero();        // umbilicals[i].point: connection point (the thesis's centroid d) in rack axes from rack CM [m]
  Mat6 stiffness = Mat6::Zero();    // umbilicals[i].stiffness (6x6, or from k_translation/k_rotation diagonals) [N/m, N, N m/rad]
  Mat6 damping = Mat6::Zero();      // umbilicals[i].damping (6x6) [N s/m, N s, N m s/rad]
  std::optional<double> damping_ratio;  // umbilicals[i].damping_ratio: modal zeta (Appendix D) instead of a matrix
  PreloadMode preload = PreloadMode::Spring;  // umbilicals[i].preload: spring | station | rack | none
                                    //   spring: the preload lives inside the spring (rest offset; default)
                                    //   station: constant wrench held in station axes
                                    //   rack: constant wrench held in rack axes
                                    //   none: no preload (rack is not in equilibrium)
  std::optional<AmplitudeDependenceSpec> amplitude_dependence;  // umbilicals[i].amplitude_dependence (absent: linear)
  std::string station_node;          // umbilicals[i].station_node (flexible station; empty: the rack's node)
};

// YAML: disturbers: [ {name: fan, body: rack, ...} ]
// A rotor on a pin joint, spun at a prescribed speed, carrying an imbalance
// point mass m_p at radius e from the axis.
struct DisturberSpec {
  std::string name = "disturber";
  std::string body = "rack";        // disturbers[i].body: a rack name or "station"
  Vec3 position = Vec3::Zero();     // disturbers[i].position: rotor centre in that body's axes from its CM [m]
  Vec3 axis = Vec3::UnitZ();        // disturbers[i].axis: spin axis, that body's axes (unit)
  double speed = 0.0;               // disturbers[i].speed [rad/s]
  double imbalance_mass = 0.0;      // disturbers[i].imbalance_mass m_p [kg]
  double eccentricity = 0.0;        // disturbers[i].eccentricity e [m]
  double rotor_mass = 0.0;          // disturbers[i].rotor_mass [kg] (balanced part)
  double rotor_radius = 0.0;        // disturbers[i].rotor_radius [m] (Appendix C: m_p = 0.5% rotor_mass, e = 0.5% radius when those are not given)
  double axial_inertia = 0.0;       // disturbers[i].axial_inertia [kg m^2] (balanced part, about its axis)
  double transverse_inertia = 0.0;  // disturbers[i].transverse_inertia [kg m^2]
  double phase = 0.0;               // disturbers[i].phase: initial rotor angle [rad]
  DisturberModel model = DisturberModel::Body;  // disturbers[i].model: body (rotor body in Simbody) | force (prescribed m e W^2 force)
  // Spin-up (disturbance/envelope.hpp): at rest before `start`, the speed rises
  // from 0 to `speed` over `ramp` seconds along a C2 profile (0: at once).
  double start = 0.0;               // disturbers[i].start [s]
  double ramp = 0.0;                // disturbers[i].ramp [s]
  std::string node;                 // disturbers[i].node: station node it is mounted on (flexible station, body station)
};

// One sinusoidal component.  YAML: disturbances.station.sines[i]
struct SineSpec {
  MotionKind kind = MotionKind::Translation;  // translation (m/s^2) | rotation (rad/s^2)
  Vec3 axis = Vec3::UnitX();         // unit vector, station axes
  double amplitude = 0.0;            // [m/s^2] or [rad/s^2]
  double frequency = 0.0;            // [Hz]
  double phase = 0.0;                // [rad]
  // Amplitude envelope (disturbance/envelope.hpp): zero before start, a C2 rise over ramp.
  double start = 0.0;                // [s]
  double ramp = 0.0;                 // [s]
};

// Band-limited random acceleration from a one-sided PSD.
struct RandomSpec {
  MotionKind kind = MotionKind::Translation;
  Vec3 axis = Vec3::UnitX();
  std::vector<double> psd_frequency;  // [Hz], increasing
  std::vector<double> psd_value;      // [(m/s^2)^2/Hz] or [(rad/s^2)^2/Hz], >= 0
  double f_min = 0.01, f_max = 10.0;  // [Hz]
  int components = 400;               // number of sines the noise is built from
  unsigned seed = 1;
};

// Measured acceleration history.  YAML: disturbances.station.csv
struct CsvSeriesSpec {
  std::string file;                   // path (relative to the scenario file)
  std::string time_column = "time";   // column name with time [s]
  std::vector<std::string> columns;   // ax, ay, az (translation, station axes) in the given unit
  double scale = 1.0;                 // unit of the columns converted to m/s^2
  // Filled by the loader: the samples.
  std::vector<double> t;
  std::vector<Vec3> a;
};

struct StationMotionSpec {  // YAML: disturbances.station
  std::vector<SineSpec> sines;
  std::vector<RandomSpec> random;
  std::optional<CsvSeriesSpec> csv;
};

// One harmonic of a periodic force.  YAML: disturbances.forces[i].harmonics[k]
struct ForceHarmonicSpec {
  double amplitude = 0.0;         // [N]
  double phase = 0.0;             // [rad]
};

// A force on a body at a point.  YAML: disturbances.forces[i]
struct PointForceSpec {
  std::string name = "force";
  std::string body = "rack";
  Vec3 point = Vec3::Zero();      // body axes from body CM [m]
  Vec3 direction = Vec3::UnitX(); // unit, body axes
  ForceShape shape = ForceShape::Sine;  // sine | step | impulse | harmonics
  double amplitude = 0.0;         // [N] (impulse: [N s])
  double frequency = 0.0;         // [Hz] (sine)
  double phase = 0.0;             // [rad] (sine)
  double start = 0.0;             // [s] step / impulse time; a sine is zero before it
  double duration = 1e-3;         // [s] impulse width (a rectangle of area amplitude)
  double ramp = 0.0;              // [s] sine / step: C2 rise of the amplitude from start (disturbance/envelope.hpp)
  std::string node;               // forces[i].node: station node it acts at (flexible station, body station)
  // shape harmonics: an exercise-like periodic force, harmonic k (0-based) at
  // (k+1) frequency: sum_k amplitude_k sin(2 pi (k+1) frequency t + phase_k), times the envelope
  std::vector<ForceHarmonicSpec> harmonics;
};

// Science points where specific force is recorded.  YAML: points[i]
struct PointSpec {
  std::string name;
  std::string body = "rack";
  Vec3 position = Vec3::Zero();   // body axes from body CM [m]
  std::string node;               // points[i].node: a station node whose motion the point follows (flexible station)
};

// YAML: racks[i].aris: (or the top-level aris: with its rack:).  The ARIS
// active isolation controller on one rack (docs/aris.md Sec. 5): the 74-state
// controller of aris::build_controller as a Simbody force element with its own
// continuous states (model/aris_force.hpp).  Each rack may have its own; the
// keys below are named by the top-level form, aris.KEY (racks[i].aris.KEY the same).
struct ArisSpec {
  bool enabled = false;                  // aris.enabled
  std::string rack = "rack";             // aris.rack: the isolated rack (racks[i].aris: that rack's name)
  std::vector<int> failed_actuators;     // aris.failed_actuators: 1-based actuator numbers (1..8)
  bool passive_stiffness = true;         // aris.passive_stiffness: the actuators' flex-joint stiffness K_act at the CM
  // aris.controller.*: every block (TFs, PID, pk, cg, loop switches, sample_rate);
  // defaults = the thesis readings.  Also aris.loop_gain (controller.loop_gain)
  // and aris.target_frequency (controller.pk_omega), the stiffness-compensation target.
  aris::ArisControllerSpec controller;
  // aris.force_limit [N]: symmetric per-actuator limit on the commanded force
  // (a scalar for all 8, or a list of 8); empty = no limit.
  std::vector<double> force_limit;
  bool record_states = false;            // aris.record_states: write /aris/controller_states
  // aris.actuator_nodes (flexible station): the station node of each actuator's
  // lower end, 8 names; empty: the rack's node.
  std::vector<std::string> actuator_nodes;
  // aris.sensors.accelerometers: where the 8 sensing axes read and their errors.
  struct Accelerometers {
    AccelerometerLocation location = AccelerometerLocation::Heads;  // heads: specific force at each head point; cm: the CM's, via Txtow
    double noise_density = 0.0;      // noise_density [(m/s^2)/sqrt(Hz)], white, per axis
    double bias = 0.0;               // bias [m/s^2], added to every axis
    double quantization = 0.0;       // quantization [m/s^2 per count]; 0 = none
    long seed = 1;                   // seed of the noise sequence
    double noise_rate = 0.0;         // noise_rate [Hz]: rate of the piecewise-constant noise (0: the
                                     // controller's sample_rate, else 1 kHz)
  } accelerometers;
};

struct Scenario {
  std::string name;          // name
  std::string description;   // description
  std::string source_file;   // path of the YAML file (for messages)
  std::string source_text;   // the YAML text as given (stored in the HDF5 root)
  std::vector<std::string> overrides;  // --set KEY=VALUE strings applied on top of source_text
  double duration = 100.0;   // duration [s]
  OrbitSpec orbit;
  TermSwitches terms;
  IntegratorSpec integrator;
  OutputSpec output;
  StationSpec station;
  std::vector<RackSpec> racks;
  std::vector<UmbilicalSpec> umbilicals;
  std::vector<DisturberSpec> disturbers;
  StationMotionSpec station_motion;
  std::vector<PointForceSpec> forces;
  std::vector<PointSpec> points;
  // One ARIS section per isolated rack (enabled or not), in the order of the
  // racks: racks[i].aris, or the top-level aris: for the rack it names (not
  // both for one rack).  Empty: no controller.
  std::vector<ArisSpec> aris;
};

// The ARIS section of rack `rack` (enabled or not), or nullptr.  Code past the
// loader reads a scenario's controllers through these, or walks `aris`.
const ArisSpec* find_aris(const Scenario& s, const std::string& rack);
ArisSpec* find_aris(Scenario& s, const std::string& rack);
// Every enabled ARIS, in the order of the racks they isolate.
std::vector<const ArisSpec*> enabled_aris(const Scenario& s);
// Whether an ARIS holds states between sample instants: a discrete controller
// (aris.controller.sample_rate) or held accelerometer noise.
bool aris_sampled(const ArisSpec& a);

}  // namespace arisim
