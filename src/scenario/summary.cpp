// scenario_summary: a few lines per section for humans, SI with the thesis's
// English units alongside where they help, and derived numbers (orbit period,
// disturber force amplitude m_p e W^2 and its frequency).
#include <algorithm>
#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

#include "arisim/aris/controller.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/scenario/schema.hpp"

namespace arisim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSlug = 14.593902937206364;
constexpr double kFt = 0.3048;

std::string g(double v, int prec = 6) {
  std::ostringstream os;
  os.precision(prec);
  os << v;
  return os.str();
}

std::string v3(const Vec3& v, double scale = 1.0) {
  return "[" + g(v.x() / scale) + ", " + g(v.y() / scale) + ", " + g(v.z() / scale) + "]";
}

// A value in SI with the unit the schema table gives its key ("racks[].mass" -> "kg").
std::string q(double v, const char* key) { return g(v) + " " + schema::unit_of(key); }
std::string q(const Vec3& v, const char* key) { return v3(v) + " " + schema::unit_of(key); }

// The order of a block: its denominator's degree (leading zeros trimmed).
int order(const aris::TfSpec& t) { return aris::transfer_function(t).order(); }

std::string deg(const Vec3& v) { return v3(v, kPi / 180.0) + " deg"; }

void orbit_line(std::ostream& os, const OrbitSpec& o) {
  const double n = std::sqrt(o.mu / std::pow(o.semi_major_axis, 3));
  os << "  orbit: a = " << g(o.semi_major_axis / 1e3, 7) << " km (altitude "
     << g((o.semi_major_axis - o.earth_radius) / 1e3) << " km), e = " << g(o.eccentricity)
     << ", mean motion " << g(n, 4) << " rad/s, period " << g(2 * kPi / n, 6) << " s\n";
}

void terms_line(std::ostream& os, const TermSwitches& t) {
  std::string off;
  for (const auto& info : kTermTable)  // the one term table
    if (!(t.*info.flag)) off += std::string(off.empty() ? "" : ", ") + info.name;
  os << "  terms: " << (off.empty() ? "all on" : "off: " + off) << "\n";
}

void station_lines(std::ostream& os, const StationSpec& s) {
  os << "  station: " << to_string(s.mode) << ", mass " << q(s.mass, "station.mass") << ", inertia diag "
     << q(s.inertia.diagonal(), "station.inertia") << ", attitude (TEA) " << deg(s.attitude) << "\n";
  if (s.mode == StationMode::Free)
    os << "    attitude control kp " << q(s.attitude_kp, "station.attitude_control.kp") << ", kd "
       << q(s.attitude_kd, "station.attitude_control.kd") << "\n";
}

void rack_lines(std::ostream& os, const RackSpec& r) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(r.inertia);
  os << "  rack '" << r.name << "': mass " << q(r.mass, "racks[].mass") << " (" << g(r.mass / kSlug) << " slug), position "
     << q(r.position, "racks[].position") << ", principal moments " << q(es.eigenvalues(), "racks[].inertia") << "\n";
  if (r.initial_velocity.norm() > 0) os << "    initial velocity " << q(r.initial_velocity, "racks[].initial_velocity") << "\n";
}

void umbilical_lines(std::ostream& os, const UmbilicalSpec& u) {
  os << "  umbilical '" << u.name << "' -> rack '" << u.rack << "': point " << v3(u.point) << " m ("
     << v3(u.point, kFt) << " ft), K diag " << v3(u.stiffness.diagonal().head<3>()) << " N/m, "
     << v3(u.stiffness.diagonal().tail<3>()) << " N m/rad; damping "
     << (u.damping_ratio ? "modal zeta " + g(*u.damping_ratio) : "matrix") << ", preload " << to_string(u.preload) << "\n";
}

void disturber_lines(std::ostream& os, const DisturberSpec& d) {
  const double f = d.imbalance_mass * d.eccentricity * d.speed * d.speed;
  os << "  disturber '" << d.name << "' on " << d.body << " at " << q(d.position, "disturbers[].position") << ", axis " << v3(d.axis)
     << ": speed " << q(d.speed, "disturbers[].speed") << " = " << g(d.speed * 60 / (2 * kPi)) << " rpm = "
     << g(d.speed / (2 * kPi)) << " rev/s (a speed in Hz is read as rev/s)\n"
     << "    imbalance m_p = " << q(d.imbalance_mass, "disturbers[].imbalance_mass") << " at e = "
     << q(d.eccentricity, "disturbers[].eccentricity") << " -> force m_p e W^2 = " << g(f) << " N at " << g(d.speed / (2 * kPi)) << " Hz; model " << to_string(d.model) << "\n";
}

void motion_lines(std::ostream& os, const StationMotionSpec& m) {
  for (const auto& s : m.sines)
    os << "  station sine: " << to_string(s.kind) << " along " << v3(s.axis) << ", amplitude " << g(s.amplitude)
       << (s.kind == MotionKind::Rotation ? " rad/s^2" : " m/s^2 (" + g(s.amplitude / kMicroG) + " ug)") << " at "
       << g(s.frequency) << " Hz\n";
  for (const auto& r : m.random)
    os << "  station random: " << to_string(r.kind) << " along " << v3(r.axis) << ", PSD at " << r.psd_frequency.size()
       << " frequencies, " << g(r.f_min) << "-" << g(r.f_max) << " Hz, " << r.components << " components\n";
  if (m.csv)
    os << "  station csv: " << m.csv->file << ", " << m.csv->t.size() << " samples, t = " << g(m.csv->t.front())
       << " .. " << g(m.csv->t.back()) << " s\n";
}

void aris_lines(std::ostream& os, const ArisSpec& a) {
  const aris::ArisControllerSpec& c = a.controller;
  os << "  aris " << (a.enabled ? "enabled" : "disabled") << ", rack '" << a.rack << "': loop gain " << g(a.controller.loop_gain)
     << ", target " << g(a.controller.pk_omega) << " rad/s, " << (c.sample_rate > 0 ? "discrete at " + g(c.sample_rate) + " Hz (ZOH)" : std::string("continuous"))
     << ", passive stiffness " << (a.passive_stiffness ? "on" : "off");
  if (!a.failed_actuators.empty()) {
    os << ", failed actuators";
    for (int k : a.failed_actuators) os << " " << k;
  }
  os << "\n    blocks: elliptic order " << order(c.elliptic) << ", accel filter order " << order(c.accel_filter)
     << ", compensator order " << order(c.accel_comp) << ", lag order " << order(c.lag) << ", actuator order "
     << order(c.actuator) << "; PID " << g(c.kp) << "/" << g(c.ki) << "/" << g(c.kd) << "; pk " << to_string(c.pk_mass)
     << " (" << c.pk_zero.size() << " zeroed); cg " << v3(c.cg) << " m; loops accel "
     << (c.accel_loop ? "on" : "off") << ", position " << (c.position_loop ? "on" : "off") << ", stiffness comp "
     << (c.stiffness_compensation ? "on" : "off") << "\n";
  os << "    accelerometers at " << to_string(a.accelerometers.location) << ", noise " << g(a.accelerometers.noise_density)
     << " (m/s^2)/rtHz, bias " << g(a.accelerometers.bias) << " m/s^2, quantization "
     << g(a.accelerometers.quantization) << " m/s^2; force limit "
     << (a.force_limit.empty() ? std::string("none") : g(*std::max_element(a.force_limit.begin(), a.force_limit.end())) + " N (max)")
     << "\n";
}

}  // namespace

std::string scenario_summary(const Scenario& s) {
  std::ostringstream os;
  os << "scenario '" << s.name << "'" << (s.source_file.empty() ? "" : " (" + s.source_file + ")") << "\n";
  if (!s.description.empty()) os << "  " << s.description << "\n";
  for (const auto& o : s.overrides) os << "  --set " << o << "\n";
  os << "  duration " << q(s.duration, "duration") << ", output " << q(s.output.rate, "output.rate") << " ("
     << static_cast<long long>(std::floor(s.duration * s.output.rate + 1e-9)) + 1 << " samples), specific force "
     << to_string(s.output.specific_force) << ", accelerations " << to_string(s.output.accelerations) << "; integrator "
     << to_string(s.integrator.method) << ", accuracy "
     << g(s.integrator.accuracy) << ", max step " << q(s.integrator.max_step, "integrator.max_step") << "\n";
  orbit_line(os, s.orbit);
  terms_line(os, s.terms);
  station_lines(os, s.station);
  for (const auto& r : s.racks) rack_lines(os, r);
  for (const auto& u : s.umbilicals) umbilical_lines(os, u);
  for (const auto& d : s.disturbers) disturber_lines(os, d);
  motion_lines(os, s.station_motion);
  for (const auto& f : s.forces) {
    os << "  force '" << f.name << "' on " << f.body << ": " << to_string(f.shape);
    if (f.shape == ForceShape::Harmonics) {
      os << " of " << g(f.frequency) << " Hz, amplitudes";
      for (const auto& h : f.harmonics) os << " " << g(h.amplitude);
      os << " N";
    } else {
      os << ", amplitude " << g(f.amplitude) << (f.shape == ForceShape::Impulse ? " N s" : " N");
    }
    os << " along " << v3(f.direction) << "\n";
  }
  for (const auto& p : s.points)
    os << "  point '" << p.name << "' on " << p.body << " at " << q(p.position, "points[].position") << "\n";
  for (const auto& a : s.aris) aris_lines(os, a);
  return os.str();
}

}  // namespace arisim
