#include "arisim/disturbance/envelope.hpp"

#include <cmath>

namespace arisim {
namespace {
constexpr double kTwoPi = 6.283185307179586;
}  // namespace

double Envelope::value(double t) const {
  if (t < start) return 0.0;
  if (ramp <= 0.0 || t >= start + ramp) return 1.0;
  const double s = (t - start) / ramp;
  return s * s * s * (10.0 + s * (-15.0 + 6.0 * s));
}

double Envelope::rate(double t) const {
  if (ramp <= 0.0 || t <= start || t >= start + ramp) return 0.0;
  const double s = (t - start) / ramp;
  return 30.0 * s * s * (1.0 - s) * (1.0 - s) / ramp;
}

double Envelope::curvature(double t) const {
  if (ramp <= 0.0 || t <= start || t >= start + ramp) return 0.0;
  const double s = (t - start) / ramp;
  return 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (ramp * ramp);
}

double Envelope::integral(double t) const {
  if (t <= start) return 0.0;
  if (ramp <= 0.0) return t - start;
  if (t >= start + ramp) return t - start - 0.5 * ramp;
  const double s = (t - start) / ramp;
  return ramp * s * s * s * s * (2.5 + s * (-3.0 + s));
}

void rotor_axes(const Vec3& axis, Vec3& u1, Vec3& u2) {
  const Vec3 ax = axis.normalized();
  u1 = ax.unitOrthogonal();
  u2 = ax.cross(u1);
}

Spin disturber_spin(const DisturberSpec& d, double t) {
  const Envelope e{d.start, d.ramp};
  Spin s;
  if (e.always_on()) {
    s.angle = d.phase + d.speed * t;
    s.rate = d.speed;
    return s;
  }
  s.angle = d.phase + d.speed * e.integral(t);
  s.rate = d.speed * e.value(t);
  s.acceleration = d.speed * e.rate(t);
  return s;
}

Vec3 imbalance_force(const DisturberSpec& d, double t) {
  Vec3 u1, u2;
  rotor_axes(d.axis, u1, u2);
  const Spin s = disturber_spin(d, t);
  const double c = std::cos(s.angle), sn = std::sin(s.angle);
  const Vec3 radial = c * u1 + sn * u2, tangential = -sn * u1 + c * u2;
  return d.imbalance_mass * d.eccentricity * (s.rate * s.rate * radial - s.acceleration * tangential);
}

double point_force_magnitude(const PointForceSpec& f, double t) {
  if (f.shape == ForceShape::Impulse) return (t >= f.start && t < f.start + f.duration) ? f.amplitude / f.duration : 0.0;
  const double e = Envelope{f.start, f.ramp}.value(t);
  if (e == 0.0) return 0.0;  // not started: exactly zero (and a bad amplitude stays out of the dynamics until then)
  if (f.shape == ForceShape::Step) return f.amplitude * e;
  if (f.shape == ForceShape::Harmonics) {
    double sum = 0.0;
    for (size_t k = 0; k < f.harmonics.size(); ++k)
      sum += f.harmonics[k].amplitude * std::sin(kTwoPi * static_cast<double>(k + 1) * f.frequency * t + f.harmonics[k].phase);
    return e * sum;
  }
  return e * f.amplitude * std::sin(kTwoPi * f.frequency * t + f.phase);  // sine
}

namespace {
std::vector<SineSum::Line> harmonic_lines(const PointForceSpec& f) {
  std::vector<SineSum::Line> lines;
  if (f.shape != ForceShape::Harmonics) return lines;
  for (size_t k = 0; k < f.harmonics.size(); ++k)  // omega as point_force_magnitude's product, bit for bit
    lines.push_back({1.0, f.harmonics[k].amplitude, kTwoPi * static_cast<double>(k + 1) * f.frequency,
                     f.harmonics[k].phase});
  return lines;
}
}  // namespace

PointForceMagnitude::PointForceMagnitude(const PointForceSpec& f) : spec_(f), harmonics_(harmonic_lines(f)) {}

double PointForceMagnitude::at(double t) const {
  if (spec_.shape != ForceShape::Harmonics) return point_force_magnitude(spec_, t);
  const double e = Envelope{spec_.start, spec_.ramp}.value(t);
  if (e == 0.0) return 0.0;  // as point_force_magnitude
  return e * harmonics_.at(t).a;
}

}  // namespace arisim
