// ARIS controller and closed loop: see include/arisim/aris/controller.hpp.
#include "arisim/aris/controller.hpp"

#include "arisim/aris/discretize.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"

#include <stdexcept>

namespace arisim::aris {

using Eigen::MatrixXd;

TransferFunction transfer_function(const TfSpec& t) {
  return t.zpk ? TransferFunction::from_zpk(t.zeros, t.poles, t.gain, t.name) : TransferFunction(t.num, t.den, t.name);
}

TransferFunction pid_tf(double kp, double ki, double kd, double wd) {
  if (!(wd > 0.0)) throw InputError("", 0, "aris.controller.pid.derivative_pole", "must be > 0");
  const TransferFunction p = TransferFunction::constant(kp);
  const TransferFunction i({ki}, {1.0, 0.0});
  const TransferFunction d({kd, 0.0}, {1.0 / wd, 1.0});
  return p + i + d;
}

ArisController build_controller(const ArisGeometry& g, const ArisControllerSpec& s, const Mat6& M,
                                const Mat6& K) {
  ArisController c;
  c.spec = s;
  // ctm: acceleration at the rack-centre origin -> CM (a_cm = a_o + alpha x cg);
  // ctmi = ctm^T: wrench at the CM -> wrench about the rack-centre origin.
  c.ctm = point_transfer(s.cg);
  c.ctmi = c.ctm.transpose();
  // Stiffness compensation.
  if (s.pk_mass == PkMass::Full) {
    c.pk = s.pk_omega * s.pk_omega * M - K;
  } else {
    c.pk = -K;
    for (int i = 0; i < 6; ++i) c.pk(i, i) = s.pk_omega * s.pk_omega * M(i, i) - K(i, i);
  }
  for (const auto& e : s.pk_zero) {
    if (e.first < 0 || e.first > 5 || e.second < 0 || e.second > 5)
      throw InputError("", 0, "aris.controller.pk_zero", "index out of 0..5");
    c.pk(e.first, e.second) = 0.0;
  }
  if (!s.stiffness_compensation) c.pk.setZero();

  const MatrixXd Twtom = g.Twtom, Txtow = g.Txtow, Tmtox = g.Tmtox, Txtop = g.Txtop, Tptox = g.Tptox;
  // Acceleration path: the 8 sensing-axis readings -> accel command (6).
  Lti acc = replicate(transfer_function(s.elliptic), 8);
  acc = series(acc, replicate(transfer_function(s.accel_filter), 8));
  acc = series(acc, Lti::gain(s.loop_gain * c.ctm * Tmtox));
  acc = series(acc, replicate(transfer_function(s.accel_comp), 6));
  acc = series(acc, replicate(transfer_function(s.lag), 6));
  if (!s.accel_loop) acc = Lti::gain(MatrixXd::Zero(6, 8));
  // Position path: z6 -> position command (6).
  Lti pos = series(Lti::gain(Txtop), replicate(transfer_function(s.pos_analog), 8));
  pos = series(pos, Lti::gain(Tptox));
  pos = series(pos, replicate(transfer_function(s.pos_filter), 6));
  pos = series(pos, replicate(pid_tf(s.kp, s.ki, s.kd, s.deriv_pole), 6));
  if (!s.position_loop) pos = Lti::gain(MatrixXd::Zero(6, 6));
  // Sum3 -> x M -> ctmi, plus pk z; force/torque command F (6) from [a6; z6].
  MatrixXd sum(6, 12);
  sum << c.ctmi * M, c.ctmi * M;
  Lti F = series(append(acc, pos), Lti::gain(sum));
  MatrixXd pkz = MatrixXd::Zero(6, 14);
  pkz.rightCols(6) = c.pk;
  F = parallel(F, Lti::gain(pkz));
  // Negative feedback -> actuator commands -> actuator dynamics -> [u; w].
  Lti u = series(F, Lti::gain(-MatrixXd(g.Tdelxtou)));
  u = series(u, replicate(transfer_function(s.actuator), 8));
  MatrixXd out(14, 8);
  out << MatrixXd::Identity(8, 8), MatrixXd(g.Tutox);
  c.ss_axes = series(u, Lti::gain(out));
  // CM-acceleration inputs: w8 = Twtom Txtow a6 (the rigid-body transfer to the heads).
  const MatrixXd G = Twtom * Txtow;
  c.ss = c.ss_axes;
  c.ss.B = MatrixXd(c.ss_axes.states(), 12);
  c.ss.B << c.ss_axes.B.leftCols(8) * G, c.ss_axes.B.rightCols(6);
  c.ss.D = MatrixXd(14, 12);
  c.ss.D << c.ss_axes.D.leftCols(8) * G, c.ss_axes.D.rightCols(6);
  return c;
}

Lti rack_plant(const Mat6& M, const Mat6& K, const Mat6& C, const Vec3& rp) {
  const Mat6 Mi = M.inverse();
  Eigen::Matrix<double, 6, 3> Tf = Eigen::Matrix<double, 6, 3>::Zero();
  Tf.topRows<3>() = Mat3::Identity();
  Tf.bottomRows<3>() = skew(rp);
  Lti p;
  p.A = MatrixXd::Zero(12, 12);
  p.A.block(0, 6, 6, 6) = Mat6::Identity();
  p.A.block(6, 0, 6, 6) = -Mi * K;
  p.A.block(6, 6, 6, 6) = -Mi * C;
  p.B = MatrixXd::Zero(12, 15);
  p.B.block(6, 0, 6, 6) = -Mat6::Identity();
  p.B.block(6, 6, 6, 3) = Mi * Tf;
  p.B.block(6, 9, 6, 6) = Mi;
  p.C = MatrixXd::Zero(12, 12);
  p.C.block(0, 0, 6, 6) = -Mi * K;
  p.C.block(0, 6, 6, 6) = -Mi * C;
  p.C.block(6, 0, 6, 6) = Mat6::Identity();
  p.D = MatrixXd::Zero(12, 15);
  p.D.block(0, 6, 6, 3) = Mi * Tf;
  p.D.block(0, 9, 6, 6) = Mi;
  return p;
}

ArisClosedLoop close_aris_loop(const Mat6& M, const Mat6& K_umb, const Mat6& K, const Mat6& C, const Vec3& rp,
                               const ArisGeometry& geometry, const ArisController& controller) {
  ArisClosedLoop cl;
  cl.M = M;
  cl.K_umb = K_umb;
  cl.K = K;
  cl.C = C;
  cl.geometry = geometry;
  cl.controller = controller;
  cl.plant = rack_plant(M, cl.K, cl.C, rp);
  cl.loop = connect_aris(cl.plant, cl.controller);
  return cl;
}

Lti connect_aris(const Lti& plant, const ArisController& controller) {
  if (plant.outputs() < 12 || plant.inputs() < 6)
    throw std::invalid_argument("connect_aris: the plant needs outputs [a6; z6] first and the wrench as its last 6 inputs");
  std::vector<int> y_idx(12), u_idx(6), k_idx(6);
  for (int i = 0; i < 12; ++i) y_idx[i] = i;
  const int w0 = plant.inputs() - 6;
  for (int i = 0; i < 6; ++i) {
    u_idx[i] = w0 + i;
    k_idx[i] = 8 + i;
  }
  return close_loop(plant, controller.ss, y_idx, u_idx, k_idx);
}

Lti discrete_aris_loop(const ArisClosedLoop& cl, double T) {
  const Lti Pd = zoh(cl.plant, T), Kd = zoh(cl.controller.ss, T);
  if (Pd.outputs() != 12 || Pd.inputs() < 6)
    throw std::invalid_argument("discrete_aris_loop: the plant needs outputs [a6; z6] and the wrench as its last 6 inputs");
  const int np = Pd.states(), nc = Kd.states(), n = np + nc + 6, nd = Pd.inputs() - 6;
  const MatrixXd Ca = Pd.C.topRows(6), Cz = Pd.C.bottomRows(6);
  const MatrixXd Dad = Pd.D.block(0, 0, 6, nd), Daw = Pd.D.block(0, nd, 6, 6);
  const MatrixXd Bdd = Pd.B.leftCols(nd), Bdw = Pd.B.rightCols(6);
  const MatrixXd Cc = Kd.C.bottomRows(6), Dcz = Kd.D.block(8, 6, 6, 6);
  if (Kd.D.block(8, 0, 6, 6).cwiseAbs().maxCoeff() != 0.0 || Pd.D.bottomRows(6).cwiseAbs().maxCoeff() != 0.0)
    throw std::invalid_argument("discrete_aris_loop: needs no feedthrough from acceleration to force");
  const MatrixXd Bca = Kd.B.leftCols(6), Bcz = Kd.B.rightCols(6);
  Lti g;
  g.A = MatrixXd::Zero(n, n);
  g.A.block(0, 0, np, np) = Pd.A + Bdw * Dcz * Cz;
  g.A.block(0, np, np, nc) = Bdw * Cc;
  g.A.block(np, 0, nc, np) = Bca * Ca + Bcz * Cz;
  g.A.block(np, np, nc, nc) = Kd.A;
  g.A.block(np, np + nc, nc, 6) = Bca * Daw;
  g.A.block(np + nc, 0, 6, np) = Dcz * Cz;
  g.A.block(np + nc, np, 6, nc) = Cc;
  g.B = MatrixXd::Zero(n, nd);
  g.B.topRows(np) = Bdd;
  g.B.middleRows(np, nc) = Bca * Dad;
  g.C = MatrixXd::Zero(12, n);
  g.C.block(0, 0, 6, np) = Ca;
  g.C.block(0, np + nc, 6, 6) = Daw;
  g.C.block(6, 0, 6, np) = Cz;
  g.D = MatrixXd::Zero(12, nd);
  g.D.topRows(6) = Dad;
  return g;
}

ArisClosedLoop build_closed_loop(const Mat6& M, const Mat6& K_umb, double zeta, const Vec3& rp,
                                 const ArisGeometrySpec& gspec, const ArisControllerSpec& cspec) {
  const ArisGeometry g = build_geometry(gspec);
  const Mat6 K = K_umb + g.K_act;
  // damping as the full model has it (model/rack_at_cm.hpp): Appendix D on the umbilical's own K, none on K_act
  return close_aris_loop(M, K_umb, K, modal_damping(M, K_umb, zeta), rp, g, build_controller(g, cspec, M, K));
}

}  // namespace arisim::aris
