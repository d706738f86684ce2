#include "arisim/sim/thesis_run.hpp"

#include <chrono>
#include <cmath>
#include <functional>
#include <map>

#include "arisim/aris/controller.hpp"
#include "arisim/disturbance/station_motion.hpp"
#include "arisim/error.hpp"
#include "arisim/integrate/dopri5.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/convert.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/version.hpp"

namespace arisim {
namespace {
constexpr double kTwoPi = 6.283185307179586;

// One onboard force on the rack: its point and its value in rack axes at t.
struct OnboardForce {
  Vec3 point;
  std::function<Vec3(double)> force;
};

std::vector<OnboardForce> rack_forces(const Scenario& sc) {
  std::vector<OnboardForce> out;
  const std::string& rack = sc.racks[0].name;
  for (const auto& f : sc.forces) {
    if (f.body != rack) continue;
    out.push_back({f.point, [f](double t) {
                     double mag = 0.0;
                     if (f.shape == "sine") mag = f.amplitude * std::sin(kTwoPi * f.frequency * t + f.phase);
                     else if (f.shape == "step") mag = t >= f.start ? f.amplitude : 0.0;
                     else if (f.shape == "impulse")
                       mag = (t >= f.start && t < f.start + f.duration) ? f.amplitude / f.duration : 0.0;
                     return Vec3(mag * f.direction.normalized());
                   }});
  }
  for (const auto& d : sc.disturbers) {
    if (d.body != rack) continue;
    out.push_back({d.position, [d](double t) {
                     const Vec3 ax = d.axis.normalized();
                     const Vec3 u1 = ax.unitOrthogonal(), u2 = ax.cross(u1);
                     const double ang = d.speed * t + d.phase;
                     return Vec3(d.imbalance_mass * d.eccentricity * d.speed * d.speed *
                                 (std::cos(ang) * u1 + std::sin(ang) * u2));
                   }});
  }
  return out;
}
}  // namespace

RunResult run_thesis_to_file(const Scenario& sc, const RunOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  if (sc.racks.empty()) throw InputError(sc.source_file, 0, "racks", "the thesis model needs a rack");
  // the quasi-steady specific force at equilibrium (the thesis's constants), from the full model's geometry
  OrbitalModel full(sc);
  const int rb = full.body_index(sc.racks[0].name);
  const TermBody& tb = full.bodies()[rb].term;
  const SimTK::Transform X_GF = tb.mobod.getDefaultInboardFrame();
  const Mat3 R_LR = to_eigen(X_GF.R().asMat33());
  const Vec3 p_eq = to_eigen(X_GF.p());
  const FrameState fs0 = full.orbit().at(0.0);
  const TermSwitches on = specific_force_terms(sc);
  auto dc_at = [&](const Vec3& r_R) {
    Vec3 f = -orbital_acceleration(p_eq + R_LR * r_R, Vec3::Zero(), fs0, on);
    if (r_R.isZero() && on.gravity_gradient_force)
      f -= gravity_gradient_force(R_LR * tb.inertia_B * R_LR.transpose(), p_eq, fs0) / tb.mass;
    return Vec3(R_LR.transpose() * f);
  };
  const Vec3 f_dc = dc_at(Vec3::Zero());

  // the linear model: station rotation about the station CM, as the full model moves it
  linear::ThesisOptions lo;
  lo.specific_force = sc.output.specific_force;
  const Mat3 R_SR = to_eigen(rotation_123(sc.racks[0].attitude).asMat33());
  lo.angaccel_center = Vec3(-R_SR.transpose() * sc.racks[0].position);
  const std::vector<OnboardForce> forces = rack_forces(sc);
  lo.force_point = forces.empty() ? Vec3::Zero() : forces[0].point;
  const linear::ThesisModel tm = linear::build_thesis_model(sc, 0, lo);
  const StationMotion motion(sc.station_motion);
  const Vec3 arm = -*lo.angaccel_center;  // rack CM from the station CM, rack axes

  // The linear system x' = A x + B u, y = C x + D u, whatever its origin: the
  // passive thesis model, or with ARIS on the thesis plant closed by the
  // linear ARIS controller (aris/controller.hpp).  Outputs o_a.. index
  // [accel(3), angaccel(3), relative position(3), relative rotation(3)].
  Eigen::MatrixXd A, B, C, D;
  std::function<Eigen::VectorXd(double)> input;
  int o_a, o_w, o_p, o_r;
  std::vector<double> x;
  // station interface motion at t, in rack axes at the rack CM
  auto interface = [&](double t, Vec3& pos, Vec3& rot, Vec3& vel, Vec3& w, Vec3& acc, Vec3& alpha) {
    const Kinematics3 tr = motion.translation(t), ro = motion.rotation(t);
    rot = R_SR.transpose() * ro.x;
    w = R_SR.transpose() * ro.v;
    alpha = R_SR.transpose() * ro.a;
    pos = R_SR.transpose() * tr.x + rot.cross(arm);
    vel = R_SR.transpose() * tr.v + w.cross(arm);
    acc = R_SR.transpose() * tr.a + alpha.cross(arm);
  };
  Vec3 y_pos, y_rot, y_vel, y_w, y_acc, y_alpha;
  interface(0.0, y_pos, y_rot, y_vel, y_w, y_acc, y_alpha);
  if (sc.aris && sc.aris->enabled) {
    const ArisSetup setup = build_aris_setup(sc);
    const double zeta = sc.umbilicals.empty() || !sc.umbilicals[0].damping_ratio ? 0.015 : *sc.umbilicals[0].damping_ratio;
    const aris::ArisClosedLoop cl = aris::build_closed_loop(setup.M, setup.K_umb, zeta, Vec3::Zero(),
                                                            setup.geometry.spec, setup.controller.spec);
    // loop inputs: 0-5 y'' at the rack CM (rack axes), 6-8 a force at the CM, 9-14 a CM wrench;
    // outputs: 0-5 x'' (= contact force / m), 6-11 z; states [z; z'; controller]
    A = cl.loop.A;
    B = cl.loop.B;
    C = cl.loop.C.topRows(12);
    D = cl.loop.D.topRows(12);
    o_a = 0, o_w = 3, o_p = 6, o_r = 9;
    input = [&, forces](double t) {
      Vec3 p, r, v, w, acc, alpha;
      interface(t, p, r, v, w, acc, alpha);
      Eigen::VectorXd u = Eigen::VectorXd::Zero(15);
      u.segment<3>(0) = acc;
      u.segment<3>(3) = alpha;
      for (const auto& f : forces) {
        const Vec3 F = f.force(t);
        u.segment<3>(9) += F;
        u.segment<3>(12) += f.point.cross(F);
      }
      return u;
    };
    x.assign(A.rows(), 0.0);
    for (int j = 0; j < 3; ++j) {
      x[j] = -y_pos[j];
      x[3 + j] = -y_rot[j];
      x[6 + j] = -y_vel[j];
      x[9 + j] = -y_w[j];
    }
  } else {
    // the model's input is a force at one point: one set of force columns per force point
    const int i_sa = linear::parse_input_name("station.accel.x"), i_sw = linear::parse_input_name("station.angaccel.x");
    const int i_f = linear::parse_input_name("rack.force.x");
    const int nf = static_cast<int>(forces.size()), n = static_cast<int>(tm.ss.A.rows());
    A = tm.ss.A;
    B.resize(n, 6 + 3 * nf);
    D.resize(tm.ss.D.rows(), 6 + 3 * nf);
    B.leftCols(3) = tm.ss.B.middleCols(i_sa, 3);
    B.middleCols(3, 3) = tm.ss.B.middleCols(i_sw, 3);
    D.leftCols(3) = tm.ss.D.middleCols(i_sa, 3);
    D.middleCols(3, 3) = tm.ss.D.middleCols(i_sw, 3);
    for (int k = 0; k < nf; ++k) {
      linear::ThesisOptions lf = lo;
      lf.force_point = forces[k].point;
      const linear::ThesisModel m = linear::build_thesis_model(sc, 0, lf);
      B.middleCols(6 + 3 * k, 3) = m.ss.B.middleCols(i_f, 3);
      D.middleCols(6 + 3 * k, 3) = m.ss.D.middleCols(i_f, 3);
    }
    C = tm.ss.C;
    o_a = linear::parse_output_name("rack.accel.x"), o_w = linear::parse_output_name("rack.angaccel.x");
    o_p = linear::parse_output_name("rack.pos.x"), o_r = linear::parse_output_name("rack.rot.x");
    input = [&, forces, nf](double t) {
      Eigen::VectorXd u(6 + 3 * nf);
      u.segment<3>(0) = motion.translation(t).a;
      u.segment<3>(3) = motion.rotation(t).a;
      for (int k = 0; k < nf; ++k) u.segment<3>(6 + 3 * k) = forces[k].force(t);
      return u;
    };
    // initial state: the rack at rest in LVLH at equilibrium, as the full model
    // starts it, while the station may already move (z = x - y, so z(0) = -y(0))
    x.assign(n, 0.0);
    const std::map<std::string, Vec3> init = {{"y.pos", y_pos}, {"y.rot", y_rot}, {"y.vel", y_vel}, {"y.angvel", y_w},
                                              {"z.pos", -y_pos}, {"z.rot", -y_rot}, {"z.vel", -y_vel},
                                              {"z.angvel", -y_w}};
    for (int i = 0; i < n; ++i) {
      const std::string& name = tm.ss.states[i];
      const auto it = init.find(name.substr(0, name.rfind('.')));
      if (it != init.end()) x[i] = it->second[name.back() - 'x'];
    }
  }
  const int n = static_cast<int>(A.rows());
  auto rhs = [&](double t, const std::vector<double>& xs, std::vector<double>& dx) {
    Eigen::Map<const Eigen::VectorXd> xv(xs.data(), n);
    const Eigen::VectorXd d = A * xv + B * input(t);
    dx.assign(d.data(), d.data() + n);
  };
  auto outputs = [&](double t, const std::vector<double>& xs) {
    Eigen::Map<const Eigen::VectorXd> xv(xs.data(), n);
    return Eigen::VectorXd(C * xv + D * input(t));
  };
  // tolerances: positions on length_scale, velocities on length_scale / time_scale
  // (the controller's states, with ARIS, on the position scale)
  const auto& is = sc.integrator;
  std::vector<double> atol(n, is.accuracy * is.length_scale);
  for (int i = 6; i < std::min(n, 12); ++i) atol[i] /= is.time_scale;

  Recorder rec(opt.output_path, recorder_info(sc, "thesis"), sc.output.chunk);
  rec.set_attribute("/", "specific_force_mode", sc.output.specific_force);
  const std::string g = "/" + sc.racks[0].name;
  const int id_t = rec.add_series("/time", 1, "s", "", "simulation time since the start of the run");
  const int id_f = rec.add_series(g + "/specific_force_cm", 3, "m/s^2", "body",
                                  "specific force at the CM, thesis model (Eq. 73) + quasi-steady constants");
  const int id_w = rec.add_series(g + "/angular_acceleration", 3, "rad/s^2", "body", "angular acceleration, thesis model");
  const int id_p = rec.add_series(g + "/relative_position", 3, "m", "body",
                                  "CM displacement relative to the station interface, thesis model");
  const int id_r = rec.add_series(g + "/relative_rotation", 3, "rad", "body", "small rotation relative to the station");
  std::vector<std::pair<int, Vec3>> pts;
  std::vector<Vec3> pts_dc;
  for (const auto& p : sc.points) {
    if (p.body != sc.racks[0].name) continue;
    pts.push_back({rec.add_series("/points/" + p.name + "/specific_force", 3, "m/s^2", "body:" + p.body,
                                  "specific force at the point, thesis model: f_CM + alpha x r"),
                   p.position});
    pts_dc.push_back(dc_at(p.position) - f_dc);
  }
  auto write = [&](double t, const std::vector<double>& x) {
    const Eigen::VectorXd y = outputs(t, x);
    const Vec3 f = Vec3(y.segment<3>(o_a)) + f_dc, w = y.segment<3>(o_w);
    rec.append(id_t, &t);
    rec.append(id_f, f.data());
    rec.append(id_w, w.data());
    const Vec3 pz = y.segment<3>(o_p), rz = y.segment<3>(o_r);
    rec.append(id_p, pz.data());
    rec.append(id_r, rz.data());
    for (size_t k = 0; k < pts.size(); ++k) {
      const Vec3 fp = f + w.cross(pts[k].second) + pts_dc[k];
      rec.append(pts[k].first, fp.data());
    }
  };
  Dopri5 ode(rhs, atol, is.accuracy, is.max_step);
  std::vector<double> xi;
  ode.reset(0.0, x);
  ode.set_limit(sc.duration);
  const double dt = 1.0 / sc.output.rate;
  const long n_out = static_cast<long>(std::floor(sc.duration / dt + 1e-9));
  RunResult res;
  try {
    write(0.0, x);
    long k = 1;
    while (k <= n_out) {
      if (g_stop_signal.load()) throw RunError("interrupted by signal at t = " + std::to_string(ode.t()) + " s");
      ode.step();
      while (k <= n_out && k * dt <= ode.t() + 1e-12) {
        ode.interpolate(k * dt, xi);
        write(k * dt, xi);
        ++k;
      }
    }
    res.stats.samples = n_out + 1;
    res.stats.steps = ode.steps();
    res.stats.evaluations = ode.evaluations();
    res.stats.t_end = ode.t();
  } catch (const std::exception& e) {
    rec.finish(false, std::string("incomplete: ") + e.what());
    throw;
  }
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.complete = true;
  res.status = "complete: thesis model, " + std::to_string(res.stats.samples) + " samples";
  rec.finish(true, res.status);
  return res;
}

}  // namespace arisim
