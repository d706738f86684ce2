#include "arisim/model/station_modes.hpp"

#include <cmath>

namespace arisim {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

StationModesForce::StationModesForce(const StationModalSpec& m, const SimTK::MobilizedBody& station,
                                     SimTK::SubsystemIndex forces)
    : station_(station), sub_(forces) {
  const int n = static_cast<int>(m.modes.size());
  w_.resize(n);
  zeta_.resize(n);
  for (int k = 0; k < n; ++k) {
    w_[k] = kTwoPi * m.modes[k].frequency;
    zeta_[k] = m.modes[k].damping_ratio;
  }
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    StationNodeShape s;
    s.name = m.nodes[i].name;
    s.r = m.nodes[i].position;
    s.phi.setZero(3, n);
    s.psi.setZero(3, n);
    for (int k = 0; k < n; ++k) {
      if (i >= m.modes[k].shape.size()) continue;  // a node a mode does not list: zero shape
      s.phi.col(k) = m.modes[k].shape[i].head<3>();
      s.psi.col(k) = m.modes[k].shape[i].tail<3>();
    }
    nodes_.push_back(std::move(s));
  }
}

int StationModesForce::node_index(const std::string& name) const {
  for (size_t i = 0; i < nodes_.size(); ++i)
    if (nodes_[i].name == name) return static_cast<int>(i);
  return -1;
}

void StationModesForce::realizeTopology(SimTK::State& s) const {
  z0_ = s.allocateZ(sub_, SimTK::Vector(2 * modes(), 0.0));
  q_cache_ = s.allocateCacheEntry(sub_, SimTK::Stage::Velocity, new SimTK::Value<SimTK::Vector>(SimTK::Vector(modes(), 0.0)));
}

int StationModesForce::y_start(const SimTK::State& s) const {
  return s.getNQ() + s.getNU() + static_cast<int>(s.getZStart(sub_)) + static_cast<int>(z0_);
}

void StationModesForce::add_generalized_force(const SimTK::State& s, const Eigen::VectorXd& Q) const {
  SimTK::Vector& q = SimTK::Value<SimTK::Vector>::updDowncast(s.updCacheEntry(sub_, q_cache_)).upd();
  for (int k = 0; k < modes(); ++k) q[k] += Q[k];
}

// The first force of the model: every attachment adds to Q after this.
void StationModesForce::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                                  SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  SimTK::Vector& q = SimTK::Value<SimTK::Vector>::updDowncast(s.updCacheEntry(sub_, q_cache_)).upd();
  q = 0.0;
}

void StationModesForce::realizeAcceleration(const SimTK::State& s) const {
  const SimTK::Vector& q = SimTK::Value<SimTK::Vector>::downcast(s.updCacheEntry(sub_, q_cache_)).get();
  const SimTK::Vector& z = s.getZ(sub_);
  SimTK::Vector& zd = s.updZDot(sub_);
  const int n = modes();
  for (int k = 0; k < n; ++k) {
    const double e = z[z0_ + k], ed = z[z0_ + n + k];
    zd[z0_ + k] = ed;
    zd[z0_ + n + k] = q[k] - 2.0 * zeta_[k] * w_[k] * ed - w_[k] * w_[k] * e;
  }
}

SimTK::Real StationModesForce::calcPotentialEnergy(const SimTK::State& s) const {
  const SimTK::Vector& z = s.getZ(sub_);
  double v = 0.0;
  for (int k = 0; k < modes(); ++k) v += 0.5 * w_[k] * w_[k] * z[z0_ + k] * z[z0_ + k];
  return v;
}

double StationModesForce::kinetic_energy(const SimTK::State& s) const {
  const SimTK::Vector& z = s.getZ(sub_);
  double t = 0.0;
  for (int k = 0; k < modes(); ++k) t += 0.5 * z[z0_ + modes() + k] * z[z0_ + modes() + k];
  return t;
}

Eigen::VectorXd StationModesForce::eta(const SimTK::State& s) const {
  const SimTK::Vector& z = s.getZ(sub_);
  Eigen::VectorXd e(modes());
  for (int k = 0; k < modes(); ++k) e[k] = z[z0_ + k];
  return e;
}

Eigen::VectorXd StationModesForce::eta_dot(const SimTK::State& s) const {
  const SimTK::Vector& z = s.getZ(sub_);
  Eigen::VectorXd e(modes());
  for (int k = 0; k < modes(); ++k) e[k] = z[z0_ + modes() + k];
  return e;
}

void StationModesForce::set_eta(SimTK::State& s, const Eigen::VectorXd& eta) const {
  SimTK::Vector& z = s.updZ(sub_);
  for (int k = 0; k < modes(); ++k) z[z0_ + k] = eta[k];
}

Eigen::VectorXd StationModesForce::shape_scale() const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(modes());
  for (const auto& n : nodes_)
    for (int k = 0; k < modes(); ++k) g[k] = std::max(g[k], n.phi.col(k).norm());
  return g;
}

BodyMotion side_motion(const StationSide& side, const Sample& smp) {
  return side.motion(smp.motion(side.station()), smp.raw_state(), smp.ydot());
}

}  // namespace arisim
