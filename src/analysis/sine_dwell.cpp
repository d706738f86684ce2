// The sine dwell on the full model with the Simulator; see
// include/arisim/analysis/sine_dwell.hpp.
#include "arisim/analysis/sine_dwell.hpp"

#include "arisim/model/orbital_model.hpp"
#include "arisim/sim/simulation.hpp"

namespace arisim::analysis {

linear::SineDwellResult sine_dwell(const Scenario& sc, int input, int output, const std::vector<double>& freqs_hz,
                                   const linear::FullLinearOptions& lo, const linear::SineOptions& so) {
  const linear::SimRunner run = [](const OrbitalModel& m, double t_end, double dt,
                                   const std::function<void(const Sample&)>& on_sample) {
    Simulator sim(m);
    sim.run(t_end, dt, on_sample);
  };
  return linear::sine_dwell(sc, input, output, freqs_hz, lo, so, run);
}

}  // namespace arisim::analysis
