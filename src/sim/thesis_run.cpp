#include "arisim/sim/thesis_run.hpp"

#include <chrono>
#include <cmath>
#include <map>

#include "arisim/disturbance/station_motion.hpp"
#include "arisim/error.hpp"
#include "arisim/integrate/dopri5.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/linear/thesis_model.hpp"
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
  const TermSwitches on = sc.output.specific_force == "kinematic" ? TermSwitches{} : sc.terms;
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
  const linear::StateSpace& ss = tm.ss;
  // one set of force columns per force point (the model's input is a force at one point)
  std::vector<Eigen::MatrixXd> Bf, Df;
  const int i_sa = linear::parse_input_name("station.accel.x"), i_sw = linear::parse_input_name("station.angaccel.x");
  const int i_f = linear::parse_input_name("rack.force.x");
  for (const auto& f : forces) {
    linear::ThesisOptions lf = lo;
    lf.force_point = f.point;
    const linear::ThesisModel m = linear::build_thesis_model(sc, 0, lf);
    Bf.push_back(m.ss.B.middleCols(i_f, 3));
    Df.push_back(m.ss.D.middleCols(i_f, 3));
  }
  const int o_a = linear::parse_output_name("rack.accel.x"), o_w = linear::parse_output_name("rack.angaccel.x");
  const int o_p = linear::parse_output_name("rack.pos.x"), o_r = linear::parse_output_name("rack.rot.x");

  const StationMotion motion(sc.station_motion);
  const int n = static_cast<int>(ss.A.rows());
  auto inputs = [&](double t, Eigen::VectorXd& u, std::vector<Vec3>& fv) {
    u = Eigen::VectorXd::Zero(ss.B.cols());
    u.segment<3>(i_sa) = motion.translation(t).a;
    u.segment<3>(i_sw) = motion.rotation(t).a;
    fv.resize(forces.size());
    for (size_t k = 0; k < forces.size(); ++k) fv[k] = forces[k].force(t);
  };
  Eigen::VectorXd u;
  std::vector<Vec3> fv;
  auto rhs = [&](double t, const std::vector<double>& x, std::vector<double>& dx) {
    inputs(t, u, fv);
    Eigen::Map<const Eigen::VectorXd> xv(x.data(), n);
    Eigen::VectorXd d = ss.A * xv;
    for (int j = 0; j < 6; ++j) d += ss.B.col(j) * u[j];
    for (size_t k = 0; k < forces.size(); ++k) d += Bf[k] * fv[k];
    dx.assign(d.data(), d.data() + n);
  };
  auto outputs = [&](double t, const std::vector<double>& x) {
    inputs(t, u, fv);
    Eigen::Map<const Eigen::VectorXd> xv(x.data(), n);
    Eigen::VectorXd y = ss.C * xv;
    for (int j = 0; j < 6; ++j) y += ss.D.col(j) * u[j];
    for (size_t k = 0; k < forces.size(); ++k) y += Df[k] * fv[k];
    return y;
  };
  // tolerances: positions on length_scale, velocities on length_scale / time_scale
  const auto& is = sc.integrator;
  std::vector<double> atol(n, is.accuracy * is.length_scale);
  for (int i = 0; i < n; ++i)
    if (ss.states[i].find("vel") != std::string::npos) atol[i] /= is.time_scale;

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
  // initial state: the rack at rest in LVLH at equilibrium, as the full model
  // starts it, while the station may already move (z = x - y, so z(0) = -y(0))
  std::vector<double> x(n, 0.0), xi;
  {
    const Kinematics3 tr = motion.translation(0.0), rot = motion.rotation(0.0);
    const Vec3 w_R = R_SR.transpose() * rot.v, th_R = R_SR.transpose() * rot.x;
    const Vec3 arm = -*lo.angaccel_center;  // rack CM from the rotation centre, rack axes
    const Vec3 y_pos = R_SR.transpose() * tr.x + th_R.cross(arm), y_vel = R_SR.transpose() * tr.v + w_R.cross(arm);
    const std::map<std::string, Vec3> init = {{"y.pos", y_pos}, {"y.rot", th_R}, {"y.vel", y_vel}, {"y.angvel", w_R},
                                              {"z.pos", -y_pos}, {"z.rot", -th_R}, {"z.vel", -y_vel},
                                              {"z.angvel", -w_R}};
    for (int i = 0; i < n; ++i) {
      const std::string& name = ss.states[i];
      const auto dot = name.rfind('.');
      const auto it = init.find(name.substr(0, dot));
      if (it != init.end()) x[i] = it->second["xyz"[0] == name.back() ? 0 : (name.back() == 'y' ? 1 : 2)];
    }
  }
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
