#include "arisim/sim/thesis_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <memory>

#include "arisim/aris/controller.hpp"
#include "arisim/aris/discretize.hpp"
#include "arisim/aris/lifted_hold.hpp"
#include "arisim/disturbance/envelope.hpp"
#include "arisim/disturbance/station_motion.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"
#include "arisim/integrate/dopri5.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/linear/thesis_loop.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/elements/convert.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/periodic_steady_state.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/version.hpp"

namespace arisim {
namespace {

// One onboard force on the rack: its point and its value in rack axes at t.
struct OnboardForce {
  Vec3 point;
  std::function<Vec3(double)> force;
};

// A point force's and a disturber's force at t in its body's (or node's) axes,
// the disturber as its imbalance force m e W^2, as the linear models take them.
std::function<Vec3(double)> force_of(const PointForceSpec& f) {
  return [m = PointForceMagnitude(f), dir = Vec3(f.direction.normalized())](double t) { return Vec3(m.at(t) * dir); };
}
std::function<Vec3(double)> force_of(const DisturberSpec& d) {
  return [d](double t) { return imbalance_force(d, t); };
}

std::vector<OnboardForce> rack_forces(const Scenario& sc) {
  std::vector<OnboardForce> out;
  const std::string& rack = sc.racks[0].name;
  for (const auto& f : sc.forces)
    if (f.body == rack) out.push_back({f.point, force_of(f)});
  for (const auto& d : sc.disturbers)
    if (d.body == rack) out.push_back({d.position, force_of(d)});
  return out;
}

// Forces and force-model disturbers on flexible-station nodes: their node and
// their value in the node's axes at t (the linearised model's
// station.node.NAME.force inputs).
struct NodeForce {
  std::string node;
  std::function<Vec3(double)> force;
};

std::vector<NodeForce> node_forces(const Scenario& sc) {
  std::vector<NodeForce> out;
  for (const auto& f : sc.forces)
    if (f.body == "station" && !f.node.empty()) out.push_back({f.node, force_of(f)});
  for (const auto& d : sc.disturbers)
    if (d.body == "station" && !d.node.empty()) out.push_back({d.node, force_of(d)});
  return out;
}

// What a linear run does not carry: forces and disturbers on other racks, on
// the station (off its nodes, or on nodes when the model has none), and the
// other racks' outputs; "" when it carries everything.
std::string not_carried(const Scenario& sc, const char* model, bool nodes) {
  const std::string& rack = sc.racks[0].name;
  std::vector<std::string> left;
  auto carried = [&](const std::string& body, const std::string& node) {
    return body == rack || (nodes && body == "station" && !node.empty());
  };
  for (const auto& f : sc.forces)
    if (!carried(f.body, f.node)) left.push_back("force '" + f.name + "' (on " + f.body + (f.node.empty() ? "" : " node " + f.node) + ")");
  for (const auto& d : sc.disturbers)
    if (!carried(d.body, d.node)) left.push_back("disturber '" + d.name + "' (on " + d.body + (d.node.empty() ? "" : " node " + d.node) + ")");
  if (left.empty() && sc.racks.size() == 1) return {};
  std::string msg = std::string("note: the ") + model + " model is driven by the station motion, the onboard forces of rack '" +
                    rack + "'" + (nodes ? " and the forces on station nodes" : "") + ", and records rack '" + rack + "' only";
  if (!left.empty()) {
    msg += "; not carried here: ";
    for (size_t i = 0; i < left.size(); ++i) msg += (i ? ", " : "") + left[i];
  }
  return msg + " (--model full carries them all)";
}

// One linear model run in the time domain, whatever its origin: the system
// x' = A x + B u(t), y = C x + D u(t), its input u(t) and start x0, and what
// the recorder needs to write the full model's datasets.  Outputs o_a.. index
// [accel(3), angaccel(3), relative position(3), relative rotation(3)] in y.
struct LinearRun {
  aris::Lti sys;  // inputs [station accel (3); station angaccel (3); each onboard force (3)]
  std::function<Eigen::VectorXd(double)> input;
  Eigen::VectorXd x0;
  int o_a = 0, o_w = 3, o_p = 6, o_r = 9;
  Vec3 f_dc = Vec3::Zero();       // quasi-steady CM specific force (rack axes)
  std::vector<Vec3> point_dc;     // per recorded point: its quasi-steady specific force minus f_dc
  std::vector<Vec3> point_pos;    // per recorded point: position from the CM (rack axes)
  std::vector<double> breakpoints;  // times where an input jumps (steps and impulses)
  std::string model;              // "thesis" | "linearized"
  std::string label;              // in the dataset descriptions
  std::vector<std::string> notes;  // told to the user (what the model does not carry)
};

// The input of the thesis and linearised models at t: [station acceleration (3);
// station angular acceleration (3); each onboard force (3)], their input order.
std::function<Eigen::VectorXd(double)> motion_and_force_input(std::shared_ptr<const StationMotion> motion,
                                                             std::vector<OnboardForce> forces,
                                                             std::vector<NodeForce> node = {}) {
  return [motion = std::move(motion), forces = std::move(forces), node = std::move(node)](double t) {
    const int nf = static_cast<int>(forces.size()), nn = static_cast<int>(node.size());
    Eigen::VectorXd u(6 + 3 * (nf + nn));
    u.segment<3>(0) = motion->translation(t).a;
    u.segment<3>(3) = motion->rotation(t).a;
    for (int k = 0; k < nf; ++k) u.segment<3>(6 + 3 * k) = forces[k].force(t);
    for (int k = 0; k < nn; ++k) u.segment<3>(6 + 3 * (nf + k)) = node[k].force(t);
    return u;
  };
}

// Where the rack's outputs sit in the linear models' output vector (their names).
void set_rack_outputs(LinearRun& ls) {
  ls.o_a = linear::parse_output_name("rack.accel.x"), ls.o_w = linear::parse_output_name("rack.angaccel.x");
  ls.o_p = linear::parse_output_name("rack.pos.x"), ls.o_r = linear::parse_output_name("rack.rot.x");
}

// The quasi-steady specific force of the equilibrium (the thesis's constants,
// Eqs. 74-80) at r_R from the rack CM (rack axes), from the full model's geometry.
struct QuasiSteady {
  Mat3 R_LR;
  Vec3 p_eq;
  FrameState fs0;
  TermSwitches on;
  Mat3 I_L;
  double mass;
  Vec3 at(const Vec3& r_R) const {
    Vec3 f = -orbital_acceleration(p_eq + R_LR * r_R, Vec3::Zero(), fs0, on);
    if (r_R.isZero() && on.gravity_gradient_force) f -= gravity_gradient_force(I_L, p_eq, fs0) / mass;
    return Vec3(R_LR.transpose() * f);
  }
};

QuasiSteady quasi_steady(const Scenario& sc, const OrbitalModel& full) {
  const int rb = full.body_index(sc.racks[0].name);
  const TermBody& tb = full.bodies()[rb].term;
  const SimTK::Transform X_GF = tb.mobod.getDefaultInboardFrame();
  QuasiSteady q;
  q.R_LR = to_eigen(X_GF.R().asMat33());
  q.p_eq = to_eigen(X_GF.p());
  q.fs0 = full.orbit().at(0.0);
  q.on = specific_force_terms(sc);
  q.I_L = q.R_LR * tb.inertia_B * q.R_LR.transpose();
  q.mass = tb.mass;
  return q;
}

void add_points(const Scenario& sc, const QuasiSteady& q, LinearRun& ls) {
  ls.f_dc = q.at(Vec3::Zero());
  for (const auto& p : sc.points) {
    if (p.body != sc.racks[0].name) continue;
    ls.point_pos.push_back(p.position);
    ls.point_dc.push_back(q.at(p.position) - ls.f_dc);
  }
}

}  // namespace

namespace {

// The thesis model (Eq. 73), closed by the rack's ARIS when it has an enabled
// one (linear::thesis_system); the controller's states start at zero.
LinearRun thesis_system(const Scenario& sc, const OrbitalModel& full) {
  LinearRun ls;
  ls.model = "thesis";
  ls.label = "thesis model (Eq. 73)";
  add_points(sc, quasi_steady(sc, full), ls);
  ls.breakpoints = full.load_breakpoints(sc.duration);
  // the linear model: station rotation about the station CM, as the full model moves it
  linear::ThesisOptions lo;
  lo.specific_force = sc.output.specific_force;
  const Mat3 R_SR = to_eigen(rotation_123(sc.racks[0].attitude).asMat33());
  lo.angaccel_center = Vec3(-R_SR.transpose() * sc.racks[0].position);
  const std::vector<OnboardForce> forces = rack_forces(sc);
  lo.force_point = forces.empty() ? Vec3::Zero() : forces[0].point;
  // the thesis model, closed by the rack's ARIS when it has an enabled one (linear/thesis_loop.hpp)
  const aris::Lti tm = linear::thesis_system(sc, 0, lo);
  const auto motion = std::make_shared<const StationMotion>(sc.station_motion);
  const Vec3 arm = -*lo.angaccel_center;  // rack CM from the station CM, rack axes

  // station interface motion at t, in rack axes at the rack CM
  auto interface = [motion, R_SR, arm](double t, Vec3& pos, Vec3& rot, Vec3& vel, Vec3& w, Vec3& acc, Vec3& alpha) {
    const Kinematics3 tr = motion->translation(t), ro = motion->rotation(t);
    rot = R_SR.transpose() * ro.x;
    w = R_SR.transpose() * ro.v;
    alpha = R_SR.transpose() * ro.a;
    pos = R_SR.transpose() * tr.x + rot.cross(arm);
    vel = R_SR.transpose() * tr.v + w.cross(arm);
    acc = R_SR.transpose() * tr.a + alpha.cross(arm);
  };
  Vec3 y_pos, y_rot, y_vel, y_w, y_acc, y_alpha;
  interface(0.0, y_pos, y_rot, y_vel, y_w, y_acc, y_alpha);
  // the model's input is a force at one point: one set of force columns per force point
  const int i_sa = linear::parse_input_name("station.accel.x"), i_sw = linear::parse_input_name("station.angaccel.x");
  const int i_f = linear::parse_input_name("rack.force.x");
  const int nf = static_cast<int>(forces.size()), n = static_cast<int>(tm.A.rows());
  ls.sys.A = tm.A;
  ls.sys.B.resize(n, 6 + 3 * nf);
  ls.sys.D.resize(tm.D.rows(), 6 + 3 * nf);
  ls.sys.B.leftCols(3) = tm.B.middleCols(i_sa, 3);
  ls.sys.B.middleCols(3, 3) = tm.B.middleCols(i_sw, 3);
  ls.sys.D.leftCols(3) = tm.D.middleCols(i_sa, 3);
  ls.sys.D.middleCols(3, 3) = tm.D.middleCols(i_sw, 3);
  for (int k = 0; k < nf; ++k) {
    linear::ThesisOptions lf = lo;
    lf.force_point = forces[k].point;
    const aris::Lti m = k == 0 ? tm : linear::thesis_system(sc, 0, lf);
    ls.sys.B.middleCols(6 + 3 * k, 3) = m.B.middleCols(i_f, 3);
    ls.sys.D.middleCols(6 + 3 * k, 3) = m.D.middleCols(i_f, 3);
  }
  ls.sys.C = tm.C;
  ls.sys.output_names = tm.output_names;
  ls.sys.state_names = tm.state_names;
  set_rack_outputs(ls);
  ls.input = motion_and_force_input(motion, forces);
  if (std::string w = not_carried(sc, "thesis", false); !w.empty()) ls.notes.push_back(std::move(w));
  // initial state: the rack at rest in LVLH at equilibrium, as the full model
  // starts it, while the station may already move (z = x - y, so z(0) = -y(0))
  ls.x0 = Eigen::VectorXd::Zero(n);
  const std::map<std::string, Vec3> init = {{"y.pos", y_pos}, {"y.rot", y_rot}, {"y.vel", y_vel}, {"y.angvel", y_w},
                                            {"z.pos", -y_pos}, {"z.rot", -y_rot}, {"z.vel", -y_vel},
                                            {"z.angvel", -y_w}};
  for (int i = 0; i < n; ++i) {
    const std::string& name = tm.state_names[i];
    const auto it = init.find(name.substr(0, name.rfind('.')));
    if (it != init.end()) ls.x0[i] = it->second[name.back() - 'x'];
  }
  return ls;
}

// The full Simbody model linearised about its quiet equilibrium (linear/
// linearize_full.hpp; with ARIS on, the controller's states included), driven
// by the station motion (station CM translation and rotation about the station
// CM, station axes) and every onboard force on the first rack at its own point.
LinearRun linearized_system(const Scenario& sc, const OrbitalModel& full) {
  LinearRun ls;
  ls.model = "linearized";
  ls.label = "full model linearised about the equilibrium";
  add_points(sc, quasi_steady(sc, full), ls);
  ls.breakpoints = full.load_breakpoints(sc.duration);
  const RackSpec& rack = sc.racks[0];
  const Mat3 R_SR = to_eigen(rotation_123(rack.attitude).asMat33());
  linear::FullLinearOptions lo;
  lo.angaccel_center = Vec3(-R_SR.transpose() * rack.position);  // about the station CM (r_c = 0)
  lo.prescribe_free_station = false;
  const std::vector<OnboardForce> forces = rack_forces(sc);
  if (!forces.empty()) lo.force_point = forces[0].point;
  // the other forces' points: their rack.force columns from the same linearisation
  for (size_t k = 1; k < forces.size(); ++k) lo.extra_force_points.push_back(forces[k].point);
  const linear::FullLinearModel lin = linear::linearize_full(sc, lo);
  // the CM specific force at the linearisation point (0 for a rack without
  // umbilicals, whose contact force vanishes), not the held-rack constants;
  // the points keep their quasi-steady difference from the CM
  ls.f_dc = lin.equilibrium_outputs.head<3>();
  const std::vector<NodeForce> node = node_forces(sc);
  const int nf = static_cast<int>(forces.size()), nn = static_cast<int>(node.size());
  const int n = static_cast<int>(lin.ss.A.rows());
  ls.sys.A = lin.ss.A;
  ls.sys.C = lin.ss.C;
  ls.sys.output_names = lin.ss.output_names;
  ls.sys.state_names = lin.ss.state_names;
  ls.sys.B.resize(n, 6 + 3 * (nf + nn));
  ls.sys.D.resize(lin.ss.D.rows(), 6 + 3 * (nf + nn));
  ls.sys.B.leftCols(6) = lin.ss.B.leftCols(6);
  ls.sys.D.leftCols(6) = lin.ss.D.leftCols(6);
  const int i_f = linear::parse_input_name("rack.force.x");
  for (int k = 0; k < nf; ++k) {
    ls.sys.B.middleCols(6 + 3 * k, 3) = k == 0 ? Eigen::MatrixXd(lin.ss.B.middleCols(i_f, 3)) : lin.extra_force_B[k - 1];
    ls.sys.D.middleCols(6 + 3 * k, 3) = k == 0 ? Eigen::MatrixXd(lin.ss.D.middleCols(i_f, 3)) : lin.extra_force_D[k - 1];
  }
  // forces on station nodes: the linearisation's station.node.NAME.force inputs (node axes)
  for (int k = 0; k < nn; ++k) {
    const int i_n = linear::full_input_index(sc, "station.node." + node[k].node + ".force.x");
    ls.sys.B.middleCols(6 + 3 * (nf + k), 3) = lin.ss.B.middleCols(i_n, 3);
    ls.sys.D.middleCols(6 + 3 * (nf + k), 3) = lin.ss.D.middleCols(i_n, 3);
  }
  if (std::string w = not_carried(sc, "linearized", true); !w.empty()) ls.notes.push_back(std::move(w));
  set_rack_outputs(ls);
  const auto motion = std::make_shared<const StationMotion>(sc.station_motion);
  // (a free station: the same accelerations, which the linearisation applies as
  // m a and I alpha, as the model's Control does)
  ls.input = motion_and_force_input(motion, forces, node);
  // initial state: racks at rest in LVLH at equilibrium while the station may
  // already move: y = station pose, z = x - T y = -T y (likewise velocities)
  ls.x0 = Eigen::VectorXd::Zero(n);
  if (lin.station_states) {
    const Kinematics3 tr = motion->translation(0.0), ro = motion->rotation(0.0);
    Eigen::Matrix<double, 6, 1> y, yd;
    y << tr.x, ro.x;
    yd << tr.v, ro.v;
    const int nm = lin.n_mech;
    ls.x0.segment<6>(2 * nm) = y;
    ls.x0.segment<6>(2 * nm + 6) = yd;
    ls.x0.head(nm) = -lin.rigid_map * y;
    ls.x0.segment(nm, nm) = -lin.rigid_map * yd;
  }
  // the racks' initial offsets and velocities (equilibrium axes, as the full model applies them)
  for (size_t i = 0; i < sc.racks.size() && 6 * static_cast<int>(i) < lin.n_mech; ++i) {
    const RackSpec& rk = sc.racks[i];
    const int nm = lin.n_mech, j = 6 * static_cast<int>(i);
    ls.x0.segment<3>(j) += rk.initial_offset;
    ls.x0.segment<3>(j + 3) += rk.initial_rotation;
    ls.x0.segment<3>(nm + j) += rk.initial_velocity;
    ls.x0.segment<3>(nm + j + 3) += rk.initial_angular_velocity;
  }
  return ls;
}

// The recorded outputs of a linear run: rows [o_a, o_w, o_p, o_r] (3 each) of
// y = C x + D u, as Cr x + Dr u.
struct RecordedRows {
  Eigen::MatrixXd C, D;
  explicit RecordedRows(const LinearRun& ls) : C(12, ls.sys.C.cols()), D(12, ls.sys.D.cols()) {
    const int first[4] = {ls.o_a, ls.o_w, ls.o_p, ls.o_r};
    for (int g = 0; g < 4; ++g)
      for (int i = 0; i < 3; ++i) {
        C.row(3 * g + i) = ls.sys.C.row(first[g] + i);
        D.row(3 * g + i) = ls.sys.D.row(first[g] + i);
      }
  }
  Eigen::VectorXd at(const Eigen::VectorXd& x, const Eigen::VectorXd& u) const {
    Eigen::VectorXd y = C * x;
    y.noalias() += D * u;
    return y;
  }
};

// Exact stepping: x advanced over each output interval by the matrix
// exponential (aris/discretize.hpp).  First-order hold (default): the input
// linear between its values at the interval's ends; zero-order hold: held at
// its value at the interval's midpoint.  An interval with an input jump inside
// (steps, impulses) is split there and each piece discretised on the fly, with
// the one-sided values at the jump, so piecewise-constant loads are exact.
// Runs of intervals without a jump inside are advanced K at a time with their
// recorded outputs (aris/lifted_hold.hpp): the same recursion and the same
// input samples, summed in another order.
class ExactStepper {
 public:
  ExactStepper(const LinearRun& ls, double dt, bool first_order, long steps)
      : ls_(ls), rows_(ls), dt_(dt), foh_(first_order), d_(discretize(dt)),
        lift_(d_, rows_.C, rows_.D,
              aris::LiftedHold::best_block(static_cast<int>(ls.sys.A.rows()), 12,
                                           static_cast<int>(d_.Bd.cols() * (foh_ ? 2 : 1)), steps)),
        tmp_(ls.sys.A.rows()) {}
  long pieces() const { return pieces_; }
  // the recorded outputs at t of the state x
  Eigen::VectorXd outputs(double t, const Eigen::VectorXd& x) const { return rows_.at(x, ls_.input(t)); }
  // x(k0 dt) -> x((k0 + count) dt); out(k, y) gets the recorded outputs y at k dt, k = k0 + 1 .. k0 + count
  template <class Out>
  void advance(long k0, long count, Eigen::VectorXd& x, Out&& out) {
    const int K = lift_.block(), q = lift_.inputs_per_step();
    for (long k = k0; k < k0 + count;) {
      if (k + K <= k0 + count && K > 1 && !jump_inside(k, K)) {
        for (int i = 0; i < K; ++i) {
          const double t0 = (k + i) * dt_, t1 = t0 + dt_, eps = 1e-9 * dt_;
          if (foh_) {
            v_.segment(q * i, q / 2) = ls_.input(t0 + eps);
            v_.segment(q * i + q / 2, q / 2) = ls_.input(t1 - eps);
          } else {
            v_.segment(q * i, q) = ls_.input(0.5 * (t0 + t1));
          }
          w_.col(i) = ls_.input((k + i + 1) * dt_);
        }
        lift_.advance(x, v_, w_, y_);
        pieces_ += K;
        for (int i = 0; i < K; ++i) out(k + i + 1, y_.col(i));
        k += K;
      } else {
        step(k * dt_, x);
        out(k + 1, outputs((k + 1) * dt_, x));
        ++k;
      }
    }
  }

 private:
  aris::HoldStep discretize(double h) const { return foh_ ? aris::foh(ls_.sys.A, ls_.sys.B, h) : aris::zoh(ls_.sys.A, ls_.sys.B, h); }
  // an input jump strictly inside one of the intervals k .. k + K - 1 (as step() splits them)
  bool jump_inside(long k, int K) const {
    const double a = k * dt_, b = (k + K) * dt_;
    for (double t : ls_.breakpoints)
      if (t > a && t < b && std::abs(t / dt_ - std::round(t / dt_)) >= 1e-9) return true;
    return false;
  }
  // x(t0) -> x(t0 + dt), one interval (split at the jumps inside)
  void step(double t0, Eigen::VectorXd& x) {
    const double t1 = t0 + dt_;
    double a = t0;
    for (double b : ls_.breakpoints) {
      if (b <= a + 1e-9 * dt_ || b >= t1 - 1e-9 * dt_) continue;
      piece(a, b, x);
      a = b;
    }
    piece(a, t1, x);
  }
  void piece(double a, double b, Eigen::VectorXd& x) {
    ++pieces_;
    const bool whole = std::abs((b - a) - dt_) <= 1e-9 * dt_;
    const aris::HoldStep local = whole ? aris::HoldStep{} : discretize(b - a);
    const aris::HoldStep& d = whole ? d_ : local;
    tmp_.noalias() = d.Ad * x;
    if (!foh_) {
      tmp_.noalias() += d.Bd * ls_.input(0.5 * (a + b));
    } else {
      const double eps = 1e-9 * dt_;  // one-sided values inside the piece
      tmp_.noalias() += d.Bd * ls_.input(a + eps);
      tmp_.noalias() += d.Bd1 * ls_.input(b - eps);
    }
    x.swap(tmp_);
  }
  const LinearRun& ls_;
  RecordedRows rows_;
  double dt_;
  bool foh_;
  aris::HoldStep d_;
  aris::LiftedHold lift_;
  Eigen::VectorXd tmp_, v_{Eigen::VectorXd(lift_.block() * lift_.inputs_per_step())};
  Eigen::MatrixXd w_{Eigen::MatrixXd(ls_.sys.B.cols(), lift_.block())}, y_;
  long pieces_ = 0;
};

// The periodic steady state of a linear run (RunOptions::steady): the affine
// one-period map x(0) -> x(T) of the exact stepping at the output interval
// (or T / ceil(T / dt) when T is no whole number of intervals), solved by one
// Newton step with M = expm(A T) (sim/periodic_steady_state.hpp); the station
// integrators [y; y'] keep their start (the station's own periodic motion).
PeriodicSteadyState linear_steady_start(const Scenario& sc, const LinearRun& ls, bool first_order, Eigen::VectorXd& x0) {
  const auto wall0 = std::chrono::steady_clock::now();
  PeriodicSteadyState st;
  st.period = forcing_period(sc).period;
  const double dt = 1.0 / sc.output.rate, T = st.period;
  const long nr = std::lround(T / dt);
  const long N = std::abs(nr * dt - T) <= 1e-9 * T && nr > 0 ? nr : static_cast<long>(std::ceil(T / dt));
  ExactStepper stepper(ls, T / static_cast<double>(N), first_order, N);
  auto P = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd xs = x;
    stepper.advance(0, N, xs, [](long, const auto&) {});
    return xs;
  };
  const int n = static_cast<int>(ls.sys.A.rows());
  std::vector<bool> fixed(n, false);
  for (int i = 0; i < n; ++i) {
    const std::string& name = ls.sys.state_names[i];
    fixed[i] = name.rfind("y.", 0) == 0 || name.rfind("ydot.", 0) == 0;
  }
  const Eigen::MatrixXd M = aris::zoh(ls.sys.A, Eigen::MatrixXd::Zero(n, 1), T).Ad;
  double r = 0.0;
  x0 = linear_periodic_start(P, M, ls.x0, fixed, &r);
  double scale = 0.0;
  for (int i = 0; i < n; ++i)
    if (!fixed[i]) scale = std::max(scale, std::abs(x0[i]));
  st.iterations = 2;
  st.unknowns = static_cast<int>(std::count(fixed.begin(), fixed.end(), false));
  st.groups.push_back({ls.model + " model states", "SI (mixed)", r, scale, scale > 0 ? r / scale : 0.0});
  st.residual_absolute = r;
  st.residual_relative = st.groups[0].relative;
  st.history.push_back(st.residual_relative);
  st.converged = st.residual_relative <= 1e-9 || r == 0.0;
  st.y.assign(x0.data(), x0.data() + n);
  st.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return st;
}

RunResult run_linear_to_file(const Scenario& sc, const LinearRun& ls, const RunOptions& opt,
                             LinearStepping stepping, std::chrono::steady_clock::time_point t0) {
  const int n = static_cast<int>(ls.sys.A.rows());

  Recorder rec(opt.output_path, recorder_info(sc, ls.model), sc.output.chunk, opt.memory);
  rec.set_attribute("/", "specific_force_mode", to_string(sc.output.specific_force));
  rec.set_attribute("/", "linear_stepping", std::string(linear_stepping_name(stepping)));
  const std::string g = "/" + sc.racks[0].name;
  const int id_t = rec.add_series("/time", 1, "s", "", "simulation time since the start of the run");
  const std::string body = body_frame(sc.racks[0].name), in = "interface:" + sc.racks[0].name;
  const int id_f = rec.add_series(g + "/specific_force_cm", 3, "m/s^2", body,
                                  "specific force at the CM, " + ls.label + " + quasi-steady constants");
  const int id_w = rec.add_series(g + "/angular_acceleration", 3, "rad/s^2", body, "angular acceleration, " + ls.label);
  const int id_p = rec.add_series(g + "/relative_position", 3, "m", in,
                                  "CM displacement relative to the station interface, " + ls.label);
  const int id_r = rec.add_series(g + "/relative_rotation", 3, "rad", in, "small rotation relative to the station");
  SwayMonitor sway{sc.racks[0].name, sc.racks[0].sway_limit};
  sway.declare(rec);
  std::vector<int> pts;
  for (const auto& p : sc.points) {
    if (p.body != sc.racks[0].name) continue;
    pts.push_back(rec.add_series("/points/" + p.name + "/specific_force", 3, "m/s^2", "body:" + p.body,
                                 "specific force at the point, " + ls.label + ": f_CM + alpha x r"));
  }
  // y: the recorded outputs (RecordedRows) at t
  auto write = [&](double t, const auto& y) {
    const Vec3 f = Vec3(y.template segment<3>(0)) + ls.f_dc, w = y.template segment<3>(3);
    rec.append(id_t, &t);
    rec.append(id_f, f.data());
    rec.append(id_w, w.data());
    const Vec3 pz = y.template segment<3>(6), rz = y.template segment<3>(9);
    rec.append(id_p, pz.data());
    sway.add(pz);
    rec.append(id_r, rz.data());
    for (size_t k = 0; k < pts.size(); ++k) {
      const Vec3 fp = f + w.cross(ls.point_pos[k]) + ls.point_dc[k];
      rec.append(pts[k], fp.data());
    }
  };
  const double dt = 1.0 / sc.output.rate;
  const long n_out = static_cast<long>(std::floor(sc.duration / dt + 1e-9));
  auto check_signal = [&opt](double t) {
    if (g_stop_signal.load()) throw RunError("interrupted by signal at t = " + std::to_string(t) + " s");
    if (opt.stop && opt.stop->load()) throw RunError("stopped at t = " + std::to_string(t) + " s");
    if (opt.on_time) opt.on_time(t);
  };
  RunResult res;
  res.notes = ls.notes;
  LinearRun steady_run = ls;  // opt.steady: started at its periodic steady state
  if (opt.steady) {
    const PeriodicSteadyState st = linear_steady_start(sc, ls, stepping != LinearStepping::Zoh, steady_run.x0);
    write_steady_state_attributes(rec, st);
    res.notes.push_back("note: " + st.summary());
  }
  const LinearRun& lr = steady_run;
  try {
    const RecordedRows rows(ls);
    write(0.0, rows.at(lr.x0, ls.input(0.0)));
    if (stepping != LinearStepping::Dopri5) {
      ExactStepper stepper(ls, dt, stepping == LinearStepping::Foh, n_out);
      Eigen::VectorXd x = lr.x0;
      check_signal(0.0);
      stepper.advance(0, n_out, x, [&](long k, const auto& y) {
        write(k * dt, y);
        if (k < n_out) check_signal(k * dt);
      });
      res.stats.steps = stepper.pieces();
      res.stats.evaluations = stepper.pieces();
      res.stats.t_end = n_out * dt;
    } else {
      auto rhs = [&](double t, const std::vector<double>& xs, std::vector<double>& dx) {
        Eigen::Map<const Eigen::VectorXd> xv(xs.data(), n);
        const Eigen::VectorXd d = ls.sys.A * xv + ls.sys.B * ls.input(t);
        dx.assign(d.data(), d.data() + n);
      };
      // tolerances: positions on length_scale, velocities on length_scale / time_scale
      // (the controller's states, with ARIS, on the position scale)
      const auto& is = sc.integrator;
      std::vector<double> atol(n, is.accuracy * is.length_scale);
      for (int i = 6; i < std::min(n, 12); ++i) atol[i] /= is.time_scale;
      Dopri5 ode(rhs, atol, is.accuracy, is.max_step);
      std::vector<double> xi, x(lr.x0.data(), lr.x0.data() + n);
      ode.reset(0.0, x);
      ode.set_limit(sc.duration);
      long k = 1;
      while (k <= n_out) {
        check_signal(ode.t());
        ode.step();
        while (k <= n_out && k * dt <= ode.t() + 1e-12) {
          ode.interpolate(k * dt, xi);
          write(k * dt, rows.at(Eigen::Map<const Eigen::VectorXd>(xi.data(), n), ls.input(k * dt)));
          ++k;
        }
      }
      res.stats.steps = ode.steps();
      res.stats.evaluations = ode.evaluations();
      res.stats.t_end = ode.t();
    }
    res.stats.samples = n_out + 1;
  } catch (const std::exception& e) {
    rec.finish(false, std::string("incomplete: ") + e.what());
    throw;
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.complete = true;
  res.status = "complete: " + ls.model + " model, " + std::to_string(res.stats.samples) + " samples";
  if (const std::string w = sway.finish(rec); !w.empty()) res.notes.push_back(w);
  rec.finish(true, res.status);
  return res;
}

}  // namespace

const char* linear_stepping_name(LinearStepping s) {
  return s == LinearStepping::Foh ? "foh" : s == LinearStepping::Zoh ? "zoh" : "dopri5";
}

RunResult run_thesis_to_file(const Scenario& sc, const RunOptions& opt, LinearStepping stepping) {
  const auto t0 = std::chrono::steady_clock::now();
  if (sc.racks.empty()) throw InputError(sc.source_file, 0, "racks", "the thesis model needs a rack");
  const OrbitalModel full(sc);
  return run_linear_to_file(sc, thesis_system(sc, full), opt, stepping, t0);
}

RunResult run_linearized_to_file(const Scenario& sc, const RunOptions& opt, LinearStepping stepping) {
  const auto t0 = std::chrono::steady_clock::now();
  if (sc.racks.empty()) throw InputError(sc.source_file, 0, "racks", "the linearised model needs a rack");
  const OrbitalModel full(sc);
  return run_linear_to_file(sc, linearized_system(sc, full), opt, stepping, t0);
}

}  // namespace arisim
