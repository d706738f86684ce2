// OrbitalModel: a Scenario turned into a Simbody system in the LVLH frame.
//
// Bodies: the station (prescribed: a Bushing mobilizer driven by the station
// interface motion; free: a Free mobilizer held at its TEA by a PD attitude
// torque), each rack (Free), each disturber with model "body" (a rotor on a Pin
// joint on its host, spun by Motion::Steady).  Free mobilizers use 1-2-3 angles
// about an inboard frame placed at the body's equilibrium pose, so that q stays
// small and needs no normalisation.  Forces, one element per law: the orbital
// force element, one umbilical element each, the ARIS elements, the point
// loads (model/point_load_force.hpp), the prescribed imbalance forces
// (model/imbalance_force.hpp), a free station's interface motion
// (model/station_motion_load.hpp) and attitude control
// (elements/station_attitude_control.hpp).  The time-dependent ones read the
// model's LoadClock (model/load_clock.hpp).  The constructor also solves the
// equilibrium (see solve_equilibrium).
#pragma once

#include <Simbody.h>

#include "arisim/model/sample.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "arisim/disturbance/station_motion.hpp"
#include "arisim/elements/umbilical.hpp"
#include "arisim/model/load_clock.hpp"
#include "arisim/model/orbital_force.hpp"
#include "arisim/orbit/reference_orbit.hpp"
#include "arisim/scenario/scenario.hpp"

namespace arisim {

class ArisForceImpl;  // model/aris_force.hpp
class StationModesForce;  // model/station_modes.hpp
class StationAttitudeControl;  // elements/station_attitude_control.hpp
class PointLoadForce;  // model/point_load_force.hpp
class ImbalanceForce;  // model/imbalance_force.hpp

struct BodyEntry {
  std::string name;       // HDF5 group: "station", rack names, "rotor_NAME"
  std::string kind;       // station | rack | rotor
  TermBody term;          // mobilized body, mass, CM, inertia, external force
  bool prescribed = false;
  int disturber = -1;     // rotor: its index in the scenario's disturbers
};

struct UmbilicalEntry {
  std::string name;
  int rack_body = -1;     // index into bodies()
  UmbilicalParams* params = nullptr;  // owned by the model, read by the force
  SimTK::Force::Custom force;
  const UmbilicalForceImpl* impl = nullptr;
  Vec3 point_R = Vec3::Zero();
};

struct EquilibriumReport {
  double residual = 0.0;         // largest |udot| of the free bodies after the solve [m/s^2 or rad/s^2]
  std::vector<Vec6> preload;     // per umbilical [N; N m], F axes
  Vec3 station_torque = Vec3::Zero();  // feed-forward attitude torque [N m], station axes
};

// How a model starts beyond its scenario: set by programs, not a scenario key.
struct ModelStart {
  // rack name -> its ARIS controller's states at t = 0 (a steady-state start of
  // a sine dwell), applied after the equilibrium solve (which always sees zero
  // controller states); a rack not listed starts at zeros.
  std::map<std::string, std::vector<double>> aris_states;
  // Set: the whole Simbody state Y = [q; u; z] at t = 0 (a periodic steady
  // state found by shooting, sim/periodic_steady_state.hpp), in place of the
  // equilibrium, the racks' initial offsets and aris_states; the equilibrium
  // is still solved (it sets the preloads and the controllers' bias).
  std::vector<double> y;
};

class OrbitalModel {
 public:
  explicit OrbitalModel(const Scenario& sc, ModelStart start = {});
  ~OrbitalModel();
  OrbitalModel(const OrbitalModel&) = delete;
  OrbitalModel& operator=(const OrbitalModel&) = delete;

  const Scenario& scenario() const { return sc_; }
  const SimTK::MultibodySystem& system() const { return *system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return *matter_; }
  const SimTK::State& initial_state() const { return state0_; }
  const ReferenceOrbit& orbit() const { return *orbit_; }
  const std::vector<BodyEntry>& bodies() const { return bodies_; }
  const std::vector<UmbilicalEntry>& umbilicals() const { return umbilicals_; }
  const EquilibriumReport& equilibrium() const { return eq_; }
  int body_index(const std::string& name) const;  // -1 when absent
  double total_mass() const { return total_mass_; }
  // The ARIS controller elements, one per enabled ARIS, in rack order.
  const std::vector<ArisForceImpl*>& aris_elements() const { return aris_; }
  // The element of rack `rack` (an enabled ARIS there), else nullptr.
  const ArisForceImpl* aris(const std::string& rack) const;
  // The first element (in a scenario with one ARIS, the one), else nullptr.
  const ArisForceImpl* aris() const { return aris_.empty() ? nullptr : aris_.front(); }

  // A flexible station's modal element (station.mode: flexible), else nullptr.
  const StationModesForce* station_modes() const { return modes_; }
  // The station side of an attachment on station node `node` (empty: the
  // first node); the rigid station body when the station is not flexible.
  // rack_connection: an umbilical or ARIS actuator (one_way: it does not drive the modes).
  StationSide station_side(const std::string& node, bool rack_connection) const;
  // The node a rack's attachments sit on (racks[i].station_node, else the first node; empty: rigid station).
  std::string rack_node(const RackSpec& r) const;

  // Prepares s for evaluation at its (t, q, u): sets prescribed q and u,
  // realizes through Acceleration.
  void realize_acceleration(SimTK::State& s) const;
  // The same through Velocity only (what an output sample needs besides udot).
  void realize_velocity(SimTK::State& s) const;
  // Overwrites the entries of the prescribed mobilizers (the prescribed station,
  // the constant-speed rotors) in udot with their exact prescribed values at s's time.
  void set_prescribed_udot(const SimTK::State& s, SimTK::Vector& udot) const;
  // Closed-form kinematics (model/sample.hpp): true when every body is a Free
  // (Euler angles) or prescribed-Bushing child of Ground with its body frame
  // on the mobilizer frame, so that body_motions() applies.
  bool closed_form_kinematics() const { return !kin_.empty(); }
  // Every body's motion (per MobilizedBodyIndex) at time t from Y = [q; u; z]
  // and its derivative, without Simbody; the prescribed station's from its
  // prescribed motion.  Only when closed_form_kinematics().
  void body_motions(double t, const double* y, const double* ydot, std::vector<BodyMotion>& out) const;

  // The known inputs that drive the model (the encke integrator's, sim/
  // stepper.hpp): functions of time only, in blocks of channels (first
  // channel; -1: none):
  //   station     9 or 18: the interface motion, StationMotion::inputs (when the
  //               scenario moves the station)
  //   loads       3 per point force: its force [N], body (node) axes
  //   imbalances  3 per force-model disturber: its force [N], host axes
  //   rotors      2 per rotor body: cos and sin of its angle q(t) (the Pin's
  //               q, from its spin law); rotor_q: that q's index in Y
  struct InputChannels {
    int station = -1, loads = -1, imbalances = -1, rotors = -1, count = 0;
    std::vector<int> rotor_q;
  };
  const InputChannels& input_channels() const { return inputs_; }
  // The count values at t (zeros while quiet).
  void known_input_values(double t, double* w) const;
  // The highest angular frequency in them [rad/s]: the fans' speeds, the
  // sines' and harmonics' frequencies, the PSD records' f_max, a CSV record's
  // Nyquist frequency (0: none); what a substep of the encke integrator must
  // resolve.
  double known_input_max_frequency() const;
  // A probe: every evaluation of the model sees the station, load and
  // imbalance channels offset by dw (count values; null: none) until it is
  // cleared.  A rotor's channels are not probed: its angle is in the state.
  void set_input_probe(const double* dw) const;

  // Times at which a load jumps (steps, impulse edges), in (0, t_end), sorted.
  // The integrators stop and restart there.
  std::vector<double> load_breakpoints(double t_end) const;
  // The integrator works on [lo, hi] between two breakpoints: loads are
  // evaluated inside it (the one-sided limit at its ends), so a jump at an
  // end belongs to the interval on its far side.  The window is no part of
  // the model's definition: it lives in the LoadClock the loads read (owned
  // here, beside the system it drives), which a run moves.
  void set_load_window(double lo, double hi) const { clock_->set_window(lo, hi); }
  const LoadClock& load_clock() const { return *clock_; }

 private:
  void build();
  void solve_equilibrium();
  void set_initial_offsets();
  void add_aris(const ArisSpec& a);
  void add_loads_and_station_control();
  void capture_aris_bias();
  // The equilibrium is that of the quasi-steady loads with the rotating
  // imbalances averaged: over equilibrium_phases() rotor phases (8 with rotor
  // bodies, else 1); equilibrium_state(k) is the initial state at t = 0 with
  // every rotor at its phase + 2 pi k / phases.
  int equilibrium_phases() const;
  SimTK::State equilibrium_state(int phase) const;

  Scenario sc_;
  std::unique_ptr<ReferenceOrbit> orbit_;
  std::unique_ptr<StationMotion> station_motion_;
  std::unique_ptr<SimTK::MultibodySystem> system_;
  std::unique_ptr<SimTK::SimbodyMatterSubsystem> matter_;
  std::unique_ptr<SimTK::GeneralForceSubsystem> forces_;
  std::vector<BodyEntry> bodies_;
  std::vector<UmbilicalEntry> umbilicals_;
  std::vector<std::unique_ptr<UmbilicalParams>> umbilical_params_;
  SimTK::State state0_;
  EquilibriumReport eq_;
  double total_mass_ = 0.0;
  // The loads' clock (window and quiet switch), read by the time-dependent
  // elements and the station motion through a pointer: a separate object, so
  // that a run moves the window without changing the model.
  std::unique_ptr<LoadClock> clock_ = std::make_unique<LoadClock>();
  InputChannels inputs_;
  const PointLoadForce* loads_force_ = nullptr;     // owned by its Force::Custom (else none)
  const ImbalanceForce* imbalance_force_ = nullptr;  // likewise
  std::vector<std::pair<int, double>> rotor_spin_;         // per rotor channel pair: disturber, q(0) - angle(0)
  void setup_input_channels();
  StationAttitudeControl* attitude_ = nullptr;  // a free station's, owned by its Force::Custom (else none)
  std::vector<ArisForceImpl*> aris_;  // each owned by its Force::Custom
  StationModesForce* modes_ = nullptr;  // a flexible station's, owned by its Force::Custom
  struct KinBody {
    int mobod = 0;           // MobilizedBodyIndex
    bool bushing = false;    // the prescribed station; else Free with Euler angles
    int q0 = 0, u0 = 0;      // first q and first u in Y (u0 counted from Y's start)
    SimTK::Transform X_GF;   // inboard frame (fixed in Ground)
  };
  std::vector<KinBody> kin_;  // empty: no closed form (e.g. a rotor on a rack)
  void setup_closed_form_kinematics();
  ModelStart start_;
};

}  // namespace arisim
