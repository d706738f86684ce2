// integrator.method encke on the full nonlinear model (every orbital term on),
// at each shipped scenario's own settings, against the dopri5 1e-12 reference
// with evaluated accelerations: each kind of known input (the broadband
// station motion, rotor bodies' angles, point forces and force-model
// imbalances on a flexible station's nodes, a rotor on a free station) carries
// its linear response exactly, and what is left in the sampled rest stays
// below the speed targets' 1e-4 ug.
#include <gtest/gtest.h>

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

// max over the racks of |specific_force_cm - reference| [ug] over `duration`
double error_ug(const std::string& scenario, const std::string& duration, const std::vector<std::string>& sets = {}) {
  auto run = [&](std::vector<std::string> s, const std::string& file) {
    s.insert(s.begin(), "duration=" + duration);
    const Scenario sc = load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/" + scenario + ".yaml", s);
    RunOptions o;
    o.output_path = tmp(file);
    run_to_file(sc, o);
    std::vector<Eigen::MatrixXd> f;
    for (const auto& r : sc.racks) f.push_back(h5_read_matrix(o.output_path, "/" + r.name + "/specific_force_cm"));
    return f;
  };
  const auto ref = run({"integrator.method=dopri5", "integrator.accuracy=1e-12", "output.accelerations=evaluated"},
                       "encke_ref_" + scenario + ".h5");
  const auto enc = run(sets, "encke_" + scenario + ".h5");
  double err = 0.0;
  for (size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(enc[i].rows(), ref[i].rows());
    err = std::max(err, (enc[i] - ref[i]).cwiseAbs().maxCoeff() / 9.80665e-6);
  }
  std::printf("encke on %s (%s): error %.3e ug\n", scenario.c_str(), duration.c_str(), err);
  return err;
}
}  // namespace

// The broadband station acceleration (three PSD records) under the stiff
// 25 Hz elliptic loop, macro steps of 1 s (20 output samples).
TEST(EnckeModel, BroadbandStationMotionUnderTheStiffArisLoop) {
  EXPECT_LT(error_ug("rme_high_gain", "20 s"), 1e-5);
}

// A 10 Hz rotor body on the rack: its imbalance as cos and sin of the known
// rotor angle, macro steps of 0.5 s (five fan periods).
TEST(EnckeModel, RotorBodyOnTheRack) { EXPECT_LT(error_ug("rotating_disturber", "10 s"), 1e-4); }

// A 3 Hz rotor body on a free station (the station a body, moved by it).
TEST(EnckeModel, RotorBodyOnAFreeStation) { EXPECT_LT(error_ug("station_disturber", "10 s"), 1e-5); }

// A harmonics point force and a 40 Hz force-model pump on the nodes of a
// flexible station, two ARIS loops, 24 modes.
TEST(EnckeModel, PointForcesAndImbalancesOnFlexibleStationNodes) {
  EXPECT_LT(error_ug("flexible_station", "5 s"), 1e-4);
}
