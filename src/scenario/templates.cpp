// Starting scenarios (scenario/templates.hpp).  The numbers are the thesis's
// baseline rack (docs/thesis-numbers.md); the station's inertia, attitude and
// the rack's location are illustrative.
#include "arisim/scenario/templates.hpp"

#include <stdexcept>

namespace arisim {
namespace {

const char* kHead = R"(# A starting scenario: edit the values, then check it with
#   arisim validate FILE        (the resolved scenario in SI, and a summary)
# and run it with
#   arisim run FILE -o FILE.h5
# Every key, its unit and its default: docs/scenario-reference.md, or `arisim keys`.
# Every dimensional value carries its unit ("54.916 slug", "100 Hz"); the units
# accepted: `arisim units`.  A bare number is an error unless the file says
# bare_numbers: si (then it is SI: kg, m, s, rad, N, Hz).
)";

const char* kBase = R"(duration: 100 s              # simulated time
orbit:
  altitude: 400 km           # circular orbit at this altitude (or semi_major_axis)
  eccentricity: 0            # 0 = circular
output:
  rate: 100 Hz               # samples per second written to the HDF5 file
station:
  mode: prescribed           # prescribed: the station follows its orbit; free: it reacts to the racks
  mass: 4.0e5 kg
  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}   # principal moments (illustrative)
  attitude: [-2 deg, -3 deg, 1 deg]   # torque equilibrium attitude, 1-2-3 angles LVLH -> station
racks:
  - name: rack
    mass: 54.916 slug        # the thesis's baseline rack
    inertia:                 # about the rack's centre of mass, rack axes
      value:
        - [183,        -0.0076831,  0.11565]
        - [-0.0076831, 194.99,     -7.1478]
        - [0.11565,    -7.1478,     81.279]
      unit: slug*ft^2
    position: [0 m, 3.0 m, 1.5 m]      # rack CM from the station CM, station axes (illustrative)
umbilicals:
  - name: umbilical
    rack: rack               # the rack it holds
    k_translation: [86.4 lbf/ft, 104.4 lbf/ft, 104.4 lbf/ft]
    k_rotation: [53.17 lbf*ft/rad, 109.27 lbf*ft/rad, 78.56 lbf*ft/rad]
    point: [-0.363 ft, -0.342 ft, -2.42 ft]   # where it acts, from the rack CM
    damping_ratio: 0.015     # modal damping ratio of the rack modes
disturbances:
  station:
    sines:                   # station vibration at the rack's interface
      - kind: translation
        axis: [1, 0, 0]
        amplitude: 0.1 ug    # micro-g (1e-6 x 9.80665 m/s^2)
        frequency: 0.1 Hz
points:
  - name: experiment         # a science point: its specific force is recorded
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]
)";

const char* kAris = R"(aris:                        # the ARIS active isolation controller (docs/aris.md)
  enabled: true
  rack: rack                 # the rack it isolates
  loop_gain: 1               # 1: the production/robust gain
  # controller: the thesis's blocks by default; force_limit: per-actuator limit
  force_limit: 10 N
)";

const char* kDisturber = R"(disturbers:                  # an imbalanced rotor on the rack (a fan)
  - name: fan
    body: rack
    position: [1.75 ft, 1.59 ft, 3.17 ft]   # from the rack CM, rack axes
    axis: [0, 0, 1]          # spin axis
    speed: 1800 rpm          # or "30 Hz" (revolutions per second) or rad/s
    rotor_mass: 2 kg         # imbalance 0.5 % of the rotor mass at 0.5 % of its radius
    rotor_radius: 0.1 m      #   unless imbalance_mass and eccentricity are given
)";

}  // namespace

const std::vector<std::string>& scenario_template_names() {
  static const std::vector<std::string> n = {"passive", "aris", "disturber"};
  return n;
}

std::string scenario_template(const std::string& name) {
  if (name == "passive")
    return std::string(kHead) + "name: passive\ndescription: the baseline rack on its umbilicals, passive\n" + kBase;
  if (name == "aris")
    return std::string(kHead) + "name: aris\ndescription: the baseline rack isolated by ARIS\n" + kBase + kAris;
  if (name == "disturber")
    return std::string(kHead) + "name: disturber\ndescription: the baseline rack with a fan on it\n" + kBase +
           kDisturber;
  throw std::invalid_argument("unknown template '" + name + "' (passive, aris, disturber)");
}

}  // namespace arisim
