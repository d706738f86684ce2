// The flexible station (station.mode: flexible) against physics: the coupled
// frequencies and free response of one mode and a rack on a spring (the
// analytic two-degree-of-freedom system), modal superposition against two
// rigid bodies joined by a spring built directly in Simbody, the rigid limit,
// energy and the Jacobi integral, one-way against two-way coupling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "arisim/elements/convert.hpp"
#include "arisim/elements/umbilical.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/model/station_modes.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"
#include "common/fixtures.hpp"
#include "common/flexible_cases.hpp"
#include "common/tidal_potential.hpp"

using namespace arisim;

namespace {

constexpr double kTwoPi = 6.283185307179586;

TermSwitches all_terms(bool on) {
  TermSwitches t;
  t.tidal_gravity = t.centripetal = t.coriolis = t.tangential = on;
  t.gravity_gradient_torque = t.gravity_gradient_force = t.rotational_coupling = t.external_forces = on;
  return t;
}

// A free station of mass Ms with one node at its CM and the given modes
// (frequency [Hz], mass-normalised z translation shape [kg^-1/2]); one rack
// of mass m at the station CM on a diagonal umbilical at its CM; no orbital
// terms, no attitude control (tests/common/flexible_cases.hpp).
Scenario one_axis(double Ms, double m, double k, const std::vector<std::pair<double, double>>& modes) {
  return test::one_node_station(Ms, m, k, modes, 2);
}

// z displacement of the rack from its equilibrium (Free mobilizer: q[5]).
double rack_z(const OrbitalModel& m, const SimTK::State& st) {
  return m.bodies()[m.body_index("rack")].term.mobod.getOneQ(st, 5);
}

}  // namespace

// Station rigid mass Ms (free), one mode (w, phi) at the node, rack m on a
// spring k at the node, all along z.  With the CM fixed (Ms xs + m xr =
// m xr0) the rack offset xi = xr - xbar and eta obey
//   m xi'' + k mu xi - k phi eta = 0,   eta'' + (w^2 + k phi^2) eta - k phi mu xi = 0,
// mu = 1 + m/Ms: m l^2 - (k mu + m (w^2 + k phi^2)) l + k mu w^2 = 0 gives the
// two coupled frequencies, and the free response from (xi0, 0) is the sum of
// the two modes.  The simulated rack position and specific force (the
// transfer function's poles and residues) against it.
TEST(FlexibleStation, OneModeAndRackMatchTheAnalyticTwoDofSystem) {
  const double Ms = 2.0e4, m = 800.0, k = 3.0e4, f0 = 1.0, mmod = 5.0e3;
  const double phi = 1.0 / std::sqrt(mmod), w = kTwoPi * f0;
  Scenario s = one_axis(Ms, m, k, {{f0, phi}});
  const double x0 = 1e-3;
  s.racks[0].initial_offset = Vec3(0, 0, x0);
  s.duration = 20.0;
  OrbitalModel model(s);
  ASSERT_NE(model.station_modes(), nullptr);
  const double mu = 1.0 + m / Ms;
  const double B = k * mu + m * (w * w + k * phi * phi);
  const double disc = std::sqrt(B * B - 4.0 * m * k * mu * w * w);
  const double l1 = (B - disc) / (2.0 * m), l2 = (B + disc) / (2.0 * m);
  // eigenvectors [1, (k mu - l m)/(k phi)]; initial (xi0, eta0 = 0)
  const double r1 = (k * mu - l1 * m) / (k * phi), r2 = (k * mu - l2 * m) / (k * phi);
  const double xbar = (m / Ms) * x0 / mu, xi0 = x0 - xbar;
  const double c1 = -r2 * xi0 / (r1 - r2), c2 = r1 * xi0 / (r1 - r2);  // c1 + c2 = xi0, c1 r1 + c2 r2 = 0
  const double w1 = std::sqrt(l1), w2 = std::sqrt(l2);
  std::printf("coupled frequencies %.9f Hz and %.9f Hz (mode alone %.3f Hz, rack on a rigid station %.6f Hz)\n",
              w1 / kTwoPi, w2 / kTwoPi, f0, std::sqrt(k * mu / m) / kTwoPi);
  Simulator sim(model);
  const int rb = model.body_index("rack");
  const TermSwitches on = specific_force_terms(s);
  double err_x = 0.0, max_x = 0.0, err_f = 0.0, max_f = 0.0, err_eta = 0.0, max_eta = 0.0;
  sim.run(s.duration, 0.05, [&](const Sample& smp) {
    const double t = smp.time();
    const double xi = c1 * std::cos(w1 * t) + c2 * std::cos(w2 * t);
    const double eta = c1 * r1 * std::cos(w1 * t) + c2 * r2 * std::cos(w2 * t);
    const double xr = xi + xbar;
    const double a = -(l1 * c1 * std::cos(w1 * t) + l2 * c2 * std::cos(w2 * t));  // xi''
    const double x_sim = rack_z(model, smp.state());
    const BodySample b = sample_body(model, rb, smp, model.orbit().at(t), on);
    const double eta_sim = model.station_modes()->eta(smp.raw_state())[0];
    err_x = std::max(err_x, std::abs(x_sim - xr));
    max_x = std::max(max_x, std::abs(xr));
    err_f = std::max(err_f, std::abs(b.specific_force_cm.z() - a));
    max_f = std::max(max_f, std::abs(a));
    err_eta = std::max(err_eta, std::abs(eta_sim - eta));
    max_eta = std::max(max_eta, std::abs(eta));
  });
  std::printf("rack position: max error %.3e of %.3e m (%.2e); specific force %.3e of %.3e m/s^2 (%.2e); "
              "eta %.2e relative\n",
              err_x, max_x, err_x / max_x, err_f, max_f, err_f / max_f, err_eta / max_eta);
  EXPECT_LT(err_x / max_x, 1e-6);
  EXPECT_LT(err_f / max_f, 1e-6);
  EXPECT_LT(err_eta / max_eta, 1e-6);
}

// The same system linearised (linearize_full, the station free, its modal
// states in A): the two coupled frequencies are eigenvalues of A.
TEST(FlexibleStation, LinearisationHasTheCoupledFrequencies) {
  const double Ms = 2.0e4, m = 800.0, k = 3.0e4, f0 = 1.0, mmod = 5.0e3;
  const double phi = 1.0 / std::sqrt(mmod), w = kTwoPi * f0;
  const Scenario s = one_axis(Ms, m, k, {{f0, phi}});
  linear::FullLinearOptions opt;
  opt.prescribe_free_station = false;
  const linear::FullLinearModel lin = linear::linearize_full(s, opt);
  ASSERT_EQ(lin.modal_states, 2);
  const double mu = 1.0 + m / Ms;
  const double B = k * mu + m * (w * w + k * phi * phi);
  const double disc = std::sqrt(B * B - 4.0 * m * k * mu * w * w);
  const Eigen::VectorXcd p = Eigen::EigenSolver<Eigen::MatrixXd>(lin.ss.A, false).eigenvalues();
  for (const double l : {(B - disc) / (2.0 * m), (B + disc) / (2.0 * m)}) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < p.size(); ++i) best = std::min(best, std::abs(std::abs(p[i]) - std::sqrt(l)));
    std::printf("coupled frequency %.9f Hz: nearest eigenvalue of the linearised full model within %.2e relative\n",
                std::sqrt(l) / kTwoPi, best / std::sqrt(l));
    EXPECT_LT(best / std::sqrt(l), 1e-6);
  }
}

// Two rigid bodies A (M1) and B (M2) joined by a spring kab along z, a rack
// C on a spring to B, built directly in Simbody (no orbit), against the
// flexible station of mass M1 + M2 with its one free-free mode computed from
// the two-body eigenproblem (node B at the station CM).
TEST(FlexibleStation, ModalSuperpositionEqualsTwoRigidBodiesJoinedByASpring) {
  const double M1 = 1.5e4, M2 = 5.0e3, kab = 4.0e5, m = 800.0, k = 3.0e4, x0 = 1e-3, T = 20.0;
  // the station's one mode: M = diag(M1, M2), K = kab [1 -1; -1 1], mass-normalised
  Eigen::Matrix2d Mm = Eigen::Vector2d(M1, M2).asDiagonal(), Km;
  Km << kab, -kab, -kab, kab;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> es(Km, Mm);
  const double wm = std::sqrt(es.eigenvalues()[1]);
  const double phiB = es.eigenvectors()(1, 1);  // B's displacement per unit eta (v^T M v = 1)
  Scenario s = one_axis(M1 + M2, m, k, {{wm / kTwoPi, phiB}});
  s.racks[0].initial_offset = Vec3(0, 0, x0);
  s.duration = T;
  OrbitalModel flex(s);
  std::vector<double> t_f, z_f;
  {
    Simulator sim(flex);
    sim.run(T, 0.05, [&](const Sample& smp) {
      t_f.push_back(smp.time());
      z_f.push_back(rack_z(flex, smp.state()));
    });
  }
  // --- the reference: three free bodies in Simbody's Ground
  using namespace SimTK;
  MultibodySystem sys;
  SimbodyMatterSubsystem matter(sys);
  GeneralForceSubsystem forces(sys);
  MobilizedBody::Free A(matter.updGround(), Transform(), Body::Rigid(MassProperties(M1, SimTK::Vec3(0), Inertia(1e7))),
                        Transform());
  MobilizedBody::Free Bb(matter.updGround(), Transform(), Body::Rigid(MassProperties(M2, SimTK::Vec3(0), Inertia(1e7))),
                         Transform());
  MobilizedBody::Free C(matter.updGround(), Transform(),
                        Body::Rigid(MassProperties(m, SimTK::Vec3(0), Inertia(to_simtk(s.racks[0].inertia)))),
                        Transform());
  UmbilicalParams pab, pbc;
  pab.K = Mat6::Zero();
  pab.K.diagonal() << kab, kab, kab, 1e6, 1e6, 1e6;
  pab.preload = PreloadMode::None;
  pbc.K = s.umbilicals[0].stiffness;
  pbc.preload = PreloadMode::None;
  Force::Custom(forces, new UmbilicalForceImpl(A, Transform(), Bb, Transform(), &pab));
  Force::Custom(forces, new UmbilicalForceImpl(Bb, Transform(), C, Transform(), &pbc));
  sys.realizeTopology();
  State st = sys.getDefaultState();
  matter.setUseEulerAngles(st, true);
  sys.realizeModel(st);
  C.setOneQ(st, 5, x0);
  RungeKuttaMersonIntegrator integ(sys);
  integ.setAccuracy(1e-14);
  integ.setMaximumStepSize(2e-3);
  TimeStepper ts(sys, integ);
  ts.initialize(st);
  double err = 0.0, zmax = 0.0;
  for (size_t i = 0; i < t_f.size(); ++i) {
    if (t_f[i] > 0.0) ts.stepTo(t_f[i]);
    const double z = C.getOneQ(integ.getState(), 5);
    err = std::max(err, std::abs(z - z_f[i]));
    zmax = std::max(zmax, std::abs(z));
  }
  std::printf("mode %.6f Hz, phi_B %.6e kg^-1/2; rack z: max difference %.3e of %.3e m (%.2e relative)\n",
              wm / kTwoPi, phiB, err, zmax, err / zmax);
  EXPECT_LT(err / zmax, 1e-6);
}

namespace {

// The baseline heavy rack on its umbilical set, 3 m from a free station's
// CM, driven by a sine force on the rack; with `modes` the station is
// flexible with a translation and rotation shape at the rack's node (the
// rack interface) and at a second node.
Scenario rack_on_station(bool flexible, double frequency_scale) {
  Scenario s = test::baseline();
  s.station.mode = flexible ? StationMode::Flexible : StationMode::Free;
  s.station.mass = 4.0e5;
  s.station.attitude_kp = Vec3(1e6, 1e6, 1e6);
  s.station.attitude_kd = Vec3(1e7, 1e7, 1e7);
  s.umbilicals[0].damping_ratio = 0.02;
  PointForceSpec f;
  f.name = "shaker";
  f.body = "rack";
  f.direction = Vec3(0.3, 0.2, 1.0).normalized();
  f.amplitude = 2.0;
  f.frequency = 0.7;
  f.ramp = 1.0;
  s.forces.push_back(f);
  if (flexible) {
    auto& fl = s.station.flexible;
    fl.nodes.push_back({"rack_site", s.racks[0].position});
    fl.nodes.push_back({"far", Vec3(20.0, -5.0, 2.0)});
    const double mm = 1.0e4;
    StationModeSpec a, b;
    a.frequency = 0.9 * frequency_scale;
    a.damping_ratio = 0.01;
    a.shape = {(Vec6() << 0.2, 0.1, 1.0, 0.01, 0.02, 0.0).finished() / std::sqrt(mm),
               (Vec6() << 0.0, 0.5, -0.4, 0.0, 0.01, 0.03).finished() / std::sqrt(mm)};
    b.frequency = 2.3 * frequency_scale;
    b.damping_ratio = 0.02;
    b.shape = {(Vec6() << 0.8, -0.3, 0.1, 0.0, -0.02, 0.01).finished() / std::sqrt(mm),
               (Vec6() << 1.0, 0.0, 0.2, 0.02, 0.0, 0.0).finished() / std::sqrt(mm)};
    fl.modes = {a, b};
  }
  s.integrator.accuracy = 1e-12;
  s.output.rate = 20.0;
  return s;
}

// The rack's CM specific force over a run.
std::vector<Vec3> rack_specific_force(const Scenario& s, double T, double dt) {
  OrbitalModel m(s);
  Simulator sim(m);
  const int rb = m.body_index("rack");
  const TermSwitches on = specific_force_terms(s);
  std::vector<Vec3> out;
  sim.run(T, dt, [&](const Sample& smp) {
    out.push_back(sample_body(m, rb, smp, m.orbit().at(smp.time()), on).specific_force_cm);
  });
  return out;
}

double relative_difference(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double e = 0.0, mx = 0.0;
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    e = std::max(e, (a[i] - b[i]).norm());
    mx = std::max(mx, b[i].norm());
  }
  return e / mx;
}

}  // namespace

// Modal frequencies x1000: the station is locally rigid and the rack sees
// the free rigid station (every orbital term on).
TEST(FlexibleStation, StiffModesReproduceTheRigidFreeStation) {
  const double T = 10.0, dt = 0.05;
  const std::vector<Vec3> rigid = rack_specific_force(rack_on_station(false, 1.0), T, dt);
  Scenario stiff = rack_on_station(true, 1000.0);
  stiff.integrator.method = IntegratorMethod::CvodeBdf;
  const double d_stiff = relative_difference(rack_specific_force(stiff, T, dt), rigid);
  const double d_soft = relative_difference(rack_specific_force(rack_on_station(true, 1.0), T, dt), rigid);
  std::printf("rack specific force, flexible against rigid free station: modes x1000 %.3e, modes x1 %.3e relative\n",
              d_stiff, d_soft);
  EXPECT_LT(d_stiff, 1e-6);
  EXPECT_GT(d_soft, 1e-3);  // the comparison can fail: the soft station differs
}

namespace {

// Mechanical energy of a model without orbital terms: Simbody's kinetic and
// potential energy (umbilicals, modal strain) plus the modes' kinetic energy.
double total_energy(const OrbitalModel& m, const SimTK::State& s) {
  return m.system().calcKineticEnergy(s) + m.system().calcPotentialEnergy(s) +
         m.station_modes()->kinetic_energy(s);
}

Scenario conservative_flexible(bool orbital_terms) {
  Scenario s = rack_on_station(true, 1.0);
  s.forces.clear();
  s.terms = all_terms(orbital_terms);
  s.station.attitude = Vec3::Zero();
  s.station.attitude_kp.setZero();
  s.station.attitude_kd.setZero();
  for (auto& md : s.station.flexible.modes) md.damping_ratio = 0.0;
  s.umbilicals[0].damping_ratio.reset();
  s.umbilicals[0].damping.setZero();
  s.umbilicals[0].preload = PreloadMode::Spring;
  s.racks[0].initial_offset = Vec3(2e-3, -1e-3, 1.5e-3);
  s.racks[0].initial_rotation = Vec3(1e-3, 2e-3, -1e-3);
  s.integrator.method = IntegratorMethod::CvodeAdams;
  s.integrator.accuracy = 1e-14;
  s.integrator.max_step = 0.2;
  return s;
}

using test::tidal_potential;

// Jacobi integral of the free bodies in the rotating frame plus the modes'
// energy and the potential of the station's feed-forward torque.
double jacobi(const OrbitalModel& m, const SimTK::State& s) {
  const FrameState fs = m.orbit().at(s.getTime());
  double h = 0.0;
  for (const auto& b : m.bodies()) {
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
  if (m.station_modes()) h += m.station_modes()->calcPotentialEnergy(s) + m.station_modes()->kinetic_energy(s);
  // the free station's feed-forward torque tau_ff (station axes, constant: the
  // equilibrium's) does the work tau_ff . theta, theta the station's rotation
  // vector from its TEA (to first order: the error ~ |tau_ff| |theta|^2 is
  // below 1e-18 J here); its potential is -tau_ff . theta
  const auto& st = m.bodies()[0].term.mobod;
  const Mat3 R_S0S = to_eigen((~st.getDefaultInboardFrame().R() * st.getBodyRotation(s)).asMat33());
  h -= m.equilibrium().station_torque.dot(rotation_vector(R_S0S));
  return h;
}

}  // namespace

// Damping off, orbital terms off: the energy of the modes, the rack, the
// umbilical and the station is conserved (the attachments' power balance is exact).
TEST(FlexibleStation, EnergyIsConservedWithoutDampingAndOrbitalTerms) {
  const Scenario s = conservative_flexible(false);
  OrbitalModel m(s);
  SimTK::State s0 = m.initial_state();
  m.realize_acceleration(s0);
  const double e0 = total_energy(m, s0);
  const double eta0 = m.station_modes()->eta(s0).norm();
  double worst = 0.0, modal_max = 0.0;
  Simulator sim(m);
  sim.run(1000.0, 1.0, [&](const Sample& smp) {
    const SimTK::State& st = smp.state();
    worst = std::max(worst, std::abs(total_energy(m, st) - e0));
    modal_max = std::max(modal_max, m.station_modes()->calcPotentialEnergy(st) + m.station_modes()->kinetic_energy(st));
  });
  std::printf("energy %.6e J (modal up to %.3e J, eta0 %.1e): max |E - E0| = %.3e J, relative %.3e over 1000 s\n", e0,
              modal_max, eta0, worst, worst / e0);
  EXPECT_GT(modal_max, 1e-3 * e0);  // the modes take part
  EXPECT_LT(worst / e0, 1e-10);
}

// Orbital terms on: the Jacobi integral (with the modes' energy) over one
// orbit, beside the same rack on the rigid free station (no modes).
double jacobi_drift(const Scenario& s, double* e_osc_out) {
  OrbitalModel m(s);
  SimTK::State s0 = m.initial_state();
  m.realize_acceleration(s0);
  const double h0 = jacobi(m, s0);
  const auto& u = m.umbilicals()[0];
  *e_osc_out = u.impl->calcPotentialEnergy(s0) - 0.5 * u.params->x0.dot(u.params->K * u.params->x0);
  double worst = 0.0;
  Simulator sim(m);
  sim.run(m.orbit().period(), 10.0, [&](const Sample& smp) { worst = std::max(worst, std::abs(jacobi(m, smp.state()) - h0)); });
  return worst;
}

TEST(FlexibleStation, JacobiIntegralIsConservedOverOneOrbit) {
  double e_osc = 0.0, e_rigid = 0.0;
  const double flex = jacobi_drift(conservative_flexible(true), &e_osc);
  Scenario rigid = conservative_flexible(true);
  rigid.station.mode = StationMode::Free;
  const double rig = jacobi_drift(rigid, &e_rigid);
  ASSERT_GT(e_osc, 1e-4);
  std::printf("Jacobi over one orbit: oscillation energy %.6e J; max |h - h0| flexible station %.3e J (%.3e), "
              "rigid free station %.3e J (%.3e)\n",
              e_osc, flex, flex / e_osc, rig, rig / e_rigid);
  // CVODE Adams at accuracy 1e-14 (as the prescribed-station Jacobi test):
  // the drift is the integration's; the modes add no drift of their own
  EXPECT_LT(flex / e_osc, 1e-9);
}

namespace {
// A station node force drives the modes; the rack (its mass and stiffness
// scaled by `scale`) follows the node.
Scenario driven_station(StationCoupling coupling, double scale) {
  Scenario s = rack_on_station(true, 1.0);
  s.forces.clear();
  PointForceSpec f;
  f.name = "exercise";
  f.body = "station";
  f.node = "far";
  f.point = s.station.flexible.nodes[1].position;
  f.direction = Vec3(0.2, 0.5, 1.0).normalized();
  f.amplitude = 100.0;
  f.frequency = 1.1;
  f.ramp = 1.0;
  s.forces.push_back(f);
  s.station.flexible.coupling = coupling;
  s.racks[0].mass *= scale;
  s.racks[0].inertia *= scale;
  s.umbilicals[0].stiffness *= scale;
  return s;
}
}  // namespace

TEST(FlexibleStation, OneWayEqualsTwoWayForAVanishingRack) {
  const double T = 10.0, dt = 0.05;
  const double tiny = relative_difference(rack_specific_force(driven_station(StationCoupling::OneWay, 1e-9), T, dt),
                                          rack_specific_force(driven_station(StationCoupling::TwoWay, 1e-9), T, dt));
  const double heavy = relative_difference(rack_specific_force(driven_station(StationCoupling::OneWay, 1.0), T, dt),
                                           rack_specific_force(driven_station(StationCoupling::TwoWay, 1.0), T, dt));
  std::printf("rack specific force, one-way against two-way: rack mass x1e-9 %.3e, baseline rack %.3e relative\n", tiny,
              heavy);
  EXPECT_LT(tiny, 1e-9);
  EXPECT_GT(heavy, 1e-4);  // the comparison can fail: a heavy rack feeds back
}

// The YAML keys: inline modes are stored mass-normalised, node keys resolve,
// and a scenario with a node force and a science point on a node runs and
// records the modal coordinates.
TEST(FlexibleStation, LoaderStoresMassNormalisedShapesAndNodeKeys) {
  const std::string yaml = R"(name: flex
duration: 2 s
orbit: {altitude: 400 km}
output: {rate: 20 Hz}
station:
  mode: flexible
  coupling: one_way
  interface: rigid_patch
  mass: 4.0e5 kg
  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}
  nodes:
    - {name: site_a, position: [0 m, 3 m, 1.5 m]}
    - {name: pump, position: [20 m, -5 m, 2 m]}
  modes:
    - frequency: 0.8 Hz
      damping_ratio: 0.01
      modal_mass: 1.0e4 kg
      shape:
        site_a: {translation: [0.0, 0.0, 1.0], rotation: [0 rad/m, 0.01 rad/m, 0 rad/m]}
        pump: {translation: [0.5, 0.0, 0.0]}
racks:
  - name: rack
    mass: 800 kg
    inertia: {diagonal: [200, 200, 100], unit: kg*m^2}
    position: [0 m, 3 m, 1.5 m]
    station_node: site_a
umbilicals:
  - {rack: rack, k_translation: [1000 N/m, 1000 N/m, 1000 N/m], k_rotation: [100 N*m/rad, 100 N*m/rad, 100 N*m/rad], damping_ratio: 0.02}
disturbers:
  - {name: pump_motor, host: station, node: pump, speed: 3 Hz, imbalance_mass: 0.01 kg, eccentricity: 0.01 m, model: force}
disturbances:
  forces:
    - {name: exercise, body: station, node: pump, direction: [1, 0, 0], amplitude: 50 N, frequency: 1.2 Hz, ramp: 0.5 s}
points:
  - {name: pump_sensor, body: station, node: pump}
)";
  const Scenario s = load_scenario_text(yaml, "flex.yaml");
  const auto& f = s.station.flexible;
  ASSERT_EQ(f.nodes.size(), 2u);
  ASSERT_EQ(f.modes.size(), 1u);
  EXPECT_EQ(s.station.mode, StationMode::Flexible);
  EXPECT_EQ(f.coupling, StationCoupling::OneWay);
  EXPECT_EQ(f.interface, StationInterface::RigidPatch);
  EXPECT_DOUBLE_EQ(f.modes[0].frequency, 0.8);
  EXPECT_DOUBLE_EQ(f.modes[0].shape[0][2], 1.0 / 100.0);   // 1 / sqrt(1e4 kg)
  EXPECT_DOUBLE_EQ(f.modes[0].shape[0][4], 0.01 / 100.0);
  EXPECT_DOUBLE_EQ(f.modes[0].shape[1][0], 0.5 / 100.0);
  EXPECT_EQ(s.racks[0].station_node, "site_a");
  EXPECT_EQ(s.disturbers[0].body, "station");
  EXPECT_EQ(s.disturbers[0].node, "pump");
  EXPECT_EQ(s.forces[0].node, "pump");
  EXPECT_TRUE(s.forces[0].point.isApprox(Vec3(20, -5, 2)));  // the node's position by default
  EXPECT_EQ(s.points[0].node, "pump");
  OrbitalModel m(s);
  ASSERT_NE(m.station_modes(), nullptr);
  Simulator sim(m);
  double eta_max = 0.0;
  sim.run(s.duration, 0.05, [&](const Sample& smp) {
    eta_max = std::max(eta_max, m.station_modes()->eta(smp.raw_state()).cwiseAbs().maxCoeff());
  });
  // the exercise force drives the mode: eta ~ phi F / w^2 = 5e-3 * 50 / 25 ~ 1e-2 kg^1/2 m
  EXPECT_GT(eta_max, 1e-4);
}
