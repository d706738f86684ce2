// A rotor that spins up (disturbers[i].start, .ramp) in the full multibody
// model: its angle is the integral of the speed profile, the rack feels
// m_p e sqrt(w^4 + alpha^2) during the ramp and nothing before the start, and
// on the shipped rotating_disturber scenario a ramped start leaves a much
// smaller low-frequency (umbilical-mode) transient than an abrupt one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/outputs.hpp"
#include "arisim/sim/simulation.hpp"
#include "common/fixtures.hpp"

using namespace arisim;

namespace {
// A free rack (no umbilical, no orbital terms) carrying a bare imbalance mass
// at its CM: the rack's CM acceleration is the imbalance force over the total mass.
Scenario free_rack_with_fan(const std::string& model) {
  Scenario s = test::baseline();
  s.umbilicals.clear();
  s.terms = TermSwitches{false, false, false, false, false, false, false, false};
  DisturberSpec d;
  d.name = "fan";
  d.body = "rack";
  d.position = Vec3::Zero();
  d.axis = Vec3(0.3, -0.2, 1.0).normalized();
  d.speed = 2 * M_PI * 5.0;
  d.imbalance_mass = 0.01;
  d.eccentricity = 5e-4;
  d.phase = 0.3;
  d.model = *enum_from_string<DisturberModel>(model);
  d.start = 0.5;
  d.ramp = 2.0;
  s.disturbers.push_back(d);
  s.duration = 3.5;
  s.integrator.max_step = 1e-2;
  return s;
}
}  // namespace

TEST(SpinUp, RotorAngleIsTheIntegralOfTheSpeedProfileAndTheForceFollows) {
  for (const char* model : {"body", "force"}) {
    const Scenario s = free_rack_with_fan(model);
    const DisturberSpec& d = s.disturbers[0];
    OrbitalModel m(s);
    Simulator sim(m);
    const int rack = m.body_index("rack"), rotor = m.body_index("rotor_fan");
    // the force model adds no mass: the rack alone; the body model carries the imbalance mass
    const double M = s.racks[0].mass + (d.model == DisturberModel::Body ? d.imbalance_mass : 0.0);
    const double me = d.imbalance_mass * d.eccentricity;
    double worst_angle = 0, worst_force = 0, before = 0;
    long during = 0;
    sim.run(s.duration, 0.01, [&](const Sample& smp) {
      const double t = smp.state().getTime();
      const double f = sample_body(m, rack, smp, m.orbit().at(t), s.terms).specific_force_cm.norm() * M;
      const Spin sp = disturber_spin(d, t);
      if (t < d.start - 1e-9) {
        before = std::max(before, f);
        return;
      }
      const double want = me * std::sqrt(std::pow(sp.rate, 4) + sp.acceleration * sp.acceleration);
      worst_force = std::max(worst_force, std::abs(f - want) / (me * d.speed * d.speed));
      if (t < d.start + d.ramp) ++during;
      if (rotor >= 0) {
        const double q = m.bodies()[rotor].term.mobod.getOneQ(smp.state(), 0);
        // the analytic integral of the quintic profile
        const double x = std::min(1.0, (t - d.start) / d.ramp);
        const double integral = t >= d.start + d.ramp ? t - d.start - 0.5 * d.ramp
                                                      : d.ramp * (2.5 * std::pow(x, 4) - 3 * std::pow(x, 5) + std::pow(x, 6));
        worst_angle = std::max(worst_angle, std::abs(q - (d.phase + d.speed * integral)));
      }
    });
    EXPECT_GT(during, 150) << model;
    EXPECT_EQ(before, 0.0) << model << ": a force before the start";
    EXPECT_LT(worst_force, 1e-6) << model << ": |F| - m e sqrt(w^4 + alpha^2), relative to m e W^2";
    if (std::string(model) == "body") {
      EXPECT_LT(worst_angle, 1e-6) << "rotor angle [rad] against the analytic integral";
    }
  }
}

// The low-frequency content of the rack's specific force after the start:
// a moving average over exactly one revolution (10 samples of a 10 Hz fan at
// 100 Hz) removes the fan's line and its harmonics; what is left is the
// umbilical modes' transient (0.07-0.5 Hz).  Its peak deviation from its mean
// over t in [20 s, 60 s], in micro-g.  The fan (model force: the thesis's
// prescribed imbalance force) starts at 5 s, abruptly or over `ramp`.
double low_frequency_peak_ug(const std::string& model, double start, double ramp) {
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/rotating_disturber.yaml");
  s.duration = 60.0;
  s.disturbers[0].model = *enum_from_string<DisturberModel>(model);
  s.disturbers[0].start = start;
  s.disturbers[0].ramp = ramp;
  OrbitalModel m(s);
  Simulator sim(m);
  const int rack = m.body_index("rack");
  const TermSwitches on = specific_force_terms(s);
  std::deque<Vec3> last;
  Vec3 sum = Vec3::Zero();
  std::vector<Vec3> avg;
  sim.run(s.duration, 1.0 / s.output.rate, [&](const Sample& smp) {
    const double t = smp.state().getTime();
    const Vec3 f = sample_body(m, rack, smp, m.orbit().at(t), on).specific_force_cm;
    last.push_back(f);
    sum += f;
    if (last.size() > 10) {
      sum -= last.front();
      last.pop_front();
    }
    if (last.size() == 10 && t >= 20.0) avg.push_back(sum / 10.0);
  });
  Vec3 mean = Vec3::Zero();
  for (const Vec3& a : avg) mean += a;
  mean /= static_cast<double>(avg.size());
  double peak = 0.0;
  for (const Vec3& a : avg) peak = std::max(peak, (a - mean).norm());
  return peak / kMicroG;
}

TEST(SpinUp, RampedStartLeavesASmallerLowFrequencyTransient) {
  const double abrupt = low_frequency_peak_ug("force", 5.0, 0.0), ramped = low_frequency_peak_ug("force", 5.0, 10.0);
  std::printf("rotating_disturber (model force, start 5 s), rack specific_force_cm, one-revolution average, peak over "
              "20-60 s: abrupt start %.4g ug, 10 s ramp %.4g ug (ratio %.3g)\n",
              abrupt, ramped, ramped / abrupt);
  EXPECT_GT(abrupt, 0.0);
  EXPECT_LT(ramped, 0.1 * abrupt);
}

// A rotor body that spins up needs a drive torque I_a alpha, which reacts on
// the rack: the body model shows it (the force model has no rotor inertia).
TEST(SpinUp, BodyModelSpinUpReactsOnTheRackThroughTheDriveTorque) {
  const double running = low_frequency_peak_ug("body", 0.0, 0.0);  // at speed from t = 0: no spin-up
  const double spun_up = low_frequency_peak_ug("body", 5.0, 10.0);
  std::printf("rotating_disturber (model body), same measure: running from t = 0 %.4g ug, spun up over 10 s from 5 s "
              "%.4g ug\n",
              running, spun_up);
  EXPECT_GT(spun_up, 10 * running);
}
