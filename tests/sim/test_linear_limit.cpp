// The limit that ties the full model to the thesis's: with every orbital term
// off and small amplitudes, the nonlinear Simbody model and the thesis's linear
// model (Eq. 73) give the same rack response, sample by sample.
#include <gtest/gtest.h>

#include <filesystem>

#include "arisim/io/recorder.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/sim/simulation.hpp"
#include "arisim/sim/thesis_run.hpp"

using namespace arisim;

TEST(LinearLimit, FullModelWithTermsOffEqualsThesisModelSampleBySample) {
  std::vector<std::string> off;
  for (const char* t : {"tidal_gravity", "centripetal", "coriolis", "tangential", "gravity_gradient_torque",
                        "gravity_gradient_force", "rotational_coupling", "external_forces"})
    off.push_back(std::string("terms.") + t + "=false");
  off.push_back("duration=60 s");
  Scenario s = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_passive.yaml", off);
  const auto dir = std::filesystem::temp_directory_path();
  RunOptions full, thesis;
  full.output_path = (dir / "arisim_limit_full.h5").string();
  thesis.output_path = (dir / "arisim_limit_thesis.h5").string();
  run_to_file(s, full);
  run_thesis_to_file(s, thesis);
  for (const char* ds : {"/rack/specific_force_cm", "/points/experiment/specific_force", "/rack/angular_acceleration"}) {
    const Eigen::MatrixXd a = h5_read_matrix(full.output_path, ds), b = h5_read_matrix(thesis.output_path, ds);
    ASSERT_EQ(a.rows(), b.rows());
    const double peak = a.cwiseAbs().maxCoeff(), diff = (a - b).cwiseAbs().maxCoeff();
    std::printf("%s: peak %.4e, max |full - thesis| %.3e (relative %.2e)\n", ds, peak, diff, diff / peak);
    EXPECT_GT(peak, 0.0);
    EXPECT_LT(diff, 1e-4 * peak) << ds;
  }
}
