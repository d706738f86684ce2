#include "arisim/disturbance/station_motion.hpp"

#include <algorithm>
#include <cmath>

namespace arisim {
namespace {
constexpr double kTwoPi = 6.283185307179586;

// The periodic solution times the envelope E, and its exact derivatives.
void add_sine(Kinematics3& k, const Vec3& axis, double amp, double omega, double phase, const Envelope& env,
              double t) {
  const double arg = omega * t + phase;
  const double a = amp * std::sin(arg), v = -amp / omega * std::cos(arg), x = -amp / (omega * omega) * std::sin(arg);
  if (env.always_on()) {
    k.a += axis * a;
    k.v += axis * v;
    k.x += axis * x;
    return;
  }
  const double e = env.value(t), e1 = env.rate(t), e2 = env.curvature(t);
  k.a += axis * (e2 * x + 2.0 * e1 * v + e * a);
  k.v += axis * (e1 * x + e * v);
  k.x += axis * (e * x);
}
}  // namespace

StationMotion::StationMotion(const StationMotionSpec& spec) {
  for (const auto& s : spec.sines)
    sines_.push_back({s.kind == MotionKind::Rotation, s.axis.normalized(), s.amplitude, kTwoPi * s.frequency, s.phase,
                      Envelope{s.start, s.ramp}});
  for (const auto& r : spec.random) records_.push_back({r.kind == MotionKind::Rotation, r.axis.normalized(), PsdRecord(r)});
  if (spec.csv) add_csv(*spec.csv);
}

void StationMotion::add_csv(const CsvSeriesSpec& csv) {
  csv_t_ = csv.t;
  csv_a_ = csv.a;
  const size_t n = csv_t_.size();
  csv_v_.assign(n, Vec3::Zero());
  csv_x_.assign(n, Vec3::Zero());
  // At rest until the first sample; acceleration linear between samples.
  for (size_t k = 1; k < n; ++k) {
    const double h = csv_t_[k] - csv_t_[k - 1];
    const Vec3& a0 = csv_a_[k - 1];
    const Vec3& a1 = csv_a_[k];
    csv_v_[k] = csv_v_[k - 1] + h * 0.5 * (a0 + a1);
    csv_x_[k] = csv_x_[k - 1] + h * csv_v_[k - 1] + h * h * (a0 / 3.0 + a1 / 6.0);
  }
}

// The cell i with t_i <= t < t_{i+1} (t inside the record): integrators ask
// for nearby times, so the search walks from the last cell and falls back to
// bisection on a jump.
size_t StationMotion::csv_cell(double t) const {
  size_t i = csv_last_;
  for (int walk = 0; walk < 4; ++walk) {
    if (csv_t_[i] <= t && t < csv_t_[i + 1]) return csv_last_ = i;
    if (t < csv_t_[i]) {
      if (i == 0) break;
      --i;
    } else {
      if (i + 2 >= csv_t_.size()) break;
      ++i;
    }
  }
  i = static_cast<size_t>(std::upper_bound(csv_t_.begin(), csv_t_.end(), t) - csv_t_.begin()) - 1;
  return csv_last_ = i;
}

Kinematics3 StationMotion::csv_at(double t) const {
  Kinematics3 k;
  if (csv_t_.empty() || t <= csv_t_.front()) return k;
  const size_t n = csv_t_.size();
  if (t >= csv_t_.back()) {
    const double dt = t - csv_t_.back();
    k.a = csv_a_[n - 1];
    k.v = csv_v_[n - 1] + dt * k.a;
    k.x = csv_x_[n - 1] + dt * csv_v_[n - 1] + 0.5 * dt * dt * k.a;
    return k;
  }
  const size_t i = csv_cell(t);
  const double h = csv_t_[i + 1] - csv_t_[i], s = t - csv_t_[i];
  const Vec3& a0 = csv_a_[i];
  const Vec3 j = (csv_a_[i + 1] - a0) / h;
  k.a = a0 + s * j;
  k.v = csv_v_[i] + s * a0 + 0.5 * s * s * j;
  k.x = csv_x_[i] + s * csv_v_[i] + 0.5 * s * s * a0 + s * s * s * j / 6.0;
  return k;
}

void StationMotion::evaluate(double t) const {
  if (cached_ && t == cached_t_) return;
  Kinematics3 x = csv_at(t), r;
  for (const auto& s : sines_) add_sine(s.rotation ? r : x, s.axis, s.amplitude, s.omega, s.phase, s.envelope, t);
  for (const auto& p : records_) {
    const ScalarKinematics k = p.record.at(t);
    Kinematics3& to = p.rotation ? r : x;
    to.x += p.axis * k.x;
    to.v += p.axis * k.v;
    to.a += p.axis * k.a;
  }
  cached_translation_ = x;
  cached_rotation_ = r;
  cached_t_ = t;
  cached_ = true;
}

Kinematics3 StationMotion::translation(double t) const {
  evaluate(t);
  return cached_translation_;
}

Kinematics3 StationMotion::rotation(double t) const {
  evaluate(t);
  return cached_rotation_;
}

}  // namespace arisim
