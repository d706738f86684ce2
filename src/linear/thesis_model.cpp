// Thesis linear model: see include/arisim/linear/thesis_model.hpp and
// docs/linear-model.md for the equations.
#include "arisim/linear/thesis_model.hpp"

#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"
#include "arisim/model/rack_at_cm.hpp"

#include <Eigen/Geometry>

#include <cmath>

namespace arisim::linear {

namespace {

constexpr double kFt = 0.3048;

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

std::vector<std::string> axes3(const std::string& prefix) {
  return {prefix + ".x", prefix + ".y", prefix + ".z"};
}

std::vector<std::string> concat(std::initializer_list<std::vector<std::string>> parts) {
  std::vector<std::string> r;
  for (const auto& p : parts) r.insert(r.end(), p.begin(), p.end());
  return r;
}

}  // namespace

Mat3 body123(const Vec3& a) {
  return (Eigen::AngleAxisd(a(0), Vec3::UnitX()) * Eigen::AngleAxisd(a(1), Vec3::UnitY()) *
          Eigen::AngleAxisd(a(2), Vec3::UnitZ()))
      .toRotationMatrix();
}

const std::vector<std::string>& input_names() {
  static const std::vector<std::string> n =
      concat({axes3("station.accel"), axes3("station.angaccel"), axes3("rack.force")});
  return n;
}

const std::vector<std::string>& output_names() {
  static const std::vector<std::string> n = concat(
      {axes3("rack.accel"), axes3("rack.angaccel"), axes3("rack.pos"), axes3("rack.rot")});
  return n;
}

namespace {
// A flexible station's node channel (linearize_full.hpp full_input_names) named
// where only the fixed names exist.
void refuse_node_channel(const std::string& name, const std::string& key, const char* what) {
  if (name.rfind("station.node.", 0) == 0)
    throw InputError("", 0, key,
                     std::string(what) + " '" + name + "' is a station node's channel: the thesis model's station is "
                     "rigid and has no nodes; use --model full on a scenario with station.mode: flexible");
}
}  // namespace

int parse_input_name(const std::string& name, const std::string& key) {
  const auto& n = input_names();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<int>(i);
  refuse_node_channel(name, key, "input");
  throw InputError("", 0, key, "unknown input '" + name + "'; valid: " + join(n));
}

int parse_output_name(const std::string& name, const std::string& key) {
  const auto& n = output_names();
  for (size_t i = 0; i < n.size(); ++i)
    if (n[i] == name) return static_cast<int>(i);
  refuse_node_channel(name, key, "output");
  throw InputError("", 0, key, "unknown output '" + name + "'; valid: " + join(n));
}

ThesisModel build_thesis_model(const Scenario& s, int rack_index, const ThesisOptions& opt) {
  if (rack_index < 0 || rack_index >= static_cast<int>(s.racks.size()))
    throw InputError(s.source_file, 0, "racks",
                     "rack index " + std::to_string(rack_index) + " out of range (" +
                         std::to_string(s.racks.size()) + " racks)");
  const RackSpec& rack = s.racks[rack_index];
  const std::string rk = "racks[" + std::to_string(rack_index) + "]";
  if (!(rack.mass > 0.0)) throw InputError(s.source_file, 0, rk + ".mass", "must be > 0");

  ThesisModel m;
  m.options = opt;
  m.rack = rack.name;
  m.mass = rack.mass;
  m.inertia = 0.5 * (rack.inertia + rack.inertia.transpose());
  {
    Eigen::SelfAdjointEigenSolver<Mat3> es(m.inertia);
    if (!(es.eigenvalues().minCoeff() > 0.0))
      throw InputError(s.source_file, 0, rk + ".inertia", "must be positive definite");
  }

  // --- M, umbilicals' K and C at the CM: the one assembly (model/rack_at_cm.hpp)
  const RackAtCm at_cm = rack_at_cm(s, rack.name);
  m.M = at_cm.M;
  m.K_umb = at_cm.K_umb;
  m.C_umb = at_cm.C_umb;
  const Vec3 centroid = at_cm.centroid;

  // --- frames ---------------------------------------------------------------
  m.R_SR = body123(rack.attitude);
  m.R_LR0 = body123(s.station.attitude) * m.R_SR;
  const Mat3 R = m.R_LR0;  // v_L = R v_R

  // --- input points -----------------------------------------------------------
  m.angaccel_center = opt.angaccel_center ? *opt.angaccel_center : centroid;
  if (opt.force_point) {
    m.force_point = *opt.force_point;
  } else {
    m.force_point = Vec3(1.75, 1.59, 3.17) * kFt;  // thesis r_p (Sec. 8.2, Appendix F)
    for (const auto& d : s.disturbers)
      if (d.body == rack.name) {
        m.force_point = d.position;
        break;
      }
  }

  // --- orbital terms ------------------------------------------------------------
  const ThesisTerms& t = opt.terms;
  const bool kinematic = opt.specific_force == SpecificForceMode::Kinematic;
  const bool have_orbit = s.orbit.semi_major_axis > 0.0 && s.orbit.mu > 0.0;
  m.orbit_rate = have_orbit ? std::sqrt(s.orbit.mu / std::pow(s.orbit.semi_major_axis, 3)) : 0.0;
  const double n = m.orbit_rate;
  const bool need_omega = t.coriolis || t.centripetal_perturbed || t.rotational_coupling || kinematic;
  const bool need_n = t.gravity_gradient || t.gravity_gradient_torque || kinematic;
  if (need_n && !have_orbit)
    throw InputError(s.source_file, 0, "orbit.semi_major_axis",
                     "the gravity-gradient terms and the kinematic output need an orbit (a > 0)");
  if (need_omega && !t.omega_override && !have_orbit)
    throw InputError(s.source_file, 0, "orbit.semi_major_axis",
                     "the Coriolis, centripetal and rotational-coupling terms need an orbit "
                     "(a > 0) or an orbit-rate override");
  m.omega = t.omega_override ? *t.omega_override : Vec3(R.transpose() * Vec3(0.0, -n, 0.0));
  const Vec3 w = m.omega;
  const Mat3 W = skew(w);
  const Vec3 e = R.transpose() * Vec3(0.0, 0.0, -1.0);  // radial (zenith) unit vector, rack axes
  const Mat3 E = skew(e);
  const Mat3& I = m.inertia;

  const Mat3 g_cor = 2.0 * m.mass * W;
  const Mat3 k_cp = m.mass * W * W;
  const Mat3 k_tid = m.mass * n * n * R.transpose() * Vec3(1.0, 1.0, -2.0).asDiagonal() * R;
  const Mat3 k_ggt = -3.0 * n * n * (E * I - skew(I * e)) * E;
  const Mat3 g_rot = I * W + W * I - skew(I * w);
  const Mat3 k_rot = (W * I - skew(I * w)) * W;

  if (t.coriolis) {
    if (t.coriolis_relative) m.G_rel.block<3, 3>(0, 0) += g_cor;
    else m.G.block<3, 3>(0, 0) += g_cor;
  }
  if (t.centripetal_perturbed) m.Kx.block<3, 3>(0, 0) += k_cp;
  if (t.gravity_gradient) m.Kx.block<3, 3>(0, 0) += k_tid;
  if (t.gravity_gradient_torque) m.Kx.block<3, 3>(3, 3) += k_ggt;
  if (t.rotational_coupling) {
    m.G.block<3, 3>(3, 3) += g_rot;
    m.Kx.block<3, 3>(3, 3) += k_rot;
  }

  // Output terms (header comment): a6 = x'' + Gout x' + Kout x.
  if (kinematic) {
    m.Gout.block<3, 3>(0, 0) = 2.0 * W;
    m.Kout.block<3, 3>(0, 0) = W * W + k_tid / m.mass;
    m.Gout.block<3, 3>(3, 3) = W;
  } else {
    m.Gout.topRows<3>() = m.G.topRows<3>() / m.mass;
    m.Kout.topRows<3>() = m.Kx.topRows<3>() / m.mass;
    if (t.rotational_coupling) m.Gout.block<3, 3>(3, 3) = W;
  }
  m.augmented = !m.G.isZero(0.0) || !m.Kx.isZero(0.0) || !m.Gout.isZero(0.0) ||
                !m.Kout.isZero(0.0);
  m.ss = make_state_space(m);
  return m;
}

aris::Lti make_state_space(const ThesisModel& m) {
  using Eigen::MatrixXd;
  const int ns = m.augmented ? 24 : 12;
  const int nu = 9, ny = 12;
  const Mat6 Minv = m.M.inverse();
  const Mat6 Kt = m.K(), Ct = m.C();
  const Mat3 R_RS = m.R_SR.transpose();

  // y'' = Ty u, F_w = Tf u.
  Eigen::Matrix<double, 6, 9> Ty = Eigen::Matrix<double, 6, 9>::Zero();
  Ty.block<3, 3>(0, 0) = R_RS;
  Ty.block<3, 3>(0, 3) = skew(m.angaccel_center) * R_RS;  // alpha x (0 - c) = [c x] alpha
  Ty.block<3, 3>(3, 3) = R_RS;
  Eigen::Matrix<double, 6, 9> Tf = Eigen::Matrix<double, 6, 9>::Zero();
  Tf.block<3, 3>(0, 6) = Mat3::Identity();
  Tf.block<3, 3>(3, 6) = skew(m.force_point);

  aris::Lti ss;
  ss.A = MatrixXd::Zero(ns, ns);
  ss.B = MatrixXd::Zero(ns, nu);
  ss.C = MatrixXd::Zero(ny, ns);
  ss.D = MatrixXd::Zero(ny, nu);
  // z' rows
  ss.A.block(0, 6, 6, 6) = Mat6::Identity();
  // z'' = M^-1(-Kt z - Ct z' - Kx y - G y' + F_w) - y''
  ss.A.block(6, 0, 6, 6) = -Minv * Kt;
  ss.A.block(6, 6, 6, 6) = -Minv * Ct;
  ss.B.block(6, 0, 6, nu) = Minv * Tf - Ty;
  // x'' = M^-1(-Kt z - Ct z' - Kx y - G y' + F_w);  a6 = x'' + Gout (z' + y') + Kout (z + y)
  ss.C.block(0, 0, 6, 6) = -Minv * Kt + m.Kout;
  ss.C.block(0, 6, 6, 6) = -Minv * Ct + m.Gout;
  ss.D.block(0, 0, 6, nu) = Minv * Tf;
  if (m.augmented) {
    ss.A.block(6, 12, 6, 6) = -Minv * m.Kx;
    ss.A.block(6, 18, 6, 6) = -Minv * m.G;
    ss.A.block(12, 18, 6, 6) = Mat6::Identity();
    ss.B.block(18, 0, 6, nu) = Ty;
    ss.C.block(0, 12, 6, 6) = -Minv * m.Kx + m.Kout;
    ss.C.block(0, 18, 6, 6) = -Minv * m.G + m.Gout;
  }
  // rack.pos, rack.rot = z
  ss.C.block(6, 0, 6, 6) = Mat6::Identity();

  ss.input_names = input_names();
  ss.output_names = output_names();
  ss.state_names = concat({axes3("z.pos"), axes3("z.rot"), axes3("z.vel"), axes3("z.angvel")});
  if (m.augmented) {
    auto extra = concat({axes3("y.pos"), axes3("y.rot"), axes3("y.vel"), axes3("y.angvel")});
    ss.state_names.insert(ss.state_names.end(), extra.begin(), extra.end());
  }
  return ss;
}

}  // namespace arisim::linear
