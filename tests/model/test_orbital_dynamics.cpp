// Orbital dynamics of the full model against closed forms: the Jacobi
// integral, Clohessy-Wiltshire relative motion, gravity-gradient libration.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "arisim/elements/convert.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/sim/simulation.hpp"
#include "common/fixtures.hpp"
#include "common/tidal_potential.hpp"

using namespace arisim;

namespace {

using test::tidal_potential;

// Jacobi integral of the free bodies in the rotating frame (circular orbit):
// h = sum 1/2 m v^2 - 1/2 m |w x p|^2 + 1/2 w_b.I w_b - 1/2 w.I w + V_tidal + V_gg + V_springs.
double jacobi(const OrbitalModel& m, const SimTK::State& s) {
  const FrameState fs = m.orbit().at(s.getTime());
  double h = 0.0;
  for (const auto& b : m.bodies()) {
    if (b.prescribed) continue;
    const auto& mb = b.term.mobod;
    const Mat3 R = to_eigen(mb.getBodyRotation(s).asMat33());
    const Mat3 I = R * b.term.inertia_B * R.transpose();
    const Vec3 p = to_eigen(mb.findStationLocationInGround(s, to_simtk(b.term.com_B)));
    const Vec3 v = to_eigen(mb.findStationVelocityInGround(s, to_simtk(b.term.com_B)));
    const Vec3 w = to_eigen(mb.getBodyAngularVelocity(s));
    h += 0.5 * b.term.mass * v.squaredNorm() - 0.5 * b.term.mass * fs.omega.cross(p).squaredNorm();
    h += 0.5 * w.dot(I * w) - 0.5 * fs.omega.dot(I * fs.omega);
    h += tidal_potential(b.term.mass, p, fs);
    const Vec3 Rv = fs.R0 + p;
    const double Rn = Rv.norm();
    const Vec3 u = Rv / Rn;
    h += -fs.mu / (2.0 * Rn * Rn * Rn) * (I.trace() - 3.0 * u.dot(I * u));
  }
  for (const auto& u : m.umbilicals()) h += u.impl->calcPotentialEnergy(s);
  return h;
}

}  // namespace

TEST(Jacobi, ConservedOverOneOrbitWithUmbilical) {
  Scenario s = test::baseline();
  s.umbilicals[0].damping_ratio.reset();
  s.umbilicals[0].damping.setZero();
  s.umbilicals[0].preload = PreloadMode::Spring;  // conservative preload
  s.racks[0].initial_offset = Vec3(2e-3, -1e-3, 1.5e-3);
  s.racks[0].initial_rotation = Vec3(1e-3, 2e-3, -1e-3);
  // CVODE Adams (high order, smooth problem) reaches the tolerance this needs
  // at a cost DOPRI5 cannot: 2.4e-11 in ~20 s against ~5e-9 in 80 s at 1e-12.
  s.integrator.method = IntegratorMethod::CvodeAdams;
  s.integrator.accuracy = 1e-14;
  s.integrator.max_step = 0.2;
  OrbitalModel m(s);
  Simulator sim(m);
  const double period = m.orbit().period();
  // oscillation energy: kinetic + spring about the equilibrium at t = 0
  SimTK::State s0 = m.initial_state();
  m.realize_acceleration(s0);  // a copied State must be realized again before its cache is read
  const double h0 = jacobi(m, s0);
  const double e_osc = m.umbilicals()[0].impl->calcPotentialEnergy(s0) -
                       0.5 * m.umbilicals()[0].params->x0.dot(m.umbilicals()[0].params->K * m.umbilicals()[0].params->x0);
  ASSERT_GT(e_osc, 1e-4);
  double worst = 0.0;
  sim.run(period, 10.0, [&](const Sample& smp) {
    const SimTK::State& st = smp.state(); worst = std::max(worst, std::abs(jacobi(m, st) - h0)); });
  std::printf("Jacobi: oscillation energy %.6e J, max |h - h0| = %.3e J, relative %.3e over %.0f s\n", e_osc, worst,
              worst / e_osc, period);
  // The drift is the integration's round-off at accuracy 1e-14: a change of the
  // rack mass by one ulp (the slug as the units module computes it, lbf / ft in
  // double, against the decimal 14.593902937206364) moves it from 5.0e-11 to
  // 1.2e-10 of the oscillation energy.  3e-10 stays above that noise.
  EXPECT_LT(worst / e_osc, 3e-10);
}

TEST(CW, FreeDriftMatchesClohessyWiltshire) {
  Scenario s = test::baseline();
  s.umbilicals.clear();
  s.racks[0].position = Vec3::Zero();
  s.station.attitude.setZero();
  s.racks[0].initial_velocity = Vec3(1e-3, 2e-4, 5e-4);  // rack axes = LVLH here
  s.integrator.accuracy = 1e-11;
  s.integrator.max_step = 5.0;
  OrbitalModel m(s);
  const double n = m.orbit().mean_motion(), R0 = m.orbit().at(0).r;
  const int rack = m.body_index("rack");
  const auto& mb = m.bodies()[rack].term.mobod;
  const SimTK::State& st0 = m.initial_state();
  const Vec3 p0 = to_eigen(mb.getBodyOriginLocation(st0)), v0 = to_eigen(mb.getBodyOriginVelocity(st0));
  // CW in these axes (x along-track, z nadir, y = -orbit normal):
  //   x'' = 2n z',  y'' = -n^2 y,  z'' = 3n^2 z - 2n x'
  const double c = v0.x() - 2 * n * p0.z();
  const double A = p0.z() + 2 * c / n, B = v0.z() / n;
  auto cw = [&](double t) {
    const double ct = std::cos(n * t), snt = std::sin(n * t);
    return Vec3(p0.x() - 3 * c * t + 2 * A * snt + 2 * B * (1 - ct), p0.y() * ct + v0.y() / n * snt,
                A * ct + B * snt - 2 * c / n);
  };
  Simulator sim(m);
  double worst = 0.0, rho_max = 0.0;
  sim.run(m.orbit().period(), 20.0, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
    const Vec3 p = to_eigen(mb.getBodyOriginLocation(st));
    worst = std::max(worst, (p - cw(st.getTime())).norm());
    rho_max = std::max(rho_max, p.norm());
  });
  const double scale = rho_max * rho_max / R0;  // the nonlinear part is of order rho/R0 relative
  std::printf("CW: max separation %.3f m, max |p - p_CW| = %.3e m, rho^2/R0 = %.3e m, ratio %.2f\n", rho_max, worst,
              scale, worst / scale);
  EXPECT_GT(rho_max, 1.0);
  EXPECT_LT(worst, 10.0 * scale);
  EXPECT_GT(worst, 0.01 * scale) << "the nonlinear terms should show at order rho^2/R0";
}

TEST(Libration, PitchFrequencyMatchesGravityGradientTheory) {
  Scenario s = test::baseline();
  s.umbilicals.clear();
  s.racks[0].position = Vec3::Zero();
  s.station.attitude.setZero();
  const double Ix = 300, Iy = 250, Iz = 100;
  s.racks[0].inertia = Vec3(Ix, Iy, Iz).asDiagonal();
  s.racks[0].initial_rotation = Vec3(0, 1e-3, 0);  // pitch about the orbit normal
  s.integrator.accuracy = 1e-10;
  s.integrator.max_step = 20.0;
  OrbitalModel m(s);
  const double n = m.orbit().mean_motion();
  const double w_lib = n * std::sqrt(3.0 * (Ix - Iz) / Iy);
  const double T = 2 * M_PI / w_lib;
  const auto& mb = m.bodies()[m.body_index("rack")].term.mobod;
  Simulator sim(m);
  std::vector<double> crossings;
  double prev_t = 0, prev = 1e-3;
  sim.run(3.2 * T, 2.0, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
    const double pitch = mb.getOneQ(st, 1);
    if (st.getTime() > 0 && (prev > 0) != (pitch > 0))
      crossings.push_back(prev_t + (st.getTime() - prev_t) * prev / (prev - pitch));
    prev = pitch;
    prev_t = st.getTime();
  });
  ASSERT_GE(crossings.size(), 5u);
  const double period = 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
  std::printf("Libration: expected period %.3f s, measured %.3f s, relative error %.2e\n", T, period,
              std::abs(period / T - 1));
  EXPECT_NEAR(period / T, 1.0, 1e-3);
}
