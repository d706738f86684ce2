// `arisim run --model thesis` with ARIS on uses the rack's own umbilical
// damping (model/rack_at_cm.hpp), whatever it is: here a damping matrix of
// zeta = 0.3 modal damping on umbilicals[0] (not a damping_ratio, so a run
// that fell back to a fixed zeta = 0.015 would be wrong), against the ARIS
// rigid-rack loop assembled independently from aris::rack_plant with that
// damping, stepped with the same first-order hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "arisim/aris/controller.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/io/recorder.hpp"
#include "arisim/aris/discretize.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/thesis_run.hpp"

using namespace arisim;

namespace {
constexpr double kTwoPi = 6.283185307179586;

// baseline_aris without its fan and station motion, the umbilical's damping
// given as the matrix of modal damping zeta on its own K at the CM, moved to
// its point; a 1 N sine force at the rack CM along x.
Scenario scenario(double zeta, double f_hz) {
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml", {"duration=30 s"});
  s.disturbers.clear();
  s.station_motion = StationMotionSpec{};
  UmbilicalSpec& u = s.umbilicals.at(0);
  const RackSpec& r = s.racks.at(0);
  const Mat6 M = rigid_body_mass_matrix(r.mass, r.inertia);
  u.damping = transfer_from_origin(modal_damping(M, transfer_to_origin(u.stiffness, u.point), zeta), u.point);
  u.damping_ratio.reset();
  PointForceSpec f;
  f.name = "shaker";
  f.body = r.name;
  f.point = Vec3::Zero();
  f.direction = Vec3::UnitX();
  f.amplitude = 1.0;
  f.frequency = f_hz;
  s.forces.push_back(f);
  return s;
}

// The reference: rack_plant(M, K_umb + K_act, C) closed by the controller,
// input F_x at the CM (plant input 6), output rack CM x'' (output 0), FOH steps.
Eigen::VectorXd reference(const Scenario& s, double zeta, double f_hz) {
  const ArisSetup a = build_aris_setup(s, *find_aris(s, s.racks[0].name));
  const RackSpec& r = s.racks[0];
  const Mat6 M = rigid_body_mass_matrix(r.mass, r.inertia);
  const UmbilicalSpec& u = s.umbilicals[0];
  const Mat6 C = modal_damping(M, transfer_to_origin(u.stiffness, u.point), zeta);
  const aris::ArisClosedLoop cl = aris::close_aris_loop(M, a.K_umb, a.K, C, Vec3::Zero(), a.geometry, a.controller);
  const double dt = 1.0 / s.output.rate;
  const long n = static_cast<long>(std::floor(s.duration / dt + 1e-9));
  const Eigen::MatrixXd B = cl.loop.B.col(6);
  const aris::HoldStep d = aris::foh(cl.loop.A, B, dt);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(cl.loop.A.rows()), y(n + 1);
  auto force = [&](double t) { return std::sin(kTwoPi * f_hz * t); };
  for (long k = 0; k <= n; ++k) {
    y[k] = cl.loop.C.row(0).dot(x) + cl.loop.D(0, 6) * force(k * dt);
    x = d.Ad * x + d.Bd * force(k * dt) + d.Bd1 * force((k + 1) * dt);
  }
  return y;
}
}  // namespace

TEST(ThesisRunLoop, UsesTheRacksOwnUmbilicalDamping) {
  const double zeta = 0.3, f = 0.08;  // near the umbilical modes (0.05-0.38 Hz), where damping shows
  const Scenario s = scenario(zeta, f);
  RunOptions o;
  o.output_path = (std::filesystem::temp_directory_path() / "arisim_thesis_loop_zeta.h5").string();
  run_thesis_to_file(s, o, LinearStepping::Foh);
  const Eigen::MatrixXd run = h5_read_matrix(o.output_path, "/rack/specific_force_cm");
  const Eigen::VectorXd ref = reference(s, zeta, f), ref015 = reference(s, 0.015, f);
  ASSERT_EQ(run.rows(), ref.size());
  double diff = 0.0, diff015 = 0.0, peak = 0.0;
  for (Eigen::Index k = 0; k < ref.size(); ++k) {
    const double a = run(k, 0) - run(0, 0);  // minus the quasi-steady constant
    diff = std::max(diff, std::abs(a - ref[k]));
    diff015 = std::max(diff015, std::abs(ref015[k] - ref[k]));
    peak = std::max(peak, std::abs(ref[k]));
  }
  std::printf("run --model thesis, ARIS, umbilical damping matrix of zeta %.2f, 1 N %.2f Hz force, 30 s: "
              "peak %.4g m/s^2, |run - reference| %.2e, |reference(zeta 0.015) - reference| %.2e\n",
              zeta, f, peak, diff, diff015);
  // the test can fail: the loop with zeta 0.015 is far from the reference
  ASSERT_GT(diff015, 1e-2 * peak);
  EXPECT_LT(diff, 1e-8 * peak);
}
