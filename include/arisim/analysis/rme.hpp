// RME flight comparison (thesis Sec. 9.2, Figs. 24-26; docs/aris.md
// "RME comparison"): SISO isolation x->x, y->y, z->z (station translational
// acceleration at the interface -> rack CM specific force, same axis)
// averaged over the thesis code's 1/3-octave bands, beside the STS-79 flight
// data, for the thesis model (the linear rigid-rack closed loop of
// linear::thesis_closed_loop) and for the full nonlinear model (sine dwell).
//
// The thesis code's band scheme (its appendix MATLAB, after SIM_RME):
//   wtob(1) = 6 Hz, wtob(i+1) = wtob(i)/2, i = 1..12          (13 octave edges)
//   wbord   = logspace(log10(wtob(13)), log10(6), 37)          (36 bands, 2^(1/3) wide)
//   wcf(i)  = (wbord(i) + wbord(i+1)) / 2                      (arithmetic centre)
//   frequency grid: w = logspace(-3, 2, 150) rad/s, whz = w / 6.28 (sic, not 2 pi)
//   band j average: mean of the LINEAR magnitudes |H(whz(i))| over the grid
//   points with wbord(j) <= whz(i) <= wbord(j+1); plotted as 20 log10(mean).
// The flight data sit at wcf(15:29) (0.042 - 1.07 Hz), 0-based bands 14..28.
#pragma once

#include <array>
#include <complex>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/elements/amplitude_stiffness.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/linear/thesis_loop.hpp"
#include "arisim/linear/thesis_model.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim::analysis {

struct RmeBandScheme {
  std::vector<double> edges_hz;    // 37 (wbord)
  std::vector<double> centers_hz;  // 36 (wcf)
  static constexpr int kFirst = 14, kCount = 15;  // the flight bands wcf(15:29)
};
RmeBandScheme rme_band_scheme();
// The thesis code's 150-point grid [Hz]: logspace(-3, 2, 150) rad/s / 6.28.
std::vector<double> rme_grid_hz();

struct RmeBandAverage {
  std::vector<double> mean;  // per band: mean of the linear magnitudes (NaN for an empty band)
  std::vector<int> count;    // grid points in the band
};
// Average of mag (at f_hz) over every band of the scheme, as the thesis code does.
RmeBandAverage rme_band_average(const RmeBandScheme& b, const std::vector<double>& f_hz,
                                const std::vector<double>& mag);

// STS-79 flight isolation [dB] at wcf(15:29), axis 0 x, 1 y, 2 z (thesis code
// arrays gnx, gny, gnz; App. F).  OCR: the y decimals and z entries
// 5, 6, 8, 10, 12, 15 (1-based) are read through noise, uncertain by ~1 dB.
const std::array<std::array<double, 15>, 3>& rme_flight_db();

// The thesis model of racks[rack_index] closed by that rack's ARIS
// (linear::thesis_closed_loop, linear/thesis_loop.hpp: the one closed loop)
// with the thesis model's input and output names (linear::input_names(),
// output_names()):  station.accel (station axes), station.angaccel (about the
// umbilical centroid), rack.force (at the force point) -> rack.accel,
// rack.angaccel, rack.pos, rack.rot.  States [z; z'; controller].  Orbital
// terms off.  K_umb_plant replaces the plant's umbilical stiffness at the CM
// while the controller keeps the nominal one (the amplitude-dependent case).
struct ClosedLoopOptions {
  int rack_index = 0;
  std::optional<Vec3> force_point, angaccel_center;
  std::optional<Mat6> K_umb_plant;
};
using ThesisClosedLoop = linear::ThesisClosedLoop;
ThesisClosedLoop thesis_closed_loop(const Scenario& sc, const ClosedLoopOptions& o = {});

// The amplitude-dependent umbilical in the linear analysis: umbilical i's
// stiffness at the CM with the describing-function stiffness for the
// relative-motion amplitudes at its point.
struct RmeAmplitudeCase {
  // Station acceleration amplitude assumed for the flight (per frequency, a sinusoid) [m/s^2].
  double station_accel = 1e-6 * 9.80665;
  int iterations = 30;  // fixed-point iterations A -> K_eff(A) -> A per frequency
};

struct RmeAxisResult {
  std::string axis;                          // "x", "y", "z"
  std::vector<double> flight_db, thesis_db;  // 15 each
  std::vector<double> full_db;               // 15 (NaN if not computed)
  std::vector<double> amplitude_thesis_db;   // 15 (empty without an amplitude law)
  std::vector<double> amplitude_full_db;     // 15 (empty unless computed)
  std::vector<double> amplitude_small_db;    // 15: thesis model with every amplitude umbilical at K_small
  double rms_thesis = 0, rms_full = 0, rms_amplitude_thesis = 0, rms_amplitude_full = 0;  // RMS of model - flight [dB]
};

struct RmeOptions {
  int rack_index = 0;
  bool full = true;                  // also the full nonlinear model (sine dwell)
  bool amplitude_full = true;        // ... and the full model with the amplitude-dependent umbilical
  std::vector<int> bands;            // subset of 0..14 (empty: all 15)
  std::vector<int> axes = {0, 1, 2};
  RmeAmplitudeCase amplitude;
  // Sine dwell: started at the periodic steady state (steady, the default:
  // shooting, nothing settled, fit >= steady_fit_min seconds and >=
  // kSteadyFitPeriods periods: analysis::use_periodic_steady_state), or
  // (steady = false) on the thesis loop's steady state with a settle of
  // max(settle_min, 1 period) and a fit >= max(fit_min, 2 periods); spp samples/period.
  bool steady = true;
  double settle_min = 20.0, fit_min = 40.0;
  double steady_fit_min = kSteadyFitTime;
  int samples_per_period = 64;
  double max_step = 0.05;            // integrator max step [s] for the dwell
  std::function<void(const std::string&)> progress;  // optional progress lines (one call at a time)
  // The sine dwells (every axis, frequency and umbilical case: one list) run on
  // `jobs` threads, or through map_dwells when it is set (MPI ranks); the
  // result is the same bit for bit as jobs = 1.
  int jobs = 1;
  linear::DwellMap map_dwells;
};

struct RmeResult {
  std::vector<double> center_hz;     // 15 (or the subset)
  std::vector<int> bands;            // 0-based flight band indices used
  std::vector<RmeAxisResult> axes;
  bool has_amplitude = false;        // some umbilical of the rack has amplitude_dependence
  std::vector<std::string> notes;
};

RmeResult rme_compare(const Scenario& sc, const RmeOptions& o = {});

// The units of every RME number.
inline constexpr const char* kRmeUnits = "dB of (m/s^2)/(m/s^2)";
// What `arisim rme --json` prints (no trailing newline): {"scenario", "units",
// "bands": [{center_hz, band, flight_db, thesis_db, full_db, [amplitude_*_db],
// diff}], "rms", "notes"}, per-axis values as {"x": ..., ...}; NaN as null.
std::string rme_json(const RmeResult& r, const std::string& scenario);

// Sine dwell on the full nonlinear model with ARIS for station.accel along
// `axis` -> rack.accel same axis: linear::sine_dwell at each f (settle
// max(settle_min, 1 period), fit >= fit_min, integrator max_step), started on
// the steady-state response of `start` (a ThesisClosedLoop of the same scenario).
// start(f): the linear closed loop whose steady state at f starts the run.
using StartLoop = std::function<aris::Lti(double f_hz)>;
std::vector<linear::SineDwellPoint> aris_sine_dwell(const Scenario& sc, int axis, const std::vector<double>& f_hz,
                                                    double amplitude, const StartLoop& start, const RmeOptions& o);

// The describing-function closed loop of the amplitude-dependent umbilicals at
// f for station.accel along `axis` of amplitude a: fixed point of
// A_i = a |z_i(f; K_eff(A))| (z the relative pose at each umbilical's point).
ThesisClosedLoop amplitude_closed_loop(const Scenario& sc, const ClosedLoopOptions& base, int axis, double f_hz,
                                       double a, int iterations);
// The scenario without amplitude dependence (every umbilical linear, K_large).
Scenario without_amplitude_dependence(const Scenario& sc);

}  // namespace arisim::analysis
