#include "arisim/model/aris_force.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <cstdint>

#include "arisim/aris/discretize.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/model/rack_at_cm.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/orbit/terms.hpp"

namespace arisim {

ArisSetup build_aris_setup(const Scenario& sc, const ArisSpec& a) {
  bool known = false;
  for (const auto& r : sc.racks) known = known || r.name == a.rack;
  if (!known) throw InputError(sc.source_file, 0, "aris.rack", "no rack named '" + a.rack + "'");
  ArisSetup out;
  aris::ArisGeometrySpec gs = aris::thesis_geometry_spec();
  for (int k : a.failed_actuators) gs.failed[k - 1] = true;
  try {
    out.geometry = aris::build_geometry(gs);
  } catch (const InputError& e) {
    throw InputError(sc.source_file, 0, "aris.failed_actuators", std::string("singular actuator geometry: ") + e.what());
  }
  const RackAtCm at_cm = rack_at_cm(sc, a.rack);  // the one M, K_umb, C_umb (model/rack_at_cm.hpp)
  out.M = at_cm.M;
  out.K_umb = at_cm.K_umb;
  out.C_umb = at_cm.C_umb;
  out.K = out.K_umb;
  if (a.passive_stiffness) out.K += out.geometry.K_act;
  try {
    out.controller = aris::build_controller(out.geometry, a.controller, out.M, out.K);
  } catch (const std::invalid_argument& e) {
    throw InputError(sc.source_file, 0, "aris.controller", e.what());
  }
  out.force_limit = a.force_limit;
  return out;
}

double aris_gaussian(unsigned long seed, long k, int channel) {
  auto mix = [](std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
  };
  const std::uint64_t h = mix(mix(mix(static_cast<std::uint64_t>(seed)) ^ static_cast<std::uint64_t>(k)) ^
                              static_cast<std::uint64_t>(channel + 1) * 0x632BE59BD9B4E019ull);
  const std::uint64_t h2 = mix(h);
  const double u1 = (static_cast<double>(h >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  const double u2 = (static_cast<double>(h2 >> 11) + 0.5) * (1.0 / 9007199254740992.0);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

ArisForceImpl::ArisForceImpl(const ArisSpec& spec, ArisPlacement placement, SimTK::SubsystemIndex forces,
                             ArisSetup setup)
    : at_(std::move(placement)),
      rack_name_(spec.rack),
      record_states_(spec.record_states),
      sub_(forces), station_(at_.station), rack_(at_.rack.mobod), setup_(std::move(setup)) {
  reader_params_.name = "aris_pose";
  reader_params_.preload = PreloadMode::None;
  reader_ = std::make_unique<UmbilicalForceImpl>(at_.pose_side, at_.X_SF, rack_, SimTK::Transform(), &reader_params_);
  const std::string& source_file = at_.source_file;
  const aris::Lti& ss = setup_.controller.ss_axes;
  n_ = ss.states();
  A_ = ss.A;
  B_ = ss.B;
  Cu_ = ss.C.topRows(8);
  Du_ = ss.D.topRows(8);
  const double duw = Du_.leftCols(8).cwiseAbs().maxCoeff();
  if (duw != 0.0 && !(setup_.controller.spec.sample_rate > 0.0))
    throw InputError(source_file, 0, "aris.controller",
                     "the controller has a direct feedthrough from acceleration to force (" + std::to_string(duw) +
                         "): the continuous force element needs a strictly proper acceleration path "
                         "(or give aris.controller.sample_rate)");
  Twtom_ = setup_.geometry.Twtom;
  Txtow_ = setup_.geometry.Txtow;
  acc_ = spec.accelerometers;
  heads_ = acc_.location == AccelerometerLocation::Heads;
  if (setup_.controller.spec.sample_rate > 0.0) {
    sample_period_ = 1.0 / setup_.controller.spec.sample_rate;
    const aris::Lti d = aris::zoh(ss, sample_period_);
    Ad_ = d.A;
    Bd_ = d.B;
  }
  if (acc_.noise_density > 0.0) {
    const double rate = acc_.noise_rate > 0.0 ? acc_.noise_rate : discrete() ? 1.0 / sample_period_ : 1000.0;
    if (discrete() && acc_.noise_rate > 0.0 && std::abs(acc_.noise_rate * sample_period_ - 1.0) > 1e-12)
      throw InputError(source_file, 0, "aris.sensors.accelerometers.noise_rate",
                       "with a discrete controller the noise is sampled at its sample_rate; leave noise_rate out");
    noise_period_ = 1.0 / rate;
    // white noise of one-sided density nd held over 1/rate: variance nd^2 rate / 2
    noise_sigma_ = acc_.noise_density * std::sqrt(rate / 2.0);
  }
}

void ArisForceImpl::realizeTopology(SimTK::State& s) const {
  z0_ = s.allocateZ(sub_, SimTK::Vector(num_states(), 0.0));
}

int ArisForceImpl::y_start(const SimTK::State& s) const {
  return s.getNQ() + s.getNU() + static_cast<int>(s.getZStart(sub_)) + static_cast<int>(z0_);
}

Eigen::VectorXd ArisForceImpl::states(const SimTK::State& s) const {
  const SimTK::Vector& z = s.getZ(sub_);
  Eigen::VectorXd x(num_states());
  for (int i = 0; i < num_states(); ++i) x[i] = z[z0_ + i];
  return x;
}

void ArisForceImpl::set_states(SimTK::State& s, const Eigen::VectorXd& xc) const {
  SimTK::Vector& z = s.updZ(sub_);
  const int n = static_cast<int>(std::min<Eigen::Index>(xc.size(), num_states()));
  for (int i = 0; i < n; ++i) z[z0_ + i] = xc[i];
}

Vec6 ArisForceImpl::relative_pose(const SimTK::State& s) const { return reader_->read(s).x; }

Vec6 ArisForceImpl::relative_pose(const Sample& smp) const {
  return reader_->read(side_motion(at_.pose_side, smp), smp.motion(rack_)).x;
}

Vec8 ArisForceImpl::commands(const SimTK::State& s, const Vec6& zrel) const {
  const SimTK::Vector& z = s.getZ(sub_);
  Vec8 u;
  if (discrete()) {
    for (int j = 0; j < 8; ++j) u[j] = z[z0_ + n_ + j];
    return u;
  }
  Eigen::VectorXd xc(n_);
  for (int i = 0; i < n_; ++i) xc[i] = z[z0_ + i];
  return Cu_ * xc + Du_.rightCols(6) * zrel;
}

Vec8 ArisForceImpl::actuator_commands(const SimTK::State& s) const {
  return commands(s, discrete() ? Vec6::Zero().eval() : relative_pose(s));
}

Vec8 ArisForceImpl::actuator_commands(const Sample& smp) const {
  return commands(smp.raw_state(), discrete() ? Vec6::Zero().eval() : relative_pose(smp));
}

Vec8 ArisForceImpl::limit(const Vec8& u) const {
  Vec8 f = u;
  for (int j = 0; j < 8; ++j) {
    if (setup_.geometry.spec.failed[j]) f[j] = 0.0;  // a failed actuator pushes nothing
    else if (!setup_.force_limit.empty())
      f[j] = std::max(-setup_.force_limit[j], std::min(setup_.force_limit[j], u[j]));
  }
  return f;
}

int ArisForceImpl::count_saturated(const Vec8& u) const {
  if (setup_.force_limit.empty()) return 0;
  int n = 0;
  for (int j = 0; j < 8; ++j)
    if (!setup_.geometry.spec.failed[j] && std::abs(u[j]) > setup_.force_limit[j]) ++n;
  return n;
}

Vec8 ArisForceImpl::actuator_forces(const SimTK::State& s) const { return limit(actuator_commands(s)); }

int ArisForceImpl::saturated_actuators(const SimTK::State& s) const { return count_saturated(actuator_commands(s)); }

void ArisForceImpl::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bf,
                              SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const Vec8 u = actuator_forces(s);
  const SimTK::Rotation& R_GR = rack_.getBodyRotation(s);
  const aris::ArisGeometry& g = setup_.geometry;
  for (int j = 0; j < aris::kActuators; ++j) {
    if (g.spec.failed[j] || u[j] == 0.0) continue;
    const SimTK::Vec3 F_G = R_GR * to_simtk(Vec3(u[j] * g.rdnorm[j]));
    const SimTK::Vec3 p_R = to_simtk(g.spec.ract[j]);
    rack_.applyForceToBodyPoint(s, p_R, F_G, bf);
    const SimTK::Vec3 p_G = rack_.findStationLocationInGround(s, p_R);
    at_.actuator_sides[j].apply(s, p_G, -F_G, SimTK::Vec3(0), bf);  // the lower end: the same point
  }
}

Vec8 ArisForceImpl::axis_readings(const SimTK::State& s) const {
  const TermBody& b = at_.rack;
  const FrameState fs = at_.orbit->at(s.getTime());
  if (!heads_) {
    const CmAcceleration acc = cm_acceleration(b, motion_with_acceleration_of(b.mobod, s), fs, at_.sensor_terms);
    Vec6 a6;
    a6 << acc.specific_force_B, acc.angular_acceleration_B;
    return Twtom_ * (Txtow_ * a6);
  }
  const aris::ArisGeometrySpec& gs = setup_.geometry.spec;
  std::array<Vec3, aris::kHeads> f;
  const BodyMotion m = motion_with_acceleration_of(b.mobod, s);
  for (int h = 0; h < aris::kHeads; ++h) f[h] = point_specific_force(b, gs.head[h], m, fs, at_.sensor_terms);
  Vec8 w;
  for (int i = 0; i < aris::kAxes; ++i) w[i] = gs.axis[i].dot(f[gs.axis_head[i]]);
  return w;
}

Vec8 ArisForceImpl::sensed_axes(const SimTK::State& s, const Vec8& noise) const {
  Vec8 r = axis_readings(s);
  r.array() += acc_.bias;
  r += noise;
  if (acc_.quantization > 0.0)
    for (int i = 0; i < 8; ++i) r[i] = acc_.quantization * std::round(r[i] / acc_.quantization);
  return r - bias_;
}

Vec8 ArisForceImpl::noise(long k) const {
  Vec8 n = Vec8::Zero();
  if (noise_sigma_ > 0.0)
    for (int i = 0; i < 8; ++i) n[i] = noise_sigma_ * aris_gaussian(static_cast<unsigned long>(acc_.seed), k, i);
  return n;
}

void ArisForceImpl::realizeAcceleration(const SimTK::State& s) const {
  SimTK::Vector& zd = s.updZDot(sub_);
  if (discrete()) {
    for (int i = 0; i < num_states(); ++i) zd[z0_ + i] = 0.0;
    return;
  }
  const Eigen::VectorXd x = states(s);
  Eigen::Matrix<double, 14, 1> in;
  in << sensed_axes(s, sampled() ? Vec8(x.segment<8>(n_ + 8)) : Vec8::Zero()), relative_pose(s);
  const Eigen::VectorXd xd = A_ * x.head(n_) + B_ * in;
  for (int i = 0; i < n_; ++i) zd[z0_ + i] = xd[i];
  for (int i = n_; i < num_states(); ++i) zd[z0_ + i] = 0.0;
}

std::vector<double> ArisForceImpl::sample_times(double t_end) const {
  std::vector<double> t;
  if (!sampled()) return t;
  const double T = sample_period();
  for (long k = 0; k * T < t_end - 1e-9 * T; ++k) t.push_back(k * T);
  return t;
}

Eigen::VectorXd ArisForceImpl::sample_update(const SimTK::State& s) const {
  Eigen::VectorXd z = states(s);
  if (!sampled()) return z;
  const long k = std::lround(s.getTime() / sample_period());
  const Vec8 nk = noise(k);
  z.segment<8>(n_ + 8) = nk;
  if (discrete()) {
    Eigen::Matrix<double, 14, 1> e;
    e << sensed_axes(s, nk), relative_pose(s);
    const Eigen::VectorXd xc = z.head(n_);
    z.segment<8>(n_) = Cu_ * xc + Du_ * e;
    z.head(n_) = Ad_ * xc + Bd_ * e;
  }
  return z;
}

std::vector<double> ArisForceImpl::state_atol(double accuracy) const {
  const int n = n_;
  Eigen::VectorXd gain = Eigen::VectorXd::Zero(n);
  for (double f : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    Eigen::MatrixXcd Mj = -A_.cast<std::complex<double>>();
    Mj.diagonal().array() += std::complex<double>(0.0, 6.283185307179586 * f);
    // row block Cu (jwI - A)^-1: solve (jwI - A)^T X = Cu^T
    const Eigen::MatrixXcd X = Mj.transpose().partialPivLu().solve(Cu_.transpose().cast<std::complex<double>>());
    for (int i = 0; i < n; ++i) gain[i] = std::max(gain[i], X.row(i).norm());
  }
  std::vector<double> atol(num_states(), accuracy);
  for (int i = 0; i < n; ++i) atol[i] = accuracy * 1.0 / std::max(gain[i], 1e-300);
  return atol;
}

ArisSampleSchedule::ArisSampleSchedule(const std::vector<ArisForceImpl*>& elements, double t_end) {
  for (const ArisForceImpl* a : elements) {
    if (!a->sampled()) continue;
    entries_.push_back({a, a->sample_times(t_end)});
    times_.insert(times_.end(), entries_.back().t.begin(), entries_.back().t.end());
  }
  std::sort(times_.begin(), times_.end());
  times_.erase(std::unique(times_.begin(), times_.end(),
                           [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, a); }),
               times_.end());
}

void ArisSampleSchedule::skip_before(double t0) {
  for (Entry& e : entries_)
    while (e.next < e.t.size() && e.t[e.next] < t0 - 1e-9 * std::max(1.0, t0)) ++e.next;
}

bool ArisSampleSchedule::due(double t) const {
  for (const Entry& e : entries_)
    if (e.at(t)) return true;
  return false;
}

void ArisSampleSchedule::update(double t, const SimTK::State& s, double* y) {
  std::vector<std::pair<size_t, Eigen::VectorXd>> z;
  for (size_t k = 0; k < entries_.size(); ++k)  // every update from the state before the sample
    if (entries_[k].at(t)) z.emplace_back(k, entries_[k].element->sample_update(s));
  for (const auto& [k, v] : z) {
    const int z0 = entries_[k].element->y_start(s);
    for (Eigen::Index i = 0; i < v.size(); ++i) y[z0 + i] = v[i];
    ++entries_[k].next;
  }
}

}  // namespace arisim
