#include "arisim/model/aris_force.hpp"

#include <cmath>
#include <complex>

#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"
#include "arisim/model/convert.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/orbit/terms.hpp"

namespace arisim {

ArisSetup build_aris_setup(const Scenario& sc) {
  if (!sc.aris) throw InputError(sc.source_file, 0, "aris", "no aris section");
  const ArisSpec& a = *sc.aris;
  const RackSpec* rack = nullptr;
  for (const auto& r : sc.racks)
    if (r.name == a.rack) rack = &r;
  if (!rack) throw InputError(sc.source_file, 0, "aris.rack", "no rack named '" + a.rack + "'");
  ArisSetup out;
  aris::ArisGeometrySpec gs = aris::thesis_geometry_spec();
  for (int k : a.failed_actuators) gs.failed[k - 1] = true;
  try {
    out.geometry = aris::build_geometry(gs);
  } catch (const InputError& e) {
    throw InputError(sc.source_file, 0, "aris.failed_actuators", e.what());
  }
  out.M = rigid_body_mass_matrix(rack->mass, rack->inertia);
  for (const auto& u : sc.umbilicals)
    if (u.rack == a.rack) out.K_umb += transfer_to_origin(u.stiffness, u.point);
  out.K = out.K_umb + out.geometry.K_act;
  aris::ArisControllerSpec cs;
  cs.loop_gain = a.loop_gain;
  cs.pk_omega = a.target_frequency;
  out.controller = aris::build_controller(out.geometry, cs, out.M, out.K);
  return out;
}

ArisForceImpl::ArisForceImpl(const OrbitalModel* model, int rack_body, SimTK::SubsystemIndex forces,
                             const SimTK::MobilizedBody& station, const SimTK::Transform& X_SF,
                             const SimTK::MobilizedBody& rack, ArisSetup setup)
    : model_(model), rack_body_(rack_body), sub_(forces), station_(station), rack_(rack), setup_(std::move(setup)) {
  reader_params_.name = "aris_pose";
  reader_params_.preload = PreloadMode::None;
  reader_ = std::make_unique<UmbilicalForceImpl>(station, X_SF, rack, SimTK::Transform(), &reader_params_);
  const aris::Lti& ss = setup_.controller.ss;
  Cu_ = ss.C.topRows(8);
  Duz_ = ss.D.block(0, 6, 8, 6);
  const double dua = ss.D.block(0, 0, 8, 6).cwiseAbs().maxCoeff();
  if (dua != 0.0)
    throw InputError(model->scenario().source_file, 0, "aris",
                     "the controller has a direct feedthrough from acceleration to force (" + std::to_string(dua) +
                         "): the force element needs a strictly proper acceleration path");
  const Scenario& sc = model->scenario();
  f_terms_ = specific_force_terms(sc);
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
  for (int i = 0; i < num_states(); ++i) z[z0_ + i] = xc[i];
}

Vec6 ArisForceImpl::relative_pose(const SimTK::State& s) const { return reader_->read(s).x; }

Eigen::Matrix<double, 8, 1> ArisForceImpl::actuator_forces(const SimTK::State& s) const {
  return Cu_ * states(s) + Duz_ * relative_pose(s);
}

void ArisForceImpl::calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bf,
                              SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const Eigen::Matrix<double, 8, 1> u = actuator_forces(s);
  const SimTK::Rotation& R_GR = rack_.getBodyRotation(s);
  const aris::ArisGeometry& g = setup_.geometry;
  for (int j = 0; j < aris::kActuators; ++j) {
    if (g.spec.failed[j] || u[j] == 0.0) continue;
    const SimTK::Vec3 F_G = R_GR * to_simtk(Vec3(u[j] * g.rdnorm[j]));
    const SimTK::Vec3 p_R = to_simtk(g.spec.ract[j]);
    rack_.applyForceToBodyPoint(s, p_R, F_G, bf);
    const SimTK::Vec3 p_G = rack_.findStationLocationInGround(s, p_R);
    station_.applyForceToBodyPoint(s, station_.findStationAtGroundPoint(s, p_G), -F_G, bf);
  }
}

Vec6 ArisForceImpl::raw_specific_force(const SimTK::State& s) const {
  const CmAcceleration acc =
      cm_acceleration(model_->bodies()[rack_body_].term, s, model_->orbit().at(s.getTime()), f_terms_);
  Vec6 out;
  out << acc.specific_force_B, acc.angular_acceleration_B;
  return out;
}

void ArisForceImpl::realizeAcceleration(const SimTK::State& s) const {
  const aris::Lti& ss = setup_.controller.ss;
  Eigen::Matrix<double, 12, 1> in;
  in << raw_specific_force(s) - bias_, relative_pose(s);
  const Eigen::VectorXd xd = ss.A * states(s) + ss.B * in;
  SimTK::Vector& zd = s.updZDot(sub_);
  for (int i = 0; i < num_states(); ++i) zd[z0_ + i] = xd[i];
}

std::vector<double> ArisForceImpl::state_atol(double accuracy) const {
  const aris::Lti& ss = setup_.controller.ss;
  const int n = num_states();
  Eigen::VectorXd gain = Eigen::VectorXd::Zero(n);
  for (double f : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    Eigen::MatrixXcd Mj = -ss.A.cast<std::complex<double>>();
    Mj.diagonal().array() += std::complex<double>(0.0, 6.283185307179586 * f);
    // row block Cu (jwI - A)^-1: solve (jwI - A)^T X = Cu^T
    const Eigen::MatrixXcd X = Mj.transpose().partialPivLu().solve(Cu_.transpose().cast<std::complex<double>>());
    for (int i = 0; i < n; ++i) gain[i] = std::max(gain[i], X.row(i).norm());
  }
  std::vector<double> atol(n);
  for (int i = 0; i < n; ++i) atol[i] = accuracy * 1.0 / std::max(gain[i], 1e-300);
  return atol;
}

}  // namespace arisim

namespace arisim {

void OrbitalModel::add_aris() {
  using namespace SimTK;
  const ArisSpec& a = *sc_.aris;
  const int ri = body_index(a.rack);
  if (ri < 0 || bodies_[ri].kind != "rack") throw InputError(sc_.source_file, 0, "aris.rack", "no rack named '" + a.rack + "'");
  const RackSpec& rs = sc_.racks[ri - 1];
  const Mat3 R_SR = to_eigen(rotation_123(rs.attitude).asMat33());
  const Transform X_SF(Rotation(to_simtk(R_SR)), to_simtk(rs.position));  // rack CM at equilibrium, rack axes
  auto* impl = new ArisForceImpl(this, ri, forces_->getMySubsystemIndex(), bodies_[0].term.mobod, X_SF,
                                 bodies_[ri].term.mobod, build_aris_setup(sc_));
  aris_ = impl;
  Force::Custom(*forces_, impl);
  if (a.passive_stiffness) {
    // the actuators' flex-joint stiffness K_act at the CM: a 6x6 element, no damping, no preload
    auto params = std::make_unique<UmbilicalParams>();
    params->name = "aris_passive";
    params->K = impl->setup().geometry.K_act;
    params->preload = PreloadMode::None;
    Force::Custom(*forces_, new UmbilicalForceImpl(bodies_[0].term.mobod, X_SF, bodies_[ri].term.mobod, Transform(),
                                                   params.get()));
    umbilical_params_.push_back(std::move(params));  // kept alive with the model (not an umbilicals() entry)
  }
}

void OrbitalModel::capture_aris_bias() {
  // the specific force at the equilibrium (the quasi-steady load the preload carries)
  SimTK::State s = state0_;
  s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  realize_acceleration(s);
  aris_->set_bias(aris_->raw_specific_force(s));
  const std::vector<double>& x0 = sc_.aris->initial_states;
  if (!x0.empty()) {
    if (static_cast<int>(x0.size()) != aris_->num_states())
      throw InputError(sc_.source_file, 0, "aris.initial_states",
                       "expected " + std::to_string(aris_->num_states()) + " values, got " + std::to_string(x0.size()));
    aris_->set_states(state0_, Eigen::Map<const Eigen::VectorXd>(x0.data(), static_cast<Eigen::Index>(x0.size())));
  }
}

}  // namespace arisim
