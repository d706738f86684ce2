// RME flight comparison; see include/arisim/analysis/rme.hpp and docs/aris.md
// "RME comparison".
#include "arisim/analysis/rme.hpp"
#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/analysis/parallel.hpp"

#include <cmath>
#include <limits>
#include <mutex>

#include "arisim/aris/controller.hpp"
#include "arisim/disturbance/station_motion.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/error.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"

namespace arisim::analysis {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kTwoPi = 6.283185307179586;

double db(double m) { return 20.0 * std::log10(m); }

double rms_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  int n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (std::isfinite(a[i]) && std::isfinite(b[i])) s += (a[i] - b[i]) * (a[i] - b[i]), ++n;
  return n ? std::sqrt(s / n) : kNaN;
}

const RackSpec& rack_of(const Scenario& sc, int ri) {
  if (ri < 0 || ri >= static_cast<int>(sc.racks.size()))
    throw InputError(sc.source_file, 0, "racks", "no rack index " + std::to_string(ri));
  return sc.racks[ri];
}

// The rack's umbilicals with their CM stiffness and amplitude laws.
struct UmbAtCm {
  Mat6 K_point;
  Vec3 point;
  std::optional<AmplitudeLaw> law;
};
std::vector<UmbAtCm> rack_umbilicals(const Scenario& sc, const std::string& rack) {
  std::vector<UmbAtCm> out;
  for (const auto& u : sc.umbilicals) {
    if (u.rack != rack) continue;
    UmbAtCm e{u.stiffness, u.point, std::nullopt};
    if (u.amplitude_dependence) e.law = make_amplitude_law(u.stiffness, *u.amplitude_dependence);
    out.push_back(e);
  }
  return out;
}

Mat6 umbilical_sum(const std::vector<UmbAtCm>& us, const std::vector<Vec6>* amp, bool small) {
  Mat6 k = Mat6::Zero();
  for (size_t i = 0; i < us.size(); ++i) {
    Mat6 kp = us[i].K_point;
    if (us[i].law) {
      if (small) kp = us[i].law->small_motion_stiffness(kp);
      else if (amp) kp = us[i].law->effective_stiffness(kp, (*amp)[i]);
    }
    k += transfer_to_origin(kp, us[i].point);
  }
  return k;
}
}  // namespace

RmeBandScheme rme_band_scheme() {
  RmeBandScheme b;
  double wtob13 = 6.0;
  for (int i = 0; i < 12; ++i) wtob13 /= 2.0;
  const double p0 = std::log10(wtob13), p1 = std::log10(6.0);
  const int n = 13 * 3 - 2;  // 37 border points
  for (int i = 0; i < n; ++i) b.edges_hz.push_back(std::pow(10.0, p0 + (p1 - p0) * i / (n - 1)));
  for (int i = 0; i + 1 < n; ++i) b.centers_hz.push_back(0.5 * (b.edges_hz[i] + b.edges_hz[i + 1]));
  return b;
}

std::vector<double> rme_grid_hz() {
  std::vector<double> f;
  for (int i = 0; i < 150; ++i) f.push_back(std::pow(10.0, -3.0 + 5.0 * i / 149.0) / 6.28);
  return f;
}

RmeBandAverage rme_band_average(const RmeBandScheme& b, const std::vector<double>& f, const std::vector<double>& mag) {
  const size_t nb = b.centers_hz.size();
  RmeBandAverage r;
  r.mean.assign(nb, 0.0);
  r.count.assign(nb, 0);
  for (size_t i = 0; i < f.size(); ++i)
    for (size_t j = 0; j < nb; ++j)
      if (f[i] >= b.edges_hz[j] && f[i] <= b.edges_hz[j + 1]) r.mean[j] += mag[i], ++r.count[j];
  for (size_t j = 0; j < nb; ++j) r.mean[j] = r.count[j] ? r.mean[j] / r.count[j] : kNaN;
  return r;
}

const std::array<std::array<double, 15>, 3>& rme_flight_db() {
  // Thesis code (after SIM_RME): gnx "page 126", gny "page 127", gnz "pg. 128".
  // OCR: gny's decimals are printed with '-' for '.', gnz is garbled; the
  // reading in docs/thesis-numbers.md is used, z entries 5, 6, 8, 10, 12, 15 +-1 dB.
  static const std::array<std::array<double, 15>, 3> t = {{
      {-6.25, -8.74, -8.125, -12.5, -13.75, -16.9, -18.8, -18.8, -22, -22.5, -25, -27.5, -28.1, -28.8, -30.6},
      {-6.5, -9.4, -11.8, -13.5, -14.7, -16.3, -17.6, -21.2, -22.9, -24.1, -22.4, -24.7, -31.8, -29.4, -30.6},
      {-8.75, -6.25, -8.1, -8.8, -12.5, -13.5, -16.3, -16.3, -17.3, -17.0, -18.1, -21.3, -23.8, -22.0, -23.5},
  }};
  return t;
}

ThesisClosedLoop thesis_closed_loop(const Scenario& sc, const ClosedLoopOptions& o) {
  rack_of(sc, o.rack_index);
  linear::ThesisOptions to;
  to.force_point = o.force_point;
  to.angaccel_center = o.angaccel_center;
  return linear::thesis_closed_loop(sc, o.rack_index, to, o.K_umb_plant);
}

Scenario without_amplitude_dependence(const Scenario& sc) {
  Scenario s = sc;
  for (auto& u : s.umbilicals) u.amplitude_dependence.reset();
  return s;
}

ThesisClosedLoop amplitude_closed_loop(const Scenario& sc, const ClosedLoopOptions& base, int axis, double f_hz,
                                       double a, int iterations) {
  const RackSpec& rk = rack_of(sc, base.rack_index);
  const auto us = rack_umbilicals(sc, rk.name);
  std::vector<Vec6> amp(us.size(), Vec6::Zero());
  ClosedLoopOptions o = base;
  ThesisClosedLoop cl;
  for (int it = 0; it <= iterations; ++it) {
    o.K_umb_plant = umbilical_sum(us, &amp, false);
    cl = thesis_closed_loop(sc, o);
    if (it == iterations) break;
    const linear::FreqRespSolver solver(cl.ss);
    const Eigen::VectorXcd h = solver.evaluate_input(f_hz, axis);  // outputs: 6-8 rack.pos, 9-11 rack.rot
    const Eigen::Vector3cd zt = h.segment<3>(6), zr = h.segment<3>(9);
    double change = 0.0;
    for (size_t i = 0; i < us.size(); ++i) {
      if (!us[i].law) continue;
      const Eigen::Vector3cd dp = zt + zr.cross(us[i].point.cast<std::complex<double>>());
      Vec6 next;
      for (int c = 0; c < 3; ++c) next[c] = a * std::abs(dp[c]), next[3 + c] = a * std::abs(zr[c]);
      // relaxed update: the describing-function stiffness falls with A, so a
      // plain update can oscillate about the fixed point
      const Vec6 upd = it == 0 ? next : Vec6(0.5 * (amp[i] + next));
      change = std::max(change, ((upd - amp[i]).array().abs() / (upd.array().abs() + 1e-30)).maxCoeff());
      amp[i] = upd;
    }
    if (change < 1e-6) {
      o.K_umb_plant = umbilical_sum(us, &amp, false);
      cl = thesis_closed_loop(sc, o);
      break;
    }
  }
  return cl;
}

std::vector<linear::SineDwellPoint> aris_sine_dwell(const Scenario& sc, int axis, const std::vector<double>& f_hz,
                                                    double amplitude, const StartLoop& start, const RmeOptions& o) {
  Scenario base = sc;
  base.integrator.max_step = o.max_step;
  const std::string rack_name = rack_of(base, o.rack_index).name;
  linear::FullLinearOptions lo;
  lo.rack_index = o.rack_index;
  linear::SineOptions so;
  so.amplitude = amplitude;
  if (o.steady) {  // the start is the periodic steady state: nothing to settle
    use_periodic_steady_state(so);
    so.min_fit_time = o.steady_fit_min;
  } else {
    so.settle_time = o.settle_min;
    so.min_settle_periods = 1;
    so.min_fit_time = o.fit_min;
  }
  so.samples_per_period = o.samples_per_period;
  // steady-state start: state = Im(X a e^{jwt}) at t = 0, X = (jw - A)^-1 B e_axis,
  // the loop's states [z (pos, rot, vel, angvel); the controller's]
  so.start = [&](Scenario& s, ModelStart& ms, double f, double a) {
    const aris::Lti L = start(f);
    Eigen::MatrixXcd Mj = -L.A.cast<std::complex<double>>();
    Mj.diagonal().array() += std::complex<double>(0.0, kTwoPi * f);
    const Eigen::VectorXcd X = Mj.partialPivLu().solve(L.B.col(axis).cast<std::complex<double>>());
    const Eigen::VectorXd x0 = a * X.imag();
    const int nx = static_cast<int>(L.A.rows());
    const StationMotion sm(s.station_motion);
    const auto y0 = sm.translation(0.0);
    RackSpec& rk = s.racks[o.rack_index];
    rk.initial_offset = x0.segment<3>(0) + y0.x;
    rk.initial_rotation = x0.segment<3>(3);
    rk.initial_velocity = x0.segment<3>(6) + y0.v;
    rk.initial_angular_velocity = x0.segment<3>(9);
    if (find_aris(s, rack_name)) ms.aris_states[rack_name].assign(x0.data() + 12, x0.data() + nx);
  };
  if (o.progress)
    so.on_point = [&](const linear::SineDwellPoint& p) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "sine dwell axis %c, %.4g Hz: %.3f dB (fit residual %.1e)", "xyz"[axis],
                    p.frequency_hz, db(std::abs(p.h)), p.residual_rel);
      o.progress(buf);
    };
  return sine_dwell(base, axis, axis, f_hz, lo, so).points;
}

RmeResult rme_compare(const Scenario& sc_in, const RmeOptions& o_in) {
  // progress lines come from the dwells' threads: one at a time
  RmeOptions o = o_in;
  std::mutex progress_mu;
  if (o_in.progress)
    o.progress = [&](const std::string& line) {
      const std::lock_guard<std::mutex> lock(progress_mu);
      o_in.progress(line);
    };
  const RmeBandScheme bs = rme_band_scheme();
  const std::vector<double> grid = rme_grid_hz();
  RmeResult r;
  r.bands = o.bands;
  if (r.bands.empty())
    for (int j = 0; j < RmeBandScheme::kCount; ++j) r.bands.push_back(j);
  for (int j : r.bands) {
    if (j < 0 || j >= RmeBandScheme::kCount) throw InputError("", 0, "bands", "band index out of 0..14");
    r.center_hz.push_back(bs.centers_hz[RmeBandScheme::kFirst + j]);
  }
  const Scenario sc = without_amplitude_dependence(sc_in);
  const RackSpec& rk = rack_of(sc, o.rack_index);
  const auto us = rack_umbilicals(sc_in, rk.name);
  for (const auto& u : us) r.has_amplitude = r.has_amplitude || u.law.has_value();
  ClosedLoopOptions co;
  co.rack_index = o.rack_index;
  const ThesisClosedLoop nominal = thesis_closed_loop(sc, co);
  const linear::FreqRespSolver nominal_solver(nominal.ss);
  ThesisClosedLoop small;
  if (r.has_amplitude) {
    ClosedLoopOptions cs = co;
    cs.K_umb_plant = umbilical_sum(us, nullptr, true);
    small = thesis_closed_loop(sc_in, cs);
  }
  // grid points inside the requested bands
  std::vector<double> fpts;
  for (double f : grid)
    for (int j : r.bands) {
      const int b = RmeBandScheme::kFirst + j;
      if (f >= bs.edges_hz[b] && f <= bs.edges_hz[b + 1]) {
        fpts.push_back(f);
        break;
      }
    }
  auto bands_db = [&](const std::vector<double>& f, const std::vector<double>& mag) {
    const RmeBandAverage av = rme_band_average(bs, f, mag);
    std::vector<double> d;
    for (int j : r.bands) d.push_back(db(av.mean[RmeBandScheme::kFirst + j]));
    return d;
  };
  const auto& flight = rme_flight_db();
  // The sine dwells of every axis and umbilical case, one list in the order of
  // the results (axis by axis: the nominal umbilical's frequencies, then the
  // amplitude-dependent one's), each an independent run on its own model.
  struct Dwell {
    size_t axis_slot;
    bool amplitude;
    size_t fi;
  };
  std::vector<Dwell> dwells;
  const bool amplitude_dwells = r.has_amplitude && o.full && o.amplitude_full;
  for (size_t s = 0; s < o.axes.size(); ++s) {
    if (o.full)
      for (size_t i = 0; i < fpts.size(); ++i) dwells.push_back({s, false, i});
    if (amplitude_dwells)
      for (size_t i = 0; i < fpts.size(); ++i) dwells.push_back({s, true, i});
  }
  const StartLoop nominal_start = [&](double) { return nominal.ss; };
  const std::function<linear::SineDwellPoint(size_t)> run_dwell = [&](size_t k) {
    const Dwell& d = dwells[k];
    const int axis = o.axes[d.axis_slot];
    if (!d.amplitude) return aris_sine_dwell(sc, axis, {fpts[d.fi]}, o.amplitude.station_accel, nominal_start, o).at(0);
    const StartLoop start = [&](double f) {
      return amplitude_closed_loop(sc_in, co, axis, f, o.amplitude.station_accel, o.amplitude.iterations).ss;
    };
    return aris_sine_dwell(sc_in, axis, {fpts[d.fi]}, o.amplitude.station_accel, start, o).at(0);
  };
  const std::vector<linear::SineDwellPoint> points =
      o.map_dwells ? o.map_dwells(dwells.size(), run_dwell) : dwell_map(o.jobs)(dwells.size(), run_dwell);
  if (points.size() != dwells.size()) throw RunError("rme: the dwell map returned the wrong count");
  // |H| of the dwells of one axis and case, in frequency order
  auto dwell_mag = [&](size_t slot, bool amplitude) {
    std::vector<double> m(fpts.size(), kNaN);
    for (size_t k = 0; k < dwells.size(); ++k)
      if (dwells[k].axis_slot == slot && dwells[k].amplitude == amplitude) m[dwells[k].fi] = std::abs(points[k].h);
    return m;
  };
  for (size_t slot = 0; slot < o.axes.size(); ++slot) {
    const int axis = o.axes[slot];
    RmeAxisResult ax;
    ax.axis = std::string(1, "xyz"[axis]);
    for (int j : r.bands) ax.flight_db.push_back(flight[axis][j]);
    std::vector<double> mag;
    for (double f : fpts) mag.push_back(std::abs(nominal_solver.evaluate_input(f, axis)[axis]));
    ax.thesis_db = bands_db(fpts, mag);
    ax.rms_thesis = rms_diff(ax.thesis_db, ax.flight_db);
    if (o.full) {
      ax.full_db = bands_db(fpts, dwell_mag(slot, false));
      ax.rms_full = rms_diff(ax.full_db, ax.flight_db);
    } else {
      ax.full_db.assign(r.bands.size(), kNaN);
      ax.rms_full = kNaN;
    }
    if (r.has_amplitude) {
      std::vector<double> ma, ms;
      const linear::FreqRespSolver ss_small(small.ss);
      for (double f : fpts) {
        const ThesisClosedLoop cl = amplitude_closed_loop(sc_in, co, axis, f, o.amplitude.station_accel,
                                                          o.amplitude.iterations);
        ma.push_back(std::abs(linear::FreqRespSolver(cl.ss).evaluate_input(f, axis)[axis]));
        ms.push_back(std::abs(ss_small.evaluate_input(f, axis)[axis]));
      }
      ax.amplitude_thesis_db = bands_db(fpts, ma);
      ax.amplitude_small_db = bands_db(fpts, ms);
      ax.rms_amplitude_thesis = rms_diff(ax.amplitude_thesis_db, ax.flight_db);
      if (amplitude_dwells) {
        ax.amplitude_full_db = bands_db(fpts, dwell_mag(slot, true));
        ax.rms_amplitude_full = rms_diff(ax.amplitude_full_db, ax.flight_db);
      } else {
        ax.rms_amplitude_full = kNaN;
      }
    }
    r.axes.push_back(ax);
  }
  r.notes.push_back("bands: thesis code's scheme (edges 6 Hz / 2^12 .. 6 Hz, 3 per octave, arithmetic centres); "
                    "band value = 20 log10 of the mean linear |H| over the code's grid logspace(-3,2,150) rad/s / 6.28");
  if (o.full && o.steady)
    r.notes.push_back("full model: every sine dwell starts at the periodic steady state of the nonlinear model "
                      "(shooting from the thesis loop's steady state), no settling");
  r.notes.push_back("thesis model: linear rigid-rack plant (Eq. 73) closed by the linear ARIS controller, orbital terms off");
  if (o.full)
    r.notes.push_back("full model: sine dwell on the nonlinear Simbody model with the ARIS force element at every grid "
                      "point of each band, station sine amplitude " +
                      std::to_string(o.amplitude.station_accel / kMicroG) + " ug, the scenario's orbital terms");
  return r;
}

}  // namespace arisim::analysis
