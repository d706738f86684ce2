// The scenario's enumerated keys as C++ enums.
//
// A key that takes one of a fixed set of values (integrator.method,
// station.mode, umbilicals[].preload, ...) is an enum class past the loader:
// code compares enum values, never text.  Each enum's values and their YAML
// text are listed once, in the schema table (src/scenario/schema.cpp); the
// loader reads the text through that table, and the resolved JSON, the summary,
// the key reference and the run file's attributes print it back through
// to_string.  Adding a value: add it to the enum here and its text to its table
// in schema.cpp.
#pragma once

#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "arisim/aris/controller_spec.hpp"

namespace arisim {

// integrator.method
enum class IntegratorMethod { Dopri5, Rkm, Cpodes, CvodeBdf, CvodeAdams, ArkodeErk, ArkodeDirk, ArkodeImex, Etdrk4, Encke };
// output.specific_force: consistent (contact force / mass) | kinematic (a_inertial - g)
enum class SpecificForceMode { Consistent, Kinematic };
// output.accelerations: evaluated (dynamics at the sample) | interpolated (the integrator's interpolant)
enum class AccelerationSource { Evaluated, Interpolated };
// station.mode
enum class StationMode { Prescribed, Free, Flexible };
// station.coupling (flexible): two_way (the racks' reactions drive the modes) |
// one_way (modal motion without the racks' reaction, then imposed).
enum class StationCoupling { TwoWay, OneWay };
// station.interface (flexible): per_node (each attachment at its own node) |
// rigid_patch (every attachment of a rack moves with one node, rigidly transported).
enum class StationInterface { PerNode, RigidPatch };
// umbilicals[].preload (elements/umbilical.hpp applies it)
enum class PreloadMode { Spring, Station, Rack, None };
// disturbers[].model: body (a rotor body in the multibody model) | force (the prescribed m e W^2 force)
enum class DisturberModel { Body, Force };
// disturbances.station.sines[].kind, disturbances.station.random[].kind
enum class MotionKind { Translation, Rotation };
// disturbances.forces[].shape
enum class ForceShape { Sine, Step, Impulse, Harmonics };
// aris.sensors.accelerometers.location: heads (each head point) | cm (the CM's, through Txtow)
enum class AccelerometerLocation { Heads, Cm };
// aris.controller.pk.mass is aris::PkMass (aris/controller_spec.hpp).

// One value of an enum and its text in a scenario file.
template <class E>
struct EnumName {
  E value;
  const char* text;
};

template <class E>
struct is_scenario_enum : std::false_type {};

// The table of E's values and their text, in the order the key reference lists
// them (defined in schema.cpp).
template <class E>
const std::vector<EnumName<E>>& enum_names();

#define ARISIM_SCENARIO_ENUM(E)                          \
  template <>                                            \
  struct is_scenario_enum<E> : std::true_type {};        \
  template <>                                            \
  const std::vector<EnumName<E>>& enum_names<E>();
ARISIM_SCENARIO_ENUM(IntegratorMethod)
ARISIM_SCENARIO_ENUM(SpecificForceMode)
ARISIM_SCENARIO_ENUM(AccelerationSource)
ARISIM_SCENARIO_ENUM(StationMode)
ARISIM_SCENARIO_ENUM(StationCoupling)
ARISIM_SCENARIO_ENUM(StationInterface)
ARISIM_SCENARIO_ENUM(PreloadMode)
ARISIM_SCENARIO_ENUM(DisturberModel)
ARISIM_SCENARIO_ENUM(MotionKind)
ARISIM_SCENARIO_ENUM(ForceShape)
ARISIM_SCENARIO_ENUM(AccelerometerLocation)
ARISIM_SCENARIO_ENUM(aris::PkMass)
#undef ARISIM_SCENARIO_ENUM

template <class E>
using if_scenario_enum = std::enable_if_t<is_scenario_enum<E>::value, int>;

// The text of a value ("dopri5" for IntegratorMethod::Dopri5).
template <class E, if_scenario_enum<E> = 0>
std::string to_string(E v) {
  for (const auto& n : enum_names<E>())
    if (n.value == v) return n.text;
  return "?";  // not reached: every value has a row (a test checks it)
}

// The value of a text, or nullopt when it is none of them.
template <class E, if_scenario_enum<E> = 0>
std::optional<E> enum_from_string(const std::string& text) {
  for (const auto& n : enum_names<E>())
    if (text == n.text) return n.value;
  return std::nullopt;
}

// Every text of E, in table order.
template <class E, if_scenario_enum<E> = 0>
std::vector<std::string> enum_texts() {
  std::vector<std::string> out;
  for (const auto& n : enum_names<E>()) out.push_back(n.text);
  return out;
}

}  // namespace arisim
