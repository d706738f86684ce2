// ARIS geometry and mapping matrices: see include/arisim/aris/geometry.hpp.
#include "arisim/aris/geometry.hpp"

#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace arisim::aris {

namespace {
constexpr double kIn = 0.0254;                 // m
constexpr double kFt = 0.3048;                 // m
constexpr double kLbf = 4.4482216152605;       // N
constexpr double kLbfFt = kLbf * kFt;          // N m
constexpr double kLbfPerFt = kLbf / kFt;       // N/m

Mat3 rot_z(double a) {
  Mat3 r;
  r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return r;
}
}  // namespace

Eigen::MatrixXd pinv(const Eigen::MatrixXd& a) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  const double tol = std::numeric_limits<double>::epsilon() *
                     static_cast<double>(std::max(a.rows(), a.cols())) *
                     (s.size() ? s(0) : 0.0);
  Eigen::VectorXd si = Eigen::VectorXd::Zero(s.size());
  for (int i = 0; i < s.size(); ++i) si(i) = s(i) > tol ? 1.0 / s(i) : 0.0;
  return svd.matrixV() * si.asDiagonal() * svd.matrixU().transpose();
}

Vec3 thesis_modtocg_inches() {
  const Vec3 lpivot_to_modc(20.5, -45.5, 36.2);
  const Vec3 lowl_to_lpivot(-1.08, -25.58, 1.922);
  const Vec3 lowl_to_nate(0, -1.008, 0);
  const Vec3 nate_to_cg(19.56, -12.93, 38.40);
  return -lpivot_to_modc - lowl_to_lpivot + lowl_to_nate + nate_to_cg;  // [0.14, 57.142, 0.278]
}

ArisGeometrySpec thesis_geometry_spec() {
  ArisGeometrySpec g;
  const Vec3 m = thesis_modtocg_inches();
  const double ract_in[8][3] = {{-17.8, 47.2, -31.3}, {-18.6, 64.2, -29.7}, {17.8, 47.2, -31.3},
                                {18.6, 64.2, -29.7},  {13.2, 68.6, -42.2},  {-13.2, 68.6, -42.2},
                                {3.9, 47.9, 39.3},    {-3.9, 47.9, 39.3}};
  const double rend_in[8][3] = {{-17.8, 67.5, -42.6}, {-18.6, 48.4, -42.4}, {17.8, 67.5, -42.6},
                                {18.6, 48.4, -42.4},  {0.9, 59.6, -40.2},   {-0.9, 59.6, -40.2},
                                {10.7, 72.4, 39.3},   {-10.7, 72.4, 39.3}};
  const double rarm[8][3] = {{0, -1.1, -2.8}, {0, 1.5, -2.6}, {0, -1.1, -2.8}, {0, 1.5, -2.6},
                             {1.3, -2.7, 0},  {-1.3, -2.7, 0}, {-2.8, 1.2, 0},  {2.8, 1.2, 0}};
  const double len_in[8] = {23.3, 20.2, 23.3, 20.2, 15.4, 15.4, 25.4, 25.4};
  for (int j = 0; j < kActuators; ++j) {
    g.ract[j] = (Vec3(ract_in[j][0], ract_in[j][1], ract_in[j][2]) - m) * kIn;
    g.rend[j] = (Vec3(rend_in[j][0], rend_in[j][1], rend_in[j][2]) - m) * kIn;
    g.rarm[j] = Vec3(rarm[j][0], rarm[j][1], rarm[j][2]).normalized();
    g.length[j] = len_in[j] * kIn;
    g.failed[j] = false;
  }
  g.lever = 3.0 / 12.0 * kFt;
  const double k = 0.5 / 12.0 * kLbfFt;  // 0.5/12 lbf ft/rad = 0.056492 N m/rad
  g.k1 = g.k3 = g.k4 = g.kp = k;
  // Accelerometer heads (centocg = 0: the code gives them in CM coordinates).
  g.head[0] = Vec3(-17.7, 14.1, 27.9) * kIn;
  g.head[1] = Vec3(-17.7, 11.2, -31.5) * kIn;
  g.head[2] = Vec3(17.7, 11.2, -31.5) * kIn;
  const double h = std::sqrt(2.0) / 2.0;
  // Head 1: rotation about y by phia = 0.
  g.axis[0] = Vec3(h, h, 0);
  g.axis[1] = Vec3(-h, h, 0);
  const Vec3 b0(h, 0.5, 0.5), b1(-h, 0.5, 0.5), b2 = Vec3(0, -1, 1) / std::sqrt(2.0);
  const double kPi = 3.14159265358979323846;
  const Mat3 rb = rot_z(kPi / 4), rc = rot_z(-kPi / 4);  // phib = +pi/4 [read], phic = -pi/4
  g.axis[2] = rb * b0;
  g.axis[3] = rb * b1;
  g.axis[4] = rb * b2;
  g.axis[5] = rc * b0;
  g.axis[6] = rc * b1;
  g.axis[7] = rc * b2;
  g.axis_head = {0, 0, 1, 1, 1, 2, 2, 2};
  return g;
}

Mat6 actuator_local_stiffness(double k1, double k3, double k4, double kp, double r, double l) {
  const double a = (k3 + k4) / (l * l);
  Mat6 k;
  k << a, k3 / (r * l), 0, 0, 0, 0,                              //
      k3 / (r * l), (k1 + k3) / (r * r), 0, 0, 0, k1 / r,        //
      0, 0, a + kp / (r * r), k3 / l, -r * a + kp / r, 0,        //
      0, 0, k3 / l, k3, -r * k3 / l, 0,                          //
      0, 0, -r * a + kp / r, -r * k3 / l, r * r * a + kp, 0,     //
      0, k1 / r, 0, 0, 0, k1;
  return k;
}

ArisGeometry build_geometry(const ArisGeometrySpec& spec) {
  ArisGeometry g;
  g.spec = spec;
  if (!(spec.lever > 0.0)) throw InputError("", 0, "aris.geometry.lever", "must be > 0");
  g.K_act.setZero();
  for (int j = 0; j < kActuators; ++j) {
    const std::string key = "aris.geometry.actuators[" + std::to_string(j) + "]";
    const Vec3 rd = spec.rend[j] - spec.ract[j];
    if (!(rd.norm() > 0.0)) throw InputError("", 0, key, "pushrod end coincides with the flex joint");
    if (!(spec.rarm[j].norm() > 0.0)) throw InputError("", 0, key + ".rarm", "zero lever-arm vector");
    if (!(spec.length[j] > 0.0)) throw InputError("", 0, key + ".length", "must be > 0");
    g.rod_length[j] = rd.norm();
    g.rdnorm[j] = rd / rd.norm();
    g.rarm[j] = spec.rarm[j].normalized();
    g.hinge[j] = spec.ract[j] - spec.lever * g.rarm[j];
    g.rz[j] = g.rarm[j].cross(g.rdnorm[j]);
    // Tutox column (zeroed for a failed actuator, as the RME code did for #8).
    g.Tutox.col(j).head<3>() = g.rdnorm[j];
    g.Tutox.col(j).tail<3>() = spec.ract[j].cross(g.rdnorm[j]);
    if (spec.failed[j]) g.Tutox.col(j).setZero();
    // Position sensing along the pushrod.
    g.Txtop.row(j) = g.rdnorm[j].transpose() * point_transfer(spec.ract[j]).topRows<3>();
    // Passive stiffness.
    Mat3 R;
    R.col(0) = g.rarm[j];
    R.col(1) = g.rdnorm[j];
    R.col(2) = g.rz[j];
    Mat6 t = Mat6::Zero();
    t.block<3, 3>(0, 0) = R.transpose();
    t.block<3, 3>(3, 3) = R.transpose();
    g.x_local[j] = t * point_transfer(g.hinge[j]);
    g.k_local[j] = actuator_local_stiffness(spec.k1, spec.k3, spec.k4, spec.kp, spec.lever, spec.length[j]);
    g.K_act += g.x_local[j].transpose() * g.k_local[j] * g.x_local[j];
  }
  g.Txtow.setZero();
  for (int h = 0; h < kHeads; ++h) g.Txtow.block<3, 6>(3 * h, 0) = point_transfer(spec.head[h]).topRows<3>();
  g.Twtom.setZero();
  for (int i = 0; i < kAxes; ++i) {
    const int h = spec.axis_head[i];
    if (h < 0 || h >= kHeads)
      throw InputError("", 0, "aris.geometry.axis_head[" + std::to_string(i) + "]", "must be 0, 1 or 2");
    g.Twtom.block<1, 3>(i, 3 * h) = spec.axis[i].normalized().transpose();
  }
  auto rank = [](const Eigen::MatrixXd& a) {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
    const auto& s = svd.singularValues();
    int r = 0;
    for (int i = 0; i < s.size(); ++i) r += s(i) > 1e-9 * s(0);
    return r;
  };
  const Eigen::MatrixXd txtom = g.Twtom * g.Txtow;
  if (rank(g.Tutox) < 6)
    throw InputError("", 0, "aris.geometry.failed", "the working actuators cannot produce every wrench (rank < 6)");
  if (rank(g.Txtop) < 6)
    throw InputError("", 0, "aris.geometry", "the pushrod position sensing has rank < 6");
  if (rank(txtom) < 6)
    throw InputError("", 0, "aris.geometry.axis", "the accelerometer axes have rank < 6");
  g.Tdelxtou = pinv(g.Tutox);
  g.Tptox = (g.Txtop.transpose() * g.Txtop).inverse() * g.Txtop.transpose();
  g.Tmtox = pinv(txtom);
  return g;
}

Mat6 stiffness_to_thesis_units(const Mat6& k) {
  Mat6 r = k;
  r.block<3, 3>(0, 0) /= kLbfPerFt;
  r.block<3, 3>(0, 3) /= kLbf;
  r.block<3, 3>(3, 0) /= kLbf;
  r.block<3, 3>(3, 3) /= kLbfFt;
  return r;
}

Mat6 stiffness_from_thesis_units(const Mat6& k) {
  Mat6 r = k;
  r.block<3, 3>(0, 0) *= kLbfPerFt;
  r.block<3, 3>(0, 3) *= kLbf;
  r.block<3, 3>(3, 0) *= kLbf;
  r.block<3, 3>(3, 3) *= kLbfFt;
  return r;
}

}  // namespace arisim::aris
