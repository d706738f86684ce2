// integrator.method etdrk4 on the full nonlinear model (every orbital term on):
// it converges to the dopri5 1e-12 reference with the order of the method,
// under the stiff 25 Hz elliptic ARIS loop of rme_high_gain and its broadband
// station input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "arisim/io/recorder.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"

using namespace arisim;

namespace {
std::string tmp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

Eigen::MatrixXd specific_force(const std::vector<std::string>& sets, const std::string& file) {
  std::vector<std::string> all = {"duration=10 s"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Scenario sc = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/rme_high_gain.yaml", all);
  RunOptions o;
  o.output_path = tmp(file);
  run_to_file(sc, o);
  return h5_read_matrix(o.output_path, "/rack/specific_force_cm");
}
}  // namespace

// Steps of 50 ms (the output interval, the default), 25 ms and 12.5 ms: the
// error against the reference falls by more than 2^3 per halving, and at
// the default step it is below the 1e-4 ug the speed targets ask for.
TEST(Etdrk4Model, ConvergesToTheReferenceWithItsOrderOnTheStiffArisLoop) {
  const Eigen::MatrixXd ref = specific_force(
      {"integrator.method=dopri5", "integrator.accuracy=1e-12", "output.accelerations=evaluated"}, "etd_ref.h5");
  std::vector<double> err;
  for (const char* h : {"50 ms", "25 ms", "12.5 ms"}) {
    const Eigen::MatrixXd f =
        specific_force({"integrator.method=etdrk4", std::string("integrator.max_step=") + h}, "etd_h.h5");
    ASSERT_EQ(f.rows(), ref.rows());
    err.push_back((f - ref).cwiseAbs().maxCoeff() / 9.80665e-6);
    std::printf("etdrk4 on rme_high_gain (10 s), step %s: error %.3e ug\n", h, err.back());
  }
  EXPECT_LT(err[0], 1e-4);
  for (size_t i = 0; i + 1 < err.size(); ++i) EXPECT_GT(err[i] / err[i + 1], 8.0) << "halving " << i;
}
