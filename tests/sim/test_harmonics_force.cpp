// disturbances.forces[i].shape: harmonics, an exercise-like periodic force:
// the force is the sum of its harmonics (harmonic k+1 at (k+1) x frequency)
// under the sine's envelope, and in the linear limit the rack's response to it
// is the superposition of the responses to its harmonics run one at a time as
// sine forces (the full Simbody model with the orbital terms off and a small
// force; the thesis's linear model exactly).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "arisim/disturbance/envelope.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/sim/thesis_run.hpp"

using namespace arisim;

namespace {

const double kTwoPi = 6.283185307179586;

PointForceSpec exercise(double start, double ramp) {
  PointForceSpec f;
  f.name = "exercise";
  f.shape = ForceShape::Harmonics;
  f.point = Vec3(0.3, -0.2, 0.5);
  f.direction = Vec3(0.2, 0.3, 1.0).normalized();
  f.frequency = 1.2;
  f.harmonics = {{0.010, 0.0}, {0.004, 0.6}, {0.0015, 1.3}};
  f.start = start;
  f.ramp = ramp;
  return f;
}

// Harmonic k of f as a sine force of its own.
PointForceSpec harmonic_as_sine(const PointForceSpec& f, size_t k) {
  PointForceSpec s = f;
  s.name = f.name + "_" + std::to_string(k + 1);
  s.shape = ForceShape::Sine;
  s.harmonics.clear();
  s.amplitude = f.harmonics[k].amplitude;
  s.phase = f.harmonics[k].phase;
  s.frequency = static_cast<double>(k + 1) * f.frequency;
  return s;
}

Scenario quiet_passive(double duration) {
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_passive.yaml",
                             {"duration=" + std::to_string(duration) + " s"});
  for (const auto& t : kTermTable) s.terms.*(t.flag) = false;
  s.station_motion = StationMotionSpec{};
  s.forces.clear();
  return s;
}

std::string tmp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

Eigen::MatrixXd rack_f(const Scenario& sc, bool thesis, const std::string& file) {
  RunOptions o;
  o.output_path = tmp(file);
  if (thesis) run_thesis_to_file(sc, o);
  else run_to_file(sc, o);
  return h5_read_matrix(o.output_path, "/rack/specific_force_cm");
}

}  // namespace

TEST(HarmonicsForce, IsTheSumOfItsHarmonicsUnderTheEnvelope) {
  const PointForceSpec f = exercise(0.5, 2.0);
  double peak = 0.0;
  for (int i = 0; i <= 2000; ++i) {
    const double t = 0.005 * i;  // 0 .. 10 s, through the start and the ramp
    double sum = 0.0;
    for (size_t k = 0; k < f.harmonics.size(); ++k) sum += point_force_magnitude(harmonic_as_sine(f, k), t);
    const double got = point_force_magnitude(f, t);
    EXPECT_NEAR(got, sum, 1e-15) << "t = " << t;
    if (t < f.start) {
      EXPECT_EQ(got, 0.0) << "t = " << t;
    }
    if (t >= f.start + f.ramp) {  // the envelope is 1: the closed form
      const double want = 0.010 * std::sin(kTwoPi * 1.2 * t) + 0.004 * std::sin(kTwoPi * 2.4 * t + 0.6) +
                          0.0015 * std::sin(kTwoPi * 3.6 * t + 1.3);
      EXPECT_NEAR(got, want, 1e-15) << "t = " << t;
    }
    peak = std::max(peak, std::abs(got));
  }
  EXPECT_GT(peak, 0.010);  // the harmonics add up somewhere above the fundamental's amplitude
  // mid-ramp: the quintic envelope E(s) = 10 s^3 - 15 s^4 + 6 s^5 times the sum
  const double t = 1.5, s = (t - 0.5) / 2.0, e = s * s * s * (10 - 15 * s + 6 * s * s);
  const double sum = 0.010 * std::sin(kTwoPi * 1.2 * t) + 0.004 * std::sin(kTwoPi * 2.4 * t + 0.6) +
                     0.0015 * std::sin(kTwoPi * 3.6 * t + 1.3);
  EXPECT_NEAR(point_force_magnitude(f, t), e * sum, 1e-15);
}

// The linear limit: a harmonics force's response equals the sum of the
// responses to its harmonics run alone, in the full model (orbital terms off,
// 1.5-10 mN on an 800 kg rack: rotations ~1e-6 rad, so the geometric
// nonlinearity is ~1e-6 relative) and in the thesis's linear model (exact).
TEST(HarmonicsForce, ResponseIsTheSuperpositionOfSingleSineRuns) {
  const Scenario base = quiet_passive(20.0);
  const PointForceSpec f = exercise(0.0, 1.0);
  for (bool thesis : {false, true}) {
    Scenario all = base;
    all.integrator.accuracy = 1e-11;
    all.forces.push_back(f);
    const std::string tag = thesis ? "thesis" : "full";
    const Eigen::MatrixXd whole = rack_f(all, thesis, "arisim_harm_" + tag + ".h5");
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(whole.rows(), whole.cols());
    for (size_t k = 0; k < f.harmonics.size(); ++k) {
      Scenario one = all;
      one.forces = {harmonic_as_sine(f, k)};
      const Eigen::MatrixXd r = rack_f(one, thesis, "arisim_harm_" + tag + "_" + std::to_string(k) + ".h5");
      ASSERT_EQ(r.rows(), whole.rows());
      sum += r;
    }
    const double peak = whole.cwiseAbs().maxCoeff(), err = (whole - sum).cwiseAbs().maxCoeff();
    std::printf("%s model: harmonics force response peak %.4e m/s^2 (%.4g ug), |whole - sum of single sines| "
                "%.3e m/s^2, relative %.3e\n",
                tag.c_str(), peak, peak / kMicroG, err, err / peak);
    EXPECT_GT(peak, 1e-7);                       // a response to compare (a force of ~1e-2 N on 800 kg)
    EXPECT_LT(err, (thesis ? 1e-9 : 1e-6) * peak) << tag;  // measured 1.2e-14 and 5.6e-9
  }
}
