#include "arisim/orbit/terms.hpp"

#include <cmath>

namespace arisim {

Vec3 gravity(const Vec3& r, double mu) {
  const double n = r.norm();
  return -mu / (n * n * n) * r;
}

Vec3 tidal_force(double m, const Vec3& p, const FrameState& fs) {
  const Vec3 r = fs.R0 + p;
  const double r2 = r.squaredNorm();
  const double q = p.dot(p - 2.0 * r) / r2;
  const double s = std::pow(1.0 + q, 1.5);
  const double F = q * (3.0 + q * (3.0 + q)) / (1.0 + s);
  const double rn = std::sqrt(r2);
  return -m * fs.mu / (rn * r2) * (p + (F / s) * fs.R0);
}

Vec3 centripetal_force(double m, const Vec3& p, const FrameState& fs) {
  return -m * fs.omega.cross(fs.omega.cross(p));
}

Vec3 coriolis_force(double m, const Vec3& v, const FrameState& fs) {
  return -2.0 * m * fs.omega.cross(v);
}

Vec3 tangential_force(double m, const Vec3& p, const FrameState& fs) {
  return -m * fs.omega_dot.cross(p);
}

Vec3 frame_acceleration_force(double m, const FrameState& fs) { return -m * fs.a_ext; }

Vec3 gravity_gradient_torque(const Mat3& I, const Vec3& p, const FrameState& fs) {
  const Vec3 R = fs.R0 + p;
  const double n = R.norm();
  return 3.0 * fs.mu / std::pow(n, 5) * R.cross(I * R);
}

Vec3 gravity_gradient_force(const Mat3& I, const Vec3& p, const FrameState& fs) {
  const Vec3 R = fs.R0 + p;
  const double n = R.norm();
  const Vec3 u = R / n;
  const double k = 3.0 * fs.mu / (2.0 * std::pow(n, 5));
  return -k * ((I.trace() - 5.0 * u.dot(I * u)) * R + 2.0 * I * R);
}

Vec3 rotational_coupling_torque(const Mat3& I, const Vec3& w, const FrameState& fs) {
  const Vec3& wl = fs.omega;
  const Vec3 Iwl = I * wl;
  return -I * fs.omega_dot - I * wl.cross(w) - wl.cross(I * w) - w.cross(Iwl) - wl.cross(Iwl);
}

Vec3 orbital_acceleration(const Vec3& p, const Vec3& v, const FrameState& fs, const TermSwitches& on) {
  Vec3 a = Vec3::Zero();
  if (on.tidal_gravity) a += tidal_force(1.0, p, fs);
  if (on.centripetal) a += centripetal_force(1.0, p, fs);
  if (on.coriolis) a += coriolis_force(1.0, v, fs);
  if (on.tangential) a += tangential_force(1.0, p, fs);
  if (on.external_forces) a += frame_acceleration_force(1.0, fs);
  return a;
}

const std::array<TermInfo, 8> kTermTable = {{
    {"tidal_gravity", &TermSwitches::tidal_gravity, "m [g(R0+p) - g(R0)]",
     "7.1 (p), (q): perturbed part dropped; the DC part kept as a constant (Eqs. 74-80)"},
    {"centripetal", &TermSwitches::centripetal, "-m w x (w x p)",
     "7.1 (b) separation part kept as DC; (c) perturbed part dropped"},
    {"coriolis", &TermSwitches::coriolis, "-2 m w x v", "7.1 (c) dropped from Eq. 73; tried in Sec. 8.4"},
    {"tangential", &TermSwitches::tangential, "-m w' x p", "7.1 (b) dropped (e ~ 0.001)"},
    {"gravity_gradient_torque", &TermSwitches::gravity_gradient_torque, "3 mu/R^5 (R x I R)",
     "not in the thesis (point-mass gravity, Eq. 5)"},
    {"gravity_gradient_force", &TermSwitches::gravity_gradient_force,
     "-(3 mu/2R^5)[(tr I - 5 Rhat.I Rhat) R + 2 I R]", "not in the thesis (point-mass gravity)"},
    {"rotational_coupling", &TermSwitches::rotational_coupling,
     "-I w' - I(w x W) - w x IW - W x Iw - w x Iw", "7.2 (a) orbital coupling dropped"},
    {"external_forces", &TermSwitches::external_forces, "F_ext - m a_ext",
     "Eqs. 74-80 kept as constant accelerations"},
}};

}  // namespace arisim
