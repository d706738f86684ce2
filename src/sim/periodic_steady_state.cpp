// Periodic steady state by shooting; see include/arisim/sim/periodic_steady_state.hpp.
#include "arisim/sim/periodic_steady_state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "arisim/aris/discretize.hpp"
#include "arisim/error.hpp"
#include "arisim/json/json.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/units/format.hpp"

namespace arisim {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
// A singular value of M - I below this fraction of the largest is a neutral
// direction (a free station's orbital drift), left where it starts.
constexpr double kNeutral = 1e-7;

std::string num(double v) { return units::shortest_text(v); }

[[noreturn]] void refuse(const Scenario& sc, const std::string& key, const std::string& why) {
  throw InputError(sc.source_file, 0, key,
                   why + "; no periodic steady state to start from: run without --steady and discard the start-up "
                         "transient instead (terms --discard; about five time constants of the slowest mode)");
}

// The envelope of an excitation that must be on from t = 0.
void require_on_from_start(const Scenario& sc, const std::string& key, double start, double ramp) {
  if (start > 0.0 || ramp > 0.0)
    refuse(sc, key,
           "starts at " + num(start) + " s and ramps over " + num(ramp) + " s: the forcing is periodic only from t = " +
               num(start + ramp) + " s (set start: 0 s and ramp: 0 s for a steady state from t = 0)");
}

// The smallest T <= max_period with f T a whole number for every f.
double common_period(const Scenario& sc, const std::vector<double>& f, double max_period) {
  const double fmin = *std::min_element(f.begin(), f.end());
  for (long k = 1;; ++k) {
    const double T = k / fmin;
    if (T > max_period * (1.0 + 1e-12) || k > 1000000) break;
    bool ok = true;
    for (double fi : f) {
      const double c = fi * T;
      ok = ok && std::abs(c - std::round(c)) <= 1e-9 * std::max(1.0, c);
    }
    if (ok) return T;
  }
  std::string list;
  for (double fi : f) list += (list.empty() ? "" : ", ") + num(fi) + " Hz";
  refuse(sc, "disturbances", "the forcing lines (" + list + ") have no common period up to " + num(max_period) +
                                 " s (incommensurate frequencies)");
}

// Reordered DOF k (0-2 translation, 3-5 rotation) -> the Free mobilizer's q/u
// index (q = [angles; translation], u likewise), as linear/linearize_full.cpp.
int mob_index(int k) { return k < 3 ? 3 + k : k - 3; }

// The pseudo-inverse of J, in the variables scaled by d (each unknown's
// integrator tolerance, so that mixed units compare), with singular values
// below kNeutral * the largest dropped; *dropped receives their number.
Eigen::MatrixXd neutral_pinv(const Eigen::MatrixXd& J0, const Eigen::VectorXd& d, int* dropped) {
  const Eigen::MatrixXd J = d.cwiseInverse().asDiagonal() * J0 * d.asDiagonal();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  Eigen::VectorXd inv = Eigen::VectorXd::Zero(s.size());
  int k = 0;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (s(i) > kNeutral * s(0)) inv(i) = 1.0 / s(i);
    else ++k;
  }
  if (dropped) *dropped = k;
  return d.asDiagonal() * (svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose()) * d.cwiseInverse().asDiagonal();
}

struct Group {
  std::string name, unit;
  std::vector<int> members;  // indices into the unknowns
};

}  // namespace

ForcingPeriod forcing_period(const Scenario& sc, double max_period, double constant_period) {
  ForcingPeriod fp;
  if (sc.orbit.eccentricity > 0.0)
    refuse(sc, "orbit.eccentricity",
           "an eccentric orbit (e = " + num(sc.orbit.eccentricity) +
               ") changes the orbital terms over the orbit, whose period is not the forcing's");
  const auto& sm = sc.station_motion;
  if (!sm.random.empty()) refuse(sc, "disturbances.station.random", "a random PSD input is not periodic");
  if (sm.csv) refuse(sc, "disturbances.station.csv", "a measured (CSV) input is not periodic");
  for (size_t i = 0; i < sm.sines.size(); ++i) {
    const SineSpec& s = sm.sines[i];
    if (s.amplitude == 0.0) continue;
    require_on_from_start(sc, "disturbances.station.sines[" + std::to_string(i) + "]", s.start, s.ramp);
    fp.frequencies.push_back(s.frequency);
  }
  for (size_t i = 0; i < sc.forces.size(); ++i) {
    const PointForceSpec& f = sc.forces[i];
    const std::string key = "disturbances.forces[" + std::to_string(i) + "]";
    bool harmonic = false;  // harmonics: lines at (k+1) frequency, the period that of the fundamental
    for (const ForceHarmonicSpec& h : f.harmonics) harmonic = harmonic || h.amplitude != 0.0;
    if (f.shape == ForceShape::Harmonics ? !harmonic : f.amplitude == 0.0) continue;
    if (f.shape == ForceShape::Impulse) refuse(sc, key, "an impulse is not periodic");
    require_on_from_start(sc, key, f.start, f.ramp);
    if (f.shape == ForceShape::Sine || f.shape == ForceShape::Harmonics)
      fp.frequencies.push_back(f.frequency);  // a step on from t = 0 is constant
  }
  for (size_t i = 0; i < sc.disturbers.size(); ++i) {
    const DisturberSpec& d = sc.disturbers[i];
    if (d.speed == 0.0 || d.imbalance_mass * d.eccentricity == 0.0) continue;  // balanced: time-invariant
    require_on_from_start(sc, "disturbers[" + std::to_string(i) + "]", d.start, d.ramp);
    fp.frequencies.push_back(std::abs(d.speed) / kTwoPi);
  }
  for (const auto& a : sc.aris) {
    if (!a.enabled) continue;
    if (a.controller.sample_rate > 0.0)
      refuse(sc, "aris.controller.sample_rate",
             "a sampled (discrete) ARIS controller on rack '" + a.rack + "' is not handled by the steady-state search");
    if (a.accelerometers.noise_density > 0.0)
      refuse(sc, "aris.sensors.accelerometers.noise_density", "accelerometer noise on rack '" + a.rack + "' is random");
  }
  fp.constant = fp.frequencies.empty();
  fp.period = fp.constant ? constant_period : common_period(sc, fp.frequencies, max_period);
  return fp;
}

Eigen::VectorXd linear_periodic_start(const std::function<Eigen::VectorXd(const Eigen::VectorXd&)>& P,
                                      const Eigen::MatrixXd& M, const Eigen::VectorXd& x0,
                                      const std::vector<bool>& fixed, double* residual) {
  std::vector<int> v;
  for (int i = 0; i < static_cast<int>(x0.size()); ++i)
    if (!fixed[i]) v.push_back(i);
  const int nv = static_cast<int>(v.size());
  Eigen::MatrixXd J(nv, nv);
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < nv; ++j) J(i, j) = M(v[i], v[j]) - (i == j ? 1.0 : 0.0);
  const Eigen::MatrixXd Jinv = neutral_pinv(J, Eigen::VectorXd::Ones(nv), nullptr);
  Eigen::VectorXd x = x0;
  auto res = [&](const Eigen::VectorXd& xs) {
    const Eigen::VectorXd d = P(xs) - xs;
    Eigen::VectorXd r(nv);
    for (int i = 0; i < nv; ++i) r(i) = d(v[i]);
    return r;
  };
  // an affine map is solved by one step; a second refines the rounding
  for (int it = 0; it < 2; ++it) {
    const Eigen::VectorXd dv = -Jinv * res(x);
    for (int i = 0; i < nv; ++i) x(v[i]) += dv(i);
  }
  if (residual) *residual = nv ? res(x).cwiseAbs().maxCoeff() : 0.0;
  return x;
}

PeriodicSteadyState periodic_steady_state(const Scenario& sc, const SteadyStateOptions& opt, const ModelStart& start) {
  const auto wall0 = std::chrono::steady_clock::now();
  forcing_period(sc, opt.max_period);  // refuses before the model is built
  if (sc.racks.empty()) throw InputError(sc.source_file, 0, "racks", "the steady-state search needs a rack");
  const OrbitalModel model(sc, start);
  PeriodicSteadyState out = periodic_steady_state(model, opt);
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

PeriodicSteadyState periodic_steady_state(const OrbitalModel& model, const SteadyStateOptions& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  const Scenario& sc = model.scenario();
  PeriodicSteadyState out;
  const ForcingPeriod fp = forcing_period(sc, opt.max_period);
  const double T = fp.period;
  out.period = T;
  if (fp.constant)
    out.notes.push_back("constant forcing: the steady state is a fixed point; the map is taken over T = " + num(T) + " s");
  if (sc.station.external_force.squaredNorm() > 0.0 && sc.terms.external_forces)
    out.notes.push_back("the external force makes the reference orbit decay slowly: its terms are taken as they are "
                        "over the first period (the change over one period is neglected)");
  if (sc.racks.empty()) throw InputError(sc.source_file, 0, "racks", "the steady-state search needs a rack");
  const SimTK::State& s0 = model.initial_state();
  const int nq = s0.getNQ();
  // --- the linearisation (the Jacobian) and the unknowns it names
  linear::FullLinearOptions lo;
  lo.prescribe_free_station = false;
  const linear::FullLinearModel lin = linear::linearize_full(sc, lo);
  std::vector<int> li, yi;  // unknown k: its linear-state index and its Y index
  std::vector<Group> groups;
  const int n = lin.n_mech;
  const char* part[4] = {"position", "rotation", "velocity", "angular velocity"};
  const char* unit[4] = {"m", "rad", "m/s", "rad/s"};
  for (int b = 0; b < n / 6; ++b) {
    const std::string name = lin.dofs[6 * b].substr(0, lin.dofs[6 * b].rfind('.'));
    const int bi = model.body_index(name);
    if (bi < 0) throw RunError("steady state: no body '" + name + "' in the model");
    const auto& mb = model.bodies()[bi].term.mobod;
    const int q0 = mb.getFirstQIndex(s0), u0 = mb.getFirstUIndex(s0);
    for (int g = 0; g < 4; ++g) {
      Group gr{name + " " + part[g], unit[g], {}};
      for (int k = 0; k < 3; ++k) {
        const int kk = (g % 2) * 3 + k;  // reordered DOF: translation first
        gr.members.push_back(static_cast<int>(li.size()));
        li.push_back((g < 2 ? 0 : n) + 6 * b + kk);
        yi.push_back(g < 2 ? q0 + mob_index(kk) : nq + u0 + mob_index(kk));
      }
      groups.push_back(gr);
    }
  }
  for (const auto& c : lin.controllers) {
    const ArisForceImpl* a = model.aris(c.rack);
    if (!a || a->controller_states() != c.states) throw RunError("steady state: controller layout of rack '" + c.rack + "' differs");
    Group gr{"aris " + c.rack + " controller", "controller units", {}};
    const int z0 = a->y_start(s0);
    for (int i = 0; i < c.states; ++i) {
      gr.members.push_back(static_cast<int>(li.size()));
      li.push_back(c.start + i);
      yi.push_back(z0 + i);
    }
    groups.push_back(gr);
  }
  // a flexible station's modal coordinates [eta; eta'] (the z states of StationModesForce)
  if (lin.modal_states > 0) {
    const StationModesForce* md = model.station_modes();
    if (!md || 2 * md->modes() != lin.modal_states) throw RunError("steady state: the station's modal layout differs");
    const int nm = md->modes(), z0 = md->y_start(s0);
    for (int g = 0; g < 2; ++g) {
      Group gr{g == 0 ? "station modes eta" : "station modes eta_dot", g == 0 ? "kg^(1/2) m" : "kg^(1/2) m/s", {}};
      for (int i = 0; i < nm; ++i) {
        gr.members.push_back(static_cast<int>(li.size()));
        li.push_back(lin.modal_start + g * nm + i);
        yi.push_back(z0 + g * nm + i);
      }
      groups.push_back(gr);
    }
  }
  const int nv = static_cast<int>(li.size());
  out.unknowns = nv;
  // --- the monodromy of the linear part over one period, M = expm(A T), and (M - I)^+
  Eigen::MatrixXd A(nv, nv);
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < nv; ++j) A(i, j) = lin.ss.A(li[i], li[j]);
  const Eigen::MatrixXd M = aris::zoh(A, Eigen::MatrixXd::Zero(nv, 1), T).Ad;
  int neutral = 0;
  Simulator sim(model);
  const std::vector<double>& atol = sim.absolute_tolerances();
  Eigen::VectorXd dscale(nv);
  for (int k = 0; k < nv; ++k) dscale(k) = atol[yi[k]];
  const Eigen::MatrixXd Jinv = neutral_pinv(M - Eigen::MatrixXd::Identity(nv, nv), dscale, &neutral);
  if (neutral > 0)
    out.notes.push_back(std::to_string(neutral) + " neutral direction" + (neutral == 1 ? "" : "s") +
                        " of the one-period map (M - I singular: a free station's orbital drift) left at the start");
  // the rotors: angle after one period = angle at the start + Omega T
  struct Rotor {
    std::string name;
    int q = 0;
    double omega = 0.0;
  };
  std::vector<Rotor> rotors;
  for (const auto& b : model.bodies())
    if (b.kind == "rotor" && b.disturber >= 0 &&
        sc.disturbers[b.disturber].imbalance_mass * sc.disturbers[b.disturber].eccentricity != 0.0)
      rotors.push_back({b.name, static_cast<int>(b.term.mobod.getFirstQIndex(s0)), sc.disturbers[b.disturber].speed});

  // --- the one-period map of the full nonlinear model
  const double dt_out = opt.on_sample && opt.sample_interval > 0.0 ? opt.sample_interval : T;
  int evaluation = 0;
  auto P = [&](const std::vector<double>& y) {
    RestartPoint rp;
    rp.t = 0.0;
    rp.y = y;
    rp.next_sample = 1;
    sim.resume_from(rp);
    std::vector<double> yT;
    if (opt.on_sample) opt.on_sample(evaluation, 0.0, y);
    sim.run(T, dt_out, [&](const Sample& s) {
      const SimTK::Vector& Y = s.raw_state().getY();
      if (opt.on_sample) opt.on_sample(evaluation, s.time(), std::vector<double>(&Y[0], &Y[0] + Y.size()));
      if (std::abs(s.time() - T) <= 1e-9 * T) yT.assign(&Y[0], &Y[0] + Y.size());
    });
    ++evaluation;
    if (yT.size() != y.size()) throw RunError("steady state: the one-period run ended without its end state");
    return yT;
  };
  std::vector<double> y(&s0.getY()[0], &s0.getY()[0] + s0.getNY());
  std::vector<double> best_y = y;
  double best = INFINITY, prev = INFINITY;
  std::vector<StateGroupResidual> best_groups;
  for (int it = 0;; ++it) {
    const std::vector<double> yT = P(y);
    Eigen::VectorXd r(nv);
    for (int k = 0; k < nv; ++k) r(k) = yT[yi[k]] - y[yi[k]];
    // per group: the residual, its scale and the tolerance test
    std::vector<StateGroupResidual> gres;
    double worst = 0.0, worst_rel = 0.0;  // worst: residual / tolerance
    for (const Group& g : groups) {
      StateGroupResidual s{g.name, g.unit, 0.0, 0.0, 0.0};
      for (int k : g.members) {
        s.absolute = std::max(s.absolute, std::abs(r(k)));
        s.scale = std::max({s.scale, std::abs(y[yi[k]]), std::abs(yT[yi[k]]), atol[yi[k]]});
      }
      for (int k : g.members)
        worst = std::max(worst, std::abs(r(k)) / std::max({opt.rel_tol * s.scale, opt.abs_factor * atol[yi[k]], 1e-300}));
      s.relative = s.scale > 0.0 ? s.absolute / s.scale : 0.0;
      worst_rel = std::max(worst_rel, s.relative);
      gres.push_back(s);
    }
    for (const Rotor& ro : rotors) {
      const double d = yT[ro.q] - y[ro.q] - ro.omega * T;
      const double a = std::abs(d - kTwoPi * std::round(d / kTwoPi));
      gres.push_back({ro.name + " angle - Omega T", "rad", a, std::abs(ro.omega * T), a / std::max(std::abs(ro.omega * T), 1e-300)});
    }
    out.history.push_back(worst_rel);
    if (worst < best) {
      best = worst;
      best_y = y;
      out.evaluation = it;
      best_groups = gres;
    }
    // stop: out of steps, or no longer improving by half (the map's noise
    // floor), or (stop_when_converged) within the tolerance
    const bool done = opt.stop_when_converged && worst <= 1.0;
    if (done || worst == 0.0 || it >= opt.max_iterations || worst > 0.5 * prev) {
      out.converged = best <= 1.0;
      break;
    }
    prev = worst;
    const Eigen::VectorXd dv = -Jinv * r;
    for (int k = 0; k < nv; ++k) y[yi[k]] += dv(k);
    ++out.iterations;
  }
  out.y = best_y;
  out.groups = best_groups;
  for (const auto& g : out.groups) {
    out.residual_absolute = std::max(out.residual_absolute, g.absolute);
    out.residual_relative = std::max(out.residual_relative, g.relative);
  }
  if (!out.converged)
    out.notes.push_back("not converged to the tolerance (largest residual " + num(best) +
                        " times it): the integrator's accuracy limits the map; tighten integrator.accuracy");
  out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return out;
}

std::string PeriodicSteadyState::summary() const {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "periodic steady state: T = %.6g s, %d Newton step%s, %s; residual |P(x)-x| %.3g relative (largest "
                "group), %d states solved, %.3g s wall",
                period, iterations, iterations == 1 ? "" : "s", converged ? "converged" : "NOT converged",
                residual_relative, unknowns, wall_seconds);
  std::string s = buf;
  for (const auto& g : groups) {
    std::snprintf(buf, sizeof buf, "\n  %-34s residual %.3e %s (%.3e relative to %.3e %s)", g.name.c_str(),
                  g.absolute, g.unit.c_str(), g.relative, g.scale, g.unit.c_str());
    s += buf;
  }
  for (const auto& n : notes) s += "\n  note: " + n;
  return s;
}

std::string PeriodicSteadyState::json() const {
  json::Json o;
  o["period_s"] = period;
  o["iterations"] = iterations;
  o["converged"] = converged;
  o["unknowns"] = unknowns;
  o["residual_relative"] = residual_relative;
  o["residual_absolute"] = residual_absolute;
  o["history_relative"] = json::array(history);
  json::Json g = json::Json::array();
  for (const auto& r : groups) {
    json::Json j;
    j["name"] = r.name;
    j["unit"] = r.unit;
    j["absolute"] = r.absolute;
    j["scale"] = r.scale;
    j["relative"] = r.relative;
    g.push_back(std::move(j));
  }
  o["groups"] = std::move(g);
  o["notes"] = notes;
  o["wall_s"] = wall_seconds;
  return json::line(o);
}

void write_steady_state_attributes(Recorder& rec, const PeriodicSteadyState& st) {
  rec.set_attribute("/", "steady_state_period", st.period);
  rec.set_attribute("/", "steady_state_iterations", static_cast<double>(st.iterations));
  rec.set_attribute("/", "steady_state_converged", st.converged ? 1.0 : 0.0);
  rec.set_attribute("/", "steady_state_residual_relative", st.residual_relative);
  rec.set_attribute("/", "steady_state_residual_absolute", st.residual_absolute);
  rec.set_attribute("/", "steady_state", st.json());
}

}  // namespace arisim
