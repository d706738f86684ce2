#include "arisim/disturbance/station_motion.hpp"

#include <algorithm>
#include <cmath>

namespace arisim {
namespace {
constexpr double kTwoPi = 6.283185307179586;

constexpr double kUniformTolerance = 1e-6;  // of a step: the CSV grid counts as uniform
}  // namespace

StationMotion::StationMotion(const StationMotionSpec& spec) {
  // The groups in the order of their first sine, each group's lines in the sines' order.
  struct Group {
    bool rotation;
    int component;
    Envelope envelope;
    std::vector<SineSum::Line> lines;
  };
  std::vector<Group> groups;
  for (const auto& s : spec.sines) {
    const bool rotation = s.kind == MotionKind::Rotation;
    const Vec3 axis = s.axis.normalized();
    for (int j = 0; j < 3; ++j) {
      if (axis(j) == 0.0) continue;
      auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) {
        return x.rotation == rotation && x.component == j && x.envelope.start == s.start && x.envelope.ramp == s.ramp;
      });
      if (g == groups.end()) g = groups.insert(groups.end(), Group{rotation, j, Envelope{s.start, s.ramp}, {}});
      g->lines.push_back({axis(j), s.amplitude, kTwoPi * s.frequency, s.phase});
    }
  }
  for (auto& g : groups) sines_.push_back({g.rotation, g.component, g.envelope, SineSum(std::move(g.lines))});
  for (const auto& r : spec.random) records_.push_back({r.kind == MotionKind::Rotation, r.axis.normalized(), PsdRecord(r)});
  if (spec.csv) add_csv(*spec.csv);
  // the known inputs' blocks: a kind with a source (a CSV record translates)
  bool rotates = false, translates = !csv_t_.empty();
  for (const auto& g : sines_) (g.rotation ? rotates : translates) = true;
  for (const auto& r : records_) (r.rotation ? rotates : translates) = true;
  if (rotates) rotation_first_ = 0;
  if (translates) translation_first_ = rotates ? 9 : 0;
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
  if (n < 2) return;
  const double step = (csv_t_[n - 1] - csv_t_[0]) / static_cast<double>(n - 1);
  for (size_t k = 0; k < n; ++k)
    if (!(std::abs(csv_t_[k] - (csv_t_[0] + static_cast<double>(k) * step)) <= kUniformTolerance * step)) return;
  csv_step_ = step;
}

// The cell i with t_i <= t < t_{i+1} (t inside the record).  On a uniform grid
// it is floor((t - t_0) / step), give or take the rounding; otherwise
// integrators ask for nearby times, so the search walks from the last cell.
// A short walk confirms the guess; bisection after a jump.
size_t StationMotion::csv_cell(double t) const {
  size_t i = csv_last_;
  if (csv_step_ > 0.0)
    i = std::min(static_cast<size_t>(std::max(0.0, (t - csv_t_[0]) / csv_step_)), csv_t_.size() - 2);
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
  for (const auto& s : sines_) {
    const ScalarKinematics p = s.sum.at(t);  // the periodic sum; then its envelope
    Kinematics3& to = s.rotation ? r : x;
    const int j = s.component;
    if (s.envelope.always_on()) {
      to.a(j) += p.a;
      to.v(j) += p.v;
      to.x(j) += p.x;
      continue;
    }
    const double e = s.envelope.value(t), e1 = s.envelope.rate(t), e2 = s.envelope.curvature(t);
    to.a(j) += e2 * p.x + 2.0 * e1 * p.v + e * p.a;
    to.v(j) += e1 * p.x + e * p.v;
    to.x(j) += e * p.x;
  }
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

Kinematics3 StationMotion::probed(const Kinematics3& k, int first) const {
  if (!probe_ || first < 0) return k;
  Kinematics3 p = k;
  for (int j = 0; j < 3; ++j) {
    p.x(j) += probe_[first + j];
    p.v(j) += probe_[first + 3 + j];
    p.a(j) += probe_[first + 6 + j];
  }
  return p;
}

Kinematics3 StationMotion::translation(double t) const {
  evaluate(t);
  return probed(cached_translation_, translation_first_);
}

Kinematics3 StationMotion::rotation(double t) const {
  evaluate(t);
  return probed(cached_rotation_, rotation_first_);
}

void StationMotion::inputs(double t, double* w) const {
  evaluate(t);
  const Kinematics3* k[2] = {&cached_rotation_, &cached_translation_};
  const int first[2] = {rotation_first_, translation_first_};
  for (int g = 0; g < 2; ++g) {
    if (first[g] < 0) continue;
    for (int j = 0; j < 3; ++j) {
      w[first[g] + j] = k[g]->x(j);
      w[first[g] + 3 + j] = k[g]->v(j);
      w[first[g] + 6 + j] = k[g]->a(j);
    }
  }
}

}  // namespace arisim
