#include "arisim/model/orbital_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/elements/station_attitude_control.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/imbalance_force.hpp"
#include "arisim/model/point_load_force.hpp"
#include "arisim/model/rack_at_cm.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/model/station_motion_load.hpp"

namespace arisim {
namespace {
constexpr double kTwoPi = 6.283185307179586;

// The station's prescribed motion: Bushing q = [angles; translation] from the
// station interface motion (small angles: the angle rates are the angular velocity).
class StationMotionImpl : public SimTK::Motion::Custom::Implementation {
 public:
  StationMotionImpl(const StationMotion* m, const LoadClock* clock) : m_(m), clock_(clock) {}
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Position; }
  void calcPrescribedPosition(const SimTK::State& s, int nq, SimTK::Real* q) const override {
    if (clock_->quiet()) return fill(Vec3::Zero(), Vec3::Zero(), q);
    fill(m_->rotation(s.getTime()).x, m_->translation(s.getTime()).x, q);
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int nq, SimTK::Real* qd) const override {
    if (clock_->quiet()) return fill(Vec3::Zero(), Vec3::Zero(), qd);
    fill(m_->rotation(s.getTime()).v, m_->translation(s.getTime()).v, qd);
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int nq, SimTK::Real* qdd) const override {
    if (clock_->quiet()) return fill(Vec3::Zero(), Vec3::Zero(), qdd);
    fill(m_->rotation(s.getTime()).a, m_->translation(s.getTime()).a, qdd);
  }

 private:
  static void fill(const Vec3& r, const Vec3& x, SimTK::Real* q) {
    for (int i = 0; i < 3; ++i) {
      q[i] = r[i];
      q[3 + i] = x[i];
    }
  }
  const StationMotion* m_;
  const LoadClock* clock_;  // quiet while the equilibrium is solved: the station rests at its TEA
};

// A rotor's prescribed speed u = Omega(t) (disturbance/envelope.hpp): its angle
// is integrated, so that it starts from the phase the model sets.
class RotorSpinImpl : public SimTK::Motion::Custom::Implementation {
 public:
  explicit RotorSpinImpl(const DisturberSpec& d) : d_(d) {}
  SimTK::Motion::Level getLevel(const SimTK::State&) const override { return SimTK::Motion::Velocity; }
  void calcPrescribedVelocity(const SimTK::State& s, int, SimTK::Real* u) const override {
    u[0] = disturber_spin(d_, s.getTime()).rate;
  }
  void calcPrescribedVelocityDot(const SimTK::State& s, int, SimTK::Real* udot) const override {
    udot[0] = disturber_spin(d_, s.getTime()).acceleration;
  }

 private:
  DisturberSpec d_;
};

}  // namespace

OrbitalModel::OrbitalModel(const Scenario& sc, ModelStart start) : sc_(sc), start_(std::move(start)) {
  build();
  setup_closed_form_kinematics();
  solve_equilibrium();
  if (!aris_.empty()) capture_aris_bias();
  set_initial_offsets();
  if (!start_.y.empty()) {  // ModelStart::y: the whole state at t = 0
    SimTK::Vector& Y = state0_.updY();
    if (static_cast<int>(start_.y.size()) != Y.size())
      throw RunError("model start: expected " + std::to_string(Y.size()) + " state values, got " +
                     std::to_string(start_.y.size()));
    for (int i = 0; i < Y.size(); ++i) Y[i] = start_.y[i];
    realize_acceleration(state0_);
  }
  setup_input_channels();
}

OrbitalModel::~OrbitalModel() = default;

void OrbitalModel::setup_input_channels() {
  for (const auto& b : bodies_) {
    if (b.kind != "rotor") continue;
    if (inputs_.rotors < 0) inputs_.rotors = inputs_.count;
    const int q = b.term.mobod.getFirstQIndex(state0_);
    inputs_.rotor_q.push_back(q);
    rotor_spin_.emplace_back(b.disturber, state0_.getY()[q] - disturber_spin(sc_.disturbers[b.disturber], 0.0).angle);
    inputs_.count += 2;
  }
}

double OrbitalModel::known_input_max_frequency() const {
  double w = 0.0;
  for (const auto& d : sc_.disturbers) w = std::max(w, std::abs(d.speed));
  for (const auto& f : sc_.forces) {
    if (f.shape == ForceShape::Sine) w = std::max(w, kTwoPi * f.frequency);
    if (f.shape == ForceShape::Harmonics) w = std::max(w, kTwoPi * f.frequency * static_cast<double>(f.harmonics.size()));
  }
  const StationMotionSpec& st = sc_.station_motion;
  for (const auto& s : st.sines) w = std::max(w, kTwoPi * s.frequency);
  for (const auto& r : st.random) w = std::max(w, kTwoPi * r.f_max);
  if (st.csv && st.csv->t.size() >= 2) {
    double dt_min = INFINITY;
    for (size_t k = 1; k < st.csv->t.size(); ++k) dt_min = std::min(dt_min, st.csv->t[k] - st.csv->t[k - 1]);
    if (dt_min > 0.0) w = std::max(w, M_PI / dt_min);
  }
  return w;
}

void OrbitalModel::set_input_probe(const double* dw) const {
  station_motion_->set_probe(dw && inputs_.station >= 0 ? dw + inputs_.station : nullptr);
  clock_->set_probe(dw);
}

int OrbitalModel::body_index(const std::string& name) const {
  for (size_t i = 0; i < bodies_.size(); ++i)
    if (bodies_[i].name == name) return static_cast<int>(i);
  return -1;
}

void OrbitalModel::build() {
  using namespace SimTK;
  system_ = std::make_unique<MultibodySystem>();
  matter_ = std::make_unique<SimbodyMatterSubsystem>(*system_);
  forces_ = std::make_unique<GeneralForceSubsystem>(*system_);
  station_motion_ = std::make_unique<StationMotion>(sc_.station_motion);
  for (const auto& d : sc_.disturbers)
    if (d.model == DisturberModel::Body && !d.node.empty())
      throw InputError(sc_.source_file, 0, "disturbers.node",
                       "disturber '" + d.name + "': a rotor body (model: body) on a flexible station's node is not "
                       "modelled; use model: force there (the prescribed m e W^2 force moves with the node)");

  // --- geometry relative to the station CM (LVLH axes), then the composite CM
  const Mat3 R_LS = to_eigen(rotation_123(sc_.station.attitude).asMat33());
  struct Placed {
    Vec3 p_rel;  // CM from station CM, LVLH
    Mat3 R_LB;
  };
  std::vector<Placed> racks;
  for (const auto& r : sc_.racks)
    racks.push_back({R_LS * r.position, R_LS * to_eigen(rotation_123(r.attitude).asMat33())});
  double M = sc_.station.mass;
  Vec3 mp = Vec3::Zero();
  for (size_t i = 0; i < sc_.racks.size(); ++i) {
    M += sc_.racks[i].mass;
    mp += sc_.racks[i].mass * racks[i].p_rel;
  }
  auto host_pose = [&](const std::string& body, Vec3& p, Mat3& R) {
    if (body == "station") {
      p = Vec3::Zero();
      R = R_LS;
      return;
    }
    for (size_t i = 0; i < sc_.racks.size(); ++i)
      if (sc_.racks[i].name == body) {
        p = racks[i].p_rel;
        R = racks[i].R_LB;
        return;
      }
    throw InputError(sc_.source_file, 0, "disturbers.body", "no body named '" + body + "'");
  };
  for (const auto& d : sc_.disturbers) {
    if (d.model != DisturberModel::Body) continue;
    Vec3 p;
    Mat3 R;
    host_pose(d.body, p, R);
    const double m = d.rotor_mass + d.imbalance_mass;
    M += m;
    const Vec3 ax = d.axis.normalized();
    const Vec3 u1 = ax.unitOrthogonal(), u2 = ax.cross(u1);
    const Vec3 e_B = d.eccentricity * (std::cos(d.phase) * u1 + std::sin(d.phase) * u2);
    mp += d.rotor_mass * (p + R * d.position) + d.imbalance_mass * (p + R * (d.position + e_B));
  }
  total_mass_ = M;
  const Vec3 c = mp / M;  // composite CM from station CM

  // --- reference orbit with the composite's external acceleration
  Vec3 F_ext = sc_.station.external_force;
  for (const auto& r : sc_.racks) F_ext += r.external_force;
  orbit_ = std::make_unique<ReferenceOrbit>(sc_.orbit, sc_.terms.external_forces ? Vec3(F_ext / M) : Vec3::Zero(),
                                            sc_.duration + 1.0);

  // --- bodies
  std::vector<TermBody> term_bodies;
  {
    Body::Rigid body(MassProperties(sc_.station.mass, SimTK::Vec3(0), Inertia(to_simtk(sc_.station.inertia))));
    const Transform X_GF(Rotation(to_simtk(R_LS)), to_simtk(Vec3(-c)));
    BodyEntry e;
    e.name = "station";
    e.kind = "station";
    e.prescribed = sc_.station.mode == StationMode::Prescribed;
    if (e.prescribed) {
      MobilizedBody::Bushing mb(matter_->updGround(), X_GF, body, Transform());
      Motion::Custom(mb, new StationMotionImpl(station_motion_.get(), clock_.get()));
      e.term.mobod = mb;
    } else {
      MobilizedBody::Free mb(matter_->updGround(), X_GF, body, Transform());
      e.term.mobod = mb;
    }
    e.term.mass = sc_.station.mass;
    e.term.inertia_B = sc_.station.inertia;
    e.term.external_force_L = sc_.station.external_force;
    bodies_.push_back(e);
    if (!e.prescribed) term_bodies.push_back(e.term);
    if (sc_.station.mode == StationMode::Flexible) {  // the first force: it zeroes the modal forces' sum
      modes_ = new StationModesForce(sc_.station.flexible, e.term.mobod, forces_->getMySubsystemIndex());
      Force::Custom(*forces_, modes_);
    }
  }
  for (size_t i = 0; i < sc_.racks.size(); ++i) {
    const auto& r = sc_.racks[i];
    Body::Rigid body(MassProperties(r.mass, SimTK::Vec3(0), Inertia(to_simtk(r.inertia))));
    const Transform X_GF(Rotation(to_simtk(racks[i].R_LB)), to_simtk(Vec3(racks[i].p_rel - c)));
    MobilizedBody::Free mb(matter_->updGround(), X_GF, body, Transform());
    BodyEntry e;
    e.name = r.name;
    e.kind = "rack";
    e.term.mobod = mb;
    e.term.mass = r.mass;
    e.term.inertia_B = r.inertia;
    e.term.external_force_L = r.external_force;
    bodies_.push_back(e);
    term_bodies.push_back(e.term);
  }
  for (const auto& d : sc_.disturbers) {
    if (d.model != DisturberModel::Body) continue;
    const int hi = body_index(d.body);
    if (hi < 0) throw InputError(sc_.source_file, 0, "disturbers.body", "no body named '" + d.body + "'");
    const double m = d.rotor_mass + d.imbalance_mass;
    const double e = d.eccentricity;
    // rotor frame: z along the spin axis, imbalance mass on +x at angle 0
    const Mat3 I_origin = Vec3(d.transverse_inertia, d.transverse_inertia, d.axial_inertia).asDiagonal().toDenseMatrix() +
                          d.imbalance_mass * Vec3(0, e * e, e * e).asDiagonal().toDenseMatrix();
    const Vec3 com(m > 0 ? d.imbalance_mass * e / m : 0.0, 0, 0);
    Body::Rigid body(MassProperties(m, to_simtk(com), Inertia(to_simtk(I_origin))));
    const Vec3 ax = d.axis.normalized();
    Vec3 u1, u2;
    rotor_axes(ax, u1, u2);
    Mat3 R_HF;
    R_HF.col(0) = u1;
    R_HF.col(1) = u2;
    R_HF.col(2) = ax;
    MobilizedBody::Pin mb(bodies_[hi].term.mobod, Transform(Rotation(to_simtk(R_HF)), to_simtk(d.position)), body,
                          Transform());
    if (d.start > 0.0 || d.ramp > 0.0) Motion::Custom(mb, new RotorSpinImpl(d));
    else Motion::Steady(mb, d.speed);
    BodyEntry be;
    be.disturber = static_cast<int>(&d - sc_.disturbers.data());
    be.name = "rotor_" + d.name;
    be.kind = "rotor";
    be.term.mobod = mb;
    be.term.mass = m;
    be.term.com_B = com;
    // inertia about the CM (parallel axis)
    be.term.inertia_B = I_origin - m * (com.squaredNorm() * Mat3::Identity() - com * com.transpose());
    bodies_.push_back(be);
    term_bodies.push_back(be.term);
  }

  // --- umbilicals
  for (const auto& u : sc_.umbilicals) {
    const int ri = body_index(u.rack);
    if (ri < 0) throw InputError(sc_.source_file, 0, "umbilicals.rack", "no rack named '" + u.rack + "'");
    const auto& rs = sc_.racks[ri - 1];
    auto params = std::make_unique<UmbilicalParams>();
    params->name = u.name;
    params->K = u.stiffness;
    params->preload = u.preload;
    if (u.amplitude_dependence) params->amplitude = make_amplitude_law(u.stiffness, *u.amplitude_dependence);
    params->C = umbilical_damping_at_point(u, rack_mass_matrix(rs));  // the one rule (model/rack_at_cm.hpp)
    const Mat3 R_SR = to_eigen(rotation_123(rs.attitude).asMat33());
    const Transform X_SF(Rotation(to_simtk(R_SR)), to_simtk(Vec3(rs.position + R_SR * u.point)));
    const Transform X_RM(Rotation(), to_simtk(u.point));
    const std::string& node = sc_.station.flexible.interface == StationInterface::PerNode && !u.station_node.empty()
                                  ? u.station_node
                                  : rack_node(rs);
    auto* impl = new UmbilicalForceImpl(station_side(node, true), X_SF, bodies_[ri].term.mobod, X_RM, params.get());
    UmbilicalEntry ue;
    ue.name = u.name;
    ue.rack_body = ri;
    ue.params = params.get();
    ue.impl = impl;
    ue.point_R = u.point;
    ue.force = Force::Custom(*forces_, impl);
    umbilicals_.push_back(ue);
    umbilical_params_.push_back(std::move(params));
  }

  for (const ArisSpec* a : enabled_aris(sc_)) add_aris(*a);  // the ARIS controllers (model/aris_force.hpp)

  // --- orbital terms, loads and station control
  Force::Custom(*forces_, new OrbitalForceImpl(orbit_.get(), &sc_.terms, term_bodies));
  add_loads_and_station_control();

  system_->realizeTopology();
  state0_ = system_->getDefaultState();
  matter_->setUseEulerAngles(state0_, true);
  system_->realizeModel(state0_);
  for (const auto& d : sc_.disturbers) {
    if (d.model != DisturberModel::Body) continue;
    const int bi = body_index("rotor_" + d.name);
    bodies_[bi].term.mobod.setOneQ(state0_, 0, d.phase);
  }
  realize_acceleration(state0_);
}

std::vector<double> OrbitalModel::load_breakpoints(double t_end) const {
  std::vector<double> bp;
  for (const auto& f : sc_.forces) {
    if (f.shape == ForceShape::Impulse || f.ramp <= 0.0) bp.push_back(f.start);  // a jump (none at a smooth start)
    if (f.shape == ForceShape::Impulse) bp.push_back(f.start + f.duration);
  }
  for (const auto& d : sc_.disturbers)
    if (d.ramp <= 0.0) bp.push_back(d.start);  // an abrupt spin-up
  std::sort(bp.begin(), bp.end());
  bp.erase(std::unique(bp.begin(), bp.end()), bp.end());
  bp.erase(std::remove_if(bp.begin(), bp.end(), [&](double t) { return t <= 0.0 || t >= t_end; }), bp.end());
  return bp;
}

// One element per law, in the order their forces are summed (the point loads,
// the imbalance forces, a free station's interface motion, its attitude control).
void OrbitalModel::add_loads_and_station_control() {
  auto mobod_of = [&](const std::string& body, const std::string& key) -> const SimTK::MobilizedBody& {
    const int bi = body_index(body);
    if (bi < 0) throw InputError(sc_.source_file, 0, key, "no body named '" + body + "'");
    return bodies_[bi].term.mobod;
  };
  int next = station_motion_->input_count();  // the input channels (input_channels())
  inputs_.station = next > 0 ? 0 : -1;
  std::vector<PointLoad> loads;
  for (const auto& f : sc_.forces) {
    loads.push_back({f, mobod_of(f.body, "disturbances.forces.body")});
    if (!f.node.empty()) loads.back().side = station_side(f.node, false);
  }
  if (!loads.empty()) {
    inputs_.loads = next;
    next += 3 * static_cast<int>(loads.size());
    auto* e = new PointLoadForce(std::move(loads), clock_.get(), inputs_.loads);
    loads_force_ = e;
    SimTK::Force::Custom(*forces_, e);
  }
  std::vector<Imbalance> imbalances;
  for (const auto& d : sc_.disturbers)
    if (d.model == DisturberModel::Force) {
      imbalances.push_back({d, mobod_of(d.body, "disturbers.body")});
      if (!d.node.empty()) imbalances.back().side = station_side(d.node, false);
    }
  if (!imbalances.empty()) {
    inputs_.imbalances = next;
    next += 3 * static_cast<int>(imbalances.size());
    auto* e = new ImbalanceForce(std::move(imbalances), clock_.get(), inputs_.imbalances);
    imbalance_force_ = e;
    SimTK::Force::Custom(*forces_, e);
  }
  inputs_.count = next;  // the rotors' channels follow, once the state exists (setup_input_channels)
  const BodyEntry& st = bodies_[0];
  if (st.prescribed) return;
  if (!station_motion_->empty())
    SimTK::Force::Custom(*forces_, new StationMotionLoad(st.term.mobod, st.term.mass, st.term.inertia_B,
                                                         station_motion_.get(), clock_.get()));
  attitude_ = new StationAttitudeControl(st.term.mobod, sc_.station.attitude_kp, sc_.station.attitude_kd);
  SimTK::Force::Custom(*forces_, attitude_);
}

void OrbitalModel::realize_acceleration(SimTK::State& s) const {
  system_->prescribe(s);
  system_->realize(s, SimTK::Stage::Acceleration);
}

void OrbitalModel::realize_velocity(SimTK::State& s) const {
  system_->prescribe(s);
  system_->realize(s, SimTK::Stage::Velocity);
}

void OrbitalModel::setup_closed_form_kinematics() {
  kin_.clear();
  std::vector<KinBody> kin;
  const SimTK::State& s = state0_;
  for (const auto& b : bodies_) {
    const SimTK::MobilizedBody& mb = b.term.mobod;
    KinBody k;
    k.mobod = mb.getMobilizedBodyIndex();
    k.bushing = b.kind == "station" && b.prescribed;
    const bool free = SimTK::MobilizedBody::Free::isInstanceOf(mb) && matter_->getUseEulerAngles(s);
    const bool bushing = SimTK::MobilizedBody::Bushing::isInstanceOf(mb) && k.bushing;
    const bool on_ground = mb.getParentMobilizedBody().getMobilizedBodyIndex() == SimTK::GroundIndex;
    const SimTK::Transform& X_BM = mb.getDefaultOutboardFrame();
    const bool M_is_B = X_BM.p().norm() == 0.0 && (X_BM.R().asMat33() - SimTK::Mat33(1)).norm() == 0.0;
    if (!(free || bushing) || !on_ground || !M_is_B) return;  // e.g. a rotor (Pin on a rack): Simbody does it
    k.q0 = mb.getFirstQIndex(s);
    k.u0 = s.getNQ() + mb.getFirstUIndex(s);
    k.X_GF = mb.getDefaultInboardFrame();
    kin.push_back(k);
  }
  kin_ = std::move(kin);
}

// Free (Euler angles): q = [body-fixed 1-2-3 angles; p_FM], u = [w_FM; v_FM] in F.
// Bushing: the same q, u = q'; w_FM = N^-1(q) q'_angles (N of the 1-2-3
// sequence in the parent frame) and w_FM' = N^-1 q'' + (N^-1)' q'.
// F is fixed in Ground and M is B, so X_GB = X_GF X_FM and V, A are R_GF times
// the F-frame ones.
void OrbitalModel::body_motions(double t, const double* y, const double* ydot, std::vector<BodyMotion>& out) const {
  using SimTK::Vec3;
  out.resize(matter_->getNumBodies());
  out[0] = BodyMotion{};
  for (const KinBody& k : kin_) {
    Vec3 ang, pos, w, v, al, a;
    if (k.bushing) {
      Vec3 qd, qdd;
      if (clock_->quiet()) {
        ang = pos = qd = qdd = v = a = Vec3(0);
      } else {
        const Kinematics3 r = station_motion_->rotation(t), x = station_motion_->translation(t);
        ang = to_simtk(r.x), qd = to_simtk(r.v), qdd = to_simtk(r.a);
        pos = to_simtk(x.x), v = to_simtk(x.v), a = to_simtk(x.a);
      }
      const SimTK::Mat33 Ninv = SimTK::Rotation::calcNInvForBodyXYZInParentFrame(ang);
      const SimTK::Mat33 Ndot = SimTK::Rotation::calcNDotForBodyXYZInParentFrame(ang, qd);
      w = Ninv * qd;
      al = Ninv * qdd - Ninv * (Ndot * (Ninv * qd));
    } else {
      ang = Vec3(y[k.q0], y[k.q0 + 1], y[k.q0 + 2]);
      pos = Vec3(y[k.q0 + 3], y[k.q0 + 4], y[k.q0 + 5]);
      w = Vec3(y[k.u0], y[k.u0 + 1], y[k.u0 + 2]);
      v = Vec3(y[k.u0 + 3], y[k.u0 + 4], y[k.u0 + 5]);
      al = Vec3(ydot[k.u0], ydot[k.u0 + 1], ydot[k.u0 + 2]);
      a = Vec3(ydot[k.u0 + 3], ydot[k.u0 + 4], ydot[k.u0 + 5]);
    }
    const SimTK::Rotation R_FM(SimTK::BodyRotationSequence, ang[0], SimTK::XAxis, ang[1], SimTK::YAxis, ang[2],
                               SimTK::ZAxis);
    const SimTK::Rotation& R_GF = k.X_GF.R();
    BodyMotion& m = out[k.mobod];
    m.X_GB = k.X_GF * SimTK::Transform(R_FM, pos);
    m.V_GB = SimTK::SpatialVec(R_GF * w, R_GF * v);
    m.A_GB = SimTK::SpatialVec(R_GF * al, R_GF * a);
  }
}

void OrbitalModel::known_input_values(double t, double* w) const {
  const InputChannels& c = inputs_;
  if (clock_->quiet()) {
    std::fill(w, w + c.count, 0.0);
    return;
  }
  if (c.station >= 0) station_motion_->inputs(t, w + c.station);
  const double tl = clock_->load_time(t);  // as the loads read it
  if (loads_force_)
    for (size_t i = 0; i < loads_force_->loads().size(); ++i) {
      const Vec3 F = loads_force_->force_B(i, tl);
      for (int j = 0; j < 3; ++j) w[c.loads + 3 * i + j] = F[j];
    }
  if (imbalance_force_)
    for (size_t i = 0; i < imbalance_force_->imbalances().size(); ++i) {
      const Vec3 F = imbalance_force_->force_B(i, tl);
      for (int j = 0; j < 3; ++j) w[c.imbalances + 3 * i + j] = F[j];
    }
  for (size_t k = 0; k < rotor_spin_.size(); ++k) {
    const double q = rotor_spin_[k].second + disturber_spin(sc_.disturbers[rotor_spin_[k].first], t).angle;
    w[c.rotors + 2 * k] = std::cos(q);
    w[c.rotors + 2 * k + 1] = std::sin(q);
  }
}

void OrbitalModel::set_prescribed_udot(const SimTK::State& s, SimTK::Vector& udot) const {
  for (const auto& b : bodies_) {
    const SimTK::MobilizedBody& mb = b.term.mobod;
    const int u0 = mb.getFirstUIndex(s);
    if (b.kind == "rotor") {  // the prescribed spin: Omega E'(t) (zero at constant speed)
      udot[u0] = disturber_spin(sc_.disturbers[b.disturber], s.getTime()).acceleration;
    } else if (b.kind == "station" && b.prescribed) {  // Bushing (u = q'): q'' of StationMotionImpl
      const double t = s.getTime();
      const Vec3 ra = clock_->quiet() ? Vec3::Zero() : Vec3(station_motion_->rotation(t).a);
      const Vec3 xa = clock_->quiet() ? Vec3::Zero() : Vec3(station_motion_->translation(t).a);
      for (int j = 0; j < 3; ++j) {
        udot[u0 + j] = ra[j];
        udot[u0 + 3 + j] = xa[j];
      }
    }
  }
}

// Equilibrium (thesis Sec. 4.1): the racks at rest in LVLH at their nominal
// pose, the preloads chosen so that every free body's acceleration vanishes.
// The accelerations are affine in the unknowns (each rack's preload wrench, the
// free station's feed-forward torque), so the solve is linear: one evaluation
// at zero and one per unknown.  Rotating imbalances give a force of zero mean:
// the accelerations are averaged over 8 rotor phases.
int OrbitalModel::equilibrium_phases() const {
  for (const auto& d : sc_.disturbers)
    if (d.model == DisturberModel::Body) return 8;
  return 1;
}

SimTK::State OrbitalModel::equilibrium_state(int phase) const {
  SimTK::State s = state0_;
  s.setTime(0.0);
  s.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);  // the preloads may have changed under the cache
  const int phases = equilibrium_phases();
  for (const auto& d : sc_.disturbers) {
    if (d.model != DisturberModel::Body) continue;
    bodies_[body_index("rotor_" + d.name)].term.mobod.setOneQ(s, 0, d.phase + kTwoPi * phase / phases);
  }
  return s;
}

void OrbitalModel::solve_equilibrium() {
  const bool free_station = !bodies_[0].prescribed;
  std::vector<int> unknown_owner;  // per unknown: umbilical index, or -1 for station torque
  std::vector<int> unknown_comp;
  for (size_t k = 0; k < umbilicals_.size(); ++k) {
    if (umbilicals_[k].params->preload == PreloadMode::None) continue;
    for (int j = 0; j < 6; ++j) {
      unknown_owner.push_back(static_cast<int>(k));
      unknown_comp.push_back(j);
    }
  }
  if (free_station)
    for (int j = 0; j < 3; ++j) {
      unknown_owner.push_back(-1);
      unknown_comp.push_back(j);
    }
  // a flexible station: its static deflection under the quasi-steady loads
  // (unknowns eta, equations eta'' = 0)
  const int nm = modes_ ? modes_->modes() : 0;
  for (int k = 0; k < nm; ++k) {
    unknown_owner.push_back(-2);
    unknown_comp.push_back(k);
  }
  const int n = static_cast<int>(unknown_owner.size());
  if (n == 0) return;
  // the equilibrium is that of the quasi-steady loads alone: station at rest at
  // its TEA, no point forces, no prescribed imbalance forces
  const LoadClock::QuietScope quiet(*clock_);

  // equations: u-dots of the racks (6 each) and the station's rotation (3)
  std::vector<std::pair<int, int>> eqs;  // (body, u index)
  for (size_t b = 0; b < bodies_.size(); ++b)
    if (bodies_[b].kind == "rack")
      for (int j = 0; j < 6; ++j) eqs.push_back({static_cast<int>(b), j});
  if (free_station)
    for (int j = 0; j < 3; ++j) eqs.push_back({0, j});
  for (int k = 0; k < nm; ++k) eqs.push_back({-1, k});  // eta''_k
  const int m = static_cast<int>(eqs.size());

  auto set_unknowns = [&](const Eigen::VectorXd& x) {
    for (auto& u : umbilicals_) {
      u.params->w0.setZero();
      u.params->x0.setZero();
    }
    Vec3 ff = Vec3::Zero();
    Eigen::VectorXd eta = Eigen::VectorXd::Zero(nm);
    for (int i = 0; i < n; ++i) {
      if (unknown_owner[i] == -2) {  // scaled by 1/w^2: a unit moves eta'' by about 1, as a unit preload moves udot
        const double w = modes_->angular_frequency()[unknown_comp[i]];
        eta[unknown_comp[i]] = x[i] / (w * w);
      }
      else if (unknown_owner[i] < 0) ff[unknown_comp[i]] = x[i];
      else umbilicals_[unknown_owner[i]].params->w0[unknown_comp[i]] = x[i];
    }
    if (attitude_) attitude_->set_feed_forward(ff);
    if (modes_) modes_->set_eta(state0_, eta);
  };
  auto residual = [&](const Eigen::VectorXd& x) {
    set_unknowns(x);
    Eigen::VectorXd r = Eigen::VectorXd::Zero(m);
    const int phases = equilibrium_phases();
    for (int ph = 0; ph < phases; ++ph) {
      SimTK::State s = equilibrium_state(ph);
      realize_acceleration(s);
      for (int i = 0; i < m; ++i)
        r[i] += eqs[i].first < 0 ? s.getYDot()[modes_->y_start(s) + nm + eqs[i].second]
                                 : bodies_[eqs[i].first].term.mobod.getOneUDot(s, SimTK::MobilizerUIndex(eqs[i].second));
    }
    return Eigen::VectorXd(r / phases);
  };
  // Spring preloads act through the rest offset; solve with the wrench form
  // (identical at the equilibrium pose) and convert afterwards.
  std::vector<PreloadMode> modes;
  for (auto& u : umbilicals_) {
    modes.push_back(u.params->preload);
    if (u.params->preload == PreloadMode::Spring) u.params->preload = PreloadMode::Station;
  }
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd r0 = residual(x0);
  Eigen::MatrixXd G(m, n);
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    e[i] = 1.0;
    G.col(i) = residual(e) - r0;
  }
  // several umbilicals on one rack share its load: minimum-norm solution
  const Eigen::VectorXd x = G.completeOrthogonalDecomposition().solve(-r0);
  set_unknowns(x);
  const Eigen::VectorXd r1 = residual(x);
  eq_.residual = r1.cwiseAbs().maxCoeff();
  for (size_t k = 0; k < umbilicals_.size(); ++k) {
    auto& p = *umbilicals_[k].params;
    p.preload = modes[k];
    if (p.preload == PreloadMode::Spring) {
      // at the equilibrium pose the spring pushes with -K (0 - x0) = K x0: that must be w0
      Eigen::CompleteOrthogonalDecomposition<Mat6> cod(p.K);
      p.x0 = cod.solve(p.w0);
      const double miss = (p.K * p.x0 - p.w0).norm();
      if (miss > 1e-9 * (1.0 + p.w0.norm()))
        throw InputError(sc_.source_file, 0, "umbilicals[" + std::to_string(k) + "].preload",
                         "stiffness is singular in the direction of the required preload; use preload: station");
    }
    eq_.preload.push_back(p.w0);
  }
  if (attitude_) eq_.station_torque = attitude_->feed_forward();
}

void OrbitalModel::set_initial_offsets() {
  for (size_t i = 0; i < sc_.racks.size(); ++i) {
    const auto& r = sc_.racks[i];
    const auto& mb = bodies_[i + 1].term.mobod;
    // Free mobilizer with Euler angles: q = [1-2-3 angles; p_FM], u = [w_FM; v_FM] in F (= rack equilibrium axes)
    const SimTK::Rotation R(SimTK::Real(r.initial_rotation.norm()),
                            SimTK::UnitVec3(to_simtk(r.initial_rotation.norm() > 0 ? Vec3(r.initial_rotation.normalized())
                                                                                     : Vec3::UnitX())));
    SimTK::Vec3 ang = R.convertRotationToBodyFixedXYZ();
    for (int j = 0; j < 3; ++j) mb.setOneQ(state0_, j, ang[j]);
    for (int j = 0; j < 3; ++j) mb.setOneQ(state0_, 3 + j, r.initial_offset[j]);
    for (int j = 0; j < 3; ++j) mb.setOneU(state0_, j, r.initial_angular_velocity[j]);
    for (int j = 0; j < 3; ++j) mb.setOneU(state0_, 3 + j, r.initial_velocity[j]);
  }
  realize_acceleration(state0_);
}

// --- a flexible station's nodes (model/station_modes.hpp)
StationSide OrbitalModel::station_side(const std::string& node, bool rack_connection) const {
  const SimTK::MobilizedBody& st = bodies_[0].term.mobod;
  if (!modes_) return StationSide(st);
  const int i = node.empty() ? 0 : modes_->node_index(node);
  if (i < 0) throw InputError(sc_.source_file, 0, "station.nodes", "no station node named '" + node + "'");
  // one_way: the racks' connections move with the modes but do not drive them
  const bool drives = !(rack_connection && sc_.station.flexible.coupling == StationCoupling::OneWay);
  return modes_->side(i, drives);
}

std::string OrbitalModel::rack_node(const RackSpec& r) const {
  if (!r.station_node.empty() || !modes_) return r.station_node;
  return modes_->nodes().front().name;
}

// --- the ARIS elements: each is handed what it reads (model/aris_force.hpp)
const ArisForceImpl* OrbitalModel::aris(const std::string& rack) const {
  for (const ArisForceImpl* a : aris_)
    if (a->rack() == rack) return a;
  return nullptr;
}

void OrbitalModel::add_aris(const ArisSpec& a) {
  using namespace SimTK;
  const int ri = body_index(a.rack);
  if (ri < 0 || bodies_[ri].kind != "rack") throw InputError(sc_.source_file, 0, "aris.rack", "no rack named '" + a.rack + "'");
  const RackSpec& rs = sc_.racks[ri - 1];
  const Mat3 R_SR = to_eigen(rotation_123(rs.attitude).asMat33());
  const Transform X_SF(Rotation(to_simtk(R_SR)), to_simtk(rs.position));  // rack CM at equilibrium, rack axes
  ArisPlacement at;
  at.station = bodies_[0].term.mobod;
  at.X_SF = X_SF;
  at.rack = bodies_[ri].term;
  at.rack_body = ri;
  at.orbit = orbit_.get();
  at.sensor_terms = specific_force_terms(sc_);
  at.source_file = sc_.source_file;
  const std::string& node = rack_node(rs);
  at.pose_side = station_side(node, true);
  for (int j = 0; j < 8; ++j) {
    const bool own = sc_.station.flexible.interface == StationInterface::PerNode && !a.actuator_nodes.empty();
    at.actuator_sides[j] = station_side(own ? a.actuator_nodes[j] : node, true);
  }
  auto* impl = new ArisForceImpl(a, std::move(at), forces_->getMySubsystemIndex(), build_aris_setup(sc_, a));
  aris_.push_back(impl);
  Force::Custom(*forces_, impl);
  if (a.passive_stiffness) {
    // the actuators' flex-joint stiffness K_act at the CM: a 6x6 element, no damping, no preload
    auto params = std::make_unique<UmbilicalParams>();
    params->name = "aris_passive";
    params->K = impl->setup().geometry.K_act;
    params->preload = PreloadMode::None;
    Force::Custom(*forces_, new UmbilicalForceImpl(station_side(node, true), X_SF, bodies_[ri].term.mobod, Transform(),
                                                   params.get()));
    umbilical_params_.push_back(std::move(params));  // kept alive with the model (not an umbilicals() entry)
  }
}

void OrbitalModel::capture_aris_bias() {
  // The readings at the equilibrium of the quasi-steady loads alone (the load
  // the preload carries), as solve_equilibrium sees it: the station at rest at
  // its TEA, no time-dependent loads, rotating imbalances averaged over 8
  // phases.  Not the readings at t = 0: a disturbance's instantaneous value
  // there (a fan's m e W^2 at its start phase, the station sine's damping
  // force) would become a constant offset the controller acts on forever.
  // Every controller's at once, from the same states.
  if (aris_.empty()) return;
  std::vector<Vec8> sum(aris_.size(), Vec8::Zero());
  const int phases = equilibrium_phases();
  {
    const LoadClock::QuietScope quiet(*clock_);
    for (int ph = 0; ph < phases; ++ph) {
      SimTK::State s = equilibrium_state(ph);
      realize_acceleration(s);
      for (size_t k = 0; k < aris_.size(); ++k) sum[k] += aris_[k]->axis_readings(s);
    }
  }
  for (size_t k = 0; k < aris_.size(); ++k) {
    ArisForceImpl& a = *aris_[k];
    a.set_bias(sum[k] / phases);
    const auto it = start_.aris_states.find(a.rack());  // ModelStart::aris_states
    if (it == start_.aris_states.end() || it->second.empty()) continue;
    const std::vector<double>& x0 = it->second;
    if (static_cast<int>(x0.size()) != a.controller_states())
      throw InputError(sc_.source_file, 0, "aris",
                       "rack '" + a.rack() + "': initial controller states: expected " +
                           std::to_string(a.controller_states()) + " values, got " + std::to_string(x0.size()));
    a.set_states(state0_, Eigen::Map<const Eigen::VectorXd>(x0.data(), static_cast<Eigen::Index>(x0.size())));
  }
}

}  // namespace arisim
