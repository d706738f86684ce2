// What a run records, computed from a Sample (model/sample.hpp: a state
// realized through Velocity and every body's acceleration).
//
// Specific force (what an accelerometer reads) at a point P of a body:
//   f_P = a_P,inertial - g(P) = a_P,rel - orbital_acceleration(p_P, v_P)
// (orbit/terms.hpp), and at a body's CM also minus the extended-body gravity
// force per unit mass.  output.specific_force selects which terms enter:
//   consistent: the terms switched on in the model, so that f_CM is the
//               body's contact force (plus external force) over its mass;
//   kinematic:  every term, whatever the model integrated.
#pragma once

#include <Simbody.h>

#include <string>
#include <vector>

#include "arisim/io/recorder.hpp"
#include "arisim/model/orbital_model.hpp"
#include "arisim/model/sample.hpp"

namespace arisim {

struct BodySample {
  Vec3 position, velocity;          // CM, LVLH [m], [m/s]
  Eigen::Vector4d attitude;         // quaternion w,x,y,z of R_LB (LVLH -> body)
  Vec3 angular_velocity;            // relative to LVLH, body axes [rad/s]
  Vec3 specific_force_cm;           // body axes [m/s^2]
  Vec3 angular_acceleration;        // inertial, body axes [rad/s^2]
};

BodySample sample_body(const OrbitalModel& m, int body, const Sample& s, const FrameState& fs,
                       const TermSwitches& f_terms);
// Specific force at a point of a body (body axes from its CM), body axes.
Vec3 point_specific_force(const OrbitalModel& m, int body, const Vec3& point_B, const Sample& s,
                          const FrameState& fs, const TermSwitches& f_terms);

// The "frame" attribute of a quantity in a body's axes: "body:rack", "body:station".
std::string body_frame(const std::string& body);

// A rack's pose relative to its station interface frame I (the rack's nominal
// pose, fixed in the station: origin at racks[i].position, axes racks[i].attitude):
// CM displacement in I axes [m] and the rotation vector of R_IR [rad].
struct RelativePose {
  Vec3 position = Vec3::Zero(), rotation = Vec3::Zero();
};
RelativePose relative_pose(const OrbitalModel& m, int rack_body, const RackSpec& r, const Sample& s);

// A rack's sway against racks[i].sway_limit over the samples of a run: add()
// each sample's relative_position; finish() writes the attributes of
// /RACK/relative_position (max_norm [m]; with a limit, sway_limit [m],
// sway_limit_exceeded 1/0 and sway_limit_exceeded_samples) and returns a
// warning when the limit was exceeded ("" otherwise).
struct SwayMonitor {
  std::string rack;
  double limit = 0.0;     // [m], 0: none
  double max_norm = 0.0;  // largest |relative_position| [m]
  long exceeded = 0;      // samples above the limit
  void add(const Vec3& relative_position);
  void declare(Recorder& rec) const;  // the limit's attributes, when the dataset is declared
  std::string finish(Recorder& rec) const;
};

// The HDF5 group of the datasets and attributes of rack `rack`'s ARIS
// controller in a run with `controllers` of them: "/aris" when it is the only
// one, "/aris/RACK" when there are several.
std::string aris_output_group(size_t controllers, const std::string& rack);

// Declares the datasets of a run on a recorder and appends one sample row per call.
class OutputWriter {
 public:
  OutputWriter(const OrbitalModel& model, Recorder& rec);
  void write(const Sample& s);
  // Recorded samples in which at least one ARIS actuator command (of any
  // controller) exceeded its force limit (-1 without an ARIS controller),
  // including those counted before a resume (set_saturated_before).
  long aris_saturated_samples() const { return aris_.empty() ? -1 : saturated_; }
  void set_saturated_before(long n) { saturated_ = n; }
  // At the end of a run: writes each rack's largest sway (attribute max_norm of
  // /RACK/relative_position) and, with racks[i].sway_limit, whether and in how
  // many samples it was exceeded; returns a warning per rack that exceeded it.
  // (A resumed run counts the samples written since the resume.)
  std::vector<std::string> finish();

 private:
  const OrbitalModel& m_;
  Recorder& rec_;
  TermSwitches f_terms_;
  int time_id_ = -1;
  struct BodyIds {
    int body, pos, vel, att, w, f, alpha;
  };
  std::vector<BodyIds> bodies_;
  struct PointIds {
    int body, id;
    Vec3 point;
    StationSide side;  // points[i].node on a flexible station: the point follows that node
  };
  int eta_id_ = -1, eta_dot_id_ = -1;  // /station/modes/eta, eta_dot (flexible station)
  std::vector<PointIds> points_;
  std::vector<int> elements_;
  struct RackIds {
    int body = -1, pos = -1, rot = -1;  // GROUP/relative_position, GROUP/relative_rotation
    const RackSpec* spec = nullptr;
    SwayMonitor sway;
  };
  std::vector<RackIds> racks_;
  struct ArisIds {
    const ArisForceImpl* element;
    int force, states;  // GROUP/actuator_force, GROUP/controller_states (-1: not recorded)
  };
  std::vector<ArisIds> aris_;
  long saturated_ = 0;
};

}  // namespace arisim
